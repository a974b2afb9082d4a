#include "launch_command.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "launch_file.hpp"
#include "process_supervisor.hpp"

namespace rtgnav_tools {

int launch_command(const LaunchCommandOptions& options) {
  LaunchDescription launch;
  try {
    std::map<std::string, std::string> arguments;
    for (const auto& argument : options.arguments) {
      const size_t separator = argument.find(":=");
      if (separator == std::string::npos || separator == 0) {
        throw LaunchFileError("launch argument '" + argument + "' is not name:=value");
      }
      arguments[argument.substr(0, separator)] = argument.substr(separator + 2);
    }
    launch = load_launch_file(options.file, arguments);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rtgnav launch: %s\n", e.what());
    return 2;
  }
  if (options.print) {
    for (const auto& process : launch.processes) {
      std::printf("%s (%s):", process.label.c_str(), process.source.c_str());
      for (const auto& [name, value] : process.environment) std::printf(" %s=%s", name.c_str(), value.c_str());
      std::printf(" %s", process.executable.c_str());
      for (const auto& argument : process.arguments) std::printf(" %s", argument.c_str());
      std::printf("%s%s\n", process.respawn ? "  [respawn]" : "", process.required ? "  [on_exit: shutdown]" : "");
      if (!process.components.empty()) std::printf("%s", components_manifest(process.components).c_str());
    }
    return 0;
  }
  char run_dir[] = "/tmp/rtgnav_launch_XXXXXX";
  if (mkdtemp(run_dir) == nullptr) {
    std::perror("rtgnav launch: mkdtemp");
    return 1;
  }
  SupervisorOptions supervisor;
  supervisor.run_dir = run_dir;
  const int code = run_processes(launch, supervisor);
  std::filesystem::remove_all(run_dir);
  return code;
}

}  // namespace rtgnav_tools
