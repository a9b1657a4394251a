/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/evaluation/two_view_ground_truth.h>
#include <pcl_frontier/common/thread_count.h>

#include <pcl/common/centroid.h>
#include <pcl/common/eigen.h>
#include <pcl/common/point_tests.h>
#include <pcl/console/print.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <cmath>

namespace pcl_frontier
{
  namespace
  {
    using Cloud = pcl::PointCloud<pcl::PointXYZ>;
    using Tree = pcl::search::KdTree<pcl::PointXYZ>;

    /** The coverage distance d_c, in units of MPD. */
    constexpr double kCoverageInMpd = 1.5;

    /** Whether the neighbours \a nn of \a query in \a cloud leave a gap wider than pi / 2 around
      * it in the plane fitted to them. */
    bool
    oneSided (const Cloud& cloud, const pcl::Indices& nn, const pcl::PointXYZ& query)
    {
      Eigen::Matrix3f covariance;
      Eigen::Vector4f centroid;
      if (nn.size () < 3 ||
          pcl::computeMeanAndCovarianceMatrix (cloud, nn, covariance, centroid) < 3)
        return (true);
      Eigen::Vector3f normal;
      float smallest = 0.0f;
      pcl::eigen33 (covariance, smallest, normal);
      const Eigen::Vector3f u = normal.unitOrthogonal (), v = normal.cross (u);
      const Eigen::Vector3f origin = query.getVector3fMap ();
      std::vector<double> angles;
      std::vector<float> lengths;
      float longest = 0.0f;
      for (const auto index : nn)
      {
        const Eigen::Vector3f o = cloud[index].getVector3fMap () - origin;
        const float x = o.dot (u), y = o.dot (v), length = std::hypot (x, y);
        longest = std::max (longest, length);
        angles.push_back (std::atan2 (y, x));
        lengths.push_back (length);
      }
      std::size_t usable = 0;
      for (std::size_t k = 0; k < angles.size (); ++k)
        if (lengths[k] > 1e-6f * longest)
          angles[usable++] = angles[k];
      angles.resize (usable);
      if (usable < 2)
        return (true);
      std::sort (angles.begin (), angles.end ());
      double largest = 2.0 * M_PI - (angles.back () - angles.front ());
      for (std::size_t k = 1; k < usable; ++k)
        largest = std::max (largest, angles[k] - angles[k - 1]);
      return (largest > 0.5 * M_PI);
    }

    /** 1 where a point of \a second lies farther than \a distance from every point of the cloud
      * of \a map_tree (non-finite points: 0). */
    std::vector<std::uint8_t>
    uncoveredPoints (const Cloud& second, const Tree& map_tree, double distance, int threads)
    {
      const auto count = static_cast<std::ptrdiff_t> (second.size ());
      std::vector<std::uint8_t> uncovered (second.size (), 0);
#pragma omp parallel num_threads(threads)
      {
        pcl::Indices nn (1);
        std::vector<float> nn_sqr (1);
#pragma omp for schedule(dynamic, 1024)
        for (std::ptrdiff_t j = 0; j < count; ++j)
        {
          if (!pcl::isXYZFinite (second[j]))
            continue;
          uncovered[j] = map_tree.nearestKSearch (second[j], 1, nn, nn_sqr) < 1 ||
                         static_cast<double> (nn_sqr[0]) > distance * distance;
        }
      }
      return (uncovered);
    }
  } // namespace

  std::string
  twoViewClassName (TwoViewClass value)
  {
    switch (value)
    {
      case TwoViewClass::Covered:
        return ("covered");
      case TwoViewClass::Frontier:
        return ("frontier");
      case TwoViewClass::PhysicalEdge:
        return ("physical_edge");
      default:
        return ("unknown");
    }
  }

  double
  TwoViewGroundTruth::coverageDistance () const
  {
    return (kCoverageInMpd * mpd_);
  }

  std::size_t
  TwoViewGroundTruth::evidenceCount () const
  {
    const double lnr = ratio_ * mpd_, h = coverageDistance ();
    if (!(lnr > h))
      return (0);
    const double segment = lnr * lnr * std::acos (h / lnr) - h * std::sqrt (lnr * lnr - h * h);
    return (std::max<std::size_t> (1, static_cast<std::size_t> (segment / (2.0 * mpd_ * mpd_))));
  }

  bool
  TwoViewGroundTruth::compute (const Cloud::ConstPtr& map, const Cloud::ConstPtr& second,
                               std::vector<TwoViewClass>& classes) const
  {
    classes.clear ();
    if (!(mpd_ > 0.0) || !std::isfinite (mpd_) || !(ratio_ > kCoverageInMpd) ||
        !std::isfinite (ratio_) || !map || !second)
    {
      PCL_ERROR ("[pcl_frontier::TwoViewGroundTruth::compute] Invalid input: MPD = %g m (it must "
                 "be positive), r = LNR / MPD = %g (it must exceed %g), or a cloud is missing.\n",
                 mpd_, ratio_, kCoverageInMpd);
      return (false);
    }
    const double lnr = ratio_ * mpd_;
    const std::size_t evidence = evidenceCount ();
    [[maybe_unused]] const auto threads = static_cast<int> (threadCount (threads_));
    Tree map_tree (false), second_tree (false);
    map_tree.setInputCloud (map);
    second_tree.setInputCloud (second);
    const std::vector<std::uint8_t> uncovered =
      uncoveredPoints (*second, map_tree, coverageDistance (), threads);
    classes.assign (map->size (), TwoViewClass::Unknown);
    const auto count = static_cast<std::ptrdiff_t> (map->size ());
#pragma omp parallel num_threads(threads)
    {
      pcl::Indices nn;
      std::vector<float> nn_sqr;
#pragma omp for schedule(dynamic, 256)
      for (std::ptrdiff_t i = 0; i < count; ++i)
      {
        const pcl::PointXYZ& a = (*map)[i];
        if (!pcl::isXYZFinite (a))
          continue;
        const int seen = second_tree.radiusSearch (a, lnr, nn, nn_sqr);
        if (seen < 0 || static_cast<std::size_t> (seen) < evidence)
          continue;
        std::size_t beyond = 0;
        for (const auto j : nn)
          beyond += uncovered[j];
        if (beyond >= evidence)
          classes[i] = TwoViewClass::Frontier;
        else
        {
          map_tree.radiusSearch (a, lnr, nn, nn_sqr);
          classes[i] = oneSided (*map, nn, a) ? TwoViewClass::PhysicalEdge : TwoViewClass::Covered;
        }
      }
    }
    return (true);
  }

  TwoViewClassCounts
  TwoViewGroundTruth::countClasses (const std::vector<TwoViewClass>& classes)
  {
    TwoViewClassCounts counts;
    for (const TwoViewClass c : classes)
      ++counts.count[static_cast<int> (c)];
    counts.total = classes.size ();
    return (counts);
  }
} // namespace pcl_frontier
