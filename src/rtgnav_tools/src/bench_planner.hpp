#pragma once

#include <string>

namespace rtgnav_tools {
// `rtgnav bench planner`: returns the process exit code.
int bench_planner(bool json, int trials);
}  // namespace rtgnav_tools
