cmake_minimum_required(VERSION 3.16)
# C is needed: PCL 1.13's VTK targets fail to configure in a CXX-only project.
project(pcl_frontier VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Never add native-architecture or AVX code-generation flags: Debian's PCL is built without them, and mixing the two
# crashes at run time in Eigen's aligned free.

option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(PCL_FRONTIER_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PCL_FRONTIER_BUILD_EXAMPLES "Build the examples" ON)
option(PCL_FRONTIER_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(PCL_FRONTIER_USE_OPENMP "Parallelise with OpenMP when it is found" ON)
option(PCL_FRONTIER_PRECOMPILE_HEADERS
  "Precompile the PCL, Eigen and GoogleTest headers that every test program includes" ON)
# Sanitizers (scripts/test_sanitizers.sh, scripts/test_tsan.sh): a comma-separated list for
# -fsanitize=, e.g. "address,undefined" or "thread"; empty (default) builds without them. Every
# report is fatal (-fno-sanitize-recover=all). Applies to every target of this project.
set(PCL_FRONTIER_SANITIZE "" CACHE STRING "Sanitizers for -fsanitize= (e.g. address,undefined)")
if(PCL_FRONTIER_SANITIZE)
  set(PCL_FRONTIER_SANITIZE_FLAGS
    -fsanitize=${PCL_FRONTIER_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${PCL_FRONTIER_SANITIZE_FLAGS})
  add_link_options(${PCL_FRONTIER_SANITIZE_FLAGS})
  # Under AddressSanitizer Eigen stops trusting malloc's 16-byte alignment and switches to its
  # own aligned allocation (an offset stored before each block), while Debian's PCL, built
  # without sanitizers, keeps plain malloc: a cloud resized inside libpcl and freed in our code
  # then reads before its block (ASan: heap-buffer-overflow in handmade_aligned_free). glibc's
  # and ASan's malloc both align to 16 bytes on x86-64, so tell Eigen so, as PCL was built.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

# The PCL modules the core uses; the installed CMake package and pcl_frontier.pc name the same.
set(PCL_FRONTIER_PCL_COMPONENTS common kdtree search features filters io segmentation registration)
find_package(PCL 1.13 REQUIRED COMPONENTS ${PCL_FRONTIER_PCL_COMPONENTS})
if(PCL_FRONTIER_USE_OPENMP)
  find_package(OpenMP COMPONENTS CXX)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
# Installed programs and libraries find the project's libraries relative to themselves, so an
# install runs from any prefix without LD_LIBRARY_PATH or ldconfig.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
# Under the prefix /usr (the Debian packages, doc/packaging.md) the libraries are in the system's
# multiarch folder, where the loader looks anyway, and Debian's policy forbids an RPATH.
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr" AND NOT DEFINED CMAKE_SKIP_INSTALL_RPATH)
  set(CMAKE_SKIP_INSTALL_RPATH ON)
endif()

# ---------------------------------------------------------------------------------------------
# Core library, by module: needs PCL and OpenMP only.
add_library(pcl_frontier
  src/common/cell_table.cpp
  src/common/growing_array.cpp
  src/common/parse.cpp
  src/search/cell_hash.cpp
  src/search/simd.cpp
  src/features/mean_vector_estimation.cpp
  src/features/frontier_confidence.cpp
  src/filters/frontier_detection.cpp
  src/filters/neighbour_count_filter.cpp
  src/filters/plane_distance_filter.cpp
  src/filters/plane_projection_filter.cpp
  src/filters/density_relative_count_filter.cpp
  src/filters/hole_filter.cpp
  src/mapping/point_cloud_map.cpp
  src/mapping/incremental_frontiers.cpp
  src/mapping/scan_registration.cpp
  src/mapping/see_through_removal.cpp
  src/exploration/frontier_clustering.cpp
  src/exploration/goal_blacklist.cpp
  src/exploration/frontier_explorer.cpp
  src/exploration/traversability_grid.cpp
  src/exploration/grid_planner.cpp
  src/exploration/goal_pose_finder.cpp
  src/io/pcd_reader.cpp
  src/io/cloud_io.cpp
)
add_library(pcl_frontier::pcl_frontier ALIAS pcl_frontier)
target_include_directories(pcl_frontier PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(pcl_frontier SYSTEM PUBLIC ${PCL_INCLUDE_DIRS})
target_link_libraries(pcl_frontier PUBLIC ${PCL_LIBRARIES})
target_compile_definitions(pcl_frontier PUBLIC ${PCL_DEFINITIONS})
if(OpenMP_CXX_FOUND)
  target_link_libraries(pcl_frontier PRIVATE OpenMP::OpenMP_CXX)
endif()
target_compile_options(pcl_frontier PRIVATE -Wall -Wextra)
# The SONAME (libpcl_frontier.so.0) follows the project's major version.
set_target_properties(pcl_frontier PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

# ---------------------------------------------------------------------------------------------
# Simulation and evaluation library (modules sim and evaluation): needs OctoMap.
option(PCL_FRONTIER_BUILD_SIM "Build pcl_frontier_sim (simulation and evaluation; needs OctoMap)" ON)
if(PCL_FRONTIER_BUILD_SIM)
  find_package(octomap REQUIRED)
  add_library(pcl_frontier_sim
    src/sim/world.cpp
    src/sim/world_generator.cpp
    src/sim/triangle_bvh.cpp
    src/sim/lidar_simulator.cpp
    src/sim/moving_objects.cpp
    src/sim/moving_placement.cpp
    src/sim/trajectory.cpp
    src/sim/shape_generator.cpp
    src/sim/organized_scan_simulator.cpp
    src/sim/depth_sensor_model.cpp
    src/sim/scene_generator.cpp
    src/evaluation/roc.cpp
    src/evaluation/boundary_sweep.cpp
    src/evaluation/free_space_filter.cpp
    src/evaluation/shape_study.cpp
    src/evaluation/organized_ground_truth.cpp
    src/evaluation/confidence_variants.cpp
    src/evaluation/organized_study.cpp
    src/evaluation/organized_report.cpp
    src/evaluation/two_view_ground_truth.cpp
    src/evaluation/two_view_study.cpp
    src/evaluation/two_view_report.cpp
    src/evaluation/frontier_score_trainer.cpp
    src/evaluation/surface_ground_truth.cpp
    src/evaluation/voxel_frontier_detector.cpp
    src/evaluation/exploration_simulation.cpp
    src/evaluation/trail_audit.cpp
    src/evaluation/autonomous_exploration.cpp
    src/evaluation/odometry_drift.cpp
  )
  add_library(pcl_frontier::sim ALIAS pcl_frontier_sim)
  set_target_properties(pcl_frontier_sim PROPERTIES EXPORT_NAME sim
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
  target_include_directories(pcl_frontier_sim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(pcl_frontier_sim PUBLIC pcl_frontier)
  target_include_directories(pcl_frontier_sim SYSTEM PUBLIC ${OCTOMAP_INCLUDE_DIRS})
  target_link_libraries(pcl_frontier_sim PUBLIC ${OCTOMAP_LIBRARIES})
  if(OpenMP_CXX_FOUND)
    target_link_libraries(pcl_frontier_sim PRIVATE OpenMP::OpenMP_CXX)
  endif()
  target_compile_options(pcl_frontier_sim PRIVATE -Wall -Wextra)
endif()

# ---------------------------------------------------------------------------------------------
# Install and export, so that find_package(pcl_frontier [COMPONENTS sim]) works from another
# project; the core's targets and the sim's are separate files, so the core needs no OctoMap.
# Each rule names its install component, one per Debian package (cmake/pcl_frontier_packaging.cmake).
install(TARGETS pcl_frontier EXPORT pcl_frontierTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime NAMELINK_COMPONENT dev
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(PCL_FRONTIER_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/pcl_frontier)
install(EXPORT pcl_frontierTargets NAMESPACE pcl_frontier:: DESTINATION ${PCL_FRONTIER_CMAKE_DIR}
  COMPONENT dev)
set(core_modules common search features filters mapping exploration io)
foreach(module ${core_modules})
  install(DIRECTORY include/pcl_frontier/${module} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pcl_frontier
    COMPONENT dev)
endforeach()
if(PCL_FRONTIER_BUILD_SIM)
  install(TARGETS pcl_frontier_sim EXPORT pcl_frontierSimTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT sim_runtime NAMELINK_COMPONENT sim_dev
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT sim_dev
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT sim_runtime
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT pcl_frontierSimTargets NAMESPACE pcl_frontier:: DESTINATION ${PCL_FRONTIER_CMAKE_DIR}
    COMPONENT sim_dev)
  install(DIRECTORY include/pcl_frontier/sim include/pcl_frontier/evaluation
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pcl_frontier COMPONENT sim_dev)
endif()
string(REPLACE ";" " " PCL_FRONTIER_PCL_COMPONENT_LIST "${PCL_FRONTIER_PCL_COMPONENTS}")
configure_package_config_file(cmake/pcl_frontierConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/pcl_frontierConfig.cmake
  INSTALL_DESTINATION ${PCL_FRONTIER_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/pcl_frontierConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pcl_frontierConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/pcl_frontierConfigVersion.cmake
  DESTINATION ${PCL_FRONTIER_CMAKE_DIR} COMPONENT dev)
# A package carries the license as its copyright file instead (packaging/copyright).
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/pcl_frontier COMPONENT prefix_only)

# ROS 1 front end (ros/: node, nodelet, launch file) and pcl_frontier_explore_sim --bag: built
# when Debian's ROS 1 packages are found (doc/ros.md).
include(ros/cmake/ros1.cmake)
option(PCL_FRONTIER_BUILD_ROS "Build the ROS 1 node and nodelet (needs Debian's ROS 1)"
  ${PCL_FRONTIER_ROS_FOUND})
if(PCL_FRONTIER_BUILD_ROS AND NOT PCL_FRONTIER_ROS_FOUND)
  message(FATAL_ERROR "PCL_FRONTIER_BUILD_ROS is ON but ROS 1 was not found (scripts/install_deps.sh "
    "lists its packages); configure with -DPCL_FRONTIER_BUILD_ROS=OFF to build without it.")
endif()

option(PCL_FRONTIER_BUILD_TOOLS "Build the command-line tools" ON)
if(PCL_FRONTIER_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(PCL_FRONTIER_BUILD_EXAMPLES AND PCL_FRONTIER_BUILD_TOOLS)
  add_subdirectory(examples)
endif()
if(PCL_FRONTIER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
if(PCL_FRONTIER_BUILD_ROS)
  add_subdirectory(ros)
endif()
# The Python module (python/, doc/python.md): built by default when pybind11 is found, for
# Debian's /usr/bin/python3 unless Python_EXECUTABLE names another interpreter.
if(NOT DEFINED PCL_FRONTIER_BUILD_PYTHON OR PCL_FRONTIER_BUILD_PYTHON)
  if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG QUIET)
endif()
option(PCL_FRONTIER_BUILD_PYTHON "Build the Python module pcl_frontier (needs pybind11)" ${pybind11_FOUND})
if(PCL_FRONTIER_BUILD_PYTHON)
  add_subdirectory(python) # after enable_testing (): it adds the pytest tests
endif()
if(PCL_FRONTIER_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

# The pkg-config file, the changelog and the Debian packages (cpack, scripts/package.sh).
include(cmake/pcl_frontier_packaging.cmake)
