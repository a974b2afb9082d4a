#include "rtgnav_core/message_yaml.hpp"

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastcdr/exceptions/Exception.h>
#include <fastcdr/exceptions/NotEnoughMemoryException.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

namespace rtgnav {
namespace {

namespace fcdr = eprosima::fastcdr;
using Array = FieldDefinition::Array;

const char* const kStringTag = "!!str";

YAML::Node string_scalar(const std::string& text) {
  YAML::Node node(text);
  node.SetTag(kStringTag);
  return node;
}

// As Python's repr (what ros2 prints): shortest round-trip digits, ".0" on whole numbers.
template <typename Float>
std::string format_float(Float value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  char text[64];
  const auto result = std::to_chars(text, text + sizeof(text), value);
  std::string out(text, result.ptr);
  if (out.find_first_of(".e") == std::string::npos) out += ".0";
  return out;
}

size_t primitive_size(FieldType type) {
  switch (type) {
    case FieldType::Bool: case FieldType::Byte: case FieldType::Char: case FieldType::Int8: case FieldType::UInt8:
      return 1;
    case FieldType::Int16: case FieldType::UInt16: return 2;
    case FieldType::Float32: case FieldType::Int32: case FieldType::UInt32: return 4;
    case FieldType::Float64: case FieldType::Int64: case FieldType::UInt64: return 8;
    default: return 1;  // strings and messages: at least one byte each on the wire
  }
}

std::string to_utf8(const std::wstring& text) {
  std::string out;
  for (const wchar_t wide : text) {
    const auto c = static_cast<uint32_t>(wide);
    if (c < 0x80) {
      out += static_cast<char>(c);
    } else if (c < 0x800) {
      out += static_cast<char>(0xC0 | (c >> 6));
      out += static_cast<char>(0x80 | (c & 0x3F));
    } else if (c < 0x10000) {
      out += static_cast<char>(0xE0 | (c >> 12));
      out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (c & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (c >> 18));
      out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (c & 0x3F));
    }
  }
  return out;
}

std::wstring from_utf8(const std::string& text) {
  std::wstring out;
  for (size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    const int extra = c < 0x80 ? 0 : c < 0xE0 ? 1 : c < 0xF0 ? 2 : 3;
    uint32_t code = extra == 0 ? c : c & (0x3F >> extra);
    for (int k = 1; k <= extra && i + k < text.size(); ++k) code = (code << 6) | (text[i + k] & 0x3F);
    out += static_cast<wchar_t>(code);
    i += static_cast<size_t>(extra) + 1;
  }
  return out;
}

class Decoder {
 public:
  Decoder(MessageDefinitions& definitions, const DecodeOptions& options, fcdr::Cdr& cdr, size_t size)
      : definitions_(definitions), options_(options), cdr_(cdr), size_(size) {}

  YAML::Node message(const std::string& type_name, const std::string& path) {
    const MessageDefinition& definition = definitions_.get(type_name);
    YAML::Node node(YAML::NodeType::Map);
    for (const FieldDefinition& field : definition.fields) {
      node[field.name] = this->field(field, path.empty() ? field.name : path + "." + field.name);
    }
    return node;
  }

 private:
  YAML::Node field(const FieldDefinition& field, const std::string& path) {
    if (field.array == Array::None) return element(field, path);
    size_t count = field.array_size;
    if (field.array != Array::Fixed) {
      uint32_t length = 0;
      cdr_ >> length;
      count = length;
      if (field.array == Array::Bounded && count > field.array_size) {
        throw MessageYamlError(path + ": " + std::to_string(count) + " elements in a sequence bounded to " +
                               std::to_string(field.array_size));
      }
    }
    const size_t left = size_ - cdr_.getSerializedDataLength();
    if (count > left / primitive_size(field.type)) {
      throw MessageYamlError(path + ": " + std::to_string(count) + " elements cannot fit in the " +
                             std::to_string(left) + " bytes left of the sample");
    }
    YAML::Node list(YAML::NodeType::Sequence);
    for (size_t i = 0; i < count; ++i) {
      YAML::Node item = element(field, path + "[" + std::to_string(i) + "]");
      if (i < options_.truncate_length) list.push_back(item);
    }
    if (count > options_.truncate_length) list.push_back(string_scalar("..."));
    return list;
  }

  template <typename Integer>
  std::string integer() {
    Integer value{};
    cdr_ >> value;
    return std::to_string(value);
  }

