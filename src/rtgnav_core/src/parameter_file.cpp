// ROS 2 parameters files (rcl_yaml_param_parser's format), read with yaml-cpp.
#include "rtgnav_core/parameter_file.hpp"
#include "rtgnav_core/yaml_text.hpp"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string_view>

namespace rtgnav {

namespace {

constexpr const char* kParametersKey = "ros__parameters";

// yaml-cpp marks are 0-based; its null mark (-1) becomes 0, "no line".
int line_of(const YAML::Node& node) { return node.Mark().line + 1; }

std::string describe_kind(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null: return "an empty value";
    case YAML::NodeType::Scalar: return "the value '" + node.Scalar() + "'";
    case YAML::NodeType::Sequence: return "a sequence";
    case YAML::NodeType::Map: return "a map";
    default: return "nothing";
  }
}

// Node names joined as rcl joins them: '/' between keys, none added after a key ending in '/'.
std::string join_node_path(const std::string& outer, const std::string& inner) {
  if (outer.empty()) return inner;
  if (outer.back() == '/') return outer + inner;
  return outer + "/" + inner;
}

// A name token as rmw validates node names and namespaces ([A-Za-z_][A-Za-z0-9_]*), with the
// wildcard '*' allowed anywhere in it.
bool is_valid_name_token(std::string_view token) {
  if (token.empty() || std::isdigit(static_cast<unsigned char>(token.front()))) return false;
  for (const char c : token) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '*') return false;
  }
  return true;
}

std::vector<std::string_view> split_name(std::string_view fully_qualified_name) {
  if (!fully_qualified_name.empty() && fully_qualified_name.front() == '/') {
    fully_qualified_name.remove_prefix(1);
  }
  std::vector<std::string_view> tokens;
  while (true) {
    const size_t slash = fully_qualified_name.find('/');
    tokens.push_back(fully_qualified_name.substr(0, slash));
    if (slash == std::string_view::npos) return tokens;
    fully_qualified_name.remove_prefix(slash + 1);
  }
}

// '*' inside a token matches any run of characters of that token.
bool glob_matches(std::string_view pattern, std::string_view text) {
  if (pattern.empty()) return text.empty();
  if (pattern.front() == '*') {
    for (size_t skipped = 0; skipped <= text.size(); ++skipped) {
      if (glob_matches(pattern.substr(1), text.substr(skipped))) return true;
    }
    return false;
  }
  return !text.empty() && pattern.front() == text.front() &&
         glob_matches(pattern.substr(1), text.substr(1));
}

bool token_matches(std::string_view pattern, std::string_view token) {
  if (pattern == "*") return !token.empty();  // rclcpp: "/*" is "(/\w+)", one whole token
  return glob_matches(pattern, token);
}

bool tokens_match(const std::vector<std::string_view>& pattern, size_t pattern_index,
                  const std::vector<std::string_view>& name, size_t name_index) {
  if (pattern_index == pattern.size()) return name_index == name.size();
  if (pattern[pattern_index] == "**") {  // rclcpp: "/**" is "(/\w+)*", any number of tokens
    for (size_t next = name_index; next <= name.size(); ++next) {
      if (tokens_match(pattern, pattern_index + 1, name, next)) return true;
    }
    return false;
  }
  return name_index < name.size() && token_matches(pattern[pattern_index], name[name_index]) &&
         tokens_match(pattern, pattern_index + 1, name, name_index + 1);
}

std::string with_leading_slash(const std::string& name) {
  return !name.empty() && name.front() == '/' ? name : "/" + name;
}

// Walks one YAML document of a parameters file, appending an entry per parameter.
class ParameterFileReader {
 public:
  ParameterFileReader(const std::string& path, std::vector<ParameterFileEntry>& entries, bool skip_nulls = false)
      : path_(path), entries_(entries), skip_nulls_(skip_nulls) {}

