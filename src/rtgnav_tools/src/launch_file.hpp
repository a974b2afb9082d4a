// ROS 2 YAML launch files (the subset rtgnav needs), read into the processes to start.
//
//   launch:
//   - arg: {name: scenario, default: "$(dirname)/../config/scenarios/mission_small.yaml"}
//   - let: {name: config, value: "$(dirname)/../config"}
//   - node: {pkg: rtgnav_power, exec: power_budget, name: power_budget, namespace: /,
//            param: [{name: rate_hz, value: 10.0}, {from: "$(var config)/power.yaml"}],
//            remap: [{from: /odom, to: /rover/odom}], args: "--extra", respawn: true,
//            respawn_delay: 1.0, on_exit: shutdown, env: [{name: OMP_WAIT_POLICY, value: passive}]}
//   - node_container: {pkg: rtgnav_core, exec: component_container, name: rover,
//            composable_node: [{pkg: rtgnav_sim, plugin: rtgnav_sim::TerrainSimComponent,
//            name: terrain_sim, param: [...], remap: [...],
//            extra_arg: [{name: use_intra_process_comms, value: "true"}]}]}
//            (nodes and containers also take ros_args: "--enclave /rtgnav/planner")
//   - set_env: {name: ROS_SECURITY_ENABLE, value: $(var secure)}   (for the processes after it, in its scope)
//   - include: {file: "$(dirname)/other.launch.yaml", arg: [{name: x, value: "1"}]}
//   - group: {scoped: true, children: [{push-ros-namespace: {namespace: rover}}, ...]}
//
// Substitutions: $(var NAME), $(env NAME [DEFAULT]), $(find-pkg-share PKG), $(dirname)
// (the launch file's directory). Anything else — a tag, an attribute, a substitution —
// is a LaunchFileError naming FILE:LINE, as is a required arg not given, a package or
// executable not installed, and a component class not in the component index: all found
// before any process starts.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace rtgnav_tools {

struct LaunchFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// One component of a container, as ROS 2's LoadNode request carries it.
struct ComposableNodeDescription {
  std::string plugin;                      // class name in the component index
  std::string name, node_namespace;        // "" : the component's own name; "/"
  std::vector<std::pair<std::string, std::string>> remaps;          // from, to
  std::vector<std::pair<std::string, std::string>> parameters;      // name, YAML value
  std::vector<std::string> parameter_files;
  bool use_intra_process_comms = true;
};

struct ProcessDescription {
  std::string label;        // output prefix "[label]", e.g. "planner-3"
  std::string executable;   // absolute path
  std::vector<std::string> arguments;
  std::vector<std::pair<std::string, std::string>> environment;  // env: set in the child only
  bool respawn = false;
  double respawn_delay_s = 0;
  bool required = false;    // on_exit: shutdown — its exit ends the launch, non-zero
  std::string source;       // FILE:LINE of its entry
  std::vector<ComposableNodeDescription> components;  // a node_container's nodes
};

struct LaunchDescription {
  std::vector<ProcessDescription> processes;  // in the order they start
};

// Reads `path` with the launch arguments given as name:=value on the command line. As in
// ROS 2 they hold for the whole launch: an included file's arg takes one too (unless the
// include passes that arg itself). One that no arg of the file or its includes declares is
// a LaunchFileError.
LaunchDescription load_launch_file(const std::string& path, const std::map<std::string, std::string>& arguments);

// The --components file a component_container reads for a node_container's nodes.
std::string components_manifest(const std::vector<ComposableNodeDescription>& components);

}  // namespace rtgnav_tools