  YAML::Node element(const FieldDefinition& field, const std::string& path) {
    switch (field.type) {
      case FieldType::Bool: {
        uint8_t value = 0;  // Fast CDR throws on bytes other than 0 and 1: say which field
        cdr_ >> value;
        if (value > 1) throw MessageYamlError(path + ": byte " + std::to_string(value) + " is not a bool");
        return YAML::Node(value ? "true" : "false");
      }
      case FieldType::Byte: case FieldType::Char: case FieldType::UInt8: return YAML::Node(integer<uint8_t>());
      case FieldType::Int8: return YAML::Node(integer<int8_t>());
      case FieldType::Int16: return YAML::Node(integer<int16_t>());
      case FieldType::UInt16: return YAML::Node(integer<uint16_t>());
      case FieldType::Int32: return YAML::Node(integer<int32_t>());
      case FieldType::UInt32: return YAML::Node(integer<uint32_t>());
      case FieldType::Int64: return YAML::Node(integer<int64_t>());
      case FieldType::UInt64: return YAML::Node(integer<uint64_t>());
      case FieldType::Float32: {
        float value = 0;
        cdr_ >> value;
        return YAML::Node(format_float(value));
      }
      case FieldType::Float64: {
        double value = 0;
        cdr_ >> value;
        return YAML::Node(format_float(value));
      }
      case FieldType::String: {
        std::string value;
        cdr_ >> value;
        if (field.string_bound > 0 && value.size() > field.string_bound) {
          throw MessageYamlError(path + ": a string of " + std::to_string(value.size()) + " bytes, bounded to " +
                                 std::to_string(field.string_bound));
        }
        if (value.size() > options_.truncate_length) value = value.substr(0, options_.truncate_length) + "...";
        return string_scalar(value);
      }
      case FieldType::WString: {
        std::wstring value;
        cdr_ >> value;
        return string_scalar(to_utf8(value));
      }
      case FieldType::Message: return message(field.message_type, path);
    }
    return YAML::Node();
  }

  MessageDefinitions& definitions_;
  const DecodeOptions& options_;
  fcdr::Cdr& cdr_;
  size_t size_;
};

class Encoder {
 public:
  Encoder(MessageDefinitions& definitions, fcdr::Cdr& cdr) : definitions_(definitions), cdr_(cdr) {}

  void message(const std::string& type_name, const YAML::Node& value, const std::string& path) {
    const MessageDefinition& definition = definitions_.get(type_name);
    const std::string where = path.empty() ? type_name : path;
    const bool given = value.IsDefined() && !value.IsNull();
    if (given && !value.IsMap()) throw MessageYamlError(where + ": expected a mapping of " + type_name + "'s fields");
    if (given) {
      for (const auto& entry : value) {
        const std::string key = entry.first.as<std::string>();
        const auto& fields = definition.fields;
        if (std::none_of(fields.begin(), fields.end(), [&](const FieldDefinition& f) { return f.name == key; })) {
          std::string names;
          for (const FieldDefinition& field : fields) names += (names.empty() ? "" : ", ") + field.name;
          throw MessageYamlError(where + ": " + type_name + " has no field '" + key + "' (it has: " + names + ")");
        }
      }
    }
    for (const FieldDefinition& field : definition.fields) {
      YAML::Node field_value;  // a missing key's node cannot be assigned to: reset() it
      if (given && !absent(value[field.name])) field_value.reset(value[field.name]);
      if (field_value.IsNull() && !field.default_value.empty()) field_value.reset(YAML::Load(field.default_value));
      this->field(field, field_value, path.empty() ? field.name : path + "." + field.name);
    }
  }

 private:
  static bool absent(const YAML::Node& value) { return !value.IsDefined() || value.IsNull(); }

  void field(const FieldDefinition& field, const YAML::Node& value, const std::string& path) {
    if (field.array == Array::None) return element(field, value, path);
    if (!absent(value) && !value.IsSequence()) throw MessageYamlError(path + ": expected a list");
    const size_t given = absent(value) ? 0 : value.size();
    if (field.array == Array::Fixed && !absent(value) && given != field.array_size) {
      throw MessageYamlError(path + ": " + std::to_string(given) + " elements for an array of " +
                             std::to_string(field.array_size));
    }
    if (field.array == Array::Bounded && given > field.array_size) {
      throw MessageYamlError(path + ": " + std::to_string(given) + " elements for a sequence bounded to " +
                             std::to_string(field.array_size));
    }
    const size_t count = field.array == Array::Fixed ? field.array_size : given;
    if (field.array != Array::Fixed) cdr_ << static_cast<uint32_t>(count);
    for (size_t i = 0; i < count; ++i) {
      element(field, i < given ? value[i] : YAML::Node(), path + "[" + std::to_string(i) + "]");
    }
  }

