find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per class (plus the CLI and the installed-package checks).
function(pcl_frontier_add_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE pcl_frontier pcl_frontier_sim GTest::gtest GTest::gtest_main ${ARGN})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# Core classes.
pcl_frontier_add_test(test_mean_vector_estimation)
pcl_frontier_add_test(test_frontier_detection)
pcl_frontier_add_test(test_point_cloud_map)
pcl_frontier_add_test(test_shape_study)
pcl_frontier_add_test(test_cell_hash)
pcl_frontier_add_test(test_incremental_frontiers)
pcl_frontier_add_test(test_frontier_clustering)
pcl_frontier_add_test(test_cli_goals)
target_compile_definitions(test_cli_goals PRIVATE PCL_FRONTIER_GOALS_EXE="$<TARGET_FILE:pcl_frontier_goals>")
add_dependencies(test_cli_goals pcl_frontier_goals)
pcl_frontier_add_test(test_organized_ground_truth)
pcl_frontier_add_test(test_frontier_confidence)