  // A document that is itself the parameter map (no node names, no ros__parameters).
  void read_flat_document(const YAML::Node& document) {
    if (document.IsNull()) return;
    if (!document.IsMap()) fail(line_of(document), "the top level must be a map, found " + describe_kind(document));
    read_parameters(document, "", "");
  }

  void read_document(const YAML::Node& document) {
    if (document.IsNull()) return;  // an empty document, as an empty file: nothing
    if (document.IsMap() && document.size() == 0) return;  // "{}": nothing either, as rcl
    if (!document.IsMap()) {
      fail(line_of(document), "the top level must be a map of node names to "
                              "{ros__parameters: {...}}, found " + describe_kind(document));
    }
    read_node_level(document, "", line_of(document));
  }

 private:
  [[noreturn]] void fail(int line, const std::string& message) const {
    throw ParameterFileError(path_ + ":" + std::to_string(line) + ": " + message);
  }

  std::string key_text(const YAML::Node& key) const {
    if (!key.IsScalar() || key.Scalar().empty()) {
      fail(line_of(key), "a key must be a name, found " + describe_kind(key));
    }
    return key.Scalar();
  }

  // Keys above ros__parameters: node names and the namespaces around them.
  void read_node_level(const YAML::Node& map, const std::string& node_path, int node_line) {
    if (map.size() == 0) {
      fail(node_line, "node entry '" + node_path + "' has no " + kParametersKey);
    }
    for (const auto& key_value : map) {
      const std::string key = key_text(key_value.first);
      const int key_line = line_of(key_value.first);
      const YAML::Node& value = key_value.second;
      if (key == kParametersKey) {
        read_parameters_of_node(value, node_path, node_line, key_line);
      } else if (value.IsMap()) {
        read_node_level(value, join_node_path(node_path, key), key_line);
      } else if (node_path.empty()) {
        fail(key_line, "node entry '" + key + "' has no " + kParametersKey + " (found " +
                           describe_kind(value) + "); write '" + key + ": {" + kParametersKey +
                           ": {...}}'");
      } else {
        fail(key_line, "'" + key + "' is outside any " + kParametersKey + ": node entry '" +
                           node_path + "' needs '" + kParametersKey +
                           ":' above its parameters");
      }
    }
  }

  void read_parameters_of_node(const YAML::Node& parameters, const std::string& node_path,
                               int node_line, int key_line) {
    if (node_path.empty()) {
      fail(key_line, std::string(kParametersKey) +
                         " at the top level: it must sit under a node name, as in "
                         "'my_node: {ros__parameters: {...}}'");
    }
    const std::string node_pattern = with_leading_slash(node_path);
    for (const std::string_view token : split_name(node_pattern)) {
      if (!is_valid_name_token(token)) {
        fail(node_line, "invalid node name '" + node_pattern + "': token '" +
                            std::string(token) +
                            "' must be letters, digits and '_' (not starting with a digit) "
                            "or a wildcard");
      }
    }
    if (!parameters.IsMap()) {
      fail(key_line, std::string(kParametersKey) + " of node '" + node_pattern +
                         "' must be a map of parameter names to values, found " +
                         describe_kind(parameters));
    }
    read_parameters(parameters, node_pattern, "");
  }

  // Nested maps flatten with '.': {limits: {v_max: 1}} is "limits.v_max".
  void read_parameters(const YAML::Node& map, const std::string& node_pattern,
                       const std::string& prefix) {
    for (const auto& key_value : map) {
      const std::string key = key_text(key_value.first);
      const std::string name = prefix.empty() ? key : prefix + "." + key;
      const YAML::Node& value = key_value.second;
      if (value.IsMap()) {
        read_parameters(value, node_pattern, name);
        continue;
      }
      if (skip_nulls_ && value.IsNull()) continue;  // null: "the default" in a scenario file
      ParameterFileEntry entry;
      entry.node_pattern = node_pattern;
      entry.name = name;
      entry.value = read_value(value, name, node_pattern, line_of(key_value.first));
      entry.line = line_of(value);
      entries_.push_back(std::move(entry));
    }
  }

