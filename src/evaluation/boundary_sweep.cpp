/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/evaluation/boundary_sweep.h>
#include <pcl_frontier/common/thread_count.h>

#include <pcl/features/boundary.h>
#include <pcl/features/normal_3d_omp.h>

#include <cmath>
#include <cstddef>

namespace pcl_frontier
{
  std::vector<std::vector<std::uint8_t>>
  boundaryLabels (const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud,
                  const pcl::search::KdTree<pcl::PointXYZ>::Ptr& tree, double radius,
                  unsigned int threads, const std::vector<double>& angles)
  {
    const unsigned int nr_threads = threadCount (threads);
    pcl::PointCloud<pcl::Normal> normals;
    pcl::NormalEstimationOMP<pcl::PointXYZ, pcl::Normal> normal_estimation;
    normal_estimation.setInputCloud (cloud);
    normal_estimation.setSearchMethod (tree);
    normal_estimation.setRadiusSearch (radius);
    normal_estimation.setNumberOfThreads (nr_threads);
    normal_estimation.compute (normals);
    std::vector<std::vector<std::uint8_t>> boundary (angles.size (),
                                                     std::vector<std::uint8_t> (cloud->size (), 0));
    const auto count = static_cast<std::ptrdiff_t> (cloud->size ());
#pragma omp parallel num_threads(nr_threads)
    {
      // PCL's public pieces of the test: the plane's axes and isBoundaryPoint.
      pcl::BoundaryEstimation<pcl::PointXYZ, pcl::Normal, pcl::Boundary> estimation;
      pcl::Indices nn;
      std::vector<float> nn_sqr;
#pragma omp for schedule(dynamic, 256)
      for (std::ptrdiff_t i = 0; i < count; ++i)
      {
        const pcl::Normal& normal = normals[i];
        if (!std::isfinite (normal.normal_x) || !std::isfinite (normal.normal_y) ||
            !std::isfinite (normal.normal_z) ||
            tree->radiusSearch ((*cloud)[i], radius, nn, nn_sqr) <= 0)
          continue;
        Eigen::Vector4f u = Eigen::Vector4f::Zero (), v = Eigen::Vector4f::Zero ();
        estimation.getCoordinateSystemOnPlane (normal, u, v);
        for (std::size_t a = 0; a < angles.size (); ++a)
          boundary[a][i] = estimation.isBoundaryPoint (*cloud, static_cast<int> (i), nn, u, v,
                                                       static_cast<float> (angles[a]));
      }
    }
    return (boundary);
  }
} // namespace pcl_frontier
