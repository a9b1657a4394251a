find_package(GTest REQUIRED)
include(GoogleTest)

# The module of each test program. Every test carries two labels, its program's name and its
# module, and the tests of the core library's modules a third, core: `ctest -L filters` runs a
# module's tests, `ctest -L test_simd` (or -R test_simd) one program's, `ctest -L core` the
# core's. The target tests_<module> builds a module's programs, tests_core the core's,
# tests_short all but the long ones. A new program is listed here.
set(pcl_frontier_core_test_modules common search features filters mapping exploration io
    reliability)
set(pcl_frontier_tests_common test_growing_array test_cell_table test_point_spacing test_parse)
set(pcl_frontier_tests_search test_cell_hash test_default_search test_simd
    test_neighbourhood_loop)
set(pcl_frontier_tests_features test_mean_vector_estimation test_frontier_confidence)
set(pcl_frontier_tests_filters test_frontier_detection test_false_positive_filters
    test_filter_chain test_hole_filter)
set(pcl_frontier_tests_mapping test_point_cloud_map test_incremental_frontiers
    test_scan_registration test_see_through_removal)
set(pcl_frontier_tests_exploration test_frontier_clustering test_goal_blacklist
    test_frontier_explorer test_traversability_grid test_grid_planner test_goal_pose_finder)
set(pcl_frontier_tests_io test_pcd_reader)
set(pcl_frontier_tests_reliability test_bad_input test_large_coordinates test_out_of_memory)
# The core's command-line programs; the tests of pcl_frontier_explore_sim, the evaluation's
# front end, are under evaluation.
set(pcl_frontier_tests_tools test_cli_detect test_cli_goals test_fuzz_regressions)
set(pcl_frontier_tests_sim test_shape_generator test_lidar_simulator test_world_generator
    test_organized_scan_simulator test_scene_generator test_moving_objects)
set(pcl_frontier_tests_evaluation test_surface_ground_truth test_roc test_shape_study
    test_voxel_frontier_detector test_organized_ground_truth test_confidence_variants
    test_learned_frontier_score test_frontier_score_trainer test_organized_study
    test_two_view_study test_cli_eval_pair test_free_space_filter test_explore_sim test_autonomous_exploration
    test_cli_autonomous test_odometry_drift test_hole_sweep test_trail_audit)
set(pcl_frontier_test_modules ${pcl_frontier_core_test_modules} tools sim evaluation)
# The programs that run whole simulated explorations through pcl_frontier_explore_sim: labelled
# long and left out of tests_short, the programs that the sanitizer run builds.
set(pcl_frontier_long_tests test_explore_sim test_cli_autonomous test_hole_sweep)

# Parsing PCL, Eigen and GoogleTest is most of a test program's compile time: the test programs
# share one precompiled header of them, built once with their flags.
if(PCL_FRONTIER_PRECOMPILE_HEADERS)
  # Without a time stamp in it, clang's precompiled header is the same file from every build,
  # so ccache can cache it and the sources that use it.
  add_compile_options("$<$<CXX_COMPILER_ID:Clang>:SHELL:-Xclang -fno-pch-timestamp>")
  add_library(pcl_frontier_test_headers OBJECT test_headers.cpp)
  target_link_libraries(pcl_frontier_test_headers PRIVATE pcl_frontier GTest::gtest GTest::gtest_main)
  target_precompile_headers(pcl_frontier_test_headers PRIVATE <gtest/gtest.h> <pcl/point_types.h>
    <pcl/point_cloud.h> <pcl/search/kdtree.h> <pcl/io/pcd_io.h> <Eigen/Core> <string> <vector>)
endif()

