/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file pcl_frontier_node.cpp
 *  \brief pcl_frontier_node: frontiers and ranked exploration goals from lidar scans and tf, or
 *  from a SLAM map (doc/ros.md). Exits with 1 on a bad parameter.
 */
#include "frontier_node.h"

int
main (int argc, char** argv)
{
  ros::init (argc, argv, "pcl_frontier");
  ros::NodeHandle node, private_node ("~");
  pcl_frontier_ros::FrontierNode frontier_node (node, private_node);
  if (!frontier_node.init ())
    return (1);
  ros::spin ();
  return (0);
}
