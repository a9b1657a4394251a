/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/evaluation/two_view_study.h>
#include <pcl_frontier/evaluation/boundary_sweep.h>
#include <pcl_frontier/common/thread_count.h>

#include <pcl_frontier/filters/density_relative_count_filter.h>
#include <pcl_frontier/evaluation/free_space_filter.h>
#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/filters/hole_filter.h>
#include <pcl_frontier/filters/neighbour_count_filter.h>
#include <pcl_frontier/filters/plane_distance_filter.h>
#include <pcl_frontier/filters/plane_projection_filter.h>

#include <pcl/common/common.h>
#include <pcl/common/point_tests.h>
#include <pcl/common/transforms.h>
#include <pcl/console/print.h>
#include <pcl/features/normal_3d_omp.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/registration/gicp.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace pcl_frontier
{
  namespace
  {
    using Cloud = pcl::PointCloud<pcl::PointXYZ>;
    using Normals = pcl::PointCloud<pcl::Normal>;
    using Tree = pcl::search::KdTree<pcl::PointXYZ>;

    /** The finite points of \a cloud whose distance from its sensor origin lies in
      * [\a low, \a high]. */
    Cloud::Ptr
    withinRange (const Cloud& cloud, double low, double high)
    {
      Cloud::Ptr out (new Cloud);
      out->sensor_origin_ = cloud.sensor_origin_; // the free-space filter's viewpoint
      const Eigen::Vector3f origin = cloud.sensor_origin_.head<3> ();
      for (const auto& p : cloud)
      {
        if (!pcl::isXYZFinite (p))
          continue;
        const double range = (p.getVector3fMap () - origin).norm ();
        if (range >= low && range <= high)
          out->push_back (p);
      }
      return (out);
    }

    /** \a cloud thinned with pcl::VoxelGrid at \a leaf metres (pcl_frontier_detect's -voxel);
      * null with a PCL_ERROR when the extent needs more voxels than VoxelGrid takes. */
    Cloud::Ptr
    thinned (const Cloud::ConstPtr& cloud, double leaf, const char* which)
    {
      pcl::PointXYZ lo, hi;
      pcl::getMinMax3D (*cloud, lo, hi);
      double voxels = 1.0;
      for (int axis = 0; axis < 3; ++axis)
        voxels *= std::floor ((static_cast<double> (hi.data[axis]) - lo.data[axis]) / leaf) + 1.0;
      if (!(voxels < static_cast<double> (std::numeric_limits<std::int32_t>::max ())))
      {
        PCL_ERROR ("[pcl_frontier::TwoViewStudy::compute] %s spans %g x %g x %g m, too large for "
                   "pcl::VoxelGrid at MPD %g m.\n",
                   which, hi.x - lo.x, hi.y - lo.y, hi.z - lo.z, leaf);
        return (nullptr);
      }
      Cloud::Ptr out (new Cloud);
      pcl::VoxelGrid<pcl::PointXYZ> grid;
      const auto f = static_cast<float> (leaf);
      grid.setLeafSize (f, f, f);
      grid.setInputCloud (cloud);
      grid.filter (*out);
      return (out);
    }

    /** The normals of \a cloud at radius \a radius (pcl::NormalEstimationOMP). */
    Normals::Ptr
    normalsOf (const Cloud::ConstPtr& cloud, const Tree::Ptr& tree, double radius,
               unsigned int threads)
    {
      Normals::Ptr normals (new Normals);
      pcl::NormalEstimationOMP<pcl::PointXYZ, pcl::Normal> estimation;
      estimation.setInputCloud (cloud);
      estimation.setSearchMethod (tree);
      estimation.setRadiusSearch (radius);
      estimation.setNumberOfThreads (threads);
      estimation.compute (*normals);
      return (normals);
    }

    /** Fitness and RMSE of \a second (in A's frame) against \a map: inliers are the points of
      * \a second within \a inlier_distance of a point of \a map, their residual the distance
      * from the plane of that point (normal from \a normals) or from the point itself. */
    void
    measureRegistration (const Cloud& map, const Normals& normals, const Tree& tree,
                         const Cloud& second, double inlier_distance,
                         TwoViewRegistration& registration)
    {
      pcl::Indices nn (1);
      std::vector<float> nn_sqr (1);
      double sum = 0.0;
      registration.points = second.size ();
      registration.inliers = 0;
      for (const auto& b : second)
      {
        if (tree.nearestKSearch (b, 1, nn, nn_sqr) < 1 ||
            static_cast<double> (nn_sqr[0]) > inlier_distance * inlier_distance)
          continue;
        const pcl::Normal& n = normals[nn[0]];
        const Eigen::Vector3f offset = b.getVector3fMap () - map[nn[0]].getVector3fMap ();
        const double residual = std::isfinite (n.normal_x)
                                  ? static_cast<double> (offset.dot (n.getNormalVector3fMap ()))
                                  : static_cast<double> (offset.norm ());
        sum += residual * residual;
        ++registration.inliers;
      }
      registration.fitness = registration.points > 0
                               ? static_cast<double> (registration.inliers) / registration.points
                               : 0.0;
      registration.rmse = registration.inliers > 0
                            ? std::sqrt (sum / static_cast<double> (registration.inliers))
                            : std::numeric_limits<double>::quiet_NaN ();
    }

    /** Precision and recall of \a predicted against \a classes, unknown points left out. */
    TwoViewLabels
    scoreLabels (const std::string& name, const std::vector<std::uint8_t>& predicted,
                 const std::vector<TwoViewClass>& classes)
    {
      TwoViewLabels out;
      out.name = name;
      out.labels = predicted;
      std::size_t tp = 0, fp = 0, p = 0, n = 0;
      for (std::size_t i = 0; i < classes.size (); ++i)
      {
        if (classes[i] == TwoViewClass::Unknown)
          continue;
        const bool positive = classes[i] == TwoViewClass::Frontier;
        (positive ? p : n)++;
        if (predicted[i])
          (positive ? tp : fp)++;
      }
      out.recall = p > 0 ? static_cast<double> (tp) / static_cast<double> (p) : 0.0;
      out.fpr = n > 0 ? static_cast<double> (fp) / static_cast<double> (n) : 0.0;
      out.auc = 0.5 * (1.0 + out.recall - out.fpr);
      out.precision = tp + fp > 0 ? static_cast<double> (tp) / static_cast<double> (tp + fp)
                                  : std::numeric_limits<double>::quiet_NaN ();
      return (out);
    }

    /** The ROC of \a scores over the known points, with precision and recall at
      * \a threshold. */
    TwoViewScore
    scoreRoc (const std::string& name, const std::vector<float>& scores,
              const std::vector<TwoViewClass>& classes, double threshold)
    {
      std::vector<float> known;
      std::vector<std::uint8_t> truth;
      std::vector<std::uint8_t> predicted (scores.size (), 0);
      for (std::size_t i = 0; i < scores.size (); ++i)
      {
        predicted[i] = static_cast<double> (scores[i]) > threshold;
        if (classes[i] == TwoViewClass::Unknown)
          continue;
        known.push_back (scores[i]);
        truth.push_back (classes[i] == TwoViewClass::Frontier);
      }
      TwoViewScore out;
      out.name = name;
      out.roc = computeRoc (known, truth);
      out.threshold = threshold;
      const TwoViewLabels at = scoreLabels (name, predicted, classes);
      out.precision = at.precision;
      out.recall = at.recall;
      return (out);
    }

    /** The detector's final labels on \a map at FrontierDefaults with no filter and with each
      * false-positive filter at its defaults. */
    void
    detectorLabels (const Cloud::ConstPtr& map, double mpd, double lnr, unsigned int threads,
                    const std::vector<TwoViewClass>& classes, std::vector<TwoViewLabels>& labels)
    {
      using Point = pcl::PointXYZ;
      using FilterPtr = FrontierDetection<Point>::FilterPtr;
      const std::vector<std::pair<std::string, FilterPtr>> setups = {
        {"none", nullptr},
        {"count", pcl::make_shared<NeighbourCountFilter<Point>> ()},
        {"density_relative", pcl::make_shared<DensityRelativeCountFilter<Point>> ()},
        {"plane_distance", pcl::make_shared<PlaneDistanceFilter<Point>> ()},
        {"plane_projection", pcl::make_shared<PlaneProjectionFilter<Point>> ()},
        {"hole", pcl::make_shared<HoleFilter<Point>> ()},
        {"free_space", pcl::make_shared<FreeSpaceFilter<Point>> ()}};
      for (const auto& setup : setups)
      {
        FrontierDetection<Point> detection;
        detection.setInputCloud (map);
        detection.setMinPointDistance (mpd);
        detection.setRadiusSearch (lnr);
        detection.setThreshold (FrontierDefaults::threshold);
        detection.setNumberOfThreads (threads);
        detection.setWarnOnUnfitData (false);
        if (setup.second)
          detection.addFalsePositiveFilter (setup.second);
        pcl::Indices frontiers;
        detection.filter (frontiers);
        std::vector<std::uint8_t> predicted (map->size (), 0);
        for (const auto index : frontiers)
          predicted[index] = 1;
        labels.push_back (scoreLabels (setup.first, predicted, classes));
      }
    }

    /** BoundaryEstimation swept over \a angles as one ROC over the known points, with precision
      * and recall at PCL's default angle, pi / 2. */
    TwoViewScore
    boundaryScore (const Cloud::ConstPtr& map, double lnr, unsigned int threads,
                   std::vector<double> angles, const std::vector<TwoViewClass>& classes)
    {
      if (angles.empty ())
        for (int k = 1; k <= 62; ++k)
          angles.push_back (0.1 * k);
      const double default_angle = 0.5 * M_PI;
      if (std::find (angles.begin (), angles.end (), default_angle) == angles.end ())
        angles.push_back (default_angle);
      Tree::Ptr tree (new Tree (false));
      tree->setInputCloud (map);
      const auto boundary = boundaryLabels (map, tree, lnr, threads, angles);
      TwoViewScore out;
      out.name = "pcl_boundary";
      out.threshold = default_angle;
      std::vector<RocPoint> sweep;
      for (std::size_t a = 0; a < angles.size (); ++a)
      {
        const TwoViewLabels at = scoreLabels (out.name, boundary[a], classes);
        RocPoint point;
        point.threshold = angles[a];
        point.tpr = at.recall;
        point.fpr = at.fpr;
        sweep.push_back (point);
        if (angles[a] == default_angle)
        {
          out.precision = at.precision;
          out.recall = at.recall;
        }
      }
      const TwoViewClassCounts counts = TwoViewGroundTruth::countClasses (classes);
      const std::size_t positives = counts.count[static_cast<int> (TwoViewClass::Frontier)];
      out.roc = computeSweptRoc (sweep, positives, counts.total - positives - counts.count[0]);
      return (out);
    }
  } // namespace

  bool
  TwoViewStudy::checkParameters () const
  {
    if (!(mpd_ > 0.0) || !std::isfinite (mpd_) || !(ratio_ > 1.5) || !std::isfinite (ratio_) ||
        !(min_range_ >= 0.0) || !(max_range_ > min_range_))
    {
      PCL_ERROR ("[pcl_frontier::TwoViewStudy::compute] Invalid parameters: MPD = %g m (it must "
                 "be positive), r = LNR / MPD = %g (it must exceed 1.5), ranges %g to %g m.\n",
                 mpd_, ratio_, min_range_, max_range_);
      return (false);
    }
    return (true);
  }

  bool
  TwoViewStudy::registerViews (const Cloud::ConstPtr& map, const Cloud::ConstPtr& second,
                               TwoViewRegistration& registration) const
  {
    registration = TwoViewRegistration ();
    if (!checkParameters ())
      return (false);
    if (!map || !second || map->empty () || second->empty ())
    {
      PCL_ERROR ("[pcl_frontier::TwoViewStudy::registerViews] A view is empty.\n");
      return (false);
    }
    const double lnr = ratio_ * mpd_;
    pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> gicp;
    gicp.setInputSource (second);
    gicp.setInputTarget (map);
    gicp.setMaximumIterations (100);
    Eigen::Matrix4f guess = guess_;
    Cloud aligned;
    for (const double distance : {3.0 * lnr, lnr})
    {
      gicp.setMaxCorrespondenceDistance (distance);
      gicp.align (aligned, guess);
      guess = gicp.getFinalTransformation ();
    }
    registration.transform = guess;
    registration.converged = gicp.hasConverged ();
    Tree::Ptr tree (new Tree (false));
    tree->setInputCloud (map);
    const Normals::Ptr normals = normalsOf (map, tree, lnr, threadCount (threads_));
    TwoViewGroundTruth truth;
    truth.setMinPointDistance (mpd_);
    pcl::transformPointCloud (*second, aligned, guess);
    measureRegistration (*map, *normals, *tree, aligned, truth.coverageDistance (), registration);
    return (true);
  }
  bool
  TwoViewStudy::compute (const Cloud::ConstPtr& map, const Cloud::ConstPtr& second,
                         TwoViewStudyResult& result) const
  {
    result = TwoViewStudyResult ();
    if (!checkParameters ())
      return (false);
    const double lnr = ratio_ * mpd_;
    result.min_point_distance = mpd_;
    result.radius = lnr;
    const Cloud::Ptr a = map ? withinRange (*map, min_range_, max_range_) : Cloud::Ptr (new Cloud);
    const Cloud::Ptr b =
      second ? withinRange (*second, min_range_, max_range_) : Cloud::Ptr (new Cloud);
    if (a->empty () || b->empty ())
    {
      PCL_ERROR ("[pcl_frontier::TwoViewStudy::compute] View %s has no finite point within the "
                 "range limits (%g to %g m).\n",
                 a->empty () ? "A" : "B", min_range_, max_range_);
      return (false);
    }
    result.map = thinned (a, mpd_, "A");
    const Cloud::Ptr b_thinned = thinned (b, mpd_, "B");
    if (!result.map || !b_thinned || !registerViews (result.map, b_thinned, result.registration))
      return (false);
    const TwoViewRegistration& reg = result.registration;
    if (!(reg.rmse <= 0.5 * mpd_))
    {
      PCL_ERROR ("[pcl_frontier::TwoViewStudy::compute] The registration of B into A failed: "
                 "RMSE %g m over %zu inliers (fitness %.3f) exceeds MPD / 2 = %g m.\n",
                 reg.rmse, reg.inliers, reg.fitness, 0.5 * mpd_);
      return (false);
    }
    Cloud::Ptr b_in_a (new Cloud);
    pcl::transformPointCloud (*b, *b_in_a, reg.transform);
    result.second = thinned (b_in_a, mpd_, "B");
    TwoViewGroundTruth truth;
    truth.setMinPointDistance (mpd_);
    truth.setRatio (ratio_);
    truth.setNumberOfThreads (threads_);
    if (!result.second || !truth.compute (result.map, result.second, result.classes))
      return (false);
    result.coverage_distance = truth.coverageDistance ();
    result.evidence_count = truth.evidenceCount ();
    result.counts = TwoViewGroundTruth::countClasses (result.classes);
    const std::size_t positives = result.counts.count[static_cast<int> (TwoViewClass::Frontier)];
    if (positives == 0 || positives + result.counts.count[0] == result.counts.total)
    {
      PCL_ERROR ("[pcl_frontier::TwoViewStudy::compute] The two-view truth of A has %zu frontier "
                 "and %zu non-frontier points: both are needed.\n",
                 positives, result.counts.total - positives - result.counts.count[0]);
      return (false);
    }
    judge (result);
    return (true);
  }

  void
  TwoViewStudy::judge (TwoViewStudyResult& result) const
  {
    const double lnr = result.radius;
    computeNeighbourhoodScores<pcl::PointXYZ> (result.map, lnr, threads_, result.scores);
    const std::size_t size = result.map->size ();
    std::vector<float> plain (size), projected (size), confidence (size);
    for (std::size_t i = 0; i < size; ++i)
    {
      plain[i] = result.scores[i].score;
      projected[i] = result.scores[i].projected_score;
      confidence[i] = result.scores[i].confidence;
    }
    result.rocs.push_back (scoreRoc ("plain", plain, result.classes, FrontierDefaults::threshold));
    result.rocs.push_back (
      scoreRoc ("projected", projected, result.classes, FrontierDefaults::projected_threshold));
    result.rocs.push_back (
      scoreRoc ("confidence", confidence, result.classes, FrontierDefaults::confidence_threshold));
    result.rocs.push_back (
      boundaryScore (result.map, lnr, threadCount (threads_), angles_, result.classes));
    detectorLabels (result.map, mpd_, lnr, threads_, result.classes, result.labels);
  }
} // namespace pcl_frontier
