#pragma once

#include <string>

namespace rtgnav_tools {

struct MissionCommandOptions {
  std::string scenario;
  std::string planner = "energy";  // energy | baseline | speedcap | all
  std::string out_dir;             // empty: no files
  bool json = false;
  double real_time_factor = 0.0;
  bool dds = false;
  std::string log_level = "warn";
};
// `rtgnav mission`: returns the process exit code.
int mission_command(const MissionCommandOptions& options);

}  // namespace rtgnav_tools
