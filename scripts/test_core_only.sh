#!/usr/bin/env bash
# The core alone, as on a machine without liboctomap-dev: PCL_FRONTIER_BUILD_SIM=OFF, with
# find_package(octomap) disabled so that any use of it fails, then the core's tests, the detect
# and goals tools' tests, the installed-package check and the Python module's tests (the module
# needs the core only; without the sim library it has no pcl_frontier.sim) (build-core).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
# The same compiler and flags as scripts/build.sh: through ccache, the objects that build/ already
# compiled (the core library, its tests and tools) are reused, not compiled again.
source scripts/compiler_cache.sh
cmake -S . -B build-core -DCMAKE_BUILD_TYPE=Release -DPCL_FRONTIER_BUILD_SIM=OFF \
  -DCMAKE_DISABLE_FIND_PACKAGE_octomap=ON -DPCL_FRONTIER_BUILD_BENCHMARKS=OFF \
  -DPCL_FRONTIER_BUILD_ROS=OFF "${cache_flags[@]}"
cmake --build build-core -j"$(nproc)"
ctest --test-dir build-core --output-on-failure -j"$(nproc)"
