#!/usr/bin/env bash
# The main job on its built-in default: installs, builds the demo program (and the libraries it
# needs, nothing else), then finds the frontiers of a simulated tunnel section open at both ends
# and writes them to demo_output/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh --target pcl_frontier_demo
mkdir -p demo_output
./build/examples/pcl_frontier_demo demo_output
