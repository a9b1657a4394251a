/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_frontier/filters/plane_projection_filter.h>
#include <pcl_frontier/filters/impl/frontier_filter.hpp>

template <typename PointT> bool
pcl_frontier::PlaneProjectionFilter<PointT>::isFrontier (NeighbourhoodStatistics& stats,
                                                         const FrontierParameters& params) const
{
  stats.fitPlane ();
  return (stats.projectedScore (params.radius) > projected_threshold_);
}

template <typename PointT> bool
pcl_frontier::PlaneProjectionFilter<PointT>::checkOwnParameters (const FrontierParameters&) const
{
  if (!(projected_threshold_ > 0.0 && projected_threshold_ < 1.0))
  {
    PCL_ERROR ("[pcl_frontier::%s::filter] Invalid projected threshold T_p = %g: it must lie in "
               "(0, 1).\n", filter_name_.c_str (), projected_threshold_);
    return (false);
  }
  return (true);
}

#define PCL_INSTANTIATE_PlaneProjectionFilter(T) \
  template class PCL_EXPORTS pcl_frontier::PlaneProjectionFilter<T>;
