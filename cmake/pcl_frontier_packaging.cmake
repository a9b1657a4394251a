# The release: the pkg-config file, the Debian changelog and copyright files, and CPack's DEB
# generator with one package per install component (doc/packaging.md, scripts/package.sh).
# Included at the end of the top-level CMakeLists.txt, once every target and install rule exists.

# ---------------------------------------------------------------------------------------------
# One version: project(VERSION) in CMakeLists.txt. The Debian revision counts the packagings of
# one upstream version; the changelog's first entry and ros/package.xml must name the same.
set(PCL_FRONTIER_DEBIAN_REVISION 1)
set(PCL_FRONTIER_DEBIAN_VERSION ${PROJECT_VERSION}-${PCL_FRONTIER_DEBIAN_REVISION})
set(changelog ${PROJECT_SOURCE_DIR}/packaging/changelog)
set_property(DIRECTORY ${PROJECT_SOURCE_DIR} APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${changelog} ${PROJECT_SOURCE_DIR}/ros/package.xml)
file(STRINGS ${changelog} changelog_head LIMIT_COUNT 1)
if(NOT changelog_head MATCHES "^pcl-frontier \\(([^)]*)\\) ")
  message(FATAL_ERROR "packaging/changelog: the first line is not a Debian changelog entry")
endif()
if(NOT CMAKE_MATCH_1 STREQUAL PCL_FRONTIER_DEBIAN_VERSION)
  message(FATAL_ERROR "packaging/changelog names ${CMAKE_MATCH_1}, the project is "
    "${PCL_FRONTIER_DEBIAN_VERSION}: add a changelog entry for this version")
endif()
file(READ ${PROJECT_SOURCE_DIR}/ros/package.xml package_xml)
if(NOT package_xml MATCHES "<version>${PROJECT_VERSION}</version>")
  message(FATAL_ERROR "ros/package.xml does not name the version ${PROJECT_VERSION}")
endif()

# ---------------------------------------------------------------------------------------------
# pkg-config: the prefix is found from the file's own folder, so the file works wherever the
# package is unpacked or installed.
set(PCL_FRONTIER_PKGCONFIG_DIR ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
file(RELATIVE_PATH pkgconfig_to_prefix /${PCL_FRONTIER_PKGCONFIG_DIR} /)
string(REGEX REPLACE "/$" "" pkgconfig_to_prefix "${pkgconfig_to_prefix}")
set(PCL_FRONTIER_PC_PREFIX "\${pcfiledir}/${pkgconfig_to_prefix}")
# The PCL modules of find_package(PCL) in CMakeLists.txt, by their pkg-config names.
list(TRANSFORM PCL_FRONTIER_PCL_COMPONENTS PREPEND "pcl_" OUTPUT_VARIABLE pc_modules)
string(REPLACE ";" " " PCL_FRONTIER_PC_REQUIRES "${pc_modules}")
configure_file(${PROJECT_SOURCE_DIR}/cmake/pcl_frontier.pc.in
  ${PROJECT_BINARY_DIR}/pcl_frontier.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/pcl_frontier.pc DESTINATION ${PCL_FRONTIER_PKGCONFIG_DIR}
  COMPONENT dev)

# ---------------------------------------------------------------------------------------------
# The packages. Component (CMakeLists.txt's install rules) -> Debian package; prefix_only holds
# what only a `cmake --install` into a prefix needs (the LICENSE, the catkin marker, the nodelet
# in lib/), never packaged.
set(PCL_FRONTIER_PACKAGES
  runtime libpcl-frontier0
  dev libpcl-frontier-dev)
if(PCL_FRONTIER_BUILD_TOOLS)
  list(APPEND PCL_FRONTIER_PACKAGES tools pcl-frontier-tools)
endif()
if(PCL_FRONTIER_BUILD_SIM)
  list(APPEND PCL_FRONTIER_PACKAGES
    sim_runtime libpcl-frontier-sim0
    sim_dev libpcl-frontier-sim-dev)
  if(PCL_FRONTIER_BUILD_TOOLS)
    list(APPEND PCL_FRONTIER_PACKAGES sim_tools pcl-frontier-sim)
  endif()
endif()
if(PCL_FRONTIER_BUILD_ROS)
  list(APPEND PCL_FRONTIER_PACKAGES ros ros-pcl-frontier)
  # Debian's pluginlib loads plugins from /usr/lib/<multiarch>/ros when no CMAKE_PREFIX_PATH
  # names another prefix; under /usr, roslaunch finds lib/pcl_frontier without a .catkin marker.
  install(TARGETS pcl_frontier_nodelet LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/ros
    COMPONENT ros EXCLUDE_FROM_ALL)
endif()
if(PCL_FRONTIER_BUILD_PYTHON)
  list(APPEND PCL_FRONTIER_PACKAGES python python3-pcl-frontier)
endif()

# Each package's /usr/share/doc/<package>: the copyright file and the changelog, gzip'd as
# Debian does (-9, no name or time stamp, so the package is reproducible).
find_program(PCL_FRONTIER_GZIP gzip)
set(changelog_gz ${PROJECT_BINARY_DIR}/packaging/changelog.Debian.gz)
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/packaging)
execute_process(COMMAND ${PCL_FRONTIER_GZIP} -9nc ${changelog} OUTPUT_FILE ${changelog_gz}
  RESULT_VARIABLE gzip_result)
