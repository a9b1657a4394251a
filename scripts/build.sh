#!/usr/bin/env bash
# Configures and builds pcl_frontier in ./build (Release). Idempotent.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
