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

# roslaunch finds a package's programs in lib/<package> under a prefix of CMAKE_PREFIX_PATH.
add_executable(pcl_frontier_node src/pcl_frontier_node.cpp)
target_link_libraries(pcl_frontier_node PRIVATE pcl_frontier_ros_node)
target_compile_options(pcl_frontier_node PRIVATE -Wall -Wextra)
set_target_properties(pcl_frontier_node PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/lib/pcl_frontier
  INSTALL_RPATH "$ORIGIN/../../${CMAKE_INSTALL_LIBDIR}")

# The OctoMap voxel-frontier baseline on the same topics (needs the sim library).
if(TARGET pcl_frontier_sim)
  add_executable(pcl_frontier_voxel_node src/pcl_frontier_voxel_node.cpp)
  target_link_libraries(pcl_frontier_voxel_node PRIVATE pcl_frontier_sim pcl_frontier_ros::roscpp)
  target_compile_options(pcl_frontier_voxel_node PRIVATE -Wall -Wextra)
  set_target_properties(pcl_frontier_voxel_node PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/lib/pcl_frontier
    INSTALL_RPATH "$ORIGIN/../../${CMAKE_INSTALL_LIBDIR}")
  install(TARGETS pcl_frontier_voxel_node RUNTIME DESTINATION lib/pcl_frontier COMPONENT ros)
endif()

# pcl_frontier_explore: the move_base client that drives a robot to the node's goals, in place
# of explore_lite (needs actionlib, move_base_msgs and nav_msgs).
if(PCL_FRONTIER_ROS_ACTIONLIB_FOUND)
  add_executable(pcl_frontier_explore src/explore_node.cpp src/explore_client.cpp
    src/explore_goals.cpp)
  target_link_libraries(pcl_frontier_explore PRIVATE pcl_frontier pcl_frontier_ros::actionlib)
  target_compile_options(pcl_frontier_explore PRIVATE -Wall -Wextra)
  set_target_properties(pcl_frontier_explore PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/lib/pcl_frontier
    INSTALL_RPATH "$ORIGIN/../../${CMAKE_INSTALL_LIBDIR}")
  install(TARGETS pcl_frontier_explore RUNTIME DESTINATION lib/pcl_frontier COMPONENT ros)
else()
  message(WARNING "pcl_frontier_explore needs actionlib, move_base_msgs and nav_msgs "
    "(libactionlib-dev, libmove-base-msgs-dev, libnav-msgs-dev; scripts/install_deps.sh): not built.")
endif()

add_library(pcl_frontier_nodelet MODULE src/pcl_frontier_nodelet.cpp)
target_link_libraries(pcl_frontier_nodelet PRIVATE pcl_frontier_ros_node pcl_frontier_ros::nodelet)
target_compile_options(pcl_frontier_nodelet PRIVATE -Wall -Wextra)
# pluginlib finds lib/libpcl_frontier_nodelet.so (nodelet_plugins.xml) under a prefix of
# CMAKE_PREFIX_PATH: build/ros in the build tree, the install prefix once installed.
set_target_properties(pcl_frontier_nodelet PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/lib)

# pcl_frontier_sim_robot: the simulator as a ROS robot that serves move_base (needs the sim
# library, actionlib, move_base_msgs and nav_msgs).
if(TARGET pcl_frontier_sim AND PCL_FRONTIER_ROS_ACTIONLIB_FOUND)
  add_executable(pcl_frontier_sim_robot src/sim_robot_node.cpp src/sim_robot.cpp)
  target_link_libraries(pcl_frontier_sim_robot PRIVATE pcl_frontier_sim pcl_frontier_ros::actionlib)
  target_compile_options(pcl_frontier_sim_robot PRIVATE -Wall -Wextra)
  set_target_properties(pcl_frontier_sim_robot PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/lib/pcl_frontier
    INSTALL_RPATH "$ORIGIN/../../${CMAKE_INSTALL_LIBDIR}")
  install(TARGETS pcl_frontier_sim_robot RUNTIME DESTINATION lib/pcl_frontier COMPONENT ros)
