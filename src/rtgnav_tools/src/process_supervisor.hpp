// Runs a launch's processes as ros2 launch does: each started in order, every line of its
// output (stdout and stderr) printed with its label ("[planner-3] ..."), respawned when
// asked, and on Ctrl-C (SIGINT or SIGTERM to the launcher) shut down in reverse order —
// SIGINT, then SIGTERM, then SIGKILL if it does not exit in time. Each child runs in a
// process group of its own, so a terminal's Ctrl-C reaches it only through the launcher,
// and gets SIGTERM should the launcher itself die.
#pragma once

#include <string>

#include "launch_file.hpp"

namespace rtgnav_tools {

struct SupervisorOptions {
  double sigterm_after_s = 5.0;  // after SIGINT, before SIGTERM
  double sigkill_after_s = 5.0;  // after SIGTERM, before SIGKILL
  std::string run_dir;           // where node_containers' --components files go
};

// Returns when every process has ended: 0 when all ended cleanly or after Ctrl-C; 1 when a
// required (on_exit: shutdown) process ended with an error — the others are then shut
// down — or when a process that is not respawned failed.
int run_processes(const LaunchDescription& launch, const SupervisorOptions& options);

}  // namespace rtgnav_tools
