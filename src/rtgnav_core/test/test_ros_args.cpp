// The --ros-args command line, against the cases of rcl's test_arguments.
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "rtgnav_core/ros_args.hpp"

namespace rtgnav {
namespace {

using Args = std::vector<std::string>;

// Passes when parsing `argv` throws a RosArgsError whose what() is exactly `expected_message`.
::testing::AssertionResult fails_with(const Args& argv, const std::string& expected_message) {
  try {
    parse_ros_args(argv);
  } catch (const RosArgsError& error) {
    if (error.what() == expected_message) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure()
           << "message was\n  " << error.what() << "\nexpected\n  " << expected_message;
  }
  return ::testing::AssertionFailure() << "no RosArgsError thrown; expected\n  " << expected_message;
}

// ---------------------------------------------------------------- sections and program arguments

TEST(ParseRosArgs, WithoutRosArgsEverythingIsForTheProgram) {
  const RosArgs parsed = parse_ros_args(Args{"process_name", "--foo", "bar", "-r", "x:=y"});
  EXPECT_EQ((Args{"process_name", "--foo", "bar", "-r", "x:=y"}), parsed.program_args);
  EXPECT_TRUE(parsed.remap_rules.empty());
  EXPECT_TRUE(parsed.parameter_overrides.empty());
  EXPECT_TRUE(parsed.params_files.empty());
  EXPECT_TRUE(parsed.log_levels.empty());
  EXPECT_EQ("", parsed.enclave);
}

TEST(ParseRosArgs, EmptyArgvAndEmptySections) {
  EXPECT_TRUE(parse_ros_args(Args{}).program_args.empty());
  EXPECT_EQ((Args{"process_name"}), parse_ros_args(Args{"process_name", "--ros-args"}).program_args);
  EXPECT_EQ((Args{"process_name"}), parse_ros_args(Args{"process_name", "--ros-args", "--"}).program_args);
}

TEST(ParseRosArgs, SectionEndsAtDoubleDash) {
  const RosArgs parsed =
      parse_ros_args(Args{"process_name", "--ros-args", "-r", "/foo/bar:=/fiz/buz", "--", "arg", "-r"});
  EXPECT_EQ((Args{"process_name", "arg", "-r"}), parsed.program_args);
  ASSERT_EQ(1u, parsed.remap_rules.size());
  EXPECT_EQ("/foo/bar", parsed.remap_rules[0].from);
  EXPECT_EQ("/fiz/buz", parsed.remap_rules[0].to);
}

TEST(ParseRosArgs, SectionRunsToTheEnd) {
  const RosArgs parsed =
      parse_ros_args(Args{"process_name", "arg0", "--ros-args", "-r", "a:=b", "-p", "x:=1"});
  EXPECT_EQ((Args{"process_name", "arg0"}), parsed.program_args);
  EXPECT_EQ(1u, parsed.remap_rules.size());
  EXPECT_EQ(1u, parsed.parameter_overrides.size());
}

TEST(ParseRosArgs, SeveralSectionsKeepProgramArgumentsInOrder) {
  const RosArgs parsed = parse_ros_args(Args{"process_name", "arg0", "--ros-args", "-r", "a:=b", "--", "arg1",
                                             "--ros-args", "--remap", "c:=d", "--", "arg2", "--", "arg3"});
  EXPECT_EQ((Args{"process_name", "arg0", "arg1", "arg2", "--", "arg3"}), parsed.program_args);
  ASSERT_EQ(2u, parsed.remap_rules.size());
  EXPECT_EQ("a", parsed.remap_rules[0].from);
  EXPECT_EQ("c", parsed.remap_rules[1].from);
}

TEST(ParseRosArgs, RepeatedRosArgsFlagInsideASectionIsIgnored) {
  const RosArgs parsed = parse_ros_args(Args{"process_name", "--ros-args", "--ros-args", "-r", "a:=b"});
  EXPECT_EQ((Args{"process_name"}), parsed.program_args);
  EXPECT_EQ(1u, parsed.remap_rules.size());
}

TEST(ParseRosArgs, DoubleDashOutsideASectionBelongsToTheProgram) {
  EXPECT_EQ((Args{"process_name", "--", "x"}), parse_ros_args(Args{"process_name", "--", "x"}).program_args);
}

TEST(ParseRosArgs, ArgcArgvOverload) {
  const char* const argv[] = {"process_name", "--ros-args", "-r", "__node:=renamed", "--", "extra"};
  const RosArgs parsed = parse_ros_args(6, argv);
  EXPECT_EQ((Args{"process_name", "extra"}), parsed.program_args);
  ASSERT_EQ(1u, parsed.remap_rules.size());
  EXPECT_EQ(RemapRule::Kind::NodeName, parsed.remap_rules[0].kind);
  EXPECT_EQ("renamed", parsed.remap_rules[0].to);
  EXPECT_TRUE(parse_ros_args(0, nullptr).program_args.empty());
}

TEST(ParseRosArgs, ArgcArgvOverloadRejectsBadInput) {
  const char* const with_null[] = {"process_name", nullptr};
  EXPECT_THROW(parse_ros_args(2, with_null), RosArgsError);
  EXPECT_THROW(parse_ros_args(1, nullptr), RosArgsError);
  EXPECT_THROW(parse_ros_args(-1, with_null), RosArgsError);
}

// ---------------------------------------------------------------- remapping

TEST(ParseRosArgs, RemapRulesInOrderWithBothFlags) {
  const RosArgs parsed = parse_ros_args(Args{"p", "--ros-args", "-r", "/foo/bar:=/fiz/buz", "--remap",
                                             "foo:=/baz", "-r", "talker:__ns:=/ns", "-r", "__node:=n"});
  ASSERT_EQ(4u, parsed.remap_rules.size());
  EXPECT_EQ(RemapRule::Kind::Topic, parsed.remap_rules[0].kind);
  EXPECT_EQ("/fiz/buz", parsed.remap_rules[0].to);
  EXPECT_EQ("foo", parsed.remap_rules[1].from);
  EXPECT_EQ("/baz", parsed.remap_rules[1].to);
  EXPECT_EQ(RemapRule::Kind::Namespace, parsed.remap_rules[2].kind);
  EXPECT_EQ("talker", parsed.remap_rules[2].node_name);
  EXPECT_EQ("/ns", parsed.remap_rules[2].to);
  EXPECT_EQ(RemapRule::Kind::NodeName, parsed.remap_rules[3].kind);
  EXPECT_EQ("n", parsed.remap_rules[3].to);
}

TEST(ParseRosArgs, BadRemapRuleNamesTheArgumentAndTheReason) {
  EXPECT_TRUE(fails_with(Args{"p", "--ros-args", "-r", "foo:="},
                         "bad ROS argument '-r foo:=': invalid remap rule 'foo:=': expected a name token "
                         "([A-Za-z_][A-Za-z0-9_]*), found the end of the rule (at index 5)"));
  EXPECT_TRUE(
      fails_with(Args{"p", "--ros-args", "--remap", "__ns:=foo"},
                 "bad ROS argument '--remap __ns:=foo': invalid remap rule '__ns:=foo': expected a fully "
                 "qualified namespace (starting with '/'), found 'f' (at index 6)"));
  // rcl takes the next argument as the rule, whatever it is.
  EXPECT_TRUE(fails_with(Args{"p", "--ros-args", "-r", "--"},
                         "bad ROS argument '-r --': invalid remap rule '--': expected a name token "
                         "([A-Za-z_][A-Za-z0-9_]*), found '-' (at index 0)"));
}

TEST(ParseRosArgs, EveryInvalidRemapRuleOfRclIsAnError) {
  // clang-format off
  const char* const invalid_rules[] = {
      ":", "1", "~", ":=", "foo:=", ":=bar", "::=", "1:=", "~:=", "__node:=", "__node:=/foo/bar",
      "__ns:=", "__ns:=foo", ":__node:=nodename", "~:__node:=nodename", "}foo:=/bar", "f oo:=/bar",
      "foo:=/b ar", "f{oo:=/bar", "foo:=/b}ar", "rostopic://:=rosservice", "rostopic::=rosservice"};
  // clang-format on
  for (const char* rule : invalid_rules) {
    SCOPED_TRACE(rule);
    try {
      parse_ros_args(Args{"p", "--ros-args", "-r", rule});
      ADD_FAILURE() << "no RosArgsError";
    } catch (const RosArgsError& error) {
      const std::string expected_start =
          "bad ROS argument '-r " + std::string(rule) + "': invalid remap rule '";
      EXPECT_EQ(0u, std::string(error.what()).find(expected_start)) << error.what();
    }
  }
}

// ---------------------------------------------------------------- parameters

struct Override {
  std::string text, node_name, name, yaml_value;
};

TEST(ParseRosArgs, ParameterOverrides) {
  const std::vector<Override> cases = {
      {"foo:=bar", "", "foo", "bar"},
      {"fizz123:=buzz456", "", "fizz123", "buzz456"},
      {"foo.bar:=bar", "", "foo.bar", "bar"},
      {"node:foo:=bar", "node", "foo", "bar"},
      {"planner:limits.v_max_m_s:=1.5", "planner", "limits.v_max_m_s", "1.5"},
      {"use_sim_time:=true", "", "use_sim_time", "true"},
      {"names:=[a, b]", "", "names", "[a, b]"},
      {"ratio:=b:c", "", "ratio", "b:c"},
      {"url:=http://host:80", "", "url", "http://host:80"},
      {"sim:url:=http://host:80", "sim", "url", "http://host:80"},
      {"foo:=/bar", "", "foo", "/bar"},
      {"assign:=a:=b", "", "assign", "a:=b"},
      {"text:=\"\"", "", "text", "\"\""},
      {"qos_overrides./foo/bar.publisher.history:=keep_last", "", "qos_overrides./foo/bar.publisher.history",
       "keep_last"},
  };
  for (const Override& expected : cases) {
    SCOPED_TRACE(expected.text);
    for (const char* flag : {"-p", "--param"}) {
      const RosArgs parsed = parse_ros_args(Args{"p", "--ros-args", flag, expected.text});
      ASSERT_EQ(1u, parsed.parameter_overrides.size());
      EXPECT_EQ(expected.node_name, parsed.parameter_overrides[0].node_name);
      EXPECT_EQ(expected.name, parsed.parameter_overrides[0].name);
      EXPECT_EQ(expected.yaml_value, parsed.parameter_overrides[0].yaml_value);
    }
  }
}

TEST(ParseRosArgs, ParameterOverridesKeepTheirOrder) {
  const RosArgs parsed =
      parse_ros_args(Args{"p", "--ros-args", "-p", "a:=1", "--param", "b:=2", "-p", "a:=3"});
  ASSERT_EQ(3u, parsed.parameter_overrides.size());
  EXPECT_EQ("1", parsed.parameter_overrides[0].yaml_value);
  EXPECT_EQ("b", parsed.parameter_overrides[1].name);
  EXPECT_EQ("3", parsed.parameter_overrides[2].yaml_value);
}

TEST(ParseRosArgs, BadParameterOverridesNameTheArgument) {
  const std::string bad_name =
      "' is not a valid parameter name (tokens [A-Za-z_][A-Za-z0-9_]* joined by '.')";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {":=", "bad ROS argument '-p :=': '" + bad_name},
      {"foo:=", "bad ROS argument '-p foo:=': the value is empty"},
      {":=bar", "bad ROS argument '-p :=bar': '" + bad_name},
      {":", "bad ROS argument '-p :': expected NAME:=VALUE"},
      {"1", "bad ROS argument '-p 1': expected NAME:=VALUE"},
      {"~", "bad ROS argument '-p ~': expected NAME:=VALUE"},
      {"foo", "bad ROS argument '-p foo': expected NAME:=VALUE"},
      {"::=", "bad ROS argument '-p ::=': node name prefix '' is not a valid node name"},
      {"1:=", "bad ROS argument '-p 1:=': '1" + bad_name},
      {"~:=", "bad ROS argument '-p ~:=': '~" + bad_name},
      {"__node:=", "bad ROS argument '-p __node:=': '__node" + bad_name},
      {"__node:=/foo/bar", "bad ROS argument '-p __node:=/foo/bar': '__node" + bad_name},
      {"__ns:=foo", "bad ROS argument '-p __ns:=foo': '__ns" + bad_name},
      {":__node:=nodename",
       "bad ROS argument '-p :__node:=nodename': node name prefix '' is not a valid node name"},
      {"~:__node:=nodename",
       "bad ROS argument '-p ~:__node:=nodename': node name prefix '~' is not a valid node name"},
      {"}foo:=/bar", "bad ROS argument '-p }foo:=/bar': '}foo" + bad_name},
      {"f oo:=/bar", "bad ROS argument '-p f oo:=/bar': 'f oo" + bad_name},
      {"a..b:=1", "bad ROS argument '-p a..b:=1': 'a..b" + bad_name},
      {"a.:=1", "bad ROS argument '-p a.:=1': 'a." + bad_name},
      {"/foo:=1", "bad ROS argument '-p /foo:=1': '/foo" + bad_name},
      {"node:a:b:=1", "bad ROS argument '-p node:a:b:=1': 'a:b" + bad_name},
  };
  for (const auto& [text, expected_message] : cases) {
    SCOPED_TRACE(text);
    EXPECT_TRUE(fails_with(Args{"p", "--ros-args", "-p", text}, expected_message));
  }
  EXPECT_TRUE(fails_with(Args{"p", "--ros-args", "--param", "}foo:=/bar"},
                         "bad ROS argument '--param }foo:=/bar': '}foo" + bad_name));
}

TEST(ParseRosArgs, ParamsFilesInOrder) {
  const RosArgs parsed = parse_ros_args(Args{"p", "--ros-args", "--params-file", "config/rover.yaml", "-p",
                                             "a:=1", "--params-file", "/tmp/b.yaml"});
  EXPECT_EQ((Args{"config/rover.yaml", "/tmp/b.yaml"}), parsed.params_files);
  EXPECT_TRUE(fails_with(Args{"p", "--ros-args", "--params-file", ""},
                         "bad ROS argument '--params-file ': the path is empty"));
}

// ---------------------------------------------------------------- log levels

TEST(ParseRosArgs, LogLevelsAreCaseInsensitiveAndStoredLowerCase) {
  const std::vector<std::pair<std::string, LogLevelArg>> cases = {
      {"DEBUG", {"", "debug"}},
      {"INFO", {"", "info"}},
      {"WARN", {"", "warn"}},
      {"ERROR", {"", "error"}},
      {"FATAL", {"", "fatal"}},
      {"debug", {"", "debug"}},
      {"Info", {"", "info"}},
      {"rcl:=debug", {"rcl", "debug"}},
      {"planner:=WARN", {"planner", "warn"}},
      {"rover1.sim:=Error", {"rover1.sim", "error"}},
  };
  for (const auto& [text, expected] : cases) {
    SCOPED_TRACE(text);
    const RosArgs parsed = parse_ros_args(Args{"p", "--ros-args", "--log-level", text});
    ASSERT_EQ(1u, parsed.log_levels.size());
    EXPECT_EQ(expected.logger_name, parsed.log_levels[0].logger_name);
    EXPECT_EQ(expected.level, parsed.log_levels[0].level);
  }
}

TEST(ParseRosArgs, SeveralLogLevelsKeepTheirOrder) {
  const RosArgs parsed =
      parse_ros_args(Args{"p", "--ros-args", "--log-level", "warn", "--log-level", "nmpc:=debug"});
  ASSERT_EQ(2u, parsed.log_levels.size());
  EXPECT_EQ("", parsed.log_levels[0].logger_name);
  EXPECT_EQ("warn", parsed.log_levels[0].level);
  EXPECT_EQ("nmpc", parsed.log_levels[1].logger_name);
  EXPECT_EQ("debug", parsed.log_levels[1].level);
}

TEST(ParseRosArgs, BadLogLevelsNameTheArgument) {
  const std::string expected_levels = "(expected debug, info, warn, error or fatal)";
  EXPECT_TRUE(fails_with(Args{"p", "--ros-args", "--log-level", "foo"},
                         "bad ROS argument '--log-level foo': unknown log level 'foo' " + expected_levels));
  EXPECT_TRUE(fails_with(
      Args{"p", "--ros-args", "--log-level", "rcl:=verbose"},
      "bad ROS argument '--log-level rcl:=verbose': unknown log level 'verbose' " + expected_levels));
  EXPECT_TRUE(
      fails_with(Args{"p", "--ros-args", "--log-level", "UNSET"},
                 "bad ROS argument '--log-level UNSET': unknown log level 'UNSET' " + expected_levels));
  EXPECT_TRUE(fails_with(Args{"p", "--ros-args", "--log-level", "rcl:="},
                         "bad ROS argument '--log-level rcl:=': unknown log level '' " + expected_levels));
  EXPECT_TRUE(fails_with(Args{"p", "--ros-args", "--log-level", ":=debug"},
                         "bad ROS argument '--log-level :=debug': the logger name is empty"));
}

// ---------------------------------------------------------------- enclave

TEST(ParseRosArgs, Enclave) {
  EXPECT_EQ("/rover/sim", parse_ros_args(Args{"p", "--ros-args", "-e", "/rover/sim"}).enclave);
  EXPECT_EQ("/", parse_ros_args(Args{"p", "--ros-args", "--enclave", "/"}).enclave);
  EXPECT_EQ("/second", parse_ros_args(Args{"p", "--ros-args", "-e", "/first", "-e", "/second"}).enclave);
  EXPECT_TRUE(fails_with(Args{"p", "--ros-args", "-e", "relative"},
                         "bad ROS argument '-e relative': an enclave must be a fully qualified namespace: "
                         "invalid namespace 'relative': must be absolute (start with '/') (at index 0)"));
}

// ---------------------------------------------------------------- missing values and unknown flags

TEST(ParseRosArgs, FlagWithoutItsValueIsAnError) {
  for (const char* flag :
       {"-r", "--remap", "-p", "--param", "--params-file", "--log-level", "-e", "--enclave"}) {
    SCOPED_TRACE(flag);
    EXPECT_TRUE(fails_with(Args{"p", "--ros-args", flag},
                           "ROS argument '" + std::string(flag) + "' is missing its value"));
  }
}

TEST(ParseRosArgs, UnknownRosArgumentsAreErrors) {
  const std::string expected_flags =
      "(expected -r/--remap, -p/--param, --params-file, --log-level, -e/--enclave or --)";
  for (const char* argument :
       {"--custom-ros-arg", "__node:=node_name", "old_name:__node:=node_name", "/foo/bar:=bar", "foo:=/bar",
        "file_name.yaml", "--log", "--loglevel", "stdout-logs", "-R"}) {
    SCOPED_TRACE(argument);
    EXPECT_TRUE(fails_with(Args{"p", "--ros-args", argument},
                           "unknown ROS argument '" + std::string(argument) + "' " + expected_flags));
  }
  // Outside --ros-args the same text is the program's.
  EXPECT_EQ((Args{"p", "--custom-ros-arg"}), parse_ros_args(Args{"p", "--custom-ros-arg"}).program_args);
}

TEST(ParseRosArgs, RclFlagsRtgnavDoesNotImplementAreRefusedByName) {
  for (const char* flag : {"--log-config-file", "--log-file-name", "--enable-rosout-logs",
                           "--disable-rosout-logs", "--enable-stdout-logs", "--disable-stdout-logs",
                           "--enable-external-lib-logs", "--disable-external-lib-logs"}) {
    SCOPED_TRACE(flag);
    EXPECT_TRUE(fails_with(Args{"p", "--ros-args", flag, "x"},
                           "ROS argument '" + std::string(flag) + "' is not supported by rtgnav"));
  }
}

TEST(ParseRosArgs, EverythingTogether) {
  const RosArgs parsed = parse_ros_args(
      Args{"rtgnav_sim", "--scenario", "flat.yaml", "--ros-args", "-p", "foo:=bar", "-r", "__node:=node_name",
           "--params-file", "params.yaml", "--log-level", "INFO", "-e", "/enclave", "--", "--verbose"});
  EXPECT_EQ((Args{"rtgnav_sim", "--scenario", "flat.yaml", "--verbose"}), parsed.program_args);
  ASSERT_EQ(1u, parsed.parameter_overrides.size());
  EXPECT_EQ("foo", parsed.parameter_overrides[0].name);
  ASSERT_EQ(1u, parsed.remap_rules.size());
  EXPECT_EQ("node_name", parsed.remap_rules[0].to);
  EXPECT_EQ((Args{"params.yaml"}), parsed.params_files);
  ASSERT_EQ(1u, parsed.log_levels.size());
  EXPECT_EQ("info", parsed.log_levels[0].level);
  EXPECT_EQ("/enclave", parsed.enclave);
}

}  // namespace
}  // namespace rtgnav