elseif(TARGET pcl_frontier_sim)
  message(WARNING "pcl_frontier_sim_robot needs actionlib, move_base_msgs and nav_msgs "
    "(libactionlib-dev, libmove-base-msgs-dev, libnav-msgs-dev; scripts/install_deps.sh): not built.")
endif()

# The ROS package folder: package.xml, the plugin description, launch and RViz files, laid out
# in the build tree as in an install (share/pcl_frontier), so the tests run the build.
set(PCL_FRONTIER_ROS_SHARE ${CMAKE_CURRENT_BINARY_DIR}/share/pcl_frontier)
configure_file(package.xml ${PCL_FRONTIER_ROS_SHARE}/package.xml COPYONLY)
configure_file(nodelet_plugins.xml ${PCL_FRONTIER_ROS_SHARE}/nodelet_plugins.xml COPYONLY)
# roslaunch (catkin_find) looks in lib/<package> only under prefixes that hold a .catkin marker,
# as catkin's install spaces do.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/.catkin "")
configure_file(launch/exploration.launch ${PCL_FRONTIER_ROS_SHARE}/launch/exploration.launch COPYONLY)
configure_file(rviz/exploration.rviz ${PCL_FRONTIER_ROS_SHARE}/rviz/exploration.rviz COPYONLY)
# The whole loop in ROS: the sim robot, the node and the move_base client on simulated time.
configure_file(launch/sim_exploration.launch ${PCL_FRONTIER_ROS_SHARE}/launch/sim_exploration.launch
  COPYONLY)
configure_file(rviz/sim_exploration.rviz ${PCL_FRONTIER_ROS_SHARE}/rviz/sim_exploration.rviz
  COPYONLY)

install(TARGETS pcl_frontier_node RUNTIME DESTINATION lib/pcl_frontier COMPONENT ros)
# prefix_only: not in the Debian package, which puts the nodelet where Debian's pluginlib looks
# and needs no marker under /usr (cmake/pcl_frontier_packaging.cmake).
install(TARGETS pcl_frontier_nodelet LIBRARY DESTINATION lib COMPONENT prefix_only)
install(FILES package.xml nodelet_plugins.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/pcl_frontier
  COMPONENT ros)
install(DIRECTORY launch rviz DESTINATION ${CMAKE_INSTALL_DATADIR}/pcl_frontier COMPONENT ros)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/.catkin DESTINATION . COMPONENT prefix_only)

