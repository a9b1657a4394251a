/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file ground_robot.h
 *  \brief GroundRobot: the size and mobility of a wheeled or tracked ground robot, for the
 *  traversability grid, the planner and the goal poses.
 */
#pragma once

#include <algorithm>
#include <cmath>

namespace pcl_frontier
{
  /** \brief A ground robot's footprint, body height and mobility limits, in metres and degrees
    * (defaults: the method's SubT ground robot). TraversabilityGrid checks them, GridPlanner
    * moves on the cells that pass, and a pose's sensor sits sensor_height above its floor.
    */
  struct GroundRobot
  {
      /** \brief Footprint radius, in metres (default 0.4): the disc around the centre that must
        * be known, free floor. */
      float radius = 0.4f;

      /** \brief Body height, in metres (default 0.8): no map point may lie between floor +
        * max_step and floor + height within the footprint; points higher up (a tunnel's
        * ceiling) do not block. */
      float height = 0.8f;

      /** \brief Largest floor height change between neighbouring cells, in metres (default
        * 0.15): what the robot climbs, and the lowest obstacle. */
      float max_step = 0.15f;

      /** \brief Steepest floor, in degrees (default 30). */
      float max_slope_deg = 30.f;

      /** \brief Height of the lidar above the floor, in metres (default 0.6): a pose's sensor
        * position is its floor point + sensor_height. */
      float sensor_height = 0.6f;

      /** \brief The largest floor height change, in metres, between two floor points \a
        * horizontal metres apart that the robot can drive: a step of max_step, or the rise of a
        * max_slope_deg slope over that distance when it is more (a slope is judged by its
        * gradient, not as a step). */
      inline float
      climbable (float horizontal) const
      {
        return (std::max (
          max_step, horizontal * std::tan (max_slope_deg * static_cast<float> (M_PI) / 180.f)));
      }
  };
} // namespace pcl_frontier
