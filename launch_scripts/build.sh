#!/usr/bin/env bash
# Builds the workspace with colcon (Release, ccache where present) into build/ and install/.
# Extra arguments go to `colcon build`, e.g. --packages-up-to rtgnav_msgs.
#
# RTGNAV_SANITIZE=address,undefined (or thread) builds instrumented instead, with debug
# information at -O1, into build_sanitize_<name>/ and install_sanitize_<name>/ (next to the
# normal build, which stays as it is): launch_scripts/test_sanitized.sh runs tests there.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
cd "$rtgnav_root"

cmake_args=(--no-warn-unused-cli)
colcon_dirs=()
if [ -n "${RTGNAV_SANITIZE:-}" ]; then
  case "$RTGNAV_SANITIZE" in
    address|undefined|address,undefined|undefined,address|thread) ;;
    *) echo "build.sh: RTGNAV_SANITIZE='$RTGNAV_SANITIZE' is not address, undefined, address,undefined or thread" >&2
       exit 2 ;;
  esac
  flags="-fsanitize=$RTGNAV_SANITIZE -fno-omit-frame-pointer -fno-sanitize-recover=all"
  # Under AddressSanitizer Eigen switches to its own aligned malloc (Memory.h tests
  # __SANITIZE_ADDRESS__), while Debian's PCL frees with plain free: the point clouds PCL
  # allocates would be freed wrongly (ASan: heap-buffer-overflow in handmade_aligned_free).
  # glibc's malloc is 16-byte aligned, all Eigen needs without AVX: keep plain malloc.
  flags+=" -DEIGEN_MALLOC_ALREADY_ALIGNED=1"
  # -g1: line tables, all a sanitizer's report needs (the 9 packages: 378 s to build with
  # ccache off; 516 s with -g and ccache partly warm).
  cmake_args+=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1 $flags"
               "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 $flags"
               "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=$RTGNAV_SANITIZE"
               "-DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=$RTGNAV_SANITIZE"
               "-DRTGNAV_SANITIZE=$RTGNAV_SANITIZE")  # for test timeouts (rtgnav_tools)
  name=${RTGNAV_SANITIZE//,/_}
  colcon_dirs=(--build-base "build_sanitize_$name" --install-base "install_sanitize_$name")
else
  cmake_args+=(-DCMAKE_BUILD_TYPE=Release)
fi
if command -v ccache >/dev/null; then
  cmake_args+=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi

start_s=$(date +%s)
"${RTGNAV_COLCON[@]}" build --metas colcon.meta --parallel-workers 2 "${colcon_dirs[@]}" \
  "$@" --cmake-args "${cmake_args[@]}"
echo "build.sh: colcon build finished in $(( $(date +%s) - start_s )) s"
