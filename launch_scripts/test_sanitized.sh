#!/usr/bin/env bash
# The unit tests (each package's own, under src/) built with sanitizers: by default
# RTGNAV_SANITIZE=address,undefined (AddressSanitizer with LeakSanitizer, and
# UndefinedBehaviorSanitizer, every report fatal); RTGNAV_SANITIZE=thread for
# ThreadSanitizer. Builds into build_sanitize_<name>/ first (launch_scripts/build.sh), then
# runs the tests there. Exits non-zero when a test fails or a sanitizer reports.
#
#   launch_scripts/test_sanitized.sh [--quick]
#
# --quick (what test.sh, and so CI, runs): the eight library packages without rtgnav_tools,
# whose tests are mostly composed missions (5 minutes instrumented) and whose readers of
# scenario and launch files fuzz.sh runs under AddressSanitizer anyway; and without the
# three NMPC closed loops (NmpcClosedLoop.*: over 3 of the 5.2 minutes under AddressSanitizer,
# hundreds of solves of the code the NMPC's other tests solve once each), to keep CI within
# its 30 minutes.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$here/env.sh"
cd "$rtgnav_root"

packages=(rtgnav_core rtgnav_testing rtgnav_power rtgnav_terrain rtgnav_sim rtgnav_perception
          rtgnav_planner rtgnav_nmpc rtgnav_tools)
ctest_exclude=()
case "${1:-}" in
  --quick) unset 'packages[-1]'; ctest_exclude=(-E '^NmpcClosedLoop\.') ;;  # rtgnav_tools, the last
  "") ;;
  *) echo "test_sanitized.sh: unknown option '$1' (--quick)" >&2; exit 2 ;;
esac
export RTGNAV_SANITIZE="${RTGNAV_SANITIZE:-address,undefined}"
name=${RTGNAV_SANITIZE//,/_}
# The interface packages (generated type support, no rtgnav logic) are taken from the normal
# build, uninstrumented like Debian's libraries: instrumenting them is most of the build time.
RTGNAV_SANITIZE= "$here/build.sh"
set +u; source install/setup.bash; set -u
"$here/build.sh" --packages-select "${packages[@]}"

suppressions="$rtgnav_root/config/sanitizers"
# new_delete_type_mismatch=0: Fast DDS 2.9 itself (not instrumented, Debian's build) deletes
# a writer's member through the wrong type in ~RTPSWriter (88 bytes allocated, 56 deleted),
# on every DataWriter deletion; ASan cannot suppress that check per library.
export ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1:new_delete_type_mismatch=0"
export LSAN_OPTIONS="suppressions=$suppressions/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export TSAN_OPTIONS="suppressions=$suppressions/tsan.supp:halt_on_error=1:second_deadlock_stack=1"
if [ "$RTGNAV_SANITIZE" = thread ]; then
  # Debian's libgomp is not instrumented: ThreadSanitizer does not see its barriers and
  # reports every OpenMP loop's results read after the loop as a race (the planner's
  # samples, the lidar's rays). One OpenMP thread: the loops run on the caller's thread.
  export OMP_NUM_THREADS=1
  # Fast DDS's timed mutexes, which the runtime does not see locked by itself: an
  # uninstrumented pthread_mutex_clocklock that tells it (tests/sanitizers/tsan_clocklock.c).
  gcc -shared -fPIC -O2 -o "build_sanitize_$name/tsan_clocklock.so" tests/sanitizers/tsan_clocklock.c -ldl
  export LD_PRELOAD="$rtgnav_root/build_sanitize_$name/tsan_clocklock.so${LD_PRELOAD:+:$LD_PRELOAD}"
fi
rm -rf "build_sanitize_$name"/*/Testing "build_sanitize_$name"/*/test_results
set +e
"${RTGNAV_COLCON[@]}" test --metas colcon.meta --parallel-workers 1 --build-base "build_sanitize_$name" \
  --install-base "install_sanitize_$name" --packages-select "${packages[@]}" \
  --event-handlers console_cohesion+ --ctest-args --output-on-failure "${ctest_exclude[@]}"
test_rc=$?
"${RTGNAV_COLCON[@]}" test-result --test-result-base "build_sanitize_$name" | tee "log/test-result-sanitize-$name.txt"
result_rc=${PIPESTATUS[0]}
set -e
echo "test_sanitized.sh ($RTGNAV_SANITIZE): colcon test exit code $test_rc, test-result $result_rc"
[ "$test_rc" -eq 0 ] && [ "$result_rc" -eq 0 ]
