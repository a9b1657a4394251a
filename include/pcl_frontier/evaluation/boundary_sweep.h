/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file
 *  \brief PCL's pcl::BoundaryEstimation, the peer the studies compare with, swept over its
 *  angle threshold.
 */
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include <cstdint>
#include <vector>

namespace pcl_frontier
{
  /** \brief PCL's boundary test on every point of \a cloud at each angle threshold of \a angles
    * (radians; a point is a boundary point when the largest angle between its neighbours,
    * around its normal, exceeds the threshold): normals by pcl::NormalEstimationOMP at radius
    * \a radius, neighbours within \a radius from \a tree, which must be built on \a cloud.
    * \a threads OpenMP threads, 0 for all cores; the labels do not depend on it.
    * \return one labelling per angle, 1 for a boundary point; a point without a finite normal
    * or without neighbours is 0 at every angle.
    * \ingroup evaluation
    * \beyondmethod{pcl::BoundaryEstimation, the Point Cloud Library's boundary test}
    */
  std::vector<std::vector<std::uint8_t>>
  boundaryLabels (const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud,
                  const pcl::search::KdTree<pcl::PointXYZ>::Ptr& tree, double radius,
                  unsigned int threads, const std::vector<double>& angles);
} // namespace pcl_frontier
