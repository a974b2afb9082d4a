#pragma once

#include <string>
#include <vector>

namespace rtgnav_tools {
struct PlanOptions {
  std::string scenario;
  std::string planner = "energy";  // energy | baseline | speedcap | all
  std::string solver = "lbfgs";    // lbfgs | ipopt
  bool json = false;
  std::string export_csv;
};
// `rtgnav plan`: returns the process exit code.
int plan_command(const PlanOptions& options);
}  // namespace rtgnav_tools
