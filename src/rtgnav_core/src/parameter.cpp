// ParameterValue, its YAML typing (rcl_yaml_param_parser's rules) and rclcpp's range checks.
#include "rtgnav_core/parameter.hpp"

#include "rtgnav_core/yaml_text.hpp"

#include <yaml-cpp/yaml.h>

#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <type_traits>
#include <utility>

namespace rtgnav {

namespace {

// ParameterType lists the variant's alternatives in order, so a value's type is its index.
static_assert(static_cast<int>(ParameterType::StringArray) == 8,
              "ParameterType must follow the order of ParameterValue's variant");

template <typename T>
constexpr ParameterType parameter_type_of() {
  if constexpr (std::is_same_v<T, bool>) return ParameterType::Bool;
  else if constexpr (std::is_same_v<T, int64_t>) return ParameterType::Integer;
  else if constexpr (std::is_same_v<T, double>) return ParameterType::Double;
  else if constexpr (std::is_same_v<T, std::string>) return ParameterType::String;
  else if constexpr (std::is_same_v<T, std::vector<bool>>) return ParameterType::BoolArray;
  else if constexpr (std::is_same_v<T, std::vector<int64_t>>) return ParameterType::IntegerArray;
  else if constexpr (std::is_same_v<T, std::vector<double>>) return ParameterType::DoubleArray;
  else if constexpr (std::is_same_v<T, std::vector<std::string>>) return ParameterType::StringArray;
  else static_assert(sizeof(T) == 0, "not a parameter type");
}

// Shortest text that reads back as the same double, and reads back as a double: "2.0", not "2".
std::string format_double(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  std::string text(buffer.data(), result.ptr);
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

// Double-quoted YAML, so that from_yaml reads the text back as the same string.
std::string quote_string(const std::string& text) {
  std::string quoted = "\"";
  for (const char c : text) {
    switch (c) {
      case '"': quoted += "\\\""; break;
      case '\\': quoted += "\\\\"; break;
      case '\n': quoted += "\\n"; break;
      case '\t': quoted += "\\t"; break;
      case '\r': quoted += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          std::array<char, 5> escape{};
          std::snprintf(escape.data(), escape.size(), "\\x%02X", static_cast<unsigned>(c));
          quoted += escape.data();
        } else {
          quoted += c;
        }
    }
  }
  return quoted + "\"";
}

std::string format_element(bool value) { return value ? "true" : "false"; }
std::string format_element(int64_t value) { return std::to_string(value); }
std::string format_element(double value) { return format_double(value); }
std::string format_element(const std::string& value) { return quote_string(value); }

template <typename T>
std::string format_array(const std::vector<T>& values) {
  std::string text = "[";
  for (size_t i = 0; i < values.size(); ++i) {
    if (i > 0) text += ", ";
    text += format_element(static_cast<T>(values[i]));  // cast: vector<bool>'s proxy
  }
  return text + "]";
}

// rcl_yaml_param_parser's YAML 1.1 boolean words (parse.c get_value).
constexpr std::array<const char*, 11> kTrueWords = {
    "Y", "y", "yes", "Yes", "YES", "true", "True", "TRUE", "on", "On", "ON"};
constexpr std::array<const char*, 11> kFalseWords = {
    "N", "n", "no", "No", "NO", "false", "False", "FALSE", "off", "Off", "OFF"};
constexpr std::array<const char*, 3> kYamlNans = {".nan", ".NaN", ".NAN"};
constexpr std::array<const char*, 9> kYamlInfinities = {
    ".inf", ".Inf", ".INF", "+.inf", "+.Inf", "+.INF", "-.inf", "-.Inf", "-.INF"};

template <size_t N>
bool is_one_of(const std::string& text, const std::array<const char*, N>& words) {
  for (const char* word : words) {
    if (text == word) return true;
  }
  return false;
}

// As rcl: the whole text must be consumed and in range (an integer too large falls through to
// double; a double out of range stays a string).
std::optional<int64_t> parse_integer(const std::string& text) {
  if (text.empty()) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const long long value = std::strtoll(text.c_str(), &end, 0);
  if (errno != 0 || end == text.c_str() || *end != '\0') return std::nullopt;
  return static_cast<int64_t>(value);
}

std::optional<double> parse_double(const std::string& text) {
  if (text.empty()) return std::nullopt;
  if (is_one_of(text, kYamlNans)) return std::numeric_limits<double>::quiet_NaN();
  if (is_one_of(text, kYamlInfinities)) {
    const double infinity = std::numeric_limits<double>::infinity();
    return text.front() == '-' ? -infinity : infinity;
  }
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (errno != 0 || end == text.c_str() || *end != '\0') return std::nullopt;
  return value;
}

bool is_scalar_type(ParameterType type) {
  return type == ParameterType::Bool || type == ParameterType::Integer ||
         type == ParameterType::Double || type == ParameterType::String;
}

template <typename T>
std::vector<T> collect(const std::vector<ParameterValue>& elements) {
  std::vector<T> values;
  values.reserve(elements.size());
  for (const ParameterValue& element : elements) values.push_back(element.get<T>());
  return values;
}

std::vector<double> collect_doubles(const std::vector<ParameterValue>& elements) {
  std::vector<double> values;
  values.reserve(elements.size());
  for (const ParameterValue& element : elements) {
    values.push_back(element.type() == ParameterType::Integer
                         ? static_cast<double>(element.get<int64_t>())
                         : element.get<double>());
  }
  return values;
}

std::string describe_yaml_kind(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null: return "an empty value";
    case YAML::NodeType::Sequence: return "a sequence";
    case YAML::NodeType::Map: return "a map";
    default: return "a scalar";
  }
}

// --- range checks -------------------------------------------------------------------------

constexpr double kRangeUlps = 100.0;  // rclcpp's __are_doubles_equal tolerance

// rclcpp's __are_doubles_equal, except that infinities and NaN equal only themselves
// (rclcpp lets inf pass every range: |inf - x| <= inf).
bool doubles_equal(double x, double y, double scale) {
  if (x == y) return true;
  if (!std::isfinite(x) || !std::isfinite(y)) return false;
  return std::abs(x - y) <= std::numeric_limits<double>::epsilon() * scale * kRangeUlps;
}
bool doubles_equal(double x, double y) { return doubles_equal(x, y, std::abs(x + y)); }

std::string range_reason(const std::string& name, const char* range_kind,
                         const std::string& detail) {
  return "Parameter {" + name + "} doesn't comply with " + range_kind + " range: " + detail;
}

// Empty if value passes, else what is wrong with it.
std::string integer_violation(int64_t value, const IntegerRange& range) {
  if (value == range.from_value || value == range.to_value) return "";
  const std::string bounds =
      "[" + std::to_string(range.from_value) + ", " + std::to_string(range.to_value) + "]";
  if (value < range.from_value || value > range.to_value) {
    return std::to_string(value) + " is not in " + bounds;
  }
  if (range.step == 0) return "";
  // Unsigned: value > from, and the difference may not fit in int64.
  const uint64_t offset = static_cast<uint64_t>(value) - static_cast<uint64_t>(range.from_value);
  if (offset % range.step == 0) return "";
  return std::to_string(value) + " is not " + std::to_string(range.from_value) + " + k * " +
         std::to_string(range.step) + " in " + bounds;
}

std::string double_violation(double value, const FloatingPointRange& range) {
  if (doubles_equal(value, range.from_value) || doubles_equal(value, range.to_value)) return "";
  const std::string bounds =
      "[" + format_double(range.from_value) + ", " + format_double(range.to_value) + "]";
  if (!(value >= range.from_value && value <= range.to_value)) {  // NaN fails here too
    return format_double(value) + " is not in " + bounds;
  }
  if (range.step == 0.0) return "";
  const double steps = std::round((value - range.from_value) / range.step);
  const double nearest = range.from_value + steps * range.step;
  // rclcpp scales the tolerance by |value + nearest| only, which rejects 0.0 on
  // [-0.3, 0.3] step 0.1 (nearest is 5.6e-17); from + k * step carries rounding error of the
  // size of |from|, so that is added to the scale.
  const double scale = std::abs(value + nearest) + std::abs(range.from_value);
  if (doubles_equal(value, nearest, scale)) return "";
  return format_double(value) + " is not " + format_double(range.from_value) + " + k * " +
         format_double(range.step) + " in " + bounds;
}

template <typename T, typename Range, typename Check>
std::string first_element_violation(const std::vector<T>& values, const Range& range,
                                    Check check) {
  for (size_t i = 0; i < values.size(); ++i) {
    const std::string violation = check(values[i], range);
    if (!violation.empty()) return "element " + std::to_string(i) + ": " + violation;
  }
  return "";
}

}  // namespace

