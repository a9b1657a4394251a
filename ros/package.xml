<?xml version="1.0"?>
<package format="2">
  <name>pcl_frontier</name>
  <version>0.1.0</version>
  <description>Exploration frontiers on sparse point-cloud maps (the mean-vector method): a node
    and a nodelet that publish frontier points, ranked goals and the end of exploration.</description>
  <maintainer email="pcl_frontier@example.org">pcl_frontier</maintainer>
  <license>BSD-3-Clause</license>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>tf2_ros</depend>
  <depend>pcl_conversions</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <!-- The move_base action: pcl_frontier_explore sends goals, pcl_frontier_sim_robot serves them. -->
  <depend>actionlib</depend>
  <depend>move_base_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
