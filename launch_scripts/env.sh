# Sourced by every script in launch_scripts/: the environment rtgnav's builds, tests,
# demos and benchmarks run in. DDS traffic stays on this machine (loopback UDP and
# shared memory), what ROS 2 means by localhost-only.
rtgnav_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export ROS_LOCALHOST_ONLY=1
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
# colcon and the interface generator run on Debian's python3, whatever comes first on PATH.
export RTGNAV_PYTHON=/usr/bin/python3
RTGNAV_COLCON=(/usr/bin/python3 /usr/bin/colcon)
# Two cores: at most two compile jobs at a time, across all packages colcon builds at once.
export MAKEFLAGS="-j2 -l2"
export CCACHE_DIR="${CCACHE_DIR:-$HOME/.cache/ccache}"
# Paths relative to the checkout: a fresh clone elsewhere reuses the same cache entries.
export CCACHE_BASEDIR="$rtgnav_root"