  ParameterValue read_value(const YAML::Node& value, const std::string& name,
                            const std::string& node_pattern, int key_line) const {
    const std::string parameter = "parameter '" + name + "' of '" + node_pattern + "'";
    if (value.IsScalar()) return ParameterValue::from_yaml_scalar(value.Scalar(), value.Tag());
    if (value.IsNull()) {
      fail(key_line, parameter +
                         " has no value (empty, null or ~; quote \"\" for an empty string)");
    }
    if (!value.IsSequence()) fail(key_line, parameter + " has " + describe_kind(value));
    std::vector<ParameterValue> elements;
    for (const YAML::Node& element : value) {
      if (!element.IsScalar()) {
        const int line = element.IsNull() ? line_of(value) : line_of(element);
        fail(line, parameter + ": sequence element " + std::to_string(elements.size()) +
                       " is " + describe_kind(element) + "; a parameter array holds scalars");
      }
      elements.push_back(ParameterValue::from_yaml_scalar(element.Scalar(), element.Tag()));
    }
    try {
      return ParameterValue::from_yaml_sequence(elements);
    } catch (const ParameterTypeError& error) {
      fail(line_of(value), parameter + ": " + error.what());
    }
  }

  const std::string& path_;
  std::vector<ParameterFileEntry>& entries_;
  bool skip_nulls_;
};

std::string read_whole_file(const std::string& path) {
  // An ifstream opens a directory and reads it as empty: catch that first.
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored)) {
    throw ParameterFileError(path + ":0: cannot read the parameters file: it is a directory");
  }
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    throw ParameterFileError(path + ":0: cannot open the parameters file: " +
                             std::strerror(errno));
  }
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad()) {
    throw ParameterFileError(path + ":0: cannot read the parameters file: " +
                             std::strerror(errno));
  }
  return text.str();
}

}  // namespace

std::vector<ParameterFileEntry> load_parameter_file(const std::string& path) {
  const std::string text = read_whole_file(path);
  std::vector<YAML::Node> documents;
  try {
    documents = load_yaml_documents(text);
  } catch (const YAML::Exception& error) {
    throw ParameterFileError(path + ":" + std::to_string(error.mark.line + 1) +
                             ": YAML syntax error: " + error.msg);
  }
  std::vector<ParameterFileEntry> entries;
  ParameterFileReader reader(path, entries);
  for (const YAML::Node& document : documents) reader.read_document(document);
  return entries;
}

std::vector<ParameterFileEntry> load_flat_yaml_file(const std::string& path) {
  const std::string text = read_whole_file(path);
  YAML::Node document;
  try {
    document = load_yaml_document(text);
  } catch (const YAML::Exception& error) {
    throw ParameterFileError(path + ":" + std::to_string(error.mark.line + 1) + ": YAML syntax error: " + error.msg);
  }
  std::vector<ParameterFileEntry> entries;
  ParameterFileReader(path, entries, /*skip_nulls=*/true).read_flat_document(document);
  return entries;
}

bool node_pattern_matches(const std::string& node_pattern,
                          const std::string& fully_qualified_node_name) {
  return tokens_match(split_name(with_leading_slash(node_pattern)), 0,
                      split_name(with_leading_slash(fully_qualified_node_name)), 0);
}

std::map<std::string, ParameterValue> parameters_for_node(
    const std::vector<ParameterFileEntry>& entries, const std::string& fully_qualified_node_name) {
  std::map<std::string, ParameterValue> parameters;
  for (const ParameterFileEntry& entry : entries) {
    if (node_pattern_matches(entry.node_pattern, fully_qualified_node_name)) {
      parameters[entry.name] = entry.value;
    }
  }
  return parameters;
}

}  // namespace rtgnav
