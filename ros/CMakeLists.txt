# The ROS 1 front end: pcl_frontier_node, the nodelet pcl_frontier/FrontierNodelet, the launch
# file and the tests against a real roscore. Plain CMake on Debian's ROS (no catkin workspace).

# The ROS layer, shared by the node and the nodelet: messages, tf and parameters only.
add_library(pcl_frontier_ros_node STATIC src/frontier_node.cpp)
target_link_libraries(pcl_frontier_ros_node PUBLIC pcl_frontier pcl_frontier_ros::roscpp)
set_target_properties(pcl_frontier_ros_node PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(pcl_frontier_ros_node PRIVATE -Wall -Wextra)
if(OpenMP_CXX_FOUND)
  target_link_libraries(pcl_frontier_ros_node PUBLIC OpenMP::OpenMP_CXX)
endif()

add_executable(pcl_frontier_node src/pcl_frontier_node.cpp)
target_link_libraries(pcl_frontier_node PRIVATE pcl_frontier_ros_node)
target_compile_options(pcl_frontier_node PRIVATE -Wall -Wextra)

add_library(pcl_frontier_nodelet MODULE src/pcl_frontier_nodelet.cpp)
target_link_libraries(pcl_frontier_nodelet PRIVATE pcl_frontier_ros_node pcl_frontier_ros::nodelet)
target_compile_options(pcl_frontier_nodelet PRIVATE -Wall -Wextra)
# pluginlib finds lib/libpcl_frontier_nodelet.so (nodelet_plugins.xml) under a prefix of
# CMAKE_PREFIX_PATH: build/ros in the build tree, the install prefix once installed.
set_target_properties(pcl_frontier_nodelet PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/lib)

# The ROS package folder: package.xml, the plugin description, launch and RViz files, laid out
# in the build tree as in an install (share/pcl_frontier), so the tests run the build.
set(PCL_FRONTIER_ROS_SHARE ${CMAKE_CURRENT_BINARY_DIR}/share/pcl_frontier)
configure_file(package.xml ${PCL_FRONTIER_ROS_SHARE}/package.xml COPYONLY)
configure_file(nodelet_plugins.xml ${PCL_FRONTIER_ROS_SHARE}/nodelet_plugins.xml COPYONLY)

install(TARGETS pcl_frontier_node RUNTIME DESTINATION ${CMAKE_INSTALL_LIBDIR}/pcl_frontier)
install(TARGETS pcl_frontier_nodelet LIBRARY DESTINATION lib)
install(FILES package.xml nodelet_plugins.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/pcl_frontier)
install(DIRECTORY launch rviz DESTINATION ${CMAKE_INSTALL_DATADIR}/pcl_frontier)
