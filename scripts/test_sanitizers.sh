#!/usr/bin/env bash
# Builds the libraries and their test programs with AddressSanitizer and UndefinedBehaviorSanitizer
# in build-asan (PCL_FRONTIER_SANITIZE=address,undefined) and runs there the tests of the core,
# sim and evaluation libraries and of the core's tools (ctest labels core, tools, sim,
# evaluation). Left out: the programs labelled long (whole simulated explorations through
# pcl_frontier_explore_sim, minutes under ASan, over library code that the other tests run), and
# the install, examples, ROS and Python tests, which check packaging and front ends rather than
# memory. Arguments go to ctest (e.g. -R test_simd).
# Any report (memory error, leak, undefined behaviour) is fatal: the test fails and so does this
# script. Leak reports that come from PCL's or VTK's own allocations are suppressed, each with
# its reason, in test/sanitizer_suppressions/lsan.supp.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
bash scripts/install_deps.sh
source scripts/compiler_cache.sh
# ROS off: Debian's ROS libraries are not instrumented.
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo "${cache_flags[@]}" \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DPCL_FRONTIER_SANITIZE=address,undefined -DPCL_FRONTIER_BUILD_BENCHMARKS=OFF \
  -DPCL_FRONTIER_BUILD_ROS=OFF -DPCL_FRONTIER_BUILD_PYTHON=OFF
# Before the build: gtest_discover_tests runs each test program once at build time.
# alloc_dealloc_mismatch=0: Debian's PCL is built as C++14, where PointCloud has Eigen's class
# operator new (malloc); in our C++17 code Eigen 3.4 leaves it to the global, over-aligned
# operator new/delete, so a cloud that PCL allocates and a shared_ptr instantiated on our side
# deletes is malloc vs operator delete. glibc's free and delete are the same there; ASan calls
# it a mismatch (seen in pcl::io::loadPolygonFile's vtk2mesh). Every other check stays on.
export ASAN_OPTIONS="halt_on_error=1:print_stacktrace=1:detect_leaks=1:strict_string_checks=1:check_initialization_order=1:detect_stack_use_after_return=1:alloc_dealloc_mismatch=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$root/test/sanitizer_suppressions/lsan.supp:print_suppressions=0"
cmake --build build-asan -j"$(nproc)" --target tests_short
ctest --test-dir build-asan --output-on-failure -j"$(nproc)" -L '^(core|tools|sim|evaluation)$' \
  -LE '^long$' "$@"
