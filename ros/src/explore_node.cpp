/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file explore_node.cpp
 *  \brief pcl_frontier_explore: drives a robot through the move_base action to the goals of
 *  pcl_frontier_node, in place of explore_lite (doc/ros.md). Exits with 1 on a bad parameter.
 */
#include "explore_client.h"

int
main (int argc, char** argv)
{
  ros::init (argc, argv, "pcl_frontier_explore");
  ros::NodeHandle node, private_node ("~");
  pcl_frontier_ros::ExploreClient client (node, private_node);
  if (!client.init ())
    return (1);
  ros::spin ();
  return (0);
}
