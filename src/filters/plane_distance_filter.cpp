/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/filters/frontier_test.h>

#include <pcl/console/print.h>

#include <cmath>

bool
pcl_frontier::PlaneDistanceTest::needsCovariance () const
{
  return (true);
}

bool
pcl_frontier::PlaneDistanceTest::accept (NeighbourhoodStatistics& stats,
                                         const FrontierParameters&) const
{
  stats.fitPlane ();
  return (stats.planeDistance () <= plane_distance_threshold_);
}

bool
pcl_frontier::PlaneDistanceTest::checkParameters (const FrontierParameters&,
                                                  const char* class_name) const
{
  if (!(plane_distance_threshold_ > 0.0) || !std::isfinite (plane_distance_threshold_))
  {
    PCL_ERROR ("[pcl_frontier::%s::filter] Invalid plane distance threshold T_f = %g m: it must "
               "be positive and finite.\n",
               class_name, plane_distance_threshold_);
    return (false);
  }
  return (true);
}
