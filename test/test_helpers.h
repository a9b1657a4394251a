/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file test_helpers.h
 *  \brief Small deterministic clouds for the tests: dense grids whose mean vectors have
 *  closed-form values.
 */
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <cstring>
#include <vector>

namespace pcl_frontier_test
{
  /** Cell-centred grid of spacing h over [x0, x1] x [y0, y1] in z = 0: points at
    * x0 + (i + 1/2) h, so that the border of the region lies half a cell outside the points, as
    * the midpoint rule wants. */
  inline pcl::PointCloud<pcl::PointXYZ>::Ptr
  cellCentredGrid (double x0, double x1, double y0, double y1, double h)
  {
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud (new pcl::PointCloud<pcl::PointXYZ>);
    const int nx = static_cast<int> (std::lround ((x1 - x0) / h));
    const int ny = static_cast<int> (std::lround ((y1 - y0) / h));
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j)
        cloud->push_back (pcl::PointXYZ (static_cast<float> (x0 + (i + 0.5) * h),
                                         static_cast<float> (y0 + (j + 0.5) * h), 0.0f));
    return (cloud);
  }

  /** True when two clouds of FrontierScore-like points hold the same bytes. */
  template <typename PointT>
  inline bool
  identical (const pcl::PointCloud<PointT>& a, const pcl::PointCloud<PointT>& b)
  {
    if (a.size () != b.size ())
      return (false);
    for (std::size_t i = 0; i < a.size (); ++i)
      if (std::memcmp (&a[i], &b[i], sizeof (PointT)) != 0)
        return (false);
    return (true);
  }

  /** True when two clouds hold the same x, y and z, bit for bit, in the same order (the fourth
    * float of a PointXYZ is padding and not compared). */
  template <typename PointT>
  inline bool
  sameXyz (const pcl::PointCloud<PointT>& a, const pcl::PointCloud<PointT>& b)
  {
    if (a.size () != b.size ())
      return (false);
    for (std::size_t i = 0; i < a.size (); ++i)
      if (std::memcmp (a[i].data, b[i].data, 3 * sizeof (float)) != 0)
        return (false);
    return (true);
  }
} // namespace pcl_frontier_test
