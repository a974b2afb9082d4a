#pragma once

namespace rtgnav_tools {
// `rtgnav bench nmpc`: returns the process exit code.
int bench_nmpc(bool json);
}  // namespace rtgnav_tools
