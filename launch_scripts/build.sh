#!/usr/bin/env bash
# Builds the workspace with colcon (Release, ccache where present) into build/ and install/.
# Extra arguments go to `colcon build`, e.g. --packages-up-to rtgnav_msgs.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
cd "$rtgnav_root"

cmake_args=(-DCMAKE_BUILD_TYPE=Release --no-warn-unused-cli)
if command -v ccache >/dev/null; then
  cmake_args+=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi

start_s=$(date +%s)
"${RTGNAV_COLCON[@]}" build --metas colcon.meta --parallel-workers 2 \
  "$@" --cmake-args "${cmake_args[@]}"
echo "build.sh: colcon build finished in $(( $(date +%s) - start_s )) s"
