#!/usr/bin/env bash
# The test command (README quick start): on a fresh Debian 12 machine, as root, it
# installs the Debian packages rtgnav needs, builds the workspace, runs every test with
# colcon and prints the results, then fuzzes every target for 3 s (fuzz.sh) and runs the
# unit tests under AddressSanitizer and UBSan (test_sanitized.sh --quick). Exits
# non-zero when a test fails, no test ran, a fuzz target finds something or a sanitizer
# reports.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$here/env.sh"
cd "$rtgnav_root"

"$here/install_deps.sh"
"$here/build.sh"

rm -rf build/*/Testing build/*/test_results
set +e
"${RTGNAV_COLCON[@]}" test --metas colcon.meta --parallel-workers 1 \
  --event-handlers console_cohesion+ \
  --ctest-args --output-on-failure
test_rc=$?
set -e
set +e
"${RTGNAV_COLCON[@]}" test-result --verbose | tee log/test-result.txt
result_rc=${PIPESTATUS[0]}  # non-zero when any test failed, whatever the summary's wording
set -e

# Issue 12: a short fuzz run of every target (fuzz.sh), and the unit tests built with
# AddressSanitizer and UBSan (test_sanitized.sh --quick: the library packages).
set +e
"$here/fuzz.sh" --seconds 3
fuzz_rc=$?
"$here/test_sanitized.sh" --quick > log/test-sanitized.txt 2>&1
sanitized_rc=$?
set -e
if [ "$sanitized_rc" -eq 0 ]; then
  echo "sanitized: $(grep -E '^Summary: .* tests' log/test-sanitized.txt | tail -1)"
else
  grep -E 'ERROR: (Address|Leak)Sanitizer|runtime error|\[  FAILED  \]|Summary:' log/test-sanitized.txt | head -40
  echo "test.sh: the sanitized unit tests failed (log/test-sanitized.txt)" >&2
fi

summary=$(grep -E '^Summary: ' log/test-result.txt | tail -1)
total=$(sed -nE 's/^Summary: ([0-9]+) tests.*/\1/p' <<<"$summary")
# "1 failure" but "2 failures": the plural is optional.
errors=$(sed -nE 's/.* ([0-9]+) errors?,.*/\1/p' <<<"$summary")
failures=$(sed -nE 's/.* ([0-9]+) failures?,.*/\1/p' <<<"$summary")
skipped=$(sed -nE 's/.* ([0-9]+) skipped.*/\1/p' <<<"$summary")
total=${total:-0}; errors=${errors:-0}; failures=${failures:-0}; skipped=${skipped:-0}
failed=$(( errors + failures ))
echo "tests: $(( total - failed - skipped )) passed, $failed failed, $skipped skipped"

if [ "$total" -eq 0 ]; then
  echo "test.sh: no test ran" >&2
  exit 1
fi
if [ "$failed" -ne 0 ] || [ "$test_rc" -ne 0 ] || [ "$result_rc" -ne 0 ]; then
  echo "test.sh: tests failed (colcon test exit code $test_rc, test-result $result_rc)" >&2
  exit 1
fi
if [ "$fuzz_rc" -ne 0 ] || [ "$sanitized_rc" -ne 0 ]; then
  echo "test.sh: fuzz.sh exit code $fuzz_rc, test_sanitized.sh exit code $sanitized_rc" >&2
  exit 1
fi