  static std::string scalar(const YAML::Node& value, const std::string& path, const char* kind) {
    if (!value.IsScalar()) throw MessageYamlError(path + ": expected " + std::string(kind) + ", not a list or mapping");
    return value.Scalar();
  }

  template <typename Integer>
  void integer(const YAML::Node& value, const std::string& path, FieldType type) {
    Integer out{};
    if (!absent(value)) {
      const std::string text = scalar(value, path, field_type_name(type));
      const bool is_signed = std::numeric_limits<Integer>::is_signed;
      bool ok = false;
      if (is_signed) {
        long long parsed = 0;
        const auto result = std::from_chars(text.data(), text.data() + text.size(), parsed);
        ok = result.ec == std::errc() && result.ptr == text.data() + text.size() &&
             parsed >= static_cast<long long>(std::numeric_limits<Integer>::min()) &&
             parsed <= static_cast<long long>(std::numeric_limits<Integer>::max());
        out = static_cast<Integer>(parsed);
      } else {
        unsigned long long parsed = 0;
        const auto result = std::from_chars(text.data(), text.data() + text.size(), parsed);
        ok = result.ec == std::errc() && result.ptr == text.data() + text.size() &&
             parsed <= static_cast<unsigned long long>(std::numeric_limits<Integer>::max());
        out = static_cast<Integer>(parsed);
      }
      if (!ok) throw MessageYamlError(path + ": '" + text + "' is not a " + field_type_name(type));
    }
    cdr_ << out;
  }

  double floating(const YAML::Node& value, const std::string& path, FieldType type) {
    if (absent(value)) return 0.0;
    const std::string text = scalar(value, path, field_type_name(type));
    double out = 0;
    if (!YAML::convert<double>::decode(value, out)) {
      throw MessageYamlError(path + ": '" + text + "' is not a " + field_type_name(type));
    }
    if (type == FieldType::Float32 && std::isfinite(out) && std::fabs(out) > std::numeric_limits<float>::max()) {
      throw MessageYamlError(path + ": " + text + " is out of range for float32");
    }
    return out;
  }

  void element(const FieldDefinition& field, const YAML::Node& value, const std::string& path) {
    switch (field.type) {
      case FieldType::Bool: {
        bool out = false;
        if (!absent(value)) {
          const std::string text = scalar(value, path, "bool");
          if (!YAML::convert<bool>::decode(value, out)) throw MessageYamlError(path + ": '" + text + "' is not a bool");
        }
        cdr_ << out;
        return;
      }
      case FieldType::Byte: case FieldType::Char: case FieldType::UInt8: return integer<uint8_t>(value, path, field.type);
      case FieldType::Int8: return integer<int8_t>(value, path, field.type);
      case FieldType::Int16: return integer<int16_t>(value, path, field.type);
      case FieldType::UInt16: return integer<uint16_t>(value, path, field.type);
      case FieldType::Int32: return integer<int32_t>(value, path, field.type);
      case FieldType::UInt32: return integer<uint32_t>(value, path, field.type);
      case FieldType::Int64: return integer<int64_t>(value, path, field.type);
      case FieldType::UInt64: return integer<uint64_t>(value, path, field.type);
      case FieldType::Float32: cdr_ << static_cast<float>(floating(value, path, field.type)); return;
      case FieldType::Float64: cdr_ << floating(value, path, field.type); return;
      case FieldType::String: case FieldType::WString: {
        const std::string text = absent(value) ? "" : scalar(value, path, "a string");
        if (field.string_bound > 0 && text.size() > field.string_bound) {
          throw MessageYamlError(path + ": a string of " + std::to_string(text.size()) + " bytes, bounded to " +
                                 std::to_string(field.string_bound));
        }
        if (field.type == FieldType::String) {
          cdr_ << text;
        } else {
          cdr_ << from_utf8(text);
        }
        return;
      }
      case FieldType::Message: return message(field.message_type, value, path);
    }
  }

