// rtgnav launch FILE.launch.yaml [name:=value ...] [--print]: reads the launch file (every
// error found before anything starts) and runs its processes (process_supervisor.hpp);
// --print shows each process's command line instead.
#pragma once

#include <string>
#include <vector>

namespace rtgnav_tools {

struct LaunchCommandOptions {
  std::string file;
  std::vector<std::string> arguments;  // name:=value
  bool print = false;
};

// The launch's exit code; 2 for a launch file or argument error (nothing started).
int launch_command(const LaunchCommandOptions& options);

}  // namespace rtgnav_tools
