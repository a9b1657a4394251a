# The analysis behind "Why BoundaryEstimation leads" in doc/real_scans.md: a stand-alone program,
# not part of the project's build or tests, linked against a build folder of the project.
#   cmake -S doc/real_scans_analysis -B /tmp/breakdown -DPCL_FRONTIER_BUILD=$PWD/build-real
#   cmake --build /tmp/breakdown
#   LD_LIBRARY_PATH=build-real /tmp/breakdown/organized_breakdown SCAN   (a PCD file or sim:SEED)
#   LD_LIBRARY_PATH=build-real /tmp/breakdown/cap_variants 4 5 6 7 8     (shapes, then sim:SEEDs)
#   LD_LIBRARY_PATH=build-real /tmp/breakdown/rim_suppression SCAN ...   (shapes, then each scan)
#   LD_LIBRARY_PATH=build-real /tmp/breakdown/angular_gap DEV_SCAN ... --held-out SCAN ...
cmake_minimum_required(VERSION 3.16)
# C is needed: PCL 1.13's VTK targets fail to configure in a CXX-only project.
project(organized_breakdown C CXX)
set(CMAKE_CXX_STANDARD 17)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(PCL_FRONTIER_BUILD "" CACHE PATH "A build folder of pcl_frontier (with libpcl_frontier_sim.so)")
if(NOT EXISTS "${PCL_FRONTIER_BUILD}/libpcl_frontier_sim.so")
  message(FATAL_ERROR "Set PCL_FRONTIER_BUILD to a build folder of pcl_frontier.")
endif()
find_package(PCL REQUIRED COMPONENTS common io features search kdtree filters)
add_executable(organized_breakdown organized_breakdown.cpp)
target_include_directories(organized_breakdown PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../include
                           ${PCL_INCLUDE_DIRS})
target_link_libraries(organized_breakdown PRIVATE ${PCL_FRONTIER_BUILD}/libpcl_frontier_sim.so
                      ${PCL_FRONTIER_BUILD}/libpcl_frontier.so ${PCL_LIBRARIES})
add_executable(cap_variants cap_variants.cpp)
target_include_directories(cap_variants PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../include
                           ${PCL_INCLUDE_DIRS})
target_link_libraries(cap_variants PRIVATE ${PCL_FRONTIER_BUILD}/libpcl_frontier_sim.so
                      ${PCL_FRONTIER_BUILD}/libpcl_frontier.so ${PCL_LIBRARIES})
add_executable(rim_suppression rim_suppression.cpp)
target_include_directories(rim_suppression PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../include
                           ${PCL_INCLUDE_DIRS})
target_link_libraries(rim_suppression PRIVATE ${PCL_FRONTIER_BUILD}/libpcl_frontier_sim.so
                      ${PCL_FRONTIER_BUILD}/libpcl_frontier.so ${PCL_LIBRARIES})
add_executable(angular_gap angular_gap.cpp)
target_include_directories(angular_gap PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../include
                           ${PCL_INCLUDE_DIRS})
target_link_libraries(angular_gap PRIVATE ${PCL_FRONTIER_BUILD}/libpcl_frontier_sim.so
                      ${PCL_FRONTIER_BUILD}/libpcl_frontier.so ${PCL_LIBRARIES})
