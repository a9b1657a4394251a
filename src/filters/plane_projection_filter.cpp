/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/filters/frontier_test.h>

#include <pcl/console/print.h>

bool
pcl_frontier::PlaneProjectionTest::needsCovariance () const
{
  return (true);
}

bool
pcl_frontier::PlaneProjectionTest::accept (NeighbourhoodStatistics& stats,
                                           const FrontierParameters& params) const
{
  stats.fitPlane ();
  return (stats.projectedScore (params.radius) > projected_threshold_);
}

bool
pcl_frontier::PlaneProjectionTest::checkParameters (const FrontierParameters&,
                                                    const char* class_name) const
{
  if (!(projected_threshold_ > 0.0 && projected_threshold_ < 1.0))
  {
    PCL_ERROR ("[pcl_frontier::%s::filter] Invalid projected threshold T_p = %g: it must lie in "
               "(0, 1).\n",
               class_name, projected_threshold_);
    return (false);
  }
  return (true);
}
