/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/filters/impl/frontier_filter.hpp>

template <typename PointT> bool
pcl_frontier::FrontierDetection<PointT>::needsCovariance () const
{
  for (const auto& filter : filters_)
    if (filter->needsCovariance ())
      return (true);
  return (false);
}

template <typename PointT> bool
pcl_frontier::FrontierDetection<PointT>::isFrontier (NeighbourhoodStatistics& stats,
                                                     const FrontierParameters& params) const
{
  for (const auto& filter : filters_)
    if (!filter->isFrontier (stats, params))
      return (false);
  return (true);
}

template <typename PointT> bool
pcl_frontier::FrontierDetection<PointT>::checkOwnParameters (const FrontierParameters& params) const
{
  for (const auto& filter : filters_)
    if (!filter->checkOwnParameters (params))
      return (false);
  return (true);
}

#define PCL_INSTANTIATE_FrontierDetection(T) \
  template class PCL_EXPORTS pcl_frontier::FrontierDetection<T>;
