/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file pcl_frontier_voxel_node.cpp
 *  \brief pcl_frontier_voxel_node: the OctoMap voxel-frontier baseline (VoxelFrontierDetector)
 *  on pcl_frontier_node's topics, `scan` in and `frontiers` out, to compare the two methods
 *  live (doc/ros.md). Exits with 1 on a bad parameter.
 */
#include "ros_helpers.h"

#include <pcl_frontier/evaluation/voxel_frontier_detector.h>
#include <pcl_frontier/filters/frontier_defaults.h>

#include <pcl_conversions/pcl_conversions.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_ros/transform_listener.h>

#include <pcl/common/transforms.h>
#include <pcl/filters/voxel_grid.h>

#include <cmath>

namespace
{
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;

  /** \brief The node's parameters. */
  struct VoxelNodeParameters
  {
      /** \brief ~resolution: the OctoMap voxel edge, m (default MPD,
        * FrontierDefaults::min_point_distance = 0.1, like for like with the point-cloud map). */
      double resolution = pcl_frontier::FrontierDefaults::min_point_distance;
      /** \brief ~voxel_leaf: the scans' VoxelGrid leaf, m (default MPD, 0.1). */
      double voxel_leaf = pcl_frontier::FrontierDefaults::min_point_distance;
      /** \brief ~max_range: longest ray inserted, m (default -1: no limit). */
      double max_range = -1.0;
      /** \brief ~map_frame: the map's frame (default map). */
      std::string map_frame = "map";
      /** \brief ~tf_timeout: how long a scan waits for its pose, s (default 0.2). */
      double tf_timeout = 0.2;
  };

  bool
  readParameters (const ros::NodeHandle& n, VoxelNodeParameters& p)
  {
    using pcl_frontier_ros::readNumber;
    if (!readNumber (n, "resolution", p.resolution) ||
        !readNumber (n, "voxel_leaf", p.voxel_leaf) || !readNumber (n, "max_range", p.max_range) ||
        !pcl_frontier_ros::readString (n, "map_frame", p.map_frame) ||
        !readNumber (n, "tf_timeout", p.tf_timeout))
      return (false);
    const auto bad = [&n] (const char* name, double value, const char* rule)
    {
      ROS_ERROR ("pcl_frontier: parameter %s/%s = %g: %s.", n.getNamespace ().c_str (), name, value,
                 rule);
      return (false);
    };
    if (!(p.resolution > 0.0) || !std::isfinite (p.resolution))
      return (bad ("resolution", p.resolution, "must be a finite length > 0 m"));
    if (!(p.voxel_leaf > 0.0) || !std::isfinite (p.voxel_leaf))
      return (bad ("voxel_leaf", p.voxel_leaf, "must be a finite length > 0 m"));
    if (!std::isfinite (p.max_range))
      return (bad ("max_range", p.max_range, "must be finite (<= 0: no limit)"));
    if (!(p.tf_timeout >= 0.0) || !std::isfinite (p.tf_timeout))
      return (bad ("tf_timeout", p.tf_timeout, "must be a finite time >= 0 s"));
    return (true);
  }

  /** \brief Scans in, the voxel frontiers of the OctoMap out. */
  class VoxelNode
  {
    public:
      VoxelNode (const ros::NodeHandle& node, const VoxelNodeParameters& parameters)
        : node_ (node), parameters_ (parameters), listener_ (buffer_, node_)
      {
        voxels_.setResolution (parameters_.resolution);
        voxels_.setMaxRange (parameters_.max_range);
        publisher_ = node_.advertise<sensor_msgs::PointCloud2> ("frontiers", 1);
        subscriber_ = node_.subscribe ("scan", 10, &VoxelNode::scanCallback, this);
      }

    private:
      void
      scanCallback (const sensor_msgs::PointCloud2ConstPtr& msg)
      {
        Eigen::Affine3f pose;
        if (!pcl_frontier_ros::lookUpPose (buffer_, parameters_.map_frame, msg->header.frame_id,
                                           msg->header.stamp, parameters_.tf_timeout, pose,
                                           "scan (skipped)"))
          return;
        // The chain of ExplorationSimulation: VoxelGrid in the sensor frame, then OctoMap.
        Cloud::Ptr scan (new Cloud);
        pcl::fromROSMsg (*msg, *scan);
        scan->is_dense = false;
        Cloud filtered, world;
        pcl::VoxelGrid<pcl::PointXYZ> grid;
        const auto leaf = static_cast<float> (parameters_.voxel_leaf);
        grid.setLeafSize (leaf, leaf, leaf);
        grid.setInputCloud (scan);
        grid.filter (filtered);
        pcl::transformPointCloud (filtered, world, pose);
        voxels_.insert (world, Eigen::Vector3f (pose.translation ()));
        Cloud frontiers;
        voxels_.getFrontierCloud (frontiers);
        sensor_msgs::PointCloud2 out;
        pcl::toROSMsg (frontiers, out);
        out.header.frame_id = parameters_.map_frame;
        out.header.stamp = msg->header.stamp;
        publisher_.publish (out);
      }

      ros::NodeHandle node_;
      VoxelNodeParameters parameters_;
      tf2_ros::Buffer buffer_;
      tf2_ros::TransformListener listener_;
      pcl_frontier::VoxelFrontierDetector<pcl::PointXYZ> voxels_;
      ros::Publisher publisher_;
      ros::Subscriber subscriber_;
  };
} // namespace

int
main (int argc, char** argv)
{
  ros::init (argc, argv, "pcl_frontier_voxel");
  ros::NodeHandle node, private_node ("~");
  VoxelNodeParameters parameters;
  if (!readParameters (private_node, parameters))
    return (1);
  VoxelNode voxel_node (node, parameters);
  ROS_INFO ("pcl_frontier_voxel: OctoMap voxel frontiers of %s in frame %s (resolution %g m).",
            node.resolveName ("scan").c_str (), parameters.map_frame.c_str (),
            parameters.resolution);
  ros::spin ();
  return (0);
}
