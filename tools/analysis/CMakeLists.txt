# The analysis programs behind doc/real_scans.md: stand-alone, not part of the project's build or
# tests, linked against a build folder of the project (run from the repository's root):
#   cmake -S tools/analysis -B /tmp/analysis -DPCL_FRONTIER_BUILD=$PWD/build
#   cmake --build /tmp/analysis
#   LD_LIBRARY_PATH=build /tmp/analysis/organized_breakdown SCAN   (a PCD file or sim:SEED)
#   LD_LIBRARY_PATH=build /tmp/analysis/cap_variants 4 5 6 7 8     (shapes, then sim:SEEDs)
#   LD_LIBRARY_PATH=build /tmp/analysis/rim_suppression SCAN ...   (shapes, then each scan)
#   LD_LIBRARY_PATH=build /tmp/analysis/angular_gap DEV_SCAN ... --held-out SCAN ...
cmake_minimum_required(VERSION 3.16)
# C is needed: PCL 1.13's VTK targets fail to configure in a CXX-only project.
project(pcl_frontier_analysis C CXX)
set(CMAKE_CXX_STANDARD 17)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(PCL_FRONTIER_BUILD "" CACHE PATH "A build folder of pcl_frontier (with libpcl_frontier_sim.so)")
if(NOT EXISTS "${PCL_FRONTIER_BUILD}/libpcl_frontier_sim.so")
  message(FATAL_ERROR "Set PCL_FRONTIER_BUILD to a build folder of pcl_frontier.")
endif()
find_package(PCL REQUIRED COMPONENTS common io features search kdtree filters)
foreach(program organized_breakdown cap_variants rim_suppression angular_gap)
  add_executable(${program} ${program}.cpp)
  target_include_directories(${program} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../include
                             ${PCL_INCLUDE_DIRS})
  target_link_libraries(${program} PRIVATE ${PCL_FRONTIER_BUILD}/libpcl_frontier_sim.so
                        ${PCL_FRONTIER_BUILD}/libpcl_frontier.so ${PCL_LIBRARIES})
endforeach()
