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
set(PCL_FRONTIER_PC_REQUIRES
  "pcl_common pcl_kdtree pcl_search pcl_features pcl_filters pcl_io pcl_segmentation")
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
