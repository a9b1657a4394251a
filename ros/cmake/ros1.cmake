# Debian 12's ROS 1 without catkin. The packages' catkin-generated CMake configs need catkin (and
# nodelet's and rosbag's pull in ROS 2's ament-based pluginlib), so the libraries are found here by
# pkg-config (roscpp, tf2_ros) and by name (rosbag, nodelet, pluginlib, class_loader). Message and
# pcl_conversions headers are header-only, in /usr/include.
#
# Defines PCL_FRONTIER_ROS_FOUND and, when found, the imported targets
#   pcl_frontier_ros::roscpp   roscpp, tf2_ros and the message headers
#   pcl_frontier_ros::rosbag   the rosbag C++ API (writing bags)
#   pcl_frontier_ros::nodelet  nodelet and the pluginlib export macros
set(PCL_FRONTIER_ROS_FOUND FALSE)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(PCL_FRONTIER_ROSCPP QUIET IMPORTED_TARGET roscpp tf2_ros)
endif()
find_path(PCL_FRONTIER_ROS_MSGS_DIR NAMES sensor_msgs/PointCloud2.h geometry_msgs/PoseArray.h
  visualization_msgs/MarkerArray.h std_srvs/Trigger.h pcl_conversions/pcl_conversions.h)
find_path(PCL_FRONTIER_PLUGINLIB_DIR pluginlib/class_list_macros.hpp PATH_SUFFIXES pluginlib)
find_path(PCL_FRONTIER_CLASS_LOADER_DIR class_loader/class_loader.hpp PATH_SUFFIXES class_loader)
find_path(PCL_FRONTIER_AMENT_INDEX_DIR ament_index_cpp/get_resource.hpp PATH_SUFFIXES ament_index_cpp)
find_path(PCL_FRONTIER_RCUTILS_DIR rcutils/logging_macros.h PATH_SUFFIXES rcutils)
find_path(PCL_FRONTIER_RCPPUTILS_DIR rcpputils/shared_library.hpp PATH_SUFFIXES rcpputils)
foreach(lib rosbag rosbag_storage nodeletlib bondcpp class_loader ament_index_cpp rcutils rcpputils
            roslz4 console_bridge)
  string(TOUPPER ${lib} upper)
  find_library(PCL_FRONTIER_${upper}_LIBRARY ${lib})
endforeach()

