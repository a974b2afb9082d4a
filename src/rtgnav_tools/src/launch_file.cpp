#include "launch_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>

#include "joined.hpp"
#include "rtgnav_core/component.hpp"
#include "rtgnav_core/install_prefixes.hpp"
#include "rtgnav_core/yaml_text.hpp"

namespace rtgnav_tools {
namespace {

// A parameter as a ROS argument rule, name:=value with the value read as YAML: an empty
// value (an arg defaulting to "") is written as YAML's empty string, since `name:=` alone
// is no rule (rcl refuses it too).
std::string parameter_rule(const std::string& name, const std::string& value) {
  return name + ":=" + (value.empty() ? "''" : value);
}

namespace fs = std::filesystem;

// What a scope sees: variables (arg, let) and the namespace pushed so far.
struct Scope {
  std::map<std::string, std::string> variables;
  std::string node_namespace = "/";
  std::vector<std::pair<std::string, std::string>> environment;  // set_env: for the processes that follow
};

class LaunchFileReader {
 public:
  LaunchFileReader(LaunchDescription& out, std::set<std::string>& declared, int depth = 0)
      : out_(out), declared_(declared), depth_(depth) {}

  void read_file(const std::string& path, Scope scope, const std::map<std::string, std::string>& given) {
    if (!fs::exists(path)) throw LaunchFileError(path + ": no such launch file");
    YAML::Node root;
    try {
      root = rtgnav::load_yaml_file(path);
    } catch (const YAML::Exception& e) {
      throw LaunchFileError(path + ":" + std::to_string(e.mark.line + 1) + ": not YAML: " + e.msg);
    }
    const std::string previous_file = file_;
    file_ = path;
    if (!root.IsMap() || root.size() != 1 || !root["launch"] || !root["launch"].IsSequence()) {
      throw LaunchFileError(path + ":1: a launch file is one key, 'launch:', holding a list of entities");
    }
    read_entities(root["launch"], scope, given);
    file_ = previous_file;
  }

 private:
  std::string where(const YAML::Node& node) const { return file_ + ":" + std::to_string(node.Mark().line + 1); }

