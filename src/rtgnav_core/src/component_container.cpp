// component_container: loads components by class name into one process and spins them.
//
//   component_container [--executor single|multi|discrete-event] [--threads N]
//                       [--sim-duration SECONDS] CLASS[:NODE_NAME]... [--ros-args ...]
//   component_container --list
//
// --ros-args apply to every component (prefix rules with a node name to aim them:
// -r talker:chatter:=/other, or use a --params-file with node keys).
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "rtgnav_core/component.hpp"
#include "rtgnav_core/executor.hpp"

namespace {

struct ContainerOptions {
  std::string executor = "single";
  size_t threads = 0;
  double sim_duration_s = -1.0;  // discrete-event: <0 runs until no timer is left
  std::vector<std::string> components;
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
    } else if (arg == "--list") {
      options.list = true;
    } else if (arg.rfind("--", 0) == 0) {
      usage_error("unknown option '" + arg + "'");
    } else {
      options.components.push_back(arg);
    }
  }
  if (options.components.empty() && !options.list) usage_error("no component class given");
  return options;
}

}  // namespace

int main(int argc, char** argv) {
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
    for (const auto& spec : options.components) {
      const size_t colon = spec.rfind(':');
      const bool renamed = colon != std::string::npos && colon > 0 && spec[colon - 1] != ':';
      const std::string class_name = renamed ? spec.substr(0, colon) : spec;
      rtgnav::NodeOptions node_options;
      node_options.with_context(context);
      if (renamed) node_options.arguments = {"-r", "__node:=" + spec.substr(colon + 1)};
      if (discrete) node_options.append_parameter_override("use_sim_time", true);
      nodes.push_back(rtgnav::load_component(class_name, node_options));
      std::fprintf(stderr, "[INFO] [component_container]: loaded %s as %s\n", class_name.c_str(),
                   nodes.back()->get_fully_qualified_name().c_str());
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
