<library path="libpcl_frontier_nodelet">
  <class name="pcl_frontier/FrontierNodelet" type="pcl_frontier_ros::FrontierNodelet"
         base_class_type="nodelet::Nodelet">
    <description>pcl_frontier_node as a nodelet: frontiers, ranked goals and exploration_done
      from scans and tf or from a SLAM map.</description>
  </class>
</library>