  [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const {
    throw LaunchFileError(where(node) + ": " + message);
  }

  void check_attributes(const YAML::Node& node, const std::string& tag, const std::set<std::string>& known) const {
    if (!node.IsMap()) fail(node, "'" + tag + "' takes a mapping of attributes");
    for (const auto& entry : node) {
      const std::string key = entry.first.as<std::string>();
      if (known.count(key) == 0) {
        fail(entry.first, "unknown attribute '" + key + "' of '" + tag + "' (known: " + joined(known) + ")");
      }
    }
  }

  // Text with every $(...) evaluated; innermost first, so $(var $(var x)) works.
  std::string substitute(const std::string& text, const Scope& scope, const YAML::Node& at) const {
    std::string out;
    for (size_t i = 0; i < text.size();) {
      if (text.compare(i, 2, "$(") != 0) {
        out += text[i++];
        continue;
      }
      int depth = 1;
      size_t end = i + 2;
      for (; end < text.size() && depth > 0; ++end) {
        if (text.compare(end, 2, "$(") == 0) ++depth, ++end;
        else if (text[end] == ')') --depth;
      }
      if (depth != 0) fail(at, "unclosed '$(' in '" + text + "'");
      const std::string inner = substitute(text.substr(i + 2, end - i - 3), scope, at);
      std::istringstream words(inner);
      std::string command, argument;
      words >> command;
      std::vector<std::string> arguments;
      while (words >> argument) arguments.push_back(argument);
      out += evaluate(command, arguments, scope, at);
      i = end;
    }
    return out;
  }

  std::string evaluate(const std::string& command, const std::vector<std::string>& arguments, const Scope& scope,
                       const YAML::Node& at) const {
    if (command == "var" && arguments.size() == 1) {
      const auto found = scope.variables.find(arguments[0]);
      if (found == scope.variables.end()) fail(at, "$(var " + arguments[0] + "): no arg or let named '" + arguments[0] + "'");
      return found->second;
    }
    if (command == "env" && (arguments.size() == 1 || arguments.size() == 2)) {
      const char* value = std::getenv(arguments[0].c_str());
      if (value != nullptr) return value;
      if (arguments.size() == 2) return arguments[1] == "''" || arguments[1] == "\"\"" ? "" : arguments[1];
      fail(at, "$(env " + arguments[0] + "): not set, and no default given");
    }
    if (command == "find-pkg-share" && arguments.size() == 1) {
      const std::string prefix = rtgnav::find_package_prefix(arguments[0]);
      if (prefix.empty()) fail(at, "$(find-pkg-share " + arguments[0] + "): no such package installed (did you source install/setup.bash?)");
      return (fs::path(prefix) / "share" / arguments[0]).string();
    }
    if (command == "dirname" && arguments.empty()) return fs::absolute(fs::path(file_)).parent_path().string();
    fail(at, "unknown substitution '$(" + command + (arguments.empty() ? "" : " ...") +
                 ")' (known: $(var NAME), $(env NAME [DEFAULT]), $(find-pkg-share PKG), $(dirname))");
  }

  std::string text(const YAML::Node& node, const Scope& scope) const {
    if (!node.IsScalar()) fail(node, "expected a value, not a list or mapping");
    return substitute(node.Scalar(), scope, node);
  }

  std::string required_text(const YAML::Node& entity, const std::string& key, const std::string& tag,
                            const Scope& scope) const {
    if (!entity[key]) fail(entity, "'" + tag + "' needs '" + key + "'");
    return text(entity[key], scope);
  }

  bool boolean(const YAML::Node& node, const Scope& scope) const {
    const std::string value = text(node, scope);
    if (value == "true" || value == "True") return true;
    if (value == "false" || value == "False") return false;
    fail(node, "'" + value + "' is not true or false");
  }

  // A parameter value for --ros-args -p / a params file: scalars as written (after
  // substitution), lists in flow form.
  std::string parameter_value(const YAML::Node& node, const Scope& scope) const {
    if (node.IsScalar()) return text(node, scope);
    if (!node.IsSequence()) fail(node, "a parameter value is a scalar or a list");
    std::string out = "[";
    for (size_t i = 0; i < node.size(); ++i) out += (i ? ", " : "") + text(node[i], scope);
    return out + "]";
  }

  void read_entities(const YAML::Node& list, Scope& scope, const std::map<std::string, std::string>& given) {
    for (const YAML::Node& entry : list) {
      if (!entry.IsMap() || entry.size() != 1) fail(entry, "each entity is a mapping with one key: its tag");
      const std::string tag = entry.begin()->first.as<std::string>();
      const YAML::Node body = entry.begin()->second;
      if (tag == "arg") {
        check_attributes(body, tag, {"name", "default", "description"});
        const std::string name = required_text(body, "name", tag, scope);
        declared_.insert(name);
        if (const auto found = given.find(name); found != given.end()) {
          scope.variables[name] = found->second;
        } else if (scope.variables.count(name) > 0) {
          // Set on the command line or by an including file: as in ROS 2, a default does
          // not override it.
        } else if (body["default"]) {
          scope.variables[name] = text(body["default"], scope);
        } else {
          fail(body, "argument '" + name + "' is required (it has no default): give it as " + name + ":=VALUE");
        }
      } else if (tag == "let") {
        check_attributes(body, tag, {"name", "value"});
        scope.variables[required_text(body, "name", tag, scope)] = required_text(body, "value", tag, scope);
      } else if (tag == "set_env") {
        check_attributes(body, tag, {"name", "value"});
        scope.environment.emplace_back(required_text(body, "name", tag, scope), required_text(body, "value", tag, scope));
      } else if (tag == "push-ros-namespace" || tag == "push_ros_namespace") {
        check_attributes(body, tag, {"namespace"});
        scope.node_namespace = joined_namespace(scope.node_namespace, required_text(body, "namespace", tag, scope));
      } else if (tag == "node") {
        read_node(body, scope, where(entry));
      } else if (tag == "node_container") {
        read_container(body, scope, where(entry));
      } else if (tag == "include") {
        read_include(body, scope);
      } else if (tag == "group") {
        read_group(body, scope, given);
      } else {
        fail(entry, "unknown tag '" + tag + "' (known: arg, let, set_env, node, node_container, include, group, push-ros-namespace)");
      }
    }
  }

  static std::string joined_namespace(const std::string& outer, const std::string& inner) {
    if (inner.empty()) return outer;
    if (inner.front() == '/') return inner;
    return outer == "/" ? "/" + inner : outer + "/" + inner;
  }

  void read_group(const YAML::Node& body, Scope& scope, const std::map<std::string, std::string>& given) {
    check_attributes(body, "group", {"scoped", "forwarding", "children"});
    const bool scoped = !body["scoped"] || boolean(body["scoped"], scope);
    if (body["forwarding"] && !boolean(body["forwarding"], scope)) {
      fail(body["forwarding"], "forwarding: false is not supported (a group here always sees the outer variables)");
    }
    if (!body["children"] || !body["children"].IsSequence()) fail(body, "'group' needs 'children', a list of entities");
    if (scoped) {
      Scope inner = scope;
      read_entities(body["children"], inner, given);
    } else {
      read_entities(body["children"], scope, given);
    }
  }

  void read_include(const YAML::Node& body, const Scope& scope) {
    check_attributes(body, "include", {"file", "arg"});
    const std::string file = required_text(body, "file", "include", scope);
    std::map<std::string, std::string> arguments;
    if (body["arg"]) {
      if (!body["arg"].IsSequence()) fail(body["arg"], "'arg' of 'include' is a list of {name, value}");
      for (const YAML::Node& arg : body["arg"]) {
        check_attributes(arg, "arg", {"name", "value"});
        arguments[required_text(arg, "name", "arg", scope)] = required_text(arg, "value", "arg", scope);
      }
    }
    const fs::path path = fs::path(file).is_absolute() ? fs::path(file) : fs::path(file_).parent_path() / file;
    if (depth_ >= kMaxIncludeDepth) {
      fail(body, "includes nested " + std::to_string(kMaxIncludeDepth) + " deep: a file that includes itself?");
    }
    LaunchFileReader(out_, declared_, depth_ + 1).read_file(path.string(), scope, arguments);
  }

  std::string executable(const YAML::Node& body, const std::string& package, const std::string& exec) const {
    const std::string prefix = rtgnav::find_package_prefix(package);
    if (prefix.empty()) fail(body, "package '" + package + "' is not installed (did you source install/setup.bash?)");
    for (const fs::path& candidate : {fs::path(prefix) / "lib" / package / exec, fs::path(prefix) / "bin" / exec}) {
      if (fs::exists(candidate)) return candidate.string();
    }
    fail(body, "package '" + package + "' has no executable '" + exec + "' (looked in " + prefix + "/lib/" + package +
                   " and " + prefix + "/bin)");
  }

  // param, remap: the lists a node and a composable node share.
  void read_parameters(const YAML::Node& body, const Scope& scope, std::vector<std::pair<std::string, std::string>>& values,
                       std::vector<std::string>& files) const {
    if (!body["param"]) return;
    if (!body["param"].IsSequence()) fail(body["param"], "'param' is a list of {name, value} or {from: FILE}");
    for (const YAML::Node& param : body["param"]) {
      check_attributes(param, "param", {"name", "value", "from"});
      if (param["from"]) {
        const std::string file = text(param["from"], scope);
        if (!fs::exists(file)) fail(param["from"], "parameter file '" + file + "' does not exist");
        files.push_back(file);
      } else {
        if (!param["value"]) fail(param, "'param' needs 'value' (or 'from')");
        values.emplace_back(required_text(param, "name", "param", scope), parameter_value(param["value"], scope));
      }
    }
  }

  std::vector<std::pair<std::string, std::string>> read_remaps(const YAML::Node& body, const Scope& scope) const {
    std::vector<std::pair<std::string, std::string>> remaps;
    if (!body["remap"]) return remaps;
    if (!body["remap"].IsSequence()) fail(body["remap"], "'remap' is a list of {from, to}");
    for (const YAML::Node& remap : body["remap"]) {
      check_attributes(remap, "remap", {"from", "to"});
      remaps.emplace_back(required_text(remap, "from", "remap", scope), required_text(remap, "to", "remap", scope));
    }
    return remaps;
  }

  void read_process_attributes(const YAML::Node& body, const Scope& scope, ProcessDescription& process) const {
    if (body["respawn"]) process.respawn = boolean(body["respawn"], scope);
    if (body["respawn_delay"]) {
      const std::string delay = text(body["respawn_delay"], scope);
      char* end = nullptr;
      process.respawn_delay_s = std::strtod(delay.c_str(), &end);
      if (delay.empty() || *end != '\0' || !(process.respawn_delay_s >= 0) || !std::isfinite(process.respawn_delay_s)) {
        fail(body["respawn_delay"], "respawn_delay: must be seconds >= 0, not '" + delay + "'");
      }
    }
    if (body["on_exit"]) {
      const std::string on_exit = text(body["on_exit"], scope);
      if (on_exit != "shutdown") fail(body["on_exit"], "on_exit: only 'shutdown' is known, not '" + on_exit + "'");
      process.required = true;
    }
    process.environment = scope.environment;  // a node's own env comes after: it wins
    if (body["env"]) {
      if (!body["env"].IsSequence()) fail(body["env"], "'env' is a list of {name, value}");
      for (const YAML::Node& variable : body["env"]) {
        check_attributes(variable, "env", {"name", "value"});
        process.environment.emplace_back(required_text(variable, "name", "env", scope),
                                         required_text(variable, "value", "env", scope));
      }
    }
    if (body["args"]) {
      std::istringstream words(text(body["args"], scope));
      for (std::string word; words >> word;) process.arguments.push_back(word);
    }
    if (body["ros_args"]) {  // e.g. "--enclave /rtgnav/planner"; the launcher's own --ros-args follow
      std::istringstream words(text(body["ros_args"], scope));
      process.arguments.push_back("--ros-args");
      for (std::string word; words >> word;) process.arguments.push_back(word);
    }
  }

  // launch-prefix: "nice -n 10": the process runs under that command (found on PATH).
  void apply_launch_prefix(const YAML::Node& body, const Scope& scope, ProcessDescription& process) const {
    if (!body["launch-prefix"]) return;
    std::istringstream words(text(body["launch-prefix"], scope));
    std::vector<std::string> prefix;
    for (std::string word; words >> word;) prefix.push_back(word);
    if (prefix.empty()) return;
    std::string program = prefix[0];
    if (program.find('/') == std::string::npos) {
      const char* path = std::getenv("PATH");
      std::istringstream directories(path == nullptr ? "/usr/bin:/bin" : path);
      std::string found;
      for (std::string directory; found.empty() && std::getline(directories, directory, ':');) {
        if (fs::exists(fs::path(directory) / program)) found = (fs::path(directory) / program).string();
      }
      if (found.empty()) fail(body["launch-prefix"], "launch-prefix '" + program + "' is not on PATH");
      program = found;
    }
    std::vector<std::string> arguments(prefix.begin() + 1, prefix.end());
    arguments.push_back(process.executable);
    arguments.insert(arguments.end(), process.arguments.begin(), process.arguments.end());
    process.executable = program;
    process.arguments = std::move(arguments);
  }

  std::string label(const std::string& base) {
    return base + "-" + std::to_string(out_.processes.size() + 1);
  }

  void read_node(const YAML::Node& body, const Scope& scope, const std::string& source) {
    check_attributes(body, "node", {"pkg", "exec", "name", "namespace", "param", "remap", "args", "ros_args",
                                    "respawn", "respawn_delay", "on_exit", "output", "env", "launch-prefix"});
    const std::string package = required_text(body, "pkg", "node", scope);
    const std::string exec = required_text(body, "exec", "node", scope);
    ProcessDescription process;
    process.source = source;
    process.executable = executable(body, package, exec);
    read_process_attributes(body, scope, process);
    const std::string name = body["name"] ? text(body["name"], scope) : "";
    const std::string node_namespace =
        joined_namespace(scope.node_namespace, body["namespace"] ? text(body["namespace"], scope) : "");
    process.label = label(name.empty() ? exec : name);
    std::vector<std::pair<std::string, std::string>> parameters;
    std::vector<std::string> files;
    read_parameters(body, scope, parameters, files);
    std::vector<std::string>& args = process.arguments;
    args.push_back("--ros-args");
    if (!name.empty()) args.insert(args.end(), {"-r", "__node:=" + name});
    if (node_namespace != "/") args.insert(args.end(), {"-r", "__ns:=" + node_namespace});
    for (const auto& file : files) args.insert(args.end(), {"--params-file", file});
    for (const auto& [key, value] : parameters) args.insert(args.end(), {"-p", parameter_rule(key, value)});
    for (const auto& [from, to] : read_remaps(body, scope)) args.insert(args.end(), {"-r", from + ":=" + to});
    apply_launch_prefix(body, scope, process);
    out_.processes.push_back(std::move(process));
  }

  void read_container(const YAML::Node& body, const Scope& scope, const std::string& source) {
    check_attributes(body, "node_container", {"pkg", "exec", "name", "namespace", "composable_node", "args",
                                              "ros_args", "respawn", "respawn_delay", "on_exit", "output", "env", "launch-prefix"});
    ProcessDescription process;
    process.source = source;
    process.executable = executable(body, required_text(body, "pkg", "node_container", scope),
                                    required_text(body, "exec", "node_container", scope));
    read_process_attributes(body, scope, process);
    process.label = label(required_text(body, "name", "node_container", scope));
    const std::string container_namespace =
        joined_namespace(scope.node_namespace, body["namespace"] ? text(body["namespace"], scope) : "");
    if (!body["composable_node"] || !body["composable_node"].IsSequence()) {
      fail(body, "'node_container' needs 'composable_node', a list of components");
    }
    std::set<std::string> known_classes;
    for (const auto& entry : rtgnav::find_component_index_entries()) known_classes.insert(entry.class_name);
    for (const YAML::Node& node : body["composable_node"]) {
      check_attributes(node, "composable_node", {"pkg", "plugin", "name", "namespace", "param", "remap", "extra_arg"});
      required_text(node, "pkg", "composable_node", scope);
      ComposableNodeDescription component;
      component.plugin = required_text(node, "plugin", "composable_node", scope);
      if (known_classes.count(component.plugin) == 0) {
        fail(node["plugin"], "unknown plugin '" + component.plugin + "': not in the component index (known: " +
                                 joined(known_classes) + ")");
      }
      component.name = node["name"] ? text(node["name"], scope) : "";
      component.node_namespace =
          joined_namespace(container_namespace, node["namespace"] ? text(node["namespace"], scope) : "");
      read_parameters(node, scope, component.parameters, component.parameter_files);
      component.remaps = read_remaps(node, scope);
      if (node["extra_arg"]) {
        for (const YAML::Node& extra : node["extra_arg"]) {
          check_attributes(extra, "extra_arg", {"name", "value"});
          const std::string name = required_text(extra, "name", "extra_arg", scope);
          if (name != "use_intra_process_comms") fail(extra, "unknown extra_arg '" + name + "' (known: use_intra_process_comms)");
          component.use_intra_process_comms = boolean(extra["value"], scope);
        }
      }
      process.components.push_back(std::move(component));
    }
    apply_launch_prefix(body, scope, process);
    out_.processes.push_back(std::move(process));
  }

  static constexpr int kMaxIncludeDepth = 20;
  LaunchDescription& out_;
  std::set<std::string>& declared_;  // every arg name of the file and its includes
  int depth_;
  std::string file_;
};

}  // namespace

LaunchDescription load_launch_file(const std::string& path, const std::map<std::string, std::string>& arguments) {
  // Command-line arguments are launch configurations of the whole launch, as in ROS 2: an
  // included file's arg sees them too, so a top file need not declare its includes' args.
  Scope scope;
  scope.variables = arguments;
  std::set<std::string> declared;
  LaunchDescription description;
  LaunchFileReader(description, declared).read_file(path, scope, {});
  for (const auto& [name, value] : arguments) {
    if (declared.count(name) == 0) {
      throw LaunchFileError(path + ": launch argument '" + name + "' is declared by no arg of this file or its includes (" +
                            (declared.empty() ? std::string("none") : joined(declared)) + ")");
    }
  }
  return description;
}

std::string components_manifest(const std::vector<ComposableNodeDescription>& components) {
  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << "components" << YAML::Value << YAML::BeginSeq;
  for (const auto& component : components) {
    out << YAML::BeginMap << YAML::Key << "plugin" << YAML::Value << component.plugin;
    if (!component.name.empty()) out << YAML::Key << "name" << YAML::Value << component.name;
    out << YAML::Key << "namespace" << YAML::Value << component.node_namespace;
    out << YAML::Key << "remap" << YAML::Value << YAML::BeginSeq;
    for (const auto& [from, to] : component.remaps) out << (from + ":=" + to);
    out << YAML::EndSeq << YAML::Key << "param" << YAML::Value << YAML::BeginSeq;
    for (const auto& [name, value] : component.parameters) out << parameter_rule(name, value);
    out << YAML::EndSeq << YAML::Key << "params_file" << YAML::Value << YAML::BeginSeq;
    for (const auto& file : component.parameter_files) out << file;
    out << YAML::EndSeq << YAML::Key << "use_intra_process_comms" << YAML::Value << component.use_intra_process_comms;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace rtgnav_tools
