/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_frontier/filters/neighbour_count_filter.h>
#include <pcl_frontier/filters/impl/frontier_filter.hpp>

#include <cmath>

template <typename PointT> double
pcl_frontier::NeighbourCountFilter<PointT>::countThreshold (const FrontierParameters& params) const
{
  if (count_threshold_ > 0.0)
    return (count_threshold_);
  return (M_PI * params.radius * params.radius /
          (2.0 * params.min_point_distance * params.min_point_distance));
}

template <typename PointT> bool
pcl_frontier::NeighbourCountFilter<PointT>::isFrontier (NeighbourhoodStatistics& stats,
                                                        const FrontierParameters& params) const
{
  return (static_cast<double> (stats.neighbours) <= countThreshold (params));
}

template <typename PointT> bool
pcl_frontier::NeighbourCountFilter<PointT>::checkOwnParameters (const FrontierParameters&) const
{
  if (!(count_threshold_ >= 0.0) || !std::isfinite (count_threshold_))
  {
    PCL_ERROR ("[pcl_frontier::%s::filter] Invalid neighbour count threshold T_points = %g: it "
               "must be positive, or 0 to derive it from LNR and MPD.\n",
               filter_name_.c_str (), count_threshold_);
    return (false);
  }
  return (true);
}

#define PCL_INSTANTIATE_NeighbourCountFilter(T) \
  template class PCL_EXPORTS pcl_frontier::NeighbourCountFilter<T>;
