<?xml version="1.0"?>
<!-- pcl_frontier_node: frontiers and ranked exploration goals (doc/ros.md).
     On a lidar:    roslaunch pcl_frontier exploration.launch scan:=/os_cloud_node/points
     On a SLAM map: roslaunch pcl_frontier exploration.launch input:=map map_cloud_in:=/lio_sam/mapping/map_global
     Without RViz:  rviz:=false -->
<launch>
  <arg name="ns" default="/" doc="namespace of the node's topics"/>
  <!-- The node's parameters: an empty value leaves the parameter unset, so that the node uses
       its own default (pcl_frontier::FrontierDefaults and ExplorerParameters; doc/ros.md). -->
  <arg name="input" default="" doc="scan: map the scans with tf; map: take a SLAM map"/>
  <arg name="scan" default="scan" doc="the lidar's PointCloud2 topic (input:=scan)"/>
  <arg name="map_cloud_in" default="map_cloud_in" doc="the SLAM map's PointCloud2 topic (input:=map)"/>
  <arg name="map_cloud_mode" default="" doc="whole: each map message is the whole map; new: only new points"/>
  <arg name="map_frame" default=""/>
  <arg name="robot_frame" default=""/>
  <arg name="mpd" default="" doc="minimal point distance MPD, m"/>
  <arg name="radius" default="" doc="local neighbourhood radius LNR, m"/>
  <arg name="threshold" default="" doc="score threshold T"/>
  <arg name="filter" default="" doc="none, count, plane_distance, plane_projection, hole or a chain a,b"/>
  <arg name="min_cluster_size" default="" doc="points"/>
  <arg name="standoff" default="" doc="goal distance beyond its cluster, m"/>
  <arg name="blacklist_radius" default="" doc="m"/>
  <arg name="map_publish_period" default="" doc="s"/>
  <arg name="threads" default="" doc="0: all cores"/>
  <arg name="rviz" default="true"/>
  <arg name="voxel_baseline" default="false" doc="also run the OctoMap voxel-frontier baseline, in namespace voxel"/>

  <arg name="manager" default="" doc="a nodelet manager to load the nodelet into (empty: run pcl_frontier_node)"/>

  <group ns="$(arg ns)">
    <!-- The parameters of the node or nodelet named pcl_frontier. -->
    <group ns="pcl_frontier">
      <param if="$(eval input != '')" name="input" value="$(arg input)"/>
      <param if="$(eval map_cloud_mode != '')" name="map_cloud_mode" value="$(arg map_cloud_mode)"/>
      <param if="$(eval map_frame != '')" name="map_frame" value="$(arg map_frame)"/>
      <param if="$(eval robot_frame != '')" name="robot_frame" value="$(arg robot_frame)"/>
      <param if="$(eval mpd != '')" name="mpd" value="$(arg mpd)"/>
      <param if="$(eval radius != '')" name="radius" value="$(arg radius)"/>
      <param if="$(eval threshold != '')" name="threshold" value="$(arg threshold)"/>
      <param if="$(eval filter != '')" name="filter" value="$(arg filter)"/>
      <param if="$(eval min_cluster_size != '')" name="min_cluster_size" value="$(arg min_cluster_size)"/>
      <param if="$(eval standoff != '')" name="standoff" value="$(arg standoff)"/>
      <param if="$(eval blacklist_radius != '')" name="blacklist_radius" value="$(arg blacklist_radius)"/>
      <param if="$(eval map_publish_period != '')" name="map_publish_period" value="$(arg map_publish_period)"/>
      <param if="$(eval threads != '')" name="threads" value="$(arg threads)"/>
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
      <param if="$(eval map_frame != '')" name="map_frame" value="$(arg map_frame)"/>
    </node>
  </group>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="pcl_frontier_rviz"
        args="-d $(find pcl_frontier)/rviz/exploration.rviz"/>
</launch>
