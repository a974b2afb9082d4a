// The ROS 2 command line: everything between --ros-args and "--" (or the end; several
// --ros-args sections may appear), as rcl parses it:
//   -r/--remap RULE, -p/--param NAME:=VALUE (or NODE:NAME:=VALUE), --params-file FILE,
//   --log-level LEVEL (or NAME:=LEVEL), -e/--enclave NAME.
// Arguments outside --ros-args sections are returned untouched, in order, for the program.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "rtgnav_core/names.hpp"

namespace rtgnav {

// Thrown for a bad --ros-args section; what() names the offending argument.
struct RosArgsError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

struct ParameterOverrideArg {
  std::string node_name;   // empty: every node
  std::string name;        // parameter name (dots for nesting)
  std::string yaml_value;  // the value text, parsed later as a YAML scalar or flow sequence
};

struct LogLevelArg {
  std::string logger_name;  // empty: the default level
  std::string level;        // lower case: debug, info, warn, error, fatal
};

struct RosArgs {
  std::vector<RemapRule> remap_rules;
  std::vector<ParameterOverrideArg> parameter_overrides;
  std::vector<std::string> params_files;
  std::vector<LogLevelArg> log_levels;
  std::string enclave;                    // empty: not given
  std::vector<std::string> program_args;  // everything outside --ros-args (argv[0] included)
};

// argv as the program received it (argv[0] included).
RosArgs parse_ros_args(const std::vector<std::string>& argv);
RosArgs parse_ros_args(int argc, const char* const* argv);

}  // namespace rtgnav
