/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file dense_tunnel.h
 *  \brief A tunnel wall sampled far more densely than the method's MPD, as a raw scan is: the
 *  data that does not fit the default parameters.
 */
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>

namespace pcl_frontier_test
{
  /** A cylinder wall of \a radius and \a length (metres, along x) sampled every \a spacing
    * metres along the axis and, as closely as a whole number of samples allows, around it. */
  inline pcl::PointCloud<pcl::PointXYZ>::Ptr
  denseTunnel (double spacing, double radius = 0.4, double length = 0.2)
  {
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud (new pcl::PointCloud<pcl::PointXYZ>);
    const int around = static_cast<int> (std::round (2.0 * M_PI * radius / spacing));
    const int along = static_cast<int> (std::round (length / spacing)) + 1;
    for (int i = 0; i < along; ++i)
      for (int j = 0; j < around; ++j)
      {
        const double angle = 2.0 * M_PI * j / around;
        cloud->push_back (pcl::PointXYZ (static_cast<float> (i * spacing),
                                         static_cast<float> (radius * std::cos (angle)),
                                         static_cast<float> (radius * std::sin (angle))));
      }
    return (cloud);
  }
} // namespace pcl_frontier_test
