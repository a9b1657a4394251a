#!/usr/bin/env bash
# Installs what pcl_frontier needs from Debian 12's archive, skipping what is already there.
# Idempotent; no prompts. Run as root (or with sudo available).
set -euo pipefail

packages=(
  build-essential cmake pkg-config ccache
  libpcl-dev libeigen3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  liboctomap-dev
  gnuplot-nox python3-matplotlib
  # Sanitizer runs: clang with LLVM's libomp (TSan-aware, Archer) and libFuzzer.
  clang libomp-14-dev libclang-rt-14-dev
  # The ROS 1 node, nodelet and --bag (ros/, doc/ros.md) and their tests against a roscore.
  libroscpp-dev libtf2-ros-dev librosbag-dev libnodeletlib-dev libnodeletlib-tools
  libpcl-conversions-dev libsensor-msgs-dev libgeometry-msgs-dev libvisualization-msgs-dev
  libstd-msgs-dev libstd-srvs-dev libtf2-msgs-dev
  python3-roslaunch python3-rospy python3-rosbag python3-numpy python3-sensor-msgs
  python3-geometry-msgs python3-visualization-msgs python3-std-srvs python3-tf2-msgs
  # The move_base action and its make_plan service: pcl_frontier_explore (the client),
  # pcl_frontier_sim_robot (the server), and their tests.
  libactionlib-dev libmove-base-msgs-dev libnav-msgs-dev python3-actionlib
  python3-move-base-msgs python3-nav-msgs
  # The style check (scripts/check_style.sh).
  clang-format-14 git
  # The API reference (scripts/build_docs.sh).
  doxygen
  # The Python module (python/) and its tests; Open3D for examples/python (about 140 MB).
  pybind11-dev python3-dev python3-numpy python3-pytest python3-open3d
  # The Debian packages (scripts/package.sh, scripts/test_packages.sh): cpack's DEB generator
  # runs file and dpkg-shlibdeps; lintian checks the packages.
  dpkg-dev file lintian
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  exit 0
fi
echo "Installing: ${missing[*]}"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
