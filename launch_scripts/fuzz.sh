#!/usr/bin/env bash
# Fuzzes rtgnav's readers of outside bytes with libFuzzer (issue 12): the CDR decoding of
# every interface package's types, and the parameter, launch, scenario and power-books YAML readers.
#
#   launch_scripts/fuzz.sh [--seconds S] [TARGET ...]
#
# Builds tests/fuzz with clang++ into build_fuzz/ against the normal build (install/, which
# must exist: launch_scripts/build.sh), then runs each target (default: all) for S seconds
# (default 10) on its corpus in build_fuzz/corpus/<target>/: seeded with each type's default
# message, or with the shipped config/, launch and scenario files; what a run finds new is
# kept there for the next. An input that crashes, leaks, reads out of bounds, lets an
# exception out, or gets an error that does not name its file is saved as
# build_fuzz/findings/<target>/crash-* and the script exits non-zero. Reproduce one with
# `build_fuzz/<target> FILE`.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$here/env.sh"
cd "$rtgnav_root"

seconds=10
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds="$2"; shift 2 ;;
    -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
    -*) echo "fuzz.sh: unknown option '$1'" >&2; exit 2 ;;
    *) targets+=("$1"); shift ;;
  esac
done
if [ ! -f install/setup.bash ]; then
  echo "fuzz.sh: install/setup.bash is missing: run launch_scripts/build.sh first" >&2
  exit 2
fi
set +u; source install/setup.bash; set -u

launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# Not a colcon package tree: a colcon run while CMake configures would take its try_compile
# projects for packages ("CMAKE_TRY_COMPILE: Has this package been built before?", seen).
mkdir -p build_fuzz && touch build_fuzz/COLCON_IGNORE
cmake -S tests/fuzz -B build_fuzz -DCMAKE_CXX_COMPILER=clang++-14 "${launcher[@]}" >/dev/null
start_s=$(date +%s)
cmake --build build_fuzz -j2 >build_fuzz/build.log 2>&1 || { tail -40 build_fuzz/build.log >&2; echo "fuzz.sh: the build failed (build_fuzz/build.log)" >&2; exit 1; }
echo "fuzz.sh: built in $(( $(date +%s) - start_s )) s"

if [ ${#targets[@]} -eq 0 ]; then  # every target tests/fuzz/CMakeLists.txt built
  for exe in build_fuzz/fuzz_*; do [ -x "$exe" ] && [ -f "$exe" ] && targets+=("$(basename "$exe")"); done
fi

seed() {  # seed TARGET CORPUS_DIR
  case "$1" in
    fuzz_*_cdr) local pkg=${1#fuzz_}; "build_fuzz/seed_${pkg%_cdr}_cdr" "$2" ;;
    fuzz_parameter_file) cp config/*.yaml "$2" ;;
    fuzz_launch_file) cp launch_scripts/*.launch.yaml "$2" ;;
    fuzz_scenario) cp config/scenarios/*.yaml "$2" ;;
    fuzz_power_books) cp tests/fuzz/power_books_seed.yaml "$2" ;;
    *) echo "fuzz.sh: unknown target '$1'" >&2; return 2 ;;
  esac
}

failed=()
for target in "${targets[@]}"; do
  corpus="build_fuzz/corpus/$target" findings="build_fuzz/findings/$target"
  mkdir -p "$corpus" "$findings"
  seed "$target" "$corpus"
  log="build_fuzz/$target.log"
  # Allocations over 1 GiB are findings too: bytes of a message must not claim more.
  if "build_fuzz/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 \
       -print_final_stats=1 -artifact_prefix="$findings/" "$corpus" >"$log" 2>&1; then
    echo "fuzz.sh: $target: $(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -oE '[0-9]+$') inputs" \
         "in ${seconds} s, corpus $(ls "$corpus" | wc -l), no finding"
  else
    echo "fuzz.sh: $target: FINDING (log $log, inputs in $findings/):" >&2
    grep -E '^==[0-9]+==ERROR|SUMMARY|^[^ ]*: |deadly signal|uncaught' "$log" | head -5 >&2
    failed+=("$target")
  fi
done
if [ ${#failed[@]} -ne 0 ]; then
  echo "fuzz.sh: findings in ${failed[*]}" >&2
  exit 1
fi
