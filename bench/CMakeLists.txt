# Google Benchmark programs (Debian's libbenchmark-dev); bench/run_benchmarks.sh runs them and
# writes doc/performance.md.
find_package(benchmark REQUIRED)
add_executable(pcl_frontier_bench bench_frontiers.cpp)
target_link_libraries(pcl_frontier_bench PRIVATE pcl_frontier benchmark::benchmark)
if(OpenMP_CXX_FOUND)
  target_link_libraries(pcl_frontier_bench PRIVATE OpenMP::OpenMP_CXX)
endif()
target_compile_options(pcl_frontier_bench PRIVATE -Wall -Wextra)
