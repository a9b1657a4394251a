#!/usr/bin/env bash
# ThreadSanitizer run of the OpenMP paths: builds with clang and LLVM's libomp (Debian's
# clang-14, libomp-14-dev, libclang-rt-14-dev) in build-tsan, PCL_FRONTIER_SANITIZE=thread, and
# runs the tests that drive every parallel loop of the library (MeanVectorEstimation,
# FrontierFilter / FrontierDetection on both search paths, CellHash's block path, the
# false-positive filters, IncrementalFrontiers, the out-of-memory path) with 1, 2 and 8 threads.
# libomp's Archer tool (libarcher.so, loaded through OMP_TOOL_LIBRARIES) tells TSan about the
# OpenMP barriers and task edges, so only real races are reported; any report is fatal.
# GCC's libgomp is not instrumented for TSan, hence clang. Without clang++ it says so and exits 0.
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v clang++ >/dev/null 2>&1; then
  echo "test_tsan.sh: clang++ not found; the ThreadSanitizer run is skipped."
  exit 0
fi
tests=(test_mean_vector_estimation test_frontier_detection test_false_positive_filters
       test_cell_hash test_incremental_frontiers test_out_of_memory)
# The parallel loops are all in the core library: the sim library is not built (the tests take
# their maps from ShapeGenerator's source alone, as in scripts/test_core_only.sh).
source scripts/compiler_cache.sh
cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo "${cache_flags[@]}" \
  -DPCL_FRONTIER_BUILD_SIM=OFF -DCMAKE_DISABLE_FIND_PACKAGE_octomap=ON \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
  -DPCL_FRONTIER_SANITIZE=thread -DPCL_FRONTIER_BUILD_BENCHMARKS=OFF -DPCL_FRONTIER_BUILD_ROS=OFF \
  -DPCL_FRONTIER_BUILD_PYTHON=OFF
# Before the build: gtest_discover_tests runs each test program once at build time.
archer=$(clang++ -print-file-name=libarcher.so)
if [[ ! -f $archer ]]; then archer=/usr/lib/llvm-14/lib/libarcher.so; fi
export OMP_TOOL_LIBRARIES=$archer
export ARCHER_OPTIONS="verbose=1"
# ignore_noninstrumented_modules: libomp itself is not instrumented (Archer asks for it).
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:history_size=4:ignore_noninstrumented_modules=1:suppressions=$PWD/test/sanitizer_suppressions/tsan.supp"
cmake --build build-tsan -j"$(nproc)" --target "${tests[@]}"
status=0
for t in "${tests[@]}"; do
  echo "== $t (ThreadSanitizer)"
  start=$SECONDS
  if ! build-tsan/test/"$t" --gtest_brief=1; then
    echo "test_tsan.sh: $t failed or ThreadSanitizer reported a race (see above)."
    status=1
  fi
  echo "== $t: $((SECONDS - start)) s"
done
exit $status