if(NOT gzip_result EQUAL 0)
  message(FATAL_ERROR "gzip failed on packaging/changelog (${gzip_result})")
endif()
set(CPACK_COMPONENTS_ALL)
set(remaining ${PCL_FRONTIER_PACKAGES})
while(remaining)
  list(POP_FRONT remaining component package)
  list(APPEND CPACK_COMPONENTS_ALL ${component})
  string(TOUPPER ${component} upper)
  set(CPACK_DEBIAN_${upper}_PACKAGE_NAME ${package})
  install(FILES ${PROJECT_SOURCE_DIR}/packaging/copyright ${changelog_gz}
    DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/${package} COMPONENT ${component} EXCLUDE_FROM_ALL)
endwhile()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME pcl-frontier)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "pcl_frontier <pcl_frontier@example.org>")
set(CPACK_PACKAGING_INSTALL_PREFIX ${CMAKE_INSTALL_PREFIX})
set(CPACK_OUTPUT_FILE_PREFIX ${PROJECT_BINARY_DIR}/dist)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_DEBIAN_PACKAGE_RELEASE ${PCL_FRONTIER_DEBIAN_REVISION})
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# Debian's package names of the shared libraries every binary links, from dpkg-shlibdeps; our
# own libraries are found in the build tree and stated below with the exact version.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS ${PROJECT_BINARY_DIR})
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS_POLICY "=")
set(exact "(= ${PCL_FRONTIER_DEBIAN_VERSION})")

