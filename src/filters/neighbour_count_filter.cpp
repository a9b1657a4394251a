/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/filters/frontier_test.h>

#include <pcl/console/print.h>

#include <cmath>

double
pcl_frontier::NeighbourCountTest::countThreshold (const FrontierParameters& params) const
{
  if (count_threshold_ > 0.0)
    return (count_threshold_);
  return (M_PI * params.radius * params.radius /
          (2.0 * params.min_point_distance * params.min_point_distance));
}

bool
pcl_frontier::NeighbourCountTest::needsCovariance () const
{
  return (false);
}

bool
pcl_frontier::NeighbourCountTest::accept (NeighbourhoodStatistics& stats,
                                          const FrontierParameters& params) const
{
  return (static_cast<double> (stats.neighbours) <= countThreshold (params));
}

bool
pcl_frontier::NeighbourCountTest::checkParameters (const FrontierParameters&,
                                                   const char* class_name) const
{
  if (!(count_threshold_ >= 0.0) || !std::isfinite (count_threshold_))
  {
    PCL_ERROR ("[pcl_frontier::%s::filter] Invalid neighbour count threshold T_points = %g: it "
               "must be positive, or 0 to derive it from LNR and MPD.\n",
               class_name, count_threshold_);
    return (false);
  }
  return (true);
}
