// component_container: loads components by class name into one process and spins them.
//
//   component_container [--executor single|multi|discrete-event] [--threads N]
//                       [--sim-duration SECONDS] [--components FILE] CLASS[:NODE_NAME]...
//                       [--ros-args ...]
//   component_container --list
//
// --ros-args apply to every CLASS component (prefix rules with a node name to aim them:
// -r talker:chatter:=/other, or use a --params-file with node keys). A --components file
// (what `rtgnav launch` writes for a node_container) gives each component its own name,
// namespace, remaps, parameters and intra-process setting, as ROS 2's LoadNode request:
//   components:
//   - {plugin: rtgnav_demo::Talker, name: talker, namespace: /demo, remap: ["chatter:=/news"],
//      param: ["period_s:=0.5"], params_file: [], use_intra_process_comms: true}
// Such components do not take the container's own --ros-args rules, as in rclcpp_components.
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "rtgnav_core/component.hpp"
#include "rtgnav_core/executor.hpp"
#include "rtgnav_core/heap_policy.hpp"
#include "rtgnav_core/yaml_text.hpp"

namespace {

struct ContainerOptions {
  std::string executor = "single";
  size_t threads = 0;
  double sim_duration_s = -1.0;  // discrete-event: <0 runs until no timer is left
  std::vector<std::string> components;
  std::string components_file;
  bool list = false;
};

[[noreturn]] void usage_error(const std::string& message) {
  std::fprintf(stderr,
               "component_container: %s\n"
               "usage: component_container [--executor single|multi|discrete-event] [--threads N]\n"
               "                           [--sim-duration SECONDS] CLASS[:NODE_NAME]... [--ros-args ...]\n"
               "       component_container --list\n",
               message.c_str());
  std::exit(2);
}

ContainerOptions parse(const std::vector<std::string>& args) {
  ContainerOptions options;
  for (size_t i = 1; i < args.size(); ++i) {
    const std::string& arg = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) usage_error(arg + " needs a value");
      return args[++i];
    };
    if (arg == "--executor") {
      options.executor = value();
      if (options.executor != "single" && options.executor != "multi" &&
          options.executor != "discrete-event") {
        usage_error("unknown executor '" + options.executor + "'");
      }
    } else if (arg == "--threads") {
      options.threads = std::stoul(value());
    } else if (arg == "--sim-duration") {
      options.sim_duration_s = std::stod(value());
    } else if (arg == "--components") {
      options.components_file = value();
    } else if (arg == "--list") {
      options.list = true;
    } else if (arg.rfind("--", 0) == 0) {
      usage_error("unknown option '" + arg + "'");
    } else {
      options.components.push_back(arg);
    }
  }
  if (options.components.empty() && options.components_file.empty() && !options.list) {
    usage_error("no component class given");
  }
  return options;
}

// The --components file: one NodeOptions per component, with its class name.
std::vector<std::pair<std::string, rtgnav::NodeOptions>> read_components_file(const std::string& path) {
  YAML::Node root;
  try {
    root = rtgnav::load_yaml_file(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  if (!root["components"] || !root["components"].IsSequence()) throw std::runtime_error(path + ": needs a 'components' list");
  std::vector<std::pair<std::string, rtgnav::NodeOptions>> components;
  for (const YAML::Node& entry : root["components"]) {
    const std::string where = path + ":" + std::to_string(entry.Mark().line + 1);
    if (!entry["plugin"]) throw std::runtime_error(where + ": a component needs 'plugin'");
    rtgnav::NodeOptions options;
    options.use_global_arguments = false;
    if (entry["name"]) options.arguments.insert(options.arguments.end(), {"-r", "__node:=" + entry["name"].as<std::string>()});
    if (entry["namespace"]) options.arguments.insert(options.arguments.end(), {"-r", "__ns:=" + entry["namespace"].as<std::string>()});
    for (const auto& file : entry["params_file"]) options.arguments.insert(options.arguments.end(), {"--params-file", file.as<std::string>()});
    for (const auto& param : entry["param"]) options.arguments.insert(options.arguments.end(), {"-p", param.as<std::string>()});
    for (const auto& remap : entry["remap"]) options.arguments.insert(options.arguments.end(), {"-r", remap.as<std::string>()});
    if (entry["use_intra_process_comms"]) options.use_intra_process_comms = entry["use_intra_process_comms"].as<bool>();
    components.emplace_back(entry["plugin"].as<std::string>(), std::move(options));
  }
  return components;
}

}  // namespace

int main(int argc, char** argv) {
  rtgnav::keep_freed_heap_memory();
  try {
    rtgnav::ContextOptions context_options;
    context_options.arguments.assign(argv + 1, argv + argc);
    context_options.install_signal_handlers = true;
    const auto options = parse(rtgnav::parse_ros_args(argc, argv).program_args);
    if (options.list) {
      for (const auto& entry : rtgnav::find_component_index_entries()) {
        std::printf("%s  %s  (%s)\n", entry.package.c_str(), entry.class_name.c_str(),
                    entry.library_path.c_str());
      }
      return 0;
    }
    auto context = rtgnav::Context::make(context_options);
    const bool discrete = options.executor == "discrete-event";
    std::vector<std::shared_ptr<rtgnav::Node>> nodes;
    auto loaded = [&](const std::string& class_name) {
      std::fprintf(stderr, "[INFO] [component_container]: loaded %s as %s\n", class_name.c_str(),
                   nodes.back()->get_fully_qualified_name().c_str());
    };
    if (!options.components_file.empty()) {
      for (auto& [class_name, node_options] : read_components_file(options.components_file)) {
        node_options.with_context(context);
        if (discrete) node_options.append_parameter_override("use_sim_time", true);
        nodes.push_back(rtgnav::load_component(class_name, node_options));
        loaded(class_name);
      }
    }
    for (const auto& spec : options.components) {
      const size_t colon = spec.rfind(':');
      const bool renamed = colon != std::string::npos && colon > 0 && spec[colon - 1] != ':';
      const std::string class_name = renamed ? spec.substr(0, colon) : spec;
      rtgnav::NodeOptions node_options;
      node_options.with_context(context);
      if (renamed) node_options.arguments = {"-r", "__node:=" + spec.substr(colon + 1)};
      if (discrete) node_options.append_parameter_override("use_sim_time", true);
      nodes.push_back(rtgnav::load_component(class_name, node_options));
      loaded(class_name);
    }
    if (discrete) {
      rtgnav::DiscreteEventExecutor executor(context);
      for (const auto& node : nodes) executor.add_node(node);
      if (options.sim_duration_s >= 0) {
        executor.spin_for(rtgnav::Duration::from_seconds(options.sim_duration_s));
      } else {
        executor.spin();
      }
    } else if (options.executor == "multi") {
      rtgnav::MultiThreadedExecutor executor(options.threads);
      for (const auto& node : nodes) executor.add_node(node);
      executor.spin();
    } else {
      rtgnav::SingleThreadedExecutor executor;
      for (const auto& node : nodes) executor.add_node(node);
      executor.spin();
    }
    return 0;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "[FATAL] [component_container]: %s\n", error.what());
    return 1;
  }
}