# A shared library in the loader's path activates Debian's ldconfig trigger.
set(ldconfig_trigger ${PROJECT_SOURCE_DIR}/packaging/triggers)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SECTION libs)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_CONTROL_EXTRA ${ldconfig_trigger})
set(CPACK_COMPONENT_RUNTIME_DESCRIPTION "exploration frontiers on point-cloud maps, a PCL plugin
pcl_frontier finds the frontiers of a sparse point-cloud map (the
mean-vector method): the points between the surface a robot has seen and
the space it has not, with optional false-positive filters, clusters and
ranked exploration goals, as PCL classes.
.
This package holds the shared library libpcl_frontier.")

set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS "libpcl-frontier0 ${exact}, libpcl-dev")
set(CPACK_COMPONENT_DEV_DESCRIPTION "exploration frontiers on point-cloud maps - development files
pcl_frontier finds the frontiers of a sparse point-cloud map as PCL classes.
.
This package holds the headers, the CMake package
(find_package(pcl_frontier)) and the pkg-config file pcl_frontier.pc.")

set(CPACK_DEBIAN_TOOLS_PACKAGE_SECTION science)
set(CPACK_DEBIAN_TOOLS_PACKAGE_DEPENDS "libpcl-frontier0 ${exact}")
set(CPACK_COMPONENT_TOOLS_DESCRIPTION "exploration frontiers on point-cloud maps - tools
pcl_frontier finds the frontiers of a sparse point-cloud map as PCL classes.
.
This package holds the command-line programs pcl_frontier_detect (the
frontier points of a PCD map) and pcl_frontier_goals (its ranked
exploration goals).")

set(CPACK_DEBIAN_SIM_RUNTIME_PACKAGE_SECTION libs)
set(CPACK_DEBIAN_SIM_RUNTIME_PACKAGE_CONTROL_EXTRA ${ldconfig_trigger})
set(CPACK_DEBIAN_SIM_RUNTIME_PACKAGE_DEPENDS "libpcl-frontier0 ${exact}")
set(CPACK_COMPONENT_SIM_RUNTIME_DESCRIPTION "pcl_frontier simulation and evaluation library
pcl_frontier finds the frontiers of a sparse point-cloud map as PCL classes.
.
This package holds the shared library libpcl_frontier_sim: simulated
worlds and lidar, ground truths, ROC studies, the OctoMap voxel-frontier
baseline and the exploration loop.")

set(CPACK_DEBIAN_SIM_DEV_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_SIM_DEV_PACKAGE_DEPENDS
  "libpcl-frontier-dev ${exact}, libpcl-frontier-sim0 ${exact}, liboctomap-dev")
set(CPACK_COMPONENT_SIM_DEV_DESCRIPTION
  "pcl_frontier simulation and evaluation library - development files
pcl_frontier finds the frontiers of a sparse point-cloud map as PCL classes.
.
This package holds the headers of the sim and evaluation modules and the
CMake component sim (find_package(pcl_frontier COMPONENTS sim)).")

set(CPACK_DEBIAN_SIM_TOOLS_PACKAGE_SECTION science)
set(CPACK_DEBIAN_SIM_TOOLS_PACKAGE_DEPENDS
  "libpcl-frontier0 ${exact}, libpcl-frontier-sim0 ${exact}, python3")
set(CPACK_DEBIAN_SIM_TOOLS_PACKAGE_RECOMMENDS "python3-matplotlib")
set(CPACK_COMPONENT_SIM_TOOLS_DESCRIPTION "pcl_frontier simulation and evaluation tools
pcl_frontier finds the frontiers of a sparse point-cloud map as PCL classes.
.
This package holds pcl_frontier_eval (the method's study on synthetic
shapes, depth scans and two-view pairs, with its plotting script) and
pcl_frontier_explore_sim (the method in a simulated underground beside
OctoMap, and the autonomous exploration loop).")

set(CPACK_DEBIAN_ROS_PACKAGE_SECTION science)
set(ros_depends "libpcl-frontier0 ${exact}")
if(TARGET pcl_frontier_voxel_node)
  string(APPEND ros_depends ", libpcl-frontier-sim0 ${exact}")
endif()
# roslaunch for the launch file, the nodelet manager for the nodelet.
set(CPACK_DEBIAN_ROS_PACKAGE_DEPENDS "${ros_depends}, python3-roslaunch, libnodeletlib-tools")
set(CPACK_DEBIAN_ROS_PACKAGE_SUGGESTS "rviz")
set(CPACK_COMPONENT_ROS_DESCRIPTION "ROS pcl_frontier node and nodelet
pcl_frontier finds the frontiers of a sparse point-cloud map as PCL classes.
.
This package holds the ROS 1 package pcl_frontier: pcl_frontier_node and
the nodelet pcl_frontier/FrontierNodelet (scans with tf, or a SLAM map,
in; frontiers, ranked goals, RViz markers and exploration_done out), the
OctoMap baseline node, a launch file and an RViz configuration.")

set(CPACK_DEBIAN_PYTHON_PACKAGE_SECTION python)
set(python_depends "libpcl-frontier0 ${exact}")
if(PCL_FRONTIER_BUILD_SIM)
  string(APPEND python_depends ", libpcl-frontier-sim0 ${exact}")
endif()
if(Python_VERSION_MAJOR AND Python_VERSION_MINOR)
  math(EXPR next_minor "${Python_VERSION_MINOR} + 1")
  string(APPEND python_depends ", python3 (>= ${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}~)"
    ", python3 (<< ${Python_VERSION_MAJOR}.${next_minor})")
endif()
set(CPACK_DEBIAN_PYTHON_PACKAGE_DEPENDS "${python_depends}, python3-numpy")
set(CPACK_COMPONENT_PYTHON_DESCRIPTION "exploration frontiers on point-cloud maps - Python 3 module
pcl_frontier finds the frontiers of a sparse point-cloud map as PCL classes.
.
This package holds the Python 3 module pcl_frontier: numpy arrays of
points in, frontier indices and scores, goals and an incremental map out.")

include(CPack)
