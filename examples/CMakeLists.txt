# Short programs that show the API, each one file.
add_executable(voxel_grid_pipeline voxel_grid_pipeline.cpp)
target_link_libraries(voxel_grid_pipeline PRIVATE pcl_frontier)

if(PCL_FRONTIER_BUILD_SIM)
  # The built-in default job of scripts/demo.sh: a simulated tunnel section and its frontiers.
  add_executable(pcl_frontier_demo pcl_frontier_demo.cpp)
  target_link_libraries(pcl_frontier_demo PRIVATE pcl_frontier_sim)
  # A planner's loop over the ranked goals.
  add_executable(planner_loop planner_loop.cpp)
  target_link_libraries(planner_loop PRIVATE pcl_frontier_sim)
endif()
# The frontiers of a 10 M point map, at once and kept scan by scan: time and memory per point.
add_executable(large_maps large_maps.cpp)
target_link_libraries(large_maps PRIVATE pcl_frontier)
