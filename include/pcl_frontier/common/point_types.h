/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file point_types.h
 *  \brief Point types of pcl_frontier: the per-point output of the mean-vector method.
 */
#pragma once

#include <pcl/pcl_macros.h>
#include <pcl/point_types.h>
#include <pcl/register_point_struct.h>

#include <cstdint>
#include <ostream>

/** \brief The point types the library is compiled for (PCL_INSTANTIATE sequence). Any other
  * type with x, y, z works header-only when PCL_NO_PRECOMPILE is defined, as in PCL. */
// clang-format off
#define PCL_FRONTIER_XYZ_POINT_TYPES \
  (pcl::PointXYZ)(pcl::PointXYZI)(pcl::PointXYZRGB)(pcl::PointXYZRGBA)(pcl::PointNormal) \
  (pcl::PointXYZINormal)
// clang-format on

namespace pcl_frontier
{
  /** \brief What the mean-vector method says about one point of a map.
    *
    * P_t is the point, P_m the mean of the points within the local neighbourhood radius LNR
    * (P_t itself included).
    * - \a score: ||P_t - P_m|| / LNR, dimensionless, in [0, 1); NaN where P_t is not finite.
    * - \a neighbours: the number of map points within LNR of P_t, P_t included (0 where P_t is
    *   not finite).
    * - \a direction_x, \a direction_y, \a direction_z: the unit vector from P_m towards P_t, which
    *   on a frontier points out of the explored surface, towards unexplored space; zero where it
    *   is undefined (P_t equal to P_m, or no neighbours).
    */
  struct FrontierScore
  {
      float score;
      std::uint32_t neighbours;
      float direction_x;
      float direction_y;
      float direction_z;
  };

  inline std::ostream&
  operator<< (std::ostream& os, const FrontierScore& p)
  {
    return os << "(" << p.score << " " << p.neighbours << " " << p.direction_x << " "
              << p.direction_y << " " << p.direction_z << ")";
  }
} // namespace pcl_frontier

// One field a line, as PCL registers its own types.
// clang-format off
POINT_CLOUD_REGISTER_POINT_STRUCT (pcl_frontier::FrontierScore,
                                   (float, score, score)
                                   (std::uint32_t, neighbours, neighbours)
                                   (float, direction_x, direction_x)
                                   (float, direction_y, direction_y)
                                   (float, direction_z, direction_z))
// clang-format on
