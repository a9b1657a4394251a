/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file moving_placement.h
 *  \brief placeMovingObjects: walking people and a door along a procedural world's main route
 *  (part of the pcl_frontier::sim library).
 */
#pragma once

#include <pcl_frontier/sim/world.h>

namespace pcl_frontier
{
  /** \brief Where placeMovingObjects puts people and a door, in metres along the centre line's
    * main route from node 0 (the start). */
  struct MovingPlacement
  {
      /** \brief Number of walking people (default 0). */
      unsigned int people = 0;
      /** \brief Where the first person's stretch begins, in metres (default 4). */
      double people_start = 4.0;
      /** \brief Length of each person's stretch, walked back and forth, in metres (default 8). */
      double people_stretch = 8.0;
      /** \brief Distance between the starts of consecutive people's stretches, in metres
        * (default 6). */
      double people_spacing = 6.0;
      /** \brief Put a door across the main route (default false). */
      bool door = false;
      /** \brief Where the door stands, in metres (default 20). */
      double door_distance = 20.0;
      /** \brief Time from which the door is open, in seconds (default 60). */
      double door_open_time = 60.0;
      /** \brief The person's cylinder: its defaults (WalkingPerson). */
      WalkingPerson person;
  };

  /** \brief Add walking people and a door to \a world's moving objects, on its main route
    * (CentreLine::main_route; the longest path from node 0 when empty). Each person walks the
    * floor beneath its stretch of the route (the floor found by a ray cast down from the
    * centre line); person k's stretch starts people_start + k people_spacing metres along the
    * route, cut at the route's end. The door is a panel normal to the route at door_distance
    * (its normal along the route, away from the start),
    * spanning the passage's cross-section there (rays cast sideways, up and down from the
    * centre line) plus 0.3 m on each side, so that it closes the passage.
    * \return false (PCL_ERROR) when the world has no main route, a stretch or the door lies
    * beyond its end, or no floor is found under the route */
  bool
  placeMovingObjects (World& world, const MovingPlacement& placement);
} // namespace pcl_frontier
