#!/usr/bin/env bash
# Configures and builds pcl_frontier in ./build (Release), through ccache when it is installed.
# Idempotent. Arguments go to cmake --build: `bash scripts/build.sh --target pcl_frontier_demo`
# builds one program and what it needs; without them everything is built.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
source scripts/compiler_cache.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "${cache_flags[@]}"
cmake --build build -j"$(nproc)" "$@"
