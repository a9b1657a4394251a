find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per class (plus the CLI and the installed-package checks).
function(pcl_frontier_add_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE pcl_frontier pcl_frontier_sim GTest::gtest GTest::gtest_main ${ARGN})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

pcl_frontier_add_test(test_mean_vector_estimation)
pcl_frontier_add_test(test_frontier_detection)
pcl_frontier_add_test(test_false_positive_filters)
pcl_frontier_add_test(test_shape_generator)
pcl_frontier_add_test(test_roc)

pcl_frontier_add_test(test_cli_detect)
add_dependencies(test_cli_detect pcl_frontier_detect)
target_compile_definitions(test_cli_detect PRIVATE
  PCL_FRONTIER_DETECT_EXE="$<TARGET_FILE:pcl_frontier_detect>")

# An outside project configured and built against the installed package.
add_test(NAME installed_package_consumer
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_check
    -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/check_consumer.cmake)
set_tests_properties(installed_package_consumer PROPERTIES TIMEOUT 900)
