# Google Benchmark programs (Debian's libbenchmark-dev); bench/run_benchmarks.sh runs them and
# writes doc/performance.md.
find_package(benchmark REQUIRED)
add_executable(pcl_frontier_bench bench_frontiers.cpp)
target_link_libraries(pcl_frontier_bench PRIVATE pcl_frontier benchmark::benchmark)
if(OpenMP_CXX_FOUND)
  target_link_libraries(pcl_frontier_bench PRIVATE OpenMP::OpenMP_CXX)
endif()
target_compile_options(pcl_frontier_bench PRIVATE -Wall -Wextra)

# Peak resident size of a 10 M point map through FrontierDetection (issue 8; doc/reliability.md).
# A plain program (a high-water mark needs a fresh process per configuration); CI does not run it.
add_executable(pcl_frontier_bench_memory bench_memory.cpp)
target_link_libraries(pcl_frontier_bench_memory PRIVATE pcl_frontier)
target_compile_options(pcl_frontier_bench_memory PRIVATE -Wall -Wextra)

# Cost per lidar scan of the point-cloud chain and of the OctoMap baseline (issue 5;
# doc/underground.md). Minutes of run time: not part of run_benchmarks.sh.
if(PCL_FRONTIER_BUILD_SIM)
  add_executable(pcl_frontier_bench_explore_sim bench_explore_sim.cpp)
  target_link_libraries(pcl_frontier_bench_explore_sim PRIVATE pcl_frontier_sim benchmark::benchmark)
  target_compile_options(pcl_frontier_bench_explore_sim PRIVATE -Wall -Wextra)
endif()
# Both include the headers whose templates hold OpenMP pragmas; compiled with OpenMP like the
# libraries, so that the headers mean the same here (and GCC has no unknown pragma to warn of).
if(OpenMP_CXX_FOUND)
  target_link_libraries(pcl_frontier_bench_memory PRIVATE OpenMP::OpenMP_CXX)
  if(TARGET pcl_frontier_bench_explore_sim)
    target_link_libraries(pcl_frontier_bench_explore_sim PRIVATE OpenMP::OpenMP_CXX)
  endif()
endif()