# The node and the nodelet against a real roscore on the simulator's bag (test/test_ros_node.py),
# and an autonomous run's bag read back (test/test_autonomous_bag.py); Debian's /usr/bin/python3
# with rospy, rosbag and numpy.
if(PCL_FRONTIER_BUILD_TESTS AND TARGET pcl_frontier_explore_sim)
  find_program(PCL_FRONTIER_ROSCORE roscore)
  find_program(PCL_FRONTIER_NODELET_MANAGER nodelet PATHS /usr/lib/nodelet NO_DEFAULT_PATH)
  set(PCL_FRONTIER_ROS_PYTHON /usr/bin/python3)
  execute_process(COMMAND ${PCL_FRONTIER_ROS_PYTHON} -c
    "import rospy, rosbag, rosgraph, numpy, std_srvs.srv, sensor_msgs.msg, geometry_msgs.msg, visualization_msgs.msg, tf2_msgs.msg"
    RESULT_VARIABLE python_missing OUTPUT_QUIET ERROR_QUIET)
  if(PCL_FRONTIER_ROSCORE AND PCL_FRONTIER_NODELET_MANAGER AND python_missing EQUAL 0)
    add_test(NAME ros_node_against_roscore
      COMMAND ${PCL_FRONTIER_ROS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test/test_ros_node.py
        --node $<TARGET_FILE:pcl_frontier_node> --nodelet ${PCL_FRONTIER_NODELET_MANAGER}
        --voxel-node $<TARGET_FILE:pcl_frontier_voxel_node>
        --sim $<TARGET_FILE:pcl_frontier_explore_sim> --share ${CMAKE_CURRENT_BINARY_DIR}/share
        --prefix ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(ros_node_against_roscore PROPERTIES TIMEOUT 240 LABELS ros)
    add_test(NAME ros_autonomous_bag
      COMMAND ${PCL_FRONTIER_ROS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test/test_autonomous_bag.py
        --sim $<TARGET_FILE:pcl_frontier_explore_sim>)
    set_tests_properties(ros_autonomous_bag PROPERTIES TIMEOUT 300 LABELS ros)
    add_test(NAME ros_launch_file
      COMMAND ${PCL_FRONTIER_ROS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test/test_launch_file.py
        $<TARGET_FILE:pcl_frontier_node> ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(ros_launch_file PROPERTIES LABELS ros)
    # pcl_frontier_explore against a scripted move_base server, and the node's latched outputs.
    execute_process(COMMAND ${PCL_FRONTIER_ROS_PYTHON} -c
      "import actionlib, move_base_msgs.msg, nav_msgs.srv, rosgraph_msgs.msg"
      RESULT_VARIABLE actionlib_missing OUTPUT_QUIET ERROR_QUIET)
    if(TARGET pcl_frontier_explore AND actionlib_missing EQUAL 0)
      add_test(NAME ros_explore_against_roscore
        COMMAND ${PCL_FRONTIER_ROS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test/test_explore.py
          --node $<TARGET_FILE:pcl_frontier_node> --explore $<TARGET_FILE:pcl_frontier_explore>)
      set_tests_properties(ros_explore_against_roscore PROPERTIES TIMEOUT 120 LABELS ros)
      # The whole loop (sim_exploration.launch) against the in-process loop on a small world.
      if(TARGET pcl_frontier_sim_robot)
        add_test(NAME ros_loop_against_in_process
          COMMAND ${PCL_FRONTIER_ROS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test/test_ros_loop.py
            --sim $<TARGET_FILE:pcl_frontier_explore_sim> --prefix ${CMAKE_CURRENT_BINARY_DIR}
            --rate-factor 5)
        # Alone and at 5x real time: the nodes compute in wall time while the robot's clock runs
        # on, so other tests beside it would make the loop lag its clock.
        set_tests_properties(ros_loop_against_in_process PROPERTIES TIMEOUT 180 LABELS ros
          RUN_SERIAL TRUE)
      endif()
    else()
      message(WARNING "The test of pcl_frontier_explore needs python3-actionlib, "
        "python3-move-base-msgs, python3-nav-msgs and python3-rosgraph-msgs "
        "(scripts/install_deps.sh): not added.")
    endif()
  else()
    message(WARNING "The ROS tests need roscore (python3-roslaunch), /usr/lib/nodelet/nodelet "
      "(libnodeletlib-tools) and /usr/bin/python3 with rospy, rosbag, numpy and the message "
      "modules (scripts/install_deps.sh): not added.")
  endif()
endif()

# pcl_frontier_sim_robot against a real roscore (test/test_sim_robot.py): clock, tf, scans and
# the move_base action (python3-actionlib, python3-move-base-msgs).
if(PCL_FRONTIER_BUILD_TESTS AND TARGET pcl_frontier_sim_robot)
  find_program(PCL_FRONTIER_ROSCORE roscore)
  execute_process(COMMAND /usr/bin/python3 -c
    "import rospy, rosgraph, actionlib, move_base_msgs.msg, nav_msgs.srv, std_srvs.srv, sensor_msgs.msg, tf2_msgs.msg, rosgraph_msgs.msg"
    RESULT_VARIABLE sim_robot_python_missing OUTPUT_QUIET ERROR_QUIET)
  if(PCL_FRONTIER_ROSCORE AND sim_robot_python_missing EQUAL 0)
    add_test(NAME ros_sim_robot
      COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test/test_sim_robot.py
        --robot $<TARGET_FILE:pcl_frontier_sim_robot>)
    set_tests_properties(ros_sim_robot PROPERTIES TIMEOUT 240 LABELS ros)
  else()
    message(WARNING "The sim robot's test needs roscore and /usr/bin/python3 with rospy, "
      "actionlib, move_base_msgs and nav_msgs (scripts/install_deps.sh): not added.")
  endif()
endif()
