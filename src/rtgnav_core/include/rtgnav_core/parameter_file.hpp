// ROS 2 parameter YAML files (rcl_yaml_param_parser's format):
//   /ns/node_name:            # or node_name, /**, /**/node_name, /ns/*, ...
//     ros__parameters:
//       rate_hz: 10.0
//       limits: {v_max_m_s: 1.0}   # nested maps flatten to "limits.v_max_m_s"
//       names: [a, b]
// Pure: yaml-cpp only.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "rtgnav_core/parameter.hpp"

namespace rtgnav {

// Thrown for a file that cannot be read or is not a valid parameters file; what() starts
// with "FILE:LINE:" (1-based line of the fault; 0 when the file cannot be read at all) and
// names the key at fault.
struct ParameterFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ParameterFileEntry {
  std::string node_pattern;  // as written in the file, '/' prepended when missing
  std::string name;          // flattened parameter name
  ParameterValue value;
  int line = 0;              // 1-based line of the value in the file
};

// Every entry of the file, in file order (several YAML documents are read in turn, as rcl
// does). Keys above ros__parameters are node names, nested maps adding namespaces
// (`ns: {node: {ros__parameters: ...}}` is "/ns/node"); values are typed as
// ParameterValue::from_yaml types them. An empty file (or only comments) has no entries,
// as for rcl. Throws ParameterFileError for: an unreadable file, a YAML syntax error, a top
// level that is not a map, a node entry without ros__parameters, an invalid node name, a
// parameter without a value, an empty, mixed-type or nested sequence.
std::vector<ParameterFileEntry> load_parameter_file(const std::string& path);

// A YAML file that is itself a parameter map, such as a scenario file: nested maps
// flatten to dotted names ("terrain.craters.count"), null values are left out (they mean
// "the default"), node_pattern is empty. Errors as load_parameter_file's.
std::vector<ParameterFileEntry> load_flat_yaml_file(const std::string& path);

// Does a node pattern of a parameters file match a fully qualified node name?
// "/**" matches every node; "**" any number of tokens (zero included: "/**/node" matches
// "/node"); "*" exactly one token, or inside a token any run of characters ("/cam*").
bool node_pattern_matches(const std::string& node_pattern, const std::string& fully_qualified_node_name);

// The values that apply to one node, later entries (and later files) overriding earlier.
std::map<std::string, ParameterValue> parameters_for_node(
    const std::vector<ParameterFileEntry>& entries, const std::string& fully_qualified_node_name);

}  // namespace rtgnav