# One test program per class, plus the tools' and the installed package's checks.
function(pcl_frontier_add_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE pcl_frontier GTest::gtest GTest::gtest_main ${ARGN})
  if(TARGET pcl_frontier_test_headers)
    target_precompile_headers(${name} REUSE_FROM pcl_frontier_test_headers)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_PREFIX "${name}." TEST_LIST ${name}_TESTS)
  set(module "")
  foreach(candidate ${pcl_frontier_test_modules})
    if(name IN_LIST pcl_frontier_tests_${candidate})
      set(module ${candidate})
    endif()
  endforeach()
  if(NOT module)
    message(FATAL_ERROR "${name}: add it to the list of its module (pcl_frontier_tests_<module>) "
      "at the top of test/CMakeLists.txt")
  endif()
  set(labels ${name} ${module})
  set(groups ${module})
  if(module IN_LIST pcl_frontier_core_test_modules)
    list(APPEND labels core)
    list(APPEND groups core)
  endif()
  if(name IN_LIST pcl_frontier_long_tests)
    list(APPEND labels long)
  else()
    list(APPEND groups short)
  endif()
  # gtest_discover_tests flattens a list given in its PROPERTIES: the labels are set on the
  # discovered tests by a file that ctest reads after the discovered list.
  set(labels_file ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
  file(WRITE ${labels_file} "if(DEFINED ${name}_TESTS)\n"
    "  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${labels}\")\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${labels_file})
  foreach(group ${groups})
    if(NOT TARGET tests_${group})
      add_custom_target(tests_${group})
    endif()
    add_dependencies(tests_${group} ${name})
  endforeach()
endfunction()

# The core's tests draw their maps from ShapeGenerator. Without the sim library (no OctoMap)
# its source, which needs PCL alone, is compiled into a support library for them.
if(TARGET pcl_frontier_sim)
  set(shapes pcl_frontier_sim)
else()
  add_library(pcl_frontier_test_shapes STATIC ${PROJECT_SOURCE_DIR}/src/sim/shape_generator.cpp)
  target_include_directories(pcl_frontier_test_shapes PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(pcl_frontier_test_shapes PUBLIC pcl_frontier)
  set(shapes pcl_frontier_test_shapes)
endif()

# common, search, features, filters, mapping, exploration
pcl_frontier_add_test(test_growing_array)
pcl_frontier_add_test(test_cell_table)
pcl_frontier_add_test(test_parse)
pcl_frontier_add_test(test_point_spacing)
pcl_frontier_add_test(test_cell_hash ${shapes})
pcl_frontier_add_test(test_default_search ${shapes})
pcl_frontier_add_test(test_neighbourhood_loop ${shapes})
pcl_frontier_add_test(test_simd ${shapes})
pcl_frontier_add_test(test_mean_vector_estimation ${shapes})
pcl_frontier_add_test(test_frontier_detection ${shapes})
pcl_frontier_add_test(test_false_positive_filters ${shapes})
pcl_frontier_add_test(test_filter_chain ${shapes})
pcl_frontier_add_test(test_hole_filter)
pcl_frontier_add_test(test_point_cloud_map)
pcl_frontier_add_test(test_scan_registration)
pcl_frontier_add_test(test_incremental_frontiers)
pcl_frontier_add_test(test_see_through_removal)
pcl_frontier_add_test(test_frontier_clustering ${shapes})
pcl_frontier_add_test(test_goal_blacklist)
pcl_frontier_add_test(test_frontier_explorer ${shapes})
pcl_frontier_add_test(test_traversability_grid)
pcl_frontier_add_test(test_grid_planner)
pcl_frontier_add_test(test_goal_pose_finder)
# The simulator's name tables are checked beside the core's when the sim library is built.
if(TARGET pcl_frontier_sim)
  target_link_libraries(test_parse PRIVATE pcl_frontier_sim)
  target_compile_definitions(test_parse PRIVATE PCL_FRONTIER_TEST_WITH_SIM)
endif()
# Its tunnel check scans a generated world when the sim library is built.
if(TARGET pcl_frontier_sim)
  target_link_libraries(test_goal_pose_finder PRIVATE pcl_frontier_sim)
  target_compile_definitions(test_goal_pose_finder PRIVATE PCL_FRONTIER_TEST_WITH_SIM)
endif()

# Reliability: bad input, far coordinates, out of memory (a PCL_ERROR and an empty result).
pcl_frontier_add_test(test_bad_input ${shapes})
pcl_frontier_add_test(test_large_coordinates ${shapes})
pcl_frontier_add_test(test_out_of_memory)

# io and the tools, run as a user runs them.
pcl_frontier_add_test(test_pcd_reader)
pcl_frontier_add_test(test_cli_detect ${shapes})
add_dependencies(test_cli_detect pcl_frontier_detect)
target_compile_definitions(test_cli_detect PRIVATE
  PCL_FRONTIER_DETECT_EXE="$<TARGET_FILE:pcl_frontier_detect>")
pcl_frontier_add_test(test_cli_goals)
add_dependencies(test_cli_goals pcl_frontier_goals)
target_compile_definitions(test_cli_goals PRIVATE
  PCL_FRONTIER_GOALS_EXE="$<TARGET_FILE:pcl_frontier_goals>")
# The fuzzer's seed corpus and findings, replayed in every build.
pcl_frontier_add_test(test_fuzz_regressions pcl_frontier_cli)
target_include_directories(test_fuzz_regressions PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_fuzz_regressions PRIVATE
  PCL_FRONTIER_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/fuzz_corpus"
  PCL_FRONTIER_FUZZ_REGRESSIONS="${CMAKE_CURRENT_SOURCE_DIR}/fuzz_regressions")
# libFuzzer target (clang only; scripts/run_fuzz.sh builds it in build-fuzz).
option(PCL_FRONTIER_BUILD_FUZZERS "Build the libFuzzer targets (clang)" OFF)
if(PCL_FRONTIER_BUILD_FUZZERS)
  add_executable(fuzz_load_detect fuzz/fuzz_load_detect.cpp)
  target_link_libraries(fuzz_load_detect PRIVATE pcl_frontier_cli)
  target_compile_options(fuzz_load_detect PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_load_detect PRIVATE -fsanitize=fuzzer)
endif()

# sim and evaluation
if(TARGET pcl_frontier_sim)
  pcl_frontier_add_test(test_shape_generator pcl_frontier_sim)
  pcl_frontier_add_test(test_lidar_simulator pcl_frontier_sim)
  pcl_frontier_add_test(test_world_generator pcl_frontier_sim)
  pcl_frontier_add_test(test_surface_ground_truth pcl_frontier_sim)
  pcl_frontier_add_test(test_roc pcl_frontier_sim)
  pcl_frontier_add_test(test_free_space_filter pcl_frontier_sim)
  pcl_frontier_add_test(test_shape_study pcl_frontier_sim)
  pcl_frontier_add_test(test_voxel_frontier_detector pcl_frontier_sim)
  pcl_frontier_add_test(test_organized_ground_truth pcl_frontier_sim)
  pcl_frontier_add_test(test_organized_scan_simulator pcl_frontier_sim)
  pcl_frontier_add_test(test_scene_generator pcl_frontier_sim)
  pcl_frontier_add_test(test_frontier_confidence pcl_frontier_sim)
  pcl_frontier_add_test(test_confidence_variants pcl_frontier_sim)
  pcl_frontier_add_test(test_learned_frontier_score pcl_frontier_sim)
  pcl_frontier_add_test(test_frontier_score_trainer pcl_frontier_sim)
  set(weights_header "${PROJECT_SOURCE_DIR}/include/pcl_frontier/evaluation/learned_frontier_score_weights.h")
  target_compile_definitions(test_frontier_score_trainer PRIVATE
    PCL_FRONTIER_WEIGHTS_HEADER="${weights_header}")
  pcl_frontier_add_test(test_organized_study pcl_frontier_sim)
  pcl_frontier_add_test(test_two_view_study pcl_frontier_sim)
  pcl_frontier_add_test(test_cli_eval_pair pcl_frontier_sim)
  add_dependencies(test_cli_eval_pair pcl_frontier_eval pcl_frontier_detect)
  target_compile_definitions(test_cli_eval_pair PRIVATE
    PCL_FRONTIER_EVAL_EXE="$<TARGET_FILE:pcl_frontier_eval>"
    PCL_FRONTIER_DETECT_EXE="$<TARGET_FILE:pcl_frontier_detect>")
  pcl_frontier_add_test(test_explore_sim pcl_frontier_sim)
  add_dependencies(test_explore_sim pcl_frontier_explore_sim)
  target_compile_definitions(test_explore_sim PRIVATE
    PCL_FRONTIER_EXPLORE_SIM_EXE="$<TARGET_FILE:pcl_frontier_explore_sim>")
  pcl_frontier_add_test(test_autonomous_exploration pcl_frontier_sim)
  pcl_frontier_add_test(test_odometry_drift pcl_frontier_sim)
  pcl_frontier_add_test(test_moving_objects pcl_frontier_sim)
  pcl_frontier_add_test(test_trail_audit pcl_frontier_sim)
  # tools/analysis/hole_sweep against the CLI whose runs it sweeps.
  pcl_frontier_add_test(test_hole_sweep pcl_frontier_sim)
  add_dependencies(test_hole_sweep hole_sweep pcl_frontier_explore_sim)
  target_compile_definitions(test_hole_sweep PRIVATE
    PCL_FRONTIER_HOLE_SWEEP_EXE="$<TARGET_FILE:hole_sweep>"
    PCL_FRONTIER_EXPLORE_SIM_EXE="$<TARGET_FILE:pcl_frontier_explore_sim>")
  pcl_frontier_add_test(test_cli_autonomous pcl_frontier_sim)
  add_dependencies(test_cli_autonomous pcl_frontier_explore_sim)
  target_compile_definitions(test_cli_autonomous PRIVATE
    PCL_FRONTIER_EXPLORE_SIM_EXE="$<TARGET_FILE:pcl_frontier_explore_sim>")
endif()

# An outside project configured and built against the installed package.
add_test(NAME installed_package_consumer
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_check
    -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
    -DWITH_SIM=${PCL_FRONTIER_BUILD_SIM}
    # The same compilers and sanitizers, so that a sanitized package links.
    -DC_COMPILER=${CMAKE_C_COMPILER} -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DSANITIZE=${PCL_FRONTIER_SANITIZE}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/check_consumer.cmake)
set_tests_properties(installed_package_consumer PROPERTIES TIMEOUT 900 RESOURCE_LOCK build_tree_install
  LABELS install)

# The examples, run on the demo's tunnel.
if(TARGET pcl_frontier_demo)
  add_test(NAME examples_run
    COMMAND ${CMAKE_COMMAND} -DBIN_DIR=${PROJECT_BINARY_DIR}/examples
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/examples_check
      -P ${CMAKE_CURRENT_SOURCE_DIR}/examples_check.cmake)
  set_tests_properties(examples_run PROPERTIES LABELS examples)
endif()