const char* to_string(ParameterType type) {
  switch (type) {
    case ParameterType::NotSet: return "not set";
    case ParameterType::Bool: return "bool";
    case ParameterType::Integer: return "integer";
    case ParameterType::Double: return "double";
    case ParameterType::String: return "string";
    case ParameterType::BoolArray: return "bool array";
    case ParameterType::IntegerArray: return "integer array";
    case ParameterType::DoubleArray: return "double array";
    case ParameterType::StringArray: return "string array";
  }
  return "unknown";
}

ParameterValue::ParameterValue(bool v) : value_(v) {}
ParameterValue::ParameterValue(int v) : value_(static_cast<int64_t>(v)) {}
ParameterValue::ParameterValue(int64_t v) : value_(v) {}
ParameterValue::ParameterValue(double v) : value_(v) {}
ParameterValue::ParameterValue(const char* v) : value_(std::string(v)) {}
ParameterValue::ParameterValue(std::string v) : value_(std::move(v)) {}
ParameterValue::ParameterValue(std::vector<bool> v) : value_(std::move(v)) {}
ParameterValue::ParameterValue(std::vector<int64_t> v) : value_(std::move(v)) {}
ParameterValue::ParameterValue(std::vector<double> v) : value_(std::move(v)) {}
ParameterValue::ParameterValue(std::vector<std::string> v) : value_(std::move(v)) {}

