// Launch files read into processes: arguments, substitutions, includes, groups and
// namespaces, node and container command lines, and every error naming FILE:LINE.
// (tests/launch runs the processes.)
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "launch_file.hpp"

using namespace rtgnav_tools;
namespace fs = std::filesystem;

namespace {

class LaunchFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rtgnav_launch_test_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    std::ofstream(path) << text;
    return path.string();
  }

  std::string error_of(const std::string& text, const std::map<std::string, std::string>& args = {}) {
    const std::string path = write("bad.launch.yaml", text);
    try {
      load_launch_file(path, args);
    } catch (const LaunchFileError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no error for:\n" << text;
    return "";
  }

  fs::path dir_;
};

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

}  // namespace

TEST_F(LaunchFileTest, NodeCommandLineFromArgsSubstitutionsAndNamespaces) {
  setenv("RTGNAV_LAUNCH_TEST_RATE", "0.25", 1);
  write("talker.yaml", "talker:\n  ros__parameters:\n    period_s: 0.5\n");
  const std::string path = write("demo.launch.yaml", R"yaml(launch:
- arg: {name: topic, default: /news}
- arg: {name: extra}
- let: {name: params, value: "$(dirname)/talker.yaml"}
- group:
    children:
    - push-ros-namespace: {namespace: rover}
    - node:
        pkg: rtgnav_core
        exec: talker
        name: speaker
        namespace: front
        param:
        - {from: $(var params)}
        - {name: period_s, value: $(env RTGNAV_LAUNCH_TEST_RATE)}
        - {name: gains, value: [1.0, 2.5]}
        - {name: label, value: "$(env RTGNAV_UNSET_VARIABLE fallback)"}
        remap: [{from: chatter, to: $(var topic)}]
        args: "--flag $(var extra)"
        respawn: true
        respawn_delay: 0.5
- node: {pkg: rtgnav_core, exec: listener, on_exit: shutdown}
)yaml");
  const LaunchDescription launch = load_launch_file(path, {{"extra", "given"}, {"topic", "/other"}});
  ASSERT_EQ(launch.processes.size(), 2u);
  const ProcessDescription& talker = launch.processes[0];
  EXPECT_EQ(talker.label, "speaker-1");
  EXPECT_TRUE(fs::exists(talker.executable)) << talker.executable;
  EXPECT_EQ(fs::path(talker.executable).filename(), "talker");
  EXPECT_EQ(joined(talker.arguments),
            "--flag given --ros-args -r __node:=speaker -r __ns:=/rover/front --params-file " + (dir_ / "talker.yaml").string() +
                " -p period_s:=0.25 -p gains:=[1.0, 2.5] -p label:=fallback -r chatter:=/other");
  EXPECT_TRUE(talker.respawn);
  EXPECT_DOUBLE_EQ(talker.respawn_delay_s, 0.5);
  EXPECT_FALSE(talker.required);
  EXPECT_NE(talker.source.find("demo.launch.yaml:8"), std::string::npos) << talker.source;
  // Outside the scoped group: no namespace pushed, no name given.
  const ProcessDescription& listener = launch.processes[1];
  EXPECT_EQ(listener.label, "listener-2");
  EXPECT_EQ(joined(listener.arguments), "--ros-args");
  EXPECT_TRUE(listener.required);
}

