// A node's parameters, as rclcpp's NodeParameters: declared with a default and a
// descriptor, overridden by parameter files and -p arguments, typed strictly.
#pragma once

#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "rtgnav_core/parameter.hpp"

namespace rtgnav {

// Thrown by get/set of a parameter that was never declared, and by a second declare.
struct ParameterNotDeclaredError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
struct ParameterAlreadyDeclaredError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// Thrown by declare when the default or an override is out of range or read-only-violating.
struct InvalidParameterValueError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Parameter {
  std::string name;
  ParameterValue value;
};

struct SetParametersResult {
  bool successful = true;
  std::string reason;
};

class NodeParameters {
 public:
  struct Override {
    ParameterValue value;
    std::string source;  // "FILE:LINE", "-p name:=value" or "NodeOptions"
    bool names_this_node = true;  // false for wildcard ("/**") or node-less overrides
  };

  // `node` names the node in error messages ("/ns/talker").
  NodeParameters(std::string node, std::map<std::string, Override> overrides);

  // Returns the effective value: the override if there is one, else the default.
  // Throws ParameterTypeError (override of another type), InvalidParameterValueError
  // (out of range), ParameterAlreadyDeclaredError.
  ParameterValue declare(const std::string& name, const ParameterValue& default_value,
                         const ParameterDescriptor& descriptor = {});
  bool has(const std::string& name) const;
  ParameterValue get(const std::string& name) const;  // throws ParameterNotDeclaredError
  std::vector<std::string> names() const;
  const ParameterDescriptor& descriptor(const std::string& name) const;

  // Overrides addressed to this node by name that it never declared (a typo in a
  // parameter file is otherwise silent): "name (from SOURCE)".
  std::vector<std::string> undeclared_overrides() const;

  // Validates against type, read-only, range and the on-set callbacks; applies if valid.
  SetParametersResult set(const Parameter& parameter);

  using OnSetCallback = std::function<SetParametersResult(const std::vector<Parameter>&)>;
  size_t add_on_set_callback(OnSetCallback callback);
  void remove_on_set_callback(size_t id);

 private:
  struct Declared {
    ParameterValue value;
    ParameterDescriptor descriptor;
  };
  std::string node_;
  std::map<std::string, Override> overrides_;
  mutable std::mutex mutex_;
  std::map<std::string, Declared> declared_;
  std::vector<std::pair<size_t, OnSetCallback>> on_set_callbacks_;
  size_t next_callback_id_ = 0;
};

}  // namespace rtgnav