ParameterType ParameterValue::type() const { return static_cast<ParameterType>(value_.index()); }

template <typename T>
T ParameterValue::get() const {
  if (const T* held = std::get_if<T>(&value_)) return *held;
  throw ParameterTypeError(std::string("wrong parameter type: expected [") +
                           rtgnav::to_string(parameter_type_of<T>()) + "] got [" +
                           rtgnav::to_string(type()) + "]");
}

template bool ParameterValue::get<bool>() const;
template int64_t ParameterValue::get<int64_t>() const;
template double ParameterValue::get<double>() const;
template std::string ParameterValue::get<std::string>() const;
template std::vector<bool> ParameterValue::get<std::vector<bool>>() const;
template std::vector<int64_t> ParameterValue::get<std::vector<int64_t>>() const;
template std::vector<double> ParameterValue::get<std::vector<double>>() const;
template std::vector<std::string> ParameterValue::get<std::vector<std::string>>() const;

std::string ParameterValue::to_string() const {
  switch (type()) {
    case ParameterType::NotSet: return "not set";
    case ParameterType::Bool: return format_element(std::get<bool>(value_));
    case ParameterType::Integer: return format_element(std::get<int64_t>(value_));
    case ParameterType::Double: return format_element(std::get<double>(value_));
    case ParameterType::String: return format_element(std::get<std::string>(value_));
    case ParameterType::BoolArray: return format_array(std::get<std::vector<bool>>(value_));
    case ParameterType::IntegerArray: return format_array(std::get<std::vector<int64_t>>(value_));
    case ParameterType::DoubleArray: return format_array(std::get<std::vector<double>>(value_));
    case ParameterType::StringArray:
      return format_array(std::get<std::vector<std::string>>(value_));
  }
  return "unknown";
}

bool ParameterValue::operator==(const ParameterValue& other) const {
  return value_ == other.value_;
}

ParameterValue ParameterValue::from_yaml_scalar(const std::string& text,
                                                const std::string& yaml_tag) {
  // Quoted and block scalars ("!") and explicit !!str keep their text, as rcl keeps quoted ones.
  if (yaml_tag == "!" || yaml_tag == "tag:yaml.org,2002:str") return ParameterValue(text);
  if (is_one_of(text, kTrueWords)) return ParameterValue(true);
  if (is_one_of(text, kFalseWords)) return ParameterValue(false);
  if (const auto integer = parse_integer(text)) return ParameterValue(*integer);
  if (const auto real = parse_double(text)) return ParameterValue(*real);
  return ParameterValue(text);
}

