#pragma once

#include <string>

#include "mission_runner.hpp"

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

// `rtgnav evaluate`: the same metrics and files for a graph running elsewhere (launched,
// split over processes), watched over DDS; options.planner only labels the run.
int evaluate_command(const MissionCommandOptions& options, const WatchOptions& watch);

}  // namespace rtgnav_tools
