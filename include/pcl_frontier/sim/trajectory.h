/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file trajectory.h
 *  \brief Sensor trajectories for the lidar simulator: read from a CSV file, or generated along
 *  a world's centre line (part of the pcl_frontier::sim library).
 */
#pragma once

#include <pcl_frontier/sim/world.h>

#include <Eigen/Geometry>
#include <Eigen/StdVector>

#include <string>
#include <vector>

namespace pcl_frontier
{
  /** \brief A sequence of sensor poses (sensor frame to world frame). */
  using PoseVector = std::vector<Eigen::Affine3f, Eigen::aligned_allocator<Eigen::Affine3f> >;

  /** \brief Which passages a centre-line trajectory drives through. */
  enum class Route
  {
    /** Only the centre line's main route (the trunk, the corridors): the side passages stay
      * unexplored openings (the default). */
    MainRoute,
    /** Every edge once, depth first from node 0; between the end of one branch and the start of
      * the next the sensor jumps (no scans on the way back through explored passages). */
    AllEdges
  };

  /** \brief Read poses from a CSV file, one `x,y,z,qw,qx,qy,qz` per line (metres, unit or
    * non-unit quaternion, normalised here). Empty lines and lines starting with '#' are skipped,
    * and so is a first line that is not numeric (a header). False with a PCL_ERROR naming the
    * file and line on anything else: a wrong field count, a non-number, a zero quaternion, no
    * pose at all. */
  bool
  loadTrajectory (const std::string& file, PoseVector& poses);

  /** \brief Write \a poses as `x,y,z,qw,qx,qy,qz` lines (the format loadTrajectory reads). */
  bool
  saveTrajectory (const std::string& file, const PoseVector& poses);

  /** \brief Poses every \a step metres along \a centre_line (\a route), each looking along the
    * direction of travel with a level sensor (x forward, z up). Empty with a PCL_ERROR when the
    * step is not positive or the centre line has no edge. */
  PoseVector
  centreLineTrajectory (const CentreLine& centre_line, double step, Route route = Route::MainRoute);
} // namespace pcl_frontier
