// The --ros-args command line, parsed as rcl_parse_arguments does.
#include "rtgnav_core/ros_args.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <string>
#include <vector>

namespace rtgnav {
namespace {

const std::string kRosArgsFlag = "--ros-args";
const std::string kRosArgsEnd = "--";
const std::string kSeparator = ":=";

// Flags rcl knows that rtgnav does not implement: refused by name rather than ignored.
const std::array<const char*, 8> kUnsupportedRosFlags = {
    "--log-config-file",          "--log-file-name",
    "--enable-rosout-logs",       "--disable-rosout-logs",
    "--enable-stdout-logs",       "--disable-stdout-logs",
    "--enable-external-lib-logs", "--disable-external-lib-logs"};

const std::array<const char*, 5> kLogLevels = {"debug", "info", "warn", "error", "fatal"};

[[noreturn]] void fail(const std::string& message) { throw RosArgsError(message); }

// "'-p foo:='", the argument as the user typed it.
std::string quoted_argument(const std::string& flag, const std::string& value) {
  return "'" + flag + " " + value + "'";
}

bool is_alpha(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

// A name token, [A-Za-z_][A-Za-z0-9_]*; as in rcl's lexer a leading "__" is reserved for
// __node / __ns.
bool is_name_token(const std::string& text) {
  if (text.empty() || !(is_alpha(text[0]) || text[0] == '_')) return false;
  if (text.compare(0, 2, "__") == 0) return false;
  return std::all_of(text.begin(), text.end(), [](char c) { return is_alpha(c) || is_digit(c) || c == '_'; });
}

std::vector<std::string> split(const std::string& text, char delimiter) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  for (std::size_t end = text.find(delimiter); end != std::string::npos; end = text.find(delimiter, begin)) {
    parts.push_back(text.substr(begin, end - begin));
    begin = end + 1;
  }
  parts.push_back(text.substr(begin));
  return parts;
}

// Dot-separated tokens ("limits.v_max"); a later part may also be a topic-like name, as in
// "qos_overrides./foo/bar.publisher.history", which rcl accepts for QoS overrides.
bool is_parameter_name(const std::string& name) {
  const std::vector<std::string> parts = split(name, '.');
  if (!is_name_token(parts.front())) return false;
  for (std::size_t i = 1; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    const std::string path = !part.empty() && part[0] == '/' ? part.substr(1) : part;
    const std::vector<std::string> tokens = split(path, '/');
    if (!std::all_of(tokens.begin(), tokens.end(), is_name_token)) return false;
  }
  return true;
}

// NAME:=VALUE or NODE:NAME:=VALUE; the node prefix ends at the first ':' not part of ":=".
ParameterOverrideArg parse_parameter_override(const std::string& flag, const std::string& text) {
  const std::string argument = quoted_argument(flag, text);
  const std::size_t separator = text.find(kSeparator);
  if (separator == std::string::npos) fail("bad ROS argument " + argument + ": expected NAME:=VALUE");

  ParameterOverrideArg override_arg;
  std::size_t name_begin = 0;
  const std::size_t colon = text.find(':');
  if (colon < separator) {
    override_arg.node_name = text.substr(0, colon);
    name_begin = colon + 1;
    if (!is_name_token(override_arg.node_name)) {
      fail("bad ROS argument " + argument + ": node name prefix '" + override_arg.node_name +
           "' is not a valid node name");
    }
  }
  override_arg.name = text.substr(name_begin, separator - name_begin);
  override_arg.yaml_value = text.substr(separator + kSeparator.size());
  if (!is_parameter_name(override_arg.name)) {
    fail("bad ROS argument " + argument + ": '" + override_arg.name +
         "' is not a valid parameter name (tokens [A-Za-z_][A-Za-z0-9_]* joined by '.')");
  }
  if (override_arg.yaml_value.empty()) fail("bad ROS argument " + argument + ": the value is empty");
  return override_arg;
}

std::string lower_case(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

// LEVEL or LOGGER:=LEVEL, the level case-insensitive as rcutils reads it.
LogLevelArg parse_log_level(const std::string& flag, const std::string& text) {
  const std::string argument = quoted_argument(flag, text);
  LogLevelArg log_level;
  std::string level_text = text;
  const std::size_t separator = text.find(kSeparator);
  if (separator != std::string::npos) {
    log_level.logger_name = text.substr(0, separator);
    level_text = text.substr(separator + kSeparator.size());
    if (log_level.logger_name.empty()) fail("bad ROS argument " + argument + ": the logger name is empty");
  }
  log_level.level = lower_case(level_text);
  if (std::find(kLogLevels.begin(), kLogLevels.end(), log_level.level) == kLogLevels.end()) {
    fail("bad ROS argument " + argument + ": unknown log level '" + level_text +
         "' (expected debug, info, warn, error or fatal)");
  }
  return log_level;
}

bool is_flag(const std::string& argument, const char* long_flag, const char* short_flag = nullptr) {
  return argument == long_flag || (short_flag != nullptr && argument == short_flag);
}

}  // namespace

RosArgs parse_ros_args(const std::vector<std::string>& argv) {
  RosArgs ros_args;
  bool in_ros_args = false;
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& argument = argv[i];
    if (!in_ros_args) {
      if (argument == kRosArgsFlag) {
        in_ros_args = true;
      } else {
        ros_args.program_args.push_back(argument);
      }
      continue;
    }
    if (argument == kRosArgsFlag) continue;  // rcl tolerates a repeated --ros-args
    if (argument == kRosArgsEnd) {
      in_ros_args = false;
      continue;
    }
    // Every known flag takes the next argument, whatever it is, as rcl does.
    auto take_value = [&]() -> const std::string& {
      if (i + 1 >= argv.size()) fail("ROS argument '" + argument + "' is missing its value");
      return argv[++i];
    };

    if (is_flag(argument, "--remap", "-r")) {
      const std::string& rule_text = take_value();
      try {
        ros_args.remap_rules.push_back(parse_remap_rule(rule_text));
      } catch (const NameError& error) {
        fail("bad ROS argument " + quoted_argument(argument, rule_text) + ": " + error.what());
      }
    } else if (is_flag(argument, "--param", "-p")) {
      const std::string& text = take_value();
      ros_args.parameter_overrides.push_back(parse_parameter_override(argument, text));
    } else if (is_flag(argument, "--params-file")) {
      const std::string& path = take_value();
      if (path.empty()) fail("bad ROS argument " + quoted_argument(argument, path) + ": the path is empty");
      ros_args.params_files.push_back(path);
    } else if (is_flag(argument, "--log-level")) {
      const std::string& text = take_value();
      ros_args.log_levels.push_back(parse_log_level(argument, text));
    } else if (is_flag(argument, "--enclave", "-e")) {
      const std::string& enclave = take_value();
      try {
        validate_namespace(enclave);  // rcl_validate_enclave_name applies the namespace rules
      } catch (const NameError& error) {
        fail("bad ROS argument " + quoted_argument(argument, enclave) +
             ": an enclave must be a fully qualified namespace: " + error.what());
      }
      ros_args.enclave = enclave;
    } else if (std::find(kUnsupportedRosFlags.begin(), kUnsupportedRosFlags.end(), argument) !=
               kUnsupportedRosFlags.end()) {
      fail("ROS argument '" + argument + "' is not supported by rtgnav");
    } else {
      fail("unknown ROS argument '" + argument +
           "' (expected -r/--remap, -p/--param, --params-file, --log-level, -e/--enclave or --)");
    }
  }
  return ros_args;
}

RosArgs parse_ros_args(int argc, const char* const* argv) {
  if (argc < 0) fail("argument count must not be negative");
  if (argc > 0 && argv == nullptr) fail("argv is null with a positive argument count");
  std::vector<std::string> arguments;
  arguments.reserve(static_cast<std::size_t>(argc));
  for (int i = 0; i < argc; ++i) {
    if (argv[i] == nullptr) fail("argv[" + std::to_string(i) + "] is null");
    arguments.emplace_back(argv[i]);
  }
  return parse_ros_args(arguments);
}

}  // namespace rtgnav
