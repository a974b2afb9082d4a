#include "rtgnav_core/node_parameters.hpp"

#include <algorithm>

namespace rtgnav {

NodeParameters::NodeParameters(std::string node, std::map<std::string, Override> overrides)
    : node_(std::move(node)), overrides_(std::move(overrides)) {}

ParameterValue NodeParameters::declare(const std::string& name, const ParameterValue& default_value,
                                       const ParameterDescriptor& descriptor) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (declared_.count(name)) {
    throw ParameterAlreadyDeclaredError("parameter '" + name + "' of node '" + node_ +
                                        "' is already declared");
  }
  ParameterValue value = default_value;
  std::string source = "its default";
  auto found = overrides_.find(name);
  if (found != overrides_.end()) {
    if (default_value.type() != ParameterType::NotSet &&
        found->second.value.type() != default_value.type()) {
      std::string hint;
      if (default_value.type() == ParameterType::Double &&
          found->second.value.type() == ParameterType::Integer) {
        hint = " (write " + found->second.value.to_string() + ".0 for a double)";
      }
      throw ParameterTypeError("parameter '" + name + "' of node '" + node_ + "' is a " +
                               to_string(default_value.type()) + ", but " + found->second.source +
                               " sets it to the " + to_string(found->second.value.type()) + " " +
                               found->second.value.to_string() + hint);
    }
    value = found->second.value;
    source = found->second.source;
  }
  const std::string range_error = check_parameter_range(name, value, descriptor);
  if (!range_error.empty()) {
    throw InvalidParameterValueError("node '" + node_ + "', value from " + source + ": " + range_error);
  }
  declared_[name] = Declared{value, descriptor};
  return value;
}

bool NodeParameters::has(const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return declared_.count(name) > 0;
}

ParameterValue NodeParameters::get(const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto found = declared_.find(name);
  if (found == declared_.end()) {
    throw ParameterNotDeclaredError("parameter '" + name + "' of node '" + node_ + "' is not declared");
  }
  return found->second.value;
}

std::vector<std::string> NodeParameters::names() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> result;
  for (const auto& entry : declared_) result.push_back(entry.first);
  return result;
}

std::vector<std::string> NodeParameters::undeclared_overrides() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> result;
  for (const auto& entry : overrides_) {
    if (entry.second.names_this_node && !declared_.count(entry.first)) {
      result.push_back(entry.first + " (from " + entry.second.source + ")");
    }
  }
  return result;
}

const ParameterDescriptor& NodeParameters::descriptor(const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto found = declared_.find(name);
  if (found == declared_.end()) {
    throw ParameterNotDeclaredError("parameter '" + name + "' of node '" + node_ + "' is not declared");
  }
  return found->second.descriptor;
}

SetParametersResult NodeParameters::set(const Parameter& parameter) {
  std::vector<OnSetCallback> callbacks;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto found = declared_.find(parameter.name);
    if (found == declared_.end()) {
      return {false, "parameter '" + parameter.name + "' is not declared"};
    }
    if (found->second.descriptor.read_only) {
      return {false, "parameter '" + parameter.name + "' is read-only"};
    }
    if (parameter.value.type() != found->second.value.type()) {
      return {false, "parameter '" + parameter.name + "' is a " +
                         to_string(found->second.value.type()) + ", not a " +
                         to_string(parameter.value.type())};
    }
    const std::string range_error =
        check_parameter_range(parameter.name, parameter.value, found->second.descriptor);
    if (!range_error.empty()) return {false, range_error};
    for (const auto& entry : on_set_callbacks_) callbacks.push_back(entry.second);
  }
  // Callbacks run unlocked: they may read other parameters.
  for (const auto& callback : callbacks) {
    SetParametersResult result = callback({parameter});
    if (!result.successful) return result;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  declared_[parameter.name].value = parameter.value;
  return {};
}

size_t NodeParameters::add_on_set_callback(OnSetCallback callback) {
  std::lock_guard<std::mutex> lock(mutex_);
  on_set_callbacks_.emplace_back(next_callback_id_, std::move(callback));
  return next_callback_id_++;
}

void NodeParameters::remove_on_set_callback(size_t id) {
  std::lock_guard<std::mutex> lock(mutex_);
  on_set_callbacks_.erase(std::remove_if(on_set_callbacks_.begin(), on_set_callbacks_.end(),
                                         [id](const auto& e) { return e.first == id; }),
                          on_set_callbacks_.end());
}

}  // namespace rtgnav
