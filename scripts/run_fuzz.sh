#!/usr/bin/env bash
# Builds the libFuzzer target fuzz_load_detect with clang (address, undefined) in build-fuzz and
# runs it for FUZZ_SECONDS (default 60) from the seed corpus test/fuzz_corpus/. Bytes go through
# pcl_frontier_detect's loadCloud and FrontierDetection (test/fuzz/load_detect_input.h). A crash,
# a sanitizer report, a hang (> 10 s per input) or a broken invariant fails the script and
# leaves the input in build-fuzz/artifacts/: copy it to test/fuzz_regressions/ (the regression
# test test_fuzz_regressions replays that folder in every build), then fix the bug.
# Without clang++ it says so and exits 0.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${FUZZ_SECONDS:-60}
if ! command -v clang++ >/dev/null 2>&1; then
  echo "run_fuzz.sh: clang++ not found; the libFuzzer run is skipped."
  exit 0
fi
# The target needs the core library and the CLI's loading code only.
source scripts/compiler_cache.sh
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo "${cache_flags[@]}" \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
  -DPCL_FRONTIER_SANITIZE=address,undefined,fuzzer-no-link -DPCL_FRONTIER_BUILD_FUZZERS=ON \
  -DPCL_FRONTIER_BUILD_BENCHMARKS=OFF -DPCL_FRONTIER_BUILD_SIM=OFF \
  -DCMAKE_DISABLE_FIND_PACKAGE_octomap=ON -DPCL_FRONTIER_BUILD_ROS=OFF \
  -DPCL_FRONTIER_BUILD_PYTHON=OFF
cmake --build build-fuzz -j"$(nproc)" --target fuzz_load_detect
rm -rf build-fuzz/corpus build-fuzz/artifacts
mkdir -p build-fuzz/corpus build-fuzz/artifacts
cp test/fuzz_corpus/*.pcd build-fuzz/corpus/
# alloc_dealloc_mismatch=0: PCL (C++14) and our C++17 code allocate PointCloud differently;
# scripts/test_sanitizers.sh says why this is harmless.
export ASAN_OPTIONS="halt_on_error=1:print_stacktrace=1:detect_leaks=1:alloc_dealloc_mismatch=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$PWD/test/sanitizer_suppressions/lsan.supp:print_suppressions=0"
export OMP_NUM_THREADS=2
# -close_fd_mask=2: loadCloud's one error line per rejected input would flood the log; the
# fuzzer's own reports still reach the terminal.
if ! build-fuzz/test/fuzz_load_detect -max_total_time="$seconds" -max_len=4096 -timeout=10 \
    -rss_limit_mb=2048 -close_fd_mask=2 -print_final_stats=1 \
    -artifact_prefix=build-fuzz/artifacts/ build-fuzz/corpus test/fuzz_regressions; then
  echo "run_fuzz.sh: the fuzzer found an input that fails; it is in build-fuzz/artifacts/:"
  ls -l build-fuzz/artifacts/
  exit 1
fi
echo "run_fuzz.sh: ${seconds} s of fuzzing found nothing."
