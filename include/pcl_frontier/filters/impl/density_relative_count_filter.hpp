/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_frontier/filters/density_relative_count_filter.h>
#include <pcl_frontier/filters/impl/frontier_filter.hpp>

#include <pcl/common/eigen.h>

#include <algorithm>
#include <cmath>

template <typename PointT> double
pcl_frontier::DensityRelativeCountFilter<PointT>::countRatio (const NeighbourhoodStatistics& stats,
                                                              double radius)
{
  Eigen::Matrix3d vectors;
  Eigen::Vector3d values;
  pcl::eigen33 (stats.covariance, vectors, values);  // ascending
  const double area_ratio = 4.0 * std::sqrt (std::max (values[1], 0.0) *
                                             std::max (values[2], 0.0)) / (radius * radius);
  return (std::min (1.0, area_ratio));
}

template <typename PointT> bool
pcl_frontier::DensityRelativeCountFilter<PointT>::isFrontier (NeighbourhoodStatistics& stats,
                                                              const FrontierParameters& params) const
{
  return (countRatio (stats, params.radius) <= count_fraction_);
}

template <typename PointT> bool
pcl_frontier::DensityRelativeCountFilter<PointT>::checkOwnParameters (const FrontierParameters&) const
{
  if (!(count_fraction_ > 0.0 && count_fraction_ <= 1.0))
  {
    PCL_ERROR ("[pcl_frontier::%s::filter] Invalid count fraction f = %g: it must lie in "
               "(0, 1].\n", filter_name_.c_str (), count_fraction_);
    return (false);
  }
  return (true);
}

#define PCL_INSTANTIATE_DensityRelativeCountFilter(T) \
  template class PCL_EXPORTS pcl_frontier::DensityRelativeCountFilter<T>;
