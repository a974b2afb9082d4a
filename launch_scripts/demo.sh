#!/usr/bin/env bash
# The demo (README quick start): on a fresh Debian 12 machine, as root, the same set-up as
# test.sh (Debian packages, build), then the paper's mission on lunar_paper.yaml once per
# planner — energy, baseline, speedcap — composed in one process on simulated time; prints
# the comparison table and where the plots are. Extra arguments go to `rtgnav mission`.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$here/env.sh"
cd "$rtgnav_root"

"$here/install_deps.sh"
"$here/build.sh"

set +u  # colcon's setup scripts read unset variables
source install/setup.bash
set -u
out=out/demo
set +e
rtgnav mission config/scenarios/lunar_paper.yaml --planner all --out "$out" "$@"
rc=$?
set -e
echo "demo: metrics in $out/metrics.json, time series in $out/<planner>.csv, plots in $out/*.png"
exit $rc
