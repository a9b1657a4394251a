<?xml version="1.0"?>
<!-- The whole exploration loop in ROS (doc/ros.md, "The whole loop in ROS"): the simulator as
     the robot (pcl_frontier_sim_robot, on simulated time), pcl_frontier_node on its scans and
     pcl_frontier_explore sending the node's goals to the robot's move_base, until
     exploration_done.
     roscore &
     roslaunch pcl_frontier sim_exploration.launch scenario:=tunnel
     On a mesh:     world:=/path/to/world.ply start:=0,0,1
     Without RViz:  rviz:=false -->
<launch>
  <arg name="scenario" default="tunnel" doc="tunnel, cave, urban, mine or labyrinth"/>
  <arg name="world" default="" doc="a mesh (PLY, OBJ, STL) instead of the scenario; needs start"/>
  <arg name="start" default="" doc="the sensor's start, x,y,z in m (empty: the robot's default)"/>
  <arg name="seed" default="1" doc="seed of the world, the lidar noise and the drift"/>
  <arg name="pose_drift" default="0" doc="odometry drift, m and degrees per sqrt(m) driven"/>
  <arg name="rate_factor" default="10" doc="simulated s per wall s (0: as fast as it can)"/>
  <arg name="goal_tolerance" default="2.0"
       doc="m: a goal on floor not yet mapped moves to the nearest reachable floor this close"/>
  <arg name="scan_on_arrival" default="true"
       doc="the robot also scans on reaching a goal, so the next goal comes from there"/>
  <arg name="view_share" default="0.5"
       doc="the client's view test, as the in-process loop's (0: off); the OS1-64 at 0.6 m"/>
  <arg name="ranking" default="nearest"
       doc="the client's order: nearest (make_plan's path, as the in-process loop) or utility"/>
  <arg name="map_frame" default="map" doc="the frontier node's frame: map (true pose) or odom (drifting)"/>
  <arg name="filter" default="count" doc="the node's filter: count, as the in-process loop's chain"/>
  <arg name="planner_frequency" default="1.0" doc="Hz"/>
  <arg name="progress_timeout" default="30.0" doc="simulated s"/>
  <arg name="threads" default="0" doc="OpenMP threads of the robot and the node (0: all cores)"/>
  <arg name="rviz" default="true"/>

  <!-- Every node follows the robot's /clock. -->
  <param name="use_sim_time" value="true"/>

  <node pkg="pcl_frontier" type="pcl_frontier_sim_robot" name="pcl_frontier_sim_robot"
        output="screen" required="true">
    <param name="scenario" value="$(arg scenario)"/>
    <param if="$(eval world != '')" name="world" value="$(arg world)"/>
    <param if="$(eval start != '')" name="start" value="$(arg start)" type="str"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="pose_drift" value="$(arg pose_drift)"/>
    <param name="rate_factor" value="$(arg rate_factor)"/>
    <param name="goal_tolerance" value="$(arg goal_tolerance)"/>
    <param name="threads" value="$(arg threads)"/>
    <param name="scan_on_arrival" value="$(arg scan_on_arrival)"/>
  </node>

  <node pkg="pcl_frontier" type="pcl_frontier_node" name="pcl_frontier" output="screen"
        required="true">
    <param name="input" value="scan"/>
    <param name="map_frame" value="$(arg map_frame)"/>
    <param name="robot_frame" value="base_link"/>
    <param name="filter" value="$(arg filter)"/>
    <param name="threads" value="$(arg threads)"/>
  </node>

  <node pkg="pcl_frontier" type="pcl_frontier_explore" name="explore" output="screen">
    <param name="robot_base_frame" value="base_link"/>
    <param name="planner_frequency" value="$(arg planner_frequency)"/>
    <param name="progress_timeout" value="$(arg progress_timeout)"/>
    <param name="visualize" value="true"/>
    <param name="view_share" value="$(arg view_share)"/>
    <param name="ranking" value="$(arg ranking)"/>
    <param name="sensor_height" value="0.6"/>
    <param name="min_elevation_deg" value="-22.5"/>
    <param name="max_elevation_deg" value="22.5"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="pcl_frontier_rviz"
        args="-d $(find pcl_frontier)/rviz/sim_exploration.rviz"/>
</launch>
