#include "rtgnav_core/message_definition.hpp"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "rtgnav_core/install_prefixes.hpp"

namespace rtgnav {
namespace {

const std::map<std::string, FieldType>& primitive_types() {
  static const std::map<std::string, FieldType> types = {
      {"bool", FieldType::Bool},       {"byte", FieldType::Byte},       {"char", FieldType::Char},
      {"float32", FieldType::Float32}, {"float64", FieldType::Float64}, {"int8", FieldType::Int8},
      {"uint8", FieldType::UInt8},     {"int16", FieldType::Int16},     {"uint16", FieldType::UInt16},
      {"int32", FieldType::Int32},     {"uint32", FieldType::UInt32},   {"int64", FieldType::Int64},
      {"uint64", FieldType::UInt64},   {"string", FieldType::String},   {"wstring", FieldType::WString}};
  return types;
}

std::string trim(const std::string& text) {
  const size_t first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t\r") - first + 1);
}

// The line without its comment; a '#' inside quotes is text.
std::string strip_comment(const std::string& line) {
  char quote = 0;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote != 0) {
      if (c == quote) quote = 0;
    } else if (c == '\'' || c == '"') {
      quote = c;
    } else if (c == '#') {
      return line.substr(0, i);
    }
  }
  return line;
}

size_t parse_size(const std::string& text, const std::string& where) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) {
    throw MessageDefinitionError(where + ": '" + text + "' is not an array or string bound");
  }
  return std::stoul(text);
}

}  // namespace

std::string normalize_message_type(const std::string& type_name) {
  std::vector<std::string> parts;
  std::stringstream stream(type_name);
  std::string part;
  while (std::getline(stream, part, '/')) parts.push_back(part);
  if (parts.size() == 2 && !parts[0].empty() && !parts[1].empty()) return parts[0] + "/msg/" + parts[1];
  if (parts.size() == 3 && parts[1] == "msg" && !parts[0].empty() && !parts[2].empty()) return type_name;
  throw MessageDefinitionError("'" + type_name + "' is not a message type (pkg/msg/Name)");
}

const char* field_type_name(FieldType type) {
  for (const auto& [name, value] : primitive_types()) {
    if (value == type) return name.c_str();
  }
  return "";
}

MessageDefinitions::MessageDefinitions(std::vector<std::string> prefixes)
    : prefixes_(prefixes.empty() ? install_prefixes("RTGNAV_INTERFACE_PATH") : std::move(prefixes)) {}

MessageDefinition MessageDefinitions::parse(const std::string& type_name, const std::string& text,
                                            const std::string& file) {
  MessageDefinition definition;
  definition.type_name = normalize_message_type(type_name);
  definition.file = file;
  const std::string package = definition.type_name.substr(0, definition.type_name.find('/'));
  std::istringstream lines(text);
  std::string raw;
  for (int line_number = 1; std::getline(lines, raw); ++line_number) {
    const std::string where = file + ":" + std::to_string(line_number);
    const std::string line = trim(strip_comment(raw));
    if (line.empty()) continue;
    const size_t type_end = line.find_first_of(" \t");
    if (type_end == std::string::npos) throw MessageDefinitionError(where + ": a field needs a type and a name");
    std::string type = line.substr(0, type_end);
    std::string rest = trim(line.substr(type_end));
    const size_t name_end = rest.find_first_of(" \t=");
    const std::string name = rest.substr(0, name_end);
    const std::string after_name = name_end == std::string::npos ? "" : trim(rest.substr(name_end));
    if (!after_name.empty() && after_name.front() == '=') continue;  // a constant: not on the wire

    FieldDefinition field;
    field.name = name;
    field.default_value = after_name;
    if (name.empty() || !(std::islower(static_cast<unsigned char>(name[0])))) {
      throw MessageDefinitionError(where + ": '" + name + "' is not a field name");
    }
    if (const size_t bracket = type.find('['); bracket != std::string::npos) {
      if (type.back() != ']') throw MessageDefinitionError(where + ": unclosed '[' in '" + type + "'");
      const std::string inside = type.substr(bracket + 1, type.size() - bracket - 2);
      if (inside.empty()) {
        field.array = FieldDefinition::Array::Unbounded;
      } else if (inside.rfind("<=", 0) == 0) {
        field.array = FieldDefinition::Array::Bounded;
        field.array_size = parse_size(inside.substr(2), where);
      } else {
        field.array = FieldDefinition::Array::Fixed;
        field.array_size = parse_size(inside, where);
      }
      type = type.substr(0, bracket);
    }
    if (const size_t bound = type.find("<="); bound != std::string::npos) {
      field.string_bound = parse_size(type.substr(bound + 2), where);
      type = type.substr(0, bound);
      if (type != "string" && type != "wstring") {
        throw MessageDefinitionError(where + ": only strings take a '<=' bound, not '" + type + "'");
      }
    }
    if (const auto primitive = primitive_types().find(type); primitive != primitive_types().end()) {
      field.type = primitive->second;
    } else {
      field.type = FieldType::Message;
      try {
        field.message_type = normalize_message_type(type.find('/') == std::string::npos ? package + "/" + type : type);
      } catch (const MessageDefinitionError&) {
        throw MessageDefinitionError(where + ": unknown field type '" + type + "'");
      }
    }
    definition.fields.push_back(field);
  }
  if (definition.fields.empty()) {
    // rosidl gives an empty structure one member, so it has a wire form.
    FieldDefinition placeholder;
    placeholder.name = "structure_needs_at_least_one_member";
    placeholder.type = FieldType::UInt8;
    definition.fields.push_back(placeholder);
  }
  return definition;
}

void MessageDefinitions::add(MessageDefinition definition) {
  cache_[definition.type_name] = std::move(definition);
}

const MessageDefinition& MessageDefinitions::get(const std::string& type_name) {
  const std::string normalized = normalize_message_type(type_name);
  if (const auto found = cache_.find(normalized); found != cache_.end()) return found->second;
  const std::string package = normalized.substr(0, normalized.find('/'));
  const std::string name = normalized.substr(normalized.rfind('/') + 1);
  for (const auto& prefix : prefixes_) {
    const std::filesystem::path file = std::filesystem::path(prefix) / "share" / package / "msg" / (name + ".msg");
    std::ifstream stream(file);
    if (!stream) continue;
    std::stringstream text;
    text << stream.rdbuf();
    return cache_[normalized] = parse(normalized, text.str(), file.string());
  }
  throw MessageDefinitionError("no definition of '" + normalized + "': share/" + package + "/msg/" + name +
                               ".msg is under none of " + std::to_string(prefixes_.size()) +
                               " install prefixes (RTGNAV_INTERFACE_PATH, AMENT_PREFIX_PATH, "
                               "CMAKE_PREFIX_PATH; did you source install/setup.bash?)");
}

}  // namespace rtgnav