ParameterValue ParameterValue::from_yaml_sequence(const std::vector<ParameterValue>& elements) {
  if (elements.empty()) {
    throw ParameterTypeError(
        "an empty sequence has no element type (ROS 2 rejects []; leave the parameter out to "
        "keep its default)");
  }
  ParameterType element_type = elements.front().type();
  for (size_t i = 0; i < elements.size(); ++i) {
    const ParameterType type = elements[i].type();
    if (!is_scalar_type(type)) {
      throw ParameterTypeError("sequence element " + std::to_string(i) + " is of type " +
                               rtgnav::to_string(type) + "; a parameter array holds scalars");
    }
    if (type == element_type) continue;
    const bool integers_and_doubles =
        (type == ParameterType::Integer && element_type == ParameterType::Double) ||
        (type == ParameterType::Double && element_type == ParameterType::Integer);
    if (!integers_and_doubles) {
      throw ParameterTypeError("mixed-type sequence: element " + std::to_string(i) + " (" +
                               elements[i].to_string() + ") is of type " +
                               rtgnav::to_string(type) + " but element 0 is of type " +
                               rtgnav::to_string(elements.front().type()));
    }
    element_type = ParameterType::Double;
  }
  switch (element_type) {
    case ParameterType::Bool: return ParameterValue(collect<bool>(elements));
    case ParameterType::Integer: return ParameterValue(collect<int64_t>(elements));
    case ParameterType::Double: return ParameterValue(collect_doubles(elements));
    default: return ParameterValue(collect<std::string>(elements));
  }
}

ParameterValue ParameterValue::from_yaml(const std::string& yaml_text) {
  YAML::Node node;
  try {
    node = load_yaml_document(yaml_text);
  } catch (const YAML::Exception& error) {
    throw ParameterTypeError("invalid YAML parameter value '" + yaml_text + "': " + error.msg);
  }
  switch (node.Type()) {
    case YAML::NodeType::Scalar: return from_yaml_scalar(node.Scalar(), node.Tag());
    case YAML::NodeType::Sequence: {
      std::vector<ParameterValue> elements;
      for (const YAML::Node& element : node) {
        if (!element.IsScalar()) {
          throw ParameterTypeError("parameter value '" + yaml_text + "': sequence element " +
                                   std::to_string(elements.size()) + " is " +
                                   describe_yaml_kind(element) +
                                   "; a parameter array holds scalars");
        }
        elements.push_back(from_yaml_scalar(element.Scalar(), element.Tag()));
      }
      try {
        return from_yaml_sequence(elements);
      } catch (const ParameterTypeError& error) {
        throw ParameterTypeError("parameter value '" + yaml_text + "': " + error.what());
      }
    }
    case YAML::NodeType::Null:
      throw ParameterTypeError("parameter value '" + yaml_text +
                               "' has no value (empty, null or ~; quote \"\" for an empty string)");
    default:
      throw ParameterTypeError("parameter value '" + yaml_text + "' is " +
                               describe_yaml_kind(node) +
                               ", not a scalar or a sequence of scalars");
  }
}

std::string check_parameter_range(const std::string& name, const ParameterValue& value,
                                  const ParameterDescriptor& descriptor) {
  const ParameterType type = value.type();
  if (type == ParameterType::NotSet) return "";
  if (descriptor.integer_range) {
    const IntegerRange& range = *descriptor.integer_range;
    std::string violation;
    if (type == ParameterType::Integer) {
      violation = integer_violation(value.get<int64_t>(), range);
    } else if (type == ParameterType::IntegerArray) {
      violation = first_element_violation(value.get<std::vector<int64_t>>(), range,
                                          integer_violation);
    } else {
      violation = "it does not apply to type " + std::string(rtgnav::to_string(type));
    }
    if (!violation.empty()) return range_reason(name, "integer", violation);
  }
  if (descriptor.floating_point_range) {
    const FloatingPointRange& range = *descriptor.floating_point_range;
    std::string violation;
    if (type == ParameterType::Double) {
      violation = double_violation(value.get<double>(), range);
    } else if (type == ParameterType::DoubleArray) {
      violation = first_element_violation(value.get<std::vector<double>>(), range,
                                          double_violation);
    } else {
      violation = "it does not apply to type " + std::string(rtgnav::to_string(type));
    }
    if (!violation.empty()) return range_reason(name, "floating point", violation);
  }
  return "";
}

}  // namespace rtgnav
