#pragma once

#include <string>

namespace rtgnav_tools {
// `rtgnav bench planner`: returns the process exit code.
int bench_planner(bool json, int trials, const std::string& solver = "lbfgs");  // solver: lbfgs | ipopt
}  // namespace rtgnav_tools
