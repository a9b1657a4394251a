/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/filters/frontier_test.h>

#include <pcl/common/eigen.h>
#include <pcl/console/print.h>

#include <algorithm>
#include <cmath>

double
pcl_frontier::DensityRelativeCountTest::countRatio (const NeighbourhoodStatistics& stats,
                                                    double radius)
{
  Eigen::Matrix3d vectors;
  Eigen::Vector3d values;
  pcl::eigen33 (stats.covariance, vectors, values); // ascending
  const double area_ratio =
    4.0 * std::sqrt (std::max (values[1], 0.0) * std::max (values[2], 0.0)) / (radius * radius);
  return (std::min (1.0, area_ratio));
}

bool
pcl_frontier::DensityRelativeCountTest::needsCovariance () const
{
  return (true);
}

bool
pcl_frontier::DensityRelativeCountTest::accept (NeighbourhoodStatistics& stats,
                                                const FrontierParameters& params) const
{
  return (countRatio (stats, params.radius) <= count_fraction_);
}

bool
pcl_frontier::DensityRelativeCountTest::checkParameters (const FrontierParameters&,
                                                         const char* class_name) const
{
  if (!(count_fraction_ > 0.0 && count_fraction_ <= 1.0))
  {
    PCL_ERROR ("[pcl_frontier::%s::filter] Invalid count fraction f = %g: it must lie in "
               "(0, 1].\n",
               class_name, count_fraction_);
    return (false);
  }
  return (true);
}