  MessageDefinitions& definitions_;
  fcdr::Cdr& cdr_;
};

// Quoted (single quotes, as PyYAML) where plain text would read back as something else.
std::string quote_if_needed(const std::string& text) {
  if (text.find('\n') != std::string::npos) {
    std::string escaped = "\"";
    for (const char c : text) escaped += c == '\n' ? std::string("\\n") : c == '"' ? std::string("\\\"") : c == '\\' ? std::string("\\\\") : std::string(1, c);
    return escaped + "\"";
  }
  bool needs = text.empty() || text.front() == ' ' || text.back() == ' ' ||
               std::string("-?:,[]{}#&*!|>'\"%@`~").find(text.front()) != std::string::npos ||
               text.find(": ") != std::string::npos || text.find(" #") != std::string::npos || text.back() == ':';
  if (!needs) {
    // Text that YAML would read as a number, bool or null.
    try {
      const YAML::Node plain = YAML::Load(text);
      double number = 0;
      bool boolean = false;
      needs = !plain.IsScalar() || YAML::convert<double>::decode(plain, number) ||
              YAML::convert<bool>::decode(plain, boolean);
    } catch (const YAML::Exception&) {
      needs = true;
    }
  }
  if (!needs) return text;
  std::string quoted = "'";
  for (const char c : text) quoted += c == '\'' ? std::string("''") : std::string(1, c);
  return quoted + "'";
}

std::string scalar_text(const YAML::Node& node) {
  return node.Tag() == kStringTag ? quote_if_needed(node.Scalar()) : node.Scalar();
}

void emit_node(std::ostream& out, const YAML::Node& node, int indent, const std::string& first_prefix);

// A mapping at `indent`; its first line starts with first_prefix instead (a list's "- ").
void emit_map(std::ostream& out, const YAML::Node& map, int indent, std::string first_prefix) {
  const std::string pad(static_cast<size_t>(indent), ' ');
  for (const auto& entry : map) {
    out << (first_prefix.empty() ? pad : first_prefix) << entry.first.Scalar() << ":";
    first_prefix.clear();
    const YAML::Node& value = entry.second;
    if (value.IsScalar()) {
      out << " " << scalar_text(value) << "\n";
    } else if (value.size() == 0) {
      out << (value.IsMap() ? " {}\n" : " []\n");
    } else {
      out << "\n";
      emit_node(out, value, value.IsMap() ? indent + 2 : indent, "");
    }
  }
}

void emit_node(std::ostream& out, const YAML::Node& node, int indent, const std::string& first_prefix) {
  const std::string pad(static_cast<size_t>(indent), ' ');
  if (node.IsMap()) return emit_map(out, node, indent, first_prefix);
  for (const auto& item : node) {  // a sequence: PyYAML does not indent it under its key
    if (item.IsMap() && item.size() > 0) {
      emit_map(out, item, indent + 2, pad + "- ");
    } else if (item.IsScalar()) {
      out << pad << "- " << scalar_text(item) << "\n";
    } else {
      out << pad << "- " << (item.IsMap() ? "{}" : "[]") << "\n";
    }
  }
}

}  // namespace

YAML::Node decode_message(MessageDefinitions& definitions, const std::string& type_name,
                          const std::vector<uint8_t>& serialized, const DecodeOptions& options) {
  if (serialized.size() < 4) {
    throw MessageYamlError(type_name + ": a sample of " + std::to_string(serialized.size()) +
                           " bytes has no encapsulation header");
  }
  fcdr::FastBuffer buffer(reinterpret_cast<char*>(const_cast<uint8_t*>(serialized.data())), serialized.size());
  fcdr::Cdr cdr(buffer, fcdr::Cdr::DEFAULT_ENDIAN, fcdr::Cdr::DDS_CDR);
  try {
    cdr.read_encapsulation();
    return Decoder(definitions, options, cdr, serialized.size()).message(normalize_message_type(type_name), "");
  } catch (const fcdr::exception::Exception& e) {
    throw MessageYamlError(type_name + ": the " + std::to_string(serialized.size()) +
                           "-byte sample is truncated or malformed at byte " +
                           std::to_string(cdr.getSerializedDataLength()) + " (" + e.what() + ")");
  }
}

std::vector<uint8_t> encode_message(MessageDefinitions& definitions, const std::string& type_name,
                                    const YAML::Node& value) {
  // Into a zeroed buffer, so that alignment padding goes out as zeros (Fast CDR skips it
  // without writing), larger until the sample fits.
  for (size_t capacity = 4096;; capacity *= 4) {
    std::vector<uint8_t> bytes(capacity, 0);
    fcdr::FastBuffer buffer(reinterpret_cast<char*>(bytes.data()), bytes.size());
    fcdr::Cdr cdr(buffer, fcdr::Cdr::DEFAULT_ENDIAN, fcdr::Cdr::DDS_CDR);
    try {
      cdr.serialize_encapsulation();
      Encoder(definitions, cdr).message(normalize_message_type(type_name), value, "");
    } catch (const fcdr::exception::NotEnoughMemoryException&) {
      continue;
    }
    bytes.resize(cdr.getSerializedDataLength());
    return bytes;
  }
}

std::string yaml_text(const YAML::Node& message) {
  std::ostringstream out;
  emit_node(out, message, 0, "");
  return out.str();
}

}  // namespace rtgnav
