// Typed parameter values and descriptors, as rclcpp::ParameterValue / rcl_interfaces do:
// bool, int64, double, string and arrays of each. Pure: no DDS.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace rtgnav {

enum class ParameterType {
  NotSet, Bool, Integer, Double, String, BoolArray, IntegerArray, DoubleArray, StringArray
};
const char* to_string(ParameterType type);  // "bool", "integer", "double", "string", "bool array", ...

// Thrown when a parameter is read or set as the wrong type; what() names the parameter
// (when known), the type asked for and the type it has.
struct ParameterTypeError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class ParameterValue {
 public:
  ParameterValue() = default;
  ParameterValue(bool v);
  ParameterValue(int v);
  ParameterValue(int64_t v);
  ParameterValue(double v);
  ParameterValue(const char* v);
  ParameterValue(std::string v);
  ParameterValue(std::vector<bool> v);
  ParameterValue(std::vector<int64_t> v);
  ParameterValue(std::vector<double> v);
  ParameterValue(std::vector<std::string> v);

  ParameterType type() const;
  // T one of bool, int64_t, double, std::string and std::vector of those; throws
  // ParameterTypeError on a mismatch (no silent conversion, as in ROS 2).
  template <typename T> T get() const;
  std::string to_string() const;  // YAML-like: true, 3, 2.5, "text", [1, 2]
  bool operator==(const ParameterValue& other) const;
  bool operator!=(const ParameterValue& other) const { return !(*this == other); }

  // A YAML scalar or flow sequence as ROS 2 (rcl_yaml_param_parser) reads a parameter
  // override. Plain scalars: the YAML 1.1 words rcl accepts (true/True/TRUE, yes, y, on and
  // their false twins) -> bool; text strtoll(base 0) takes whole -> integer (so 0x1F and
  // octal 010); text strtod takes whole or .inf/-.inf/.nan -> double (1e3, .5, -2.0); any
  // other text, and every quoted or !!str scalar -> string. "[1, 2]" -> integer array; the
  // elements of a sequence share one type, except that integers mixed into doubles make a
  // double array. Throws ParameterTypeError for: no value (empty, as rcl; also null and ~,
  // which rcl would read as the strings "null" and "~"), an empty sequence (it has no type;
  // rclcpp rejects it too), mixed types, nested sequences, maps and YAML syntax errors.
  static ParameterValue from_yaml(const std::string& yaml_text);
  // The two halves of from_yaml, for a YAML parser that already holds the nodes (the
  // parameters file loader). yaml_tag is the node's tag as yaml-cpp reports it: "?" plain,
  // "!" quoted or block, or a resolved tag ("tag:yaml.org,2002:str" keeps text a string).
  static ParameterValue from_yaml_scalar(const std::string& text, const std::string& yaml_tag);
  // elements: scalar values (bool, integer, double or string); throws ParameterTypeError
  // naming the first element that does not fit, or for an empty sequence.
  static ParameterValue from_yaml_sequence(const std::vector<ParameterValue>& elements);

 private:
  std::variant<std::monostate, bool, int64_t, double, std::string, std::vector<bool>,
               std::vector<int64_t>, std::vector<double>, std::vector<std::string>>
      value_;
};

struct IntegerRange {
  int64_t from_value = 0;
  int64_t to_value = 0;
  uint64_t step = 0;  // 0: any value in [from, to]
};
struct FloatingPointRange {
  double from_value = 0.0;
  double to_value = 0.0;
  double step = 0.0;  // 0: any value in [from, to]
};

struct ParameterDescriptor {
  std::string description;
  bool read_only = false;
  std::optional<IntegerRange> integer_range;
  std::optional<FloatingPointRange> floating_point_range;
};

// Empty when value satisfies descriptor's ranges, else the reason (naming the parameter),
// as rclcpp checks them: the bounds themselves always pass; inside [from, to] a nonzero step
// admits from + k * step only (doubles within 100 ulp); arrays are checked element by
// element; NaN and infinities fail any floating point range; a range of the other kind
// (an integer range on a double, ...) fails; a NotSet value passes.
std::string check_parameter_range(const std::string& name, const ParameterValue& value,
                                  const ParameterDescriptor& descriptor);

}  // namespace rtgnav
