/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file goal_pose.h
 *  \brief GoalPose: an exploration goal as a pose a ground robot can stand at (the output of
 *  GoalPoseFinder).
 */
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <limits>

namespace pcl_frontier
{
  /** \brief A frontier cluster's goal turned into a standing pose: a traversable floor cell that
    * the planner reaches from the robot, and the yaw that faces the cluster. Positions are in the
    * map frame, in metres; a 3-vector needs no alignment, so std::vector<GoalPose> is safe.
    */
  struct GoalPose
  {
      /** \brief The floor point the robot stands on: a traversable cell's centre, z its floor
        * height (the sensor is GroundRobot::sensor_height above it). */
      Eigen::Vector3f position = Eigen::Vector3f::Zero ();

      /** \brief The heading, in radians in [-pi, pi]: towards the cluster's centroid
        * (atan2), or the cluster's heading when the pose lies under the centroid. */
      float yaw = 0.f;

      /** \brief The planner's path length from the robot to the pose, in metres. */
      float path_cost = std::numeric_limits<float>::infinity ();

      /** \brief size_weight * cluster size - distance_weight * path_cost (GoalPoseFinder's
        * weights, by default FrontierClustering's). */
      float utility = 0.f;

      /** \brief The index of the cluster the pose came from, in the clusters given to
        * GoalPoseFinder::compute. */
      std::size_t cluster = 0;
  };
} // namespace pcl_frontier
