#pragma once

#include <string>
#include <vector>

namespace rtgnav_tools {
// `rtgnav bench perception`: returns the process exit code.
int bench_perception(const std::vector<std::string>& args);
}  // namespace rtgnav_tools
