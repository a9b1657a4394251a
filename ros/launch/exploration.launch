<?xml version="1.0"?>
<!-- pcl_frontier_node: frontiers and ranked exploration goals (doc/ros.md).
     On a lidar:    roslaunch pcl_frontier exploration.launch scan:=/os_cloud_node/points
     On a SLAM map: roslaunch pcl_frontier exploration.launch input:=map map_cloud_in:=/lio_sam/mapping/map_global
     Without RViz:  rviz:=false -->
<launch>
  <arg name="ns" default="/" doc="namespace of the node's topics"/>
  <arg name="input" default="scan" doc="scan: map the scans with tf; map: take a SLAM map"/>
  <arg name="scan" default="scan" doc="the lidar's PointCloud2 topic (input:=scan)"/>
  <arg name="map_cloud_in" default="map_cloud_in" doc="the SLAM map's PointCloud2 topic (input:=map)"/>
  <arg name="map_cloud_mode" default="whole" doc="whole: each map message is the whole map; new: only new points"/>
  <arg name="map_frame" default="map"/>
  <arg name="robot_frame" default="base_link"/>
  <arg name="mpd" default="0.1" doc="minimal point distance MPD, m"/>
  <arg name="radius" default="0.35" doc="local neighbourhood radius LNR, m"/>
  <arg name="threshold" default="0.22" doc="score threshold T"/>
  <arg name="filter" default="plane_projection" doc="none, count, plane_distance, plane_projection or a chain a,b"/>
  <arg name="min_cluster_size" default="10" doc="points"/>
  <arg name="standoff" default="1.0" doc="goal distance beyond its cluster, m"/>
  <arg name="blacklist_radius" default="1.0" doc="m"/>
  <arg name="map_publish_period" default="1.0" doc="s"/>
  <arg name="threads" default="0" doc="0: all cores"/>
  <arg name="rviz" default="true"/>
  <arg name="voxel_baseline" default="false" doc="also run the OctoMap voxel-frontier baseline, in namespace voxel"/>

  <arg name="manager" default="" doc="a nodelet manager to load the nodelet into (empty: run pcl_frontier_node)"/>

  <group ns="$(arg ns)">
    <!-- The parameters of the node or nodelet named pcl_frontier. -->
    <group ns="pcl_frontier">
      <param name="input" value="$(arg input)"/>
      <param name="map_cloud_mode" value="$(arg map_cloud_mode)"/>
      <param name="map_frame" value="$(arg map_frame)"/>
      <param name="robot_frame" value="$(arg robot_frame)"/>
      <param name="mpd" value="$(arg mpd)"/>
      <param name="radius" value="$(arg radius)"/>
      <param name="threshold" value="$(arg threshold)"/>
      <param name="filter" value="$(arg filter)"/>
      <param name="min_cluster_size" value="$(arg min_cluster_size)"/>
      <param name="standoff" value="$(arg standoff)"/>
      <param name="blacklist_radius" value="$(arg blacklist_radius)"/>
      <param name="map_publish_period" value="$(arg map_publish_period)"/>
      <param name="threads" value="$(arg threads)"/>
    </group>
    <node if="$(eval manager == '')" pkg="pcl_frontier" type="pcl_frontier_node"
          name="pcl_frontier" output="screen" required="true">
      <remap from="scan" to="$(arg scan)"/>
      <remap from="map_cloud_in" to="$(arg map_cloud_in)"/>
    </node>
    <node unless="$(eval manager == '')" pkg="nodelet" type="nodelet" name="pcl_frontier"
          args="load pcl_frontier/FrontierNodelet $(arg manager)" output="screen">
      <remap from="scan" to="$(arg scan)"/>
      <remap from="map_cloud_in" to="$(arg map_cloud_in)"/>
    </node>
    <node if="$(arg voxel_baseline)" ns="voxel" pkg="pcl_frontier" type="pcl_frontier_voxel_node"
          name="pcl_frontier_voxel" output="screen">
      <remap from="scan" to="$(arg scan)"/>
      <param name="map_frame" value="$(arg map_frame)"/>
    </node>
  </group>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="pcl_frontier_rviz"
        args="-d $(find pcl_frontier)/rviz/exploration.rviz"/>
</launch>