TEST_F(LaunchFileTest, IncludesPassArgumentsAndContainersCarryTheirComponents) {
  write("inner.launch.yaml", R"yaml(launch:
- arg: {name: who}
- node_container:
    pkg: rtgnav_core
    exec: component_container
    name: box_$(var who)
    namespace: demo
    composable_node:
    - pkg: rtgnav_core
      plugin: rtgnav_demo::Listener
      name: ear
      param: [{name: verbose, value: "true"}]
      remap: [{from: chatter, to: /news}]
      extra_arg: [{name: use_intra_process_comms, value: "false"}]
    - {pkg: rtgnav_core, plugin: rtgnav_demo::Talker}
)yaml");
  const std::string path = write("outer.launch.yaml", R"yaml(launch:
- include: {file: inner.launch.yaml, arg: [{name: who, value: first}]}
- include: {file: $(dirname)/inner.launch.yaml, arg: [{name: who, value: second}]}
)yaml");
  const LaunchDescription launch = load_launch_file(path, {});
  ASSERT_EQ(launch.processes.size(), 2u);
  EXPECT_EQ(launch.processes[0].label, "box_first-1");
  EXPECT_EQ(launch.processes[1].label, "box_second-2");
  const auto& components = launch.processes[0].components;
  ASSERT_EQ(components.size(), 2u);
  EXPECT_EQ(components[0].plugin, "rtgnav_demo::Listener");
  EXPECT_EQ(components[0].name, "ear");
  EXPECT_EQ(components[0].node_namespace, "/demo");
  EXPECT_FALSE(components[0].use_intra_process_comms);
  EXPECT_EQ(components[0].parameters, (std::vector<std::pair<std::string, std::string>>{{"verbose", "true"}}));
  EXPECT_EQ(components[0].remaps, (std::vector<std::pair<std::string, std::string>>{{"chatter", "/news"}}));
  EXPECT_TRUE(components[1].use_intra_process_comms);
  const std::string manifest = components_manifest(components);
  EXPECT_NE(manifest.find("plugin: rtgnav_demo::Listener"), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("chatter:=/news"), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("use_intra_process_comms: false"), std::string::npos) << manifest;
}

// An arg that defaults to "" (power_books in mission_rover_side) reaches the process as
// YAML's empty string: `-p name:=` alone is no ROS argument, and the node refused to start.
TEST_F(LaunchFileTest, AnEmptyParameterValueIsPassedAsAnEmptyString) {
  const std::string file = write("empty.launch.yaml", R"yaml(launch:
- arg: {name: books, default: ""}
- node: {pkg: rtgnav_core, exec: talker, param: [{name: books_file, value: $(var books)}]}
)yaml");
  const LaunchDescription launch = load_launch_file(file, {});
  ASSERT_EQ(launch.processes.size(), 1u);
  EXPECT_EQ(joined(launch.processes[0].arguments), "--ros-args -p books_file:=''");
}

TEST_F(LaunchFileTest, CommandLineArgumentsReachIncludedFilesAndMustBeDeclared) {
  write("side.launch.yaml", R"yaml(launch:
- arg: {name: rate, default: "1.0"}
- arg: {name: who, default: nobody}
- node: {pkg: rtgnav_core, exec: talker, name: $(var who), param: [{name: period_s, value: $(var rate)}]}
)yaml");
  const std::string top = write("top.launch.yaml", R"yaml(launch:
- include: {file: side.launch.yaml, arg: [{name: who, value: speaker}]}
)yaml");
  // rate from the command line reaches the included file; who, passed by the include, wins.
  const LaunchDescription launch = load_launch_file(top, {{"rate", "0.25"}, {"who", "ignored"}});
  ASSERT_EQ(launch.processes.size(), 1u);
  EXPECT_EQ(joined(launch.processes[0].arguments), "--ros-args -r __node:=speaker -p period_s:=0.25");
  try {
    load_launch_file(top, {{"rat", "0.25"}});
    FAIL() << "an argument no file declares was accepted";
  } catch (const LaunchFileError& e) {
    EXPECT_NE(std::string(e.what()).find("launch argument 'rat' is declared by no arg of this file or its includes (rate, who)"),
              std::string::npos) << e.what();
  }
}

