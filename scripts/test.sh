#!/usr/bin/env bash
# Installs, builds and runs the whole test suite with ctest (the README's test command).
#   --quick  only the core library's tests (ctest label core: its modules, common to io, and the
#            reliability tests), building only their programs (target tests_core); no tools,
#            sim, evaluation, ROS, Python, install or examples tests
# Further arguments go to ctest, e.g. `bash scripts/test.sh --quick -L '^filters$'`.
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ ${1:-} == --quick ]]; then
  shift
  bash scripts/build.sh --target tests_core
  ctest --test-dir build --output-on-failure -j"$(nproc)" -L '^core$' "$@"
else
  bash scripts/build.sh
  ctest --test-dir build --output-on-failure -j"$(nproc)" "$@"
fi
