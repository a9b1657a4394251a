/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file sim_robot_node.cpp
 *  \brief pcl_frontier_sim_robot: the simulator as a ROS robot that serves move_base
 *  (doc/ros.md). Exits with 1 on a bad parameter.
 */
#include "sim_robot.h"

#include <pcl/console/print.h>

int
main (int argc, char** argv)
{
  ros::init (argc, argv, "pcl_frontier_sim_robot");
  pcl::console::setVerbosityLevel (pcl::console::L_ERROR);
  ros::NodeHandle node, private_node ("~");
  pcl_frontier_ros::SimRobot robot (node, private_node);
  if (!robot.init ())
    return (1);
  robot.run ();
  return (0);
}