TEST_F(LaunchFileTest, ErrorsNameTheFileLineAndWhatIsWrong) {
  struct Case {
    std::string text, error;
  };
  const std::vector<Case> cases = {
      {"launch:\n- node: {pkg: rtgnav_core, exec: talker}\n- timer: {period: 1}\n", "bad.launch.yaml:3: unknown tag 'timer'"},
      {"launch:\n- arg: {name: scenario}\n", "bad.launch.yaml:2: argument 'scenario' is required (it has no default): give it as scenario:=VALUE"},
      {"launch:\n- node_container:\n    pkg: rtgnav_core\n    exec: component_container\n    name: c\n    composable_node:\n"
       "    - {pkg: rtgnav_core, plugin: rtgnav_demo::Talkr}\n",
       "bad.launch.yaml:7: unknown plugin 'rtgnav_demo::Talkr': not in the component index (known: "},
      {"launch:\n- node: {pkg: rtgnav_core, exec: talker, colour: red}\n", "bad.launch.yaml:2: unknown attribute 'colour' of 'node'"},
      {"launch:\n- node: {pkg: no_such_package, exec: talker}\n", "bad.launch.yaml:2: package 'no_such_package' is not installed"},
      {"launch:\n- node: {pkg: rtgnav_core, exec: no_such_exec}\n", "bad.launch.yaml:2: package 'rtgnav_core' has no executable 'no_such_exec'"},
      {"launch:\n- node: {pkg: rtgnav_core, exec: $(var nothing)}\n", "bad.launch.yaml:2: $(var nothing): no arg or let named 'nothing'"},
      {"launch:\n- node: {pkg: rtgnav_core, exec: $(eval 1+1)}\n", "bad.launch.yaml:2: unknown substitution '$(eval ...)'"},
      {"launch:\n- node: {pkg: rtgnav_core, exec: talker, respawn: sometimes}\n", "bad.launch.yaml:2: 'sometimes' is not true or false"},
      {"launch:\n- node: {pkg: rtgnav_core, exec: talker, respawn_delay: soon}\n",
       "bad.launch.yaml:2: respawn_delay: must be seconds >= 0, not 'soon'"},
      {"launch:\n- node: {pkg: rtgnav_core, exec: talker, respawn_delay: -1}\n",
       "bad.launch.yaml:2: respawn_delay: must be seconds >= 0, not '-1'"},
      {"launch:\n- node: {exec: talker}\n", "bad.launch.yaml:2: 'node' needs 'pkg'"},
      {"launch:\n- include: {file: missing.launch.yaml}\n", "missing.launch.yaml: no such launch file"},
      {"nodes: []\n", "bad.launch.yaml:1: a launch file is one key, 'launch:'"},
      {"launch:\n- include: {file: bad.launch.yaml}\n", "includes nested 20 deep: a file that includes itself?"},
      {"launch:\n- node: {pkg: rtgnav_core, exec: talker\n", "bad.launch.yaml:3: not YAML"},
  };
  for (const Case& c : cases) {
    const std::string error = error_of(c.text);
    EXPECT_NE(error.find(c.error), std::string::npos) << "wanted '" << c.error << "', got '" << error << "'";
  }
}

TEST_F(LaunchFileTest, EnvironmentAndLaunchPrefixWrapTheProcess) {
  const std::string path = write("prefix.launch.yaml", R"yaml(launch:
- node:
    pkg: rtgnav_core
    exec: talker
    env: [{name: OMP_WAIT_POLICY, value: passive}]
    launch-prefix: nice -n 10
)yaml");
  const LaunchDescription launch = load_launch_file(path, {});
  ASSERT_EQ(launch.processes.size(), 1u);
  const ProcessDescription& talker = launch.processes[0];
  EXPECT_EQ(fs::path(talker.executable).filename(), "nice");
  ASSERT_GE(talker.arguments.size(), 3u);
  EXPECT_EQ(talker.arguments[0], "-n");
  EXPECT_EQ(talker.arguments[1], "10");
  EXPECT_EQ(fs::path(talker.arguments[2]).filename(), "talker");
  EXPECT_EQ(talker.environment, (std::vector<std::pair<std::string, std::string>>{{"OMP_WAIT_POLICY", "passive"}}));
  EXPECT_NE(error_of("launch:\n- node: {pkg: rtgnav_core, exec: talker, launch-prefix: no_such_wrapper}\n")
                .find("launch-prefix 'no_such_wrapper' is not on PATH"),
            std::string::npos);
}
