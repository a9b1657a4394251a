# Runs the examples as a user runs them: the demo writes its tunnel, voxel_grid_pipeline finds
# the frontiers of that tunnel after VoxelGrid, planner_loop plans on it. Each must exit 0; the
# pipeline must find some frontier points but not all (the tunnel is open at both ends only).
# Called by ctest with BIN_DIR and WORK_DIR.
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
function(run_step)
  execute_process(COMMAND ${ARGV} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "Step failed (${result}): ${ARGV}\n${out}\n${err}")
  endif()
  set(output "${out}" PARENT_SCOPE)
endfunction()
run_step(${BIN_DIR}/pcl_frontier_demo ${WORK_DIR})
run_step(${BIN_DIR}/voxel_grid_pipeline ${WORK_DIR}/tunnel.pcd ${WORK_DIR}/frontiers.pcd)
if(NOT output MATCHES "([0-9]+) after VoxelGrid at 0.1 m, ([0-9]+) frontier points")
  message(FATAL_ERROR "voxel_grid_pipeline printed no counts:\n${output}")
endif()
if(NOT CMAKE_MATCH_2 GREATER 0 OR NOT CMAKE_MATCH_2 LESS CMAKE_MATCH_1
   OR NOT EXISTS ${WORK_DIR}/frontiers.pcd)
  message(FATAL_ERROR "voxel_grid_pipeline: ${CMAKE_MATCH_2} frontier points of ${CMAKE_MATCH_1}")
endif()
run_step(${BIN_DIR}/planner_loop ${WORK_DIR}/tunnel.pcd -steps 3)
if(NOT output MATCHES "Step 1: [1-9][0-9]* goals")
  message(FATAL_ERROR "planner_loop found no goal on the open tunnel:\n${output}")
endif()
message(STATUS "The examples ran.")
