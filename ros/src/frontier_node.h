/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file frontier_node.h
 *  \brief FrontierNode: the ROS 1 layer of pcl_frontier_node and its nodelet. It converts
 *  messages, tf and parameters for a pcl_frontier::FrontierExplorer, which holds all the logic.
 */
#pragma once

#include <pcl_frontier/common/parse.h>
#include <pcl_frontier/exploration/frontier_explorer.h>

#include <geometry_msgs/PointStamped.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <memory>
#include <mutex>
#include <string>

namespace pcl_frontier_ros
{
  /** \brief What the node maps: its ~input. */
  enum class NodeInput
  {
    /** The scans of `scan`, placed with tf ("scan"). */
    Scan,
    /** A SLAM map from `map_cloud_in` ("map"). */
    Map
  };

  /** \brief The names of ~input. */
  constexpr pcl_frontier::parse::EnumName<NodeInput> kInputNames[] = {{NodeInput::Scan, "scan"},
                                                                      {NodeInput::Map, "map"}};

  /** \brief The names of ~map_cloud_mode. */
  constexpr pcl_frontier::parse::EnumName<pcl_frontier::FrontierExplorer::MapUpdate>
    kMapCloudModeNames[] = {{pcl_frontier::FrontierExplorer::MapUpdate::Whole, "whole"},
                            {pcl_frontier::FrontierExplorer::MapUpdate::NewPoints, "new"}};

  /** \brief The node's settings beyond the library's (pcl_frontier::ExplorerParameters). */
  struct NodeParameters
  {
      /** \brief ~input: scan (build the map from `scan` and tf; default) or map (take a SLAM map
        * from `map_cloud_in`). */
      NodeInput input = NodeInput::Scan;
      /** \brief ~map_cloud_mode: whole (each `map_cloud_in` message is the whole map; default) or
        * new (only the points the SLAM map added). */
      pcl_frontier::FrontierExplorer::MapUpdate map_cloud_mode =
        pcl_frontier::FrontierExplorer::MapUpdate::Whole;
      /** \brief ~map_frame: the frame of the map and of every output (default map). */
      std::string map_frame = "map";
      /** \brief ~robot_frame: the robot's frame, whose position ranks the goals (default
        * base_link). */
      std::string robot_frame = "base_link";
      /** \brief ~map_publish_period: the least time between two `map_cloud` messages, in seconds
        * (default 1; 0 publishes after every input). */
      double map_publish_period = 1.0;
      /** \brief ~tf_timeout: how long a scan waits for its sensor pose, in seconds (default 0.2). */
      double tf_timeout = 0.2;
  };

  /** \brief FrontierNode subscribes `scan` (or `map_cloud_in`) and `blacklist_point`, publishes
    * `map_cloud`, `frontiers`, `goals`, `goal`, `goal_markers` and `exploration_done`, and offers
    * the private services ~start, ~stop and ~clear_blacklist (doc/ros.md). Topics resolve in
    * the node handle's namespace, services and parameters in the private one. */
  class FrontierNode
  {
    public:
      /** \brief A node on \a node (topics) and \a private_node (parameters, services); nothing is
        * advertised or subscribed before init(). */
      FrontierNode (const ros::NodeHandle& node, const ros::NodeHandle& private_node);

      /** \brief Read and check the parameters, then advertise and subscribe.
        * \return false after a ROS_ERROR naming the first bad parameter and its value */
      bool
      init ();

    private:
      /** \brief Read the private parameters; false after a ROS_ERROR. */
      bool
      readParameters ();

      void
      scanCallback (const sensor_msgs::PointCloud2ConstPtr& msg);

      void
      mapCallback (const sensor_msgs::PointCloud2ConstPtr& msg);

      void
      blacklistCallback (const geometry_msgs::PointStampedConstPtr& msg);

      bool
      start (std_srvs::Trigger::Request& request, std_srvs::Trigger::Response& response);

      bool
      stop (std_srvs::Trigger::Request& request, std_srvs::Trigger::Response& response);

      bool
      clearBlacklist (std_srvs::Trigger::Request& request, std_srvs::Trigger::Response& response);

      /** \brief The transform from \a frame to the map frame at \a stamp; false after a throttled
        * warning when tf has none within the timeout. */
      bool
      lookUp (const std::string& frame, const ros::Time& stamp, Eigen::Affine3f& pose,
              const char* what);

      /** \brief Update the robot position from tf (the last known one when tf has none). */
      void
      updateRobotPosition (const ros::Time& stamp);

      /** \brief Compute the goals and publish every output, stamped \a stamp (when running). */
      void
      publishResults (const ros::Time& stamp);

      void
      publishFrontiers (const std_msgs::Header& header);

      void
      publishGoals (const std_msgs::Header& header);

      ros::NodeHandle node_, private_node_;
      NodeParameters parameters_;
      pcl_frontier::FrontierExplorer explorer_;
      std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
      std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
      ros::Subscriber input_subscriber_, blacklist_subscriber_;
      ros::Publisher map_publisher_, frontiers_publisher_, goals_publisher_, goal_publisher_,
        markers_publisher_, done_publisher_;
      ros::ServiceServer start_service_, stop_service_, clear_service_;
      /** \brief Serialises the callbacks (a nodelet manager may run them on several threads). */
      std::mutex mutex_;
      bool running_ = true;
      ros::Time last_stamp_;
      ros::WallTime last_map_publish_;
      bool map_published_ = false;
  };
} // namespace pcl_frontier_ros