if(PCL_FRONTIER_ROSCPP_FOUND AND PCL_FRONTIER_ROS_MSGS_DIR AND PCL_FRONTIER_PLUGINLIB_DIR AND
   PCL_FRONTIER_CLASS_LOADER_DIR AND PCL_FRONTIER_AMENT_INDEX_DIR AND PCL_FRONTIER_RCUTILS_DIR AND
   PCL_FRONTIER_RCPPUTILS_DIR AND PCL_FRONTIER_ROSBAG_LIBRARY AND PCL_FRONTIER_ROSBAG_STORAGE_LIBRARY
   AND PCL_FRONTIER_NODELETLIB_LIBRARY AND PCL_FRONTIER_BONDCPP_LIBRARY AND
   PCL_FRONTIER_CLASS_LOADER_LIBRARY AND PCL_FRONTIER_AMENT_INDEX_CPP_LIBRARY AND
   PCL_FRONTIER_RCUTILS_LIBRARY AND PCL_FRONTIER_RCPPUTILS_LIBRARY AND
   PCL_FRONTIER_ROSLZ4_LIBRARY AND PCL_FRONTIER_CONSOLE_BRIDGE_LIBRARY)
  set(PCL_FRONTIER_ROS_FOUND TRUE)
  if(NOT TARGET pcl_frontier_ros::roscpp)
    add_library(pcl_frontier_ros::roscpp INTERFACE IMPORTED)
    target_link_libraries(pcl_frontier_ros::roscpp INTERFACE PkgConfig::PCL_FRONTIER_ROSCPP)
    target_include_directories(pcl_frontier_ros::roscpp SYSTEM INTERFACE ${PCL_FRONTIER_ROS_MSGS_DIR})
    # pluginlib's headers (included by rosbag's and nodelet's) use the ament index and rcutils.
    add_library(pcl_frontier_ros::pluginlib INTERFACE IMPORTED)
    target_include_directories(pcl_frontier_ros::pluginlib SYSTEM INTERFACE
      ${PCL_FRONTIER_PLUGINLIB_DIR} ${PCL_FRONTIER_CLASS_LOADER_DIR} ${PCL_FRONTIER_AMENT_INDEX_DIR}
      ${PCL_FRONTIER_RCUTILS_DIR} ${PCL_FRONTIER_RCPPUTILS_DIR})
    target_link_libraries(pcl_frontier_ros::pluginlib INTERFACE
      ${PCL_FRONTIER_CLASS_LOADER_LIBRARY} ${PCL_FRONTIER_AMENT_INDEX_CPP_LIBRARY}
      ${PCL_FRONTIER_RCPPUTILS_LIBRARY} ${PCL_FRONTIER_RCUTILS_LIBRARY}
      ${PCL_FRONTIER_CONSOLE_BRIDGE_LIBRARY})
    add_library(pcl_frontier_ros::rosbag INTERFACE IMPORTED)
    target_link_libraries(pcl_frontier_ros::rosbag INTERFACE pcl_frontier_ros::roscpp
      pcl_frontier_ros::pluginlib ${PCL_FRONTIER_ROSBAG_LIBRARY} ${PCL_FRONTIER_ROSBAG_STORAGE_LIBRARY}
      ${PCL_FRONTIER_ROSLZ4_LIBRARY})
    add_library(pcl_frontier_ros::nodelet INTERFACE IMPORTED)
    target_link_libraries(pcl_frontier_ros::nodelet INTERFACE pcl_frontier_ros::roscpp
      pcl_frontier_ros::pluginlib ${PCL_FRONTIER_NODELETLIB_LIBRARY} ${PCL_FRONTIER_BONDCPP_LIBRARY})
  endif()
endif()

# The move_base client pcl_frontier_explore: actionlib (pkg-config), move_base_msgs' headers and
# nav_msgs' (move_base's make_plan service, nav_msgs/GetPlan). Defines PCL_FRONTIER_ROS_ACTIONLIB_FOUND and, when found, pcl_frontier_ros::actionlib.
set(PCL_FRONTIER_ROS_ACTIONLIB_FOUND FALSE)
if(PCL_FRONTIER_ROS_FOUND)
  pkg_check_modules(PCL_FRONTIER_ACTIONLIB QUIET IMPORTED_TARGET actionlib)
  find_path(PCL_FRONTIER_MOVE_BASE_MSGS_DIR move_base_msgs/MoveBaseAction.h)
  find_path(PCL_FRONTIER_NAV_MSGS_DIR nav_msgs/GetPlan.h)
  if(PCL_FRONTIER_ACTIONLIB_FOUND AND PCL_FRONTIER_MOVE_BASE_MSGS_DIR AND PCL_FRONTIER_NAV_MSGS_DIR)
    set(PCL_FRONTIER_ROS_ACTIONLIB_FOUND TRUE)
    if(NOT TARGET pcl_frontier_ros::actionlib)
      add_library(pcl_frontier_ros::actionlib INTERFACE IMPORTED)
      target_link_libraries(pcl_frontier_ros::actionlib INTERFACE pcl_frontier_ros::roscpp
        PkgConfig::PCL_FRONTIER_ACTIONLIB)
      target_include_directories(pcl_frontier_ros::actionlib SYSTEM INTERFACE
        ${PCL_FRONTIER_MOVE_BASE_MSGS_DIR} ${PCL_FRONTIER_NAV_MSGS_DIR})
    endif()
  endif()
endif()
