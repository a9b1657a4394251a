/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_frontier/filters/plane_distance_filter.h>
#include <pcl_frontier/filters/impl/frontier_filter.hpp>

#include <cmath>

template <typename PointT> bool
pcl_frontier::PlaneDistanceFilter<PointT>::isFrontier (NeighbourhoodStatistics& stats,
                                                       const FrontierParameters&) const
{
  stats.fitPlane ();
  return (stats.planeDistance () <= plane_distance_threshold_);
}

template <typename PointT> bool
pcl_frontier::PlaneDistanceFilter<PointT>::checkOwnParameters (const FrontierParameters&) const
{
  if (!(plane_distance_threshold_ > 0.0) || !std::isfinite (plane_distance_threshold_))
  {
    PCL_ERROR ("[pcl_frontier::%s::filter] Invalid plane distance threshold T_f = %g m: it must "
               "be positive and finite.\n", filter_name_.c_str (), plane_distance_threshold_);
    return (false);
  }
  return (true);
}

#define PCL_INSTANTIATE_PlaneDistanceFilter(T) \
  template class PCL_EXPORTS pcl_frontier::PlaneDistanceFilter<T>;
