/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/evaluation/organized_study.h>
#include <pcl_frontier/evaluation/boundary_sweep.h>

#include <pcl_frontier/filters/density_relative_count_filter.h>
#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/filters/neighbour_count_filter.h>
#include <pcl_frontier/evaluation/organized_ground_truth.h>
#include <pcl_frontier/filters/plane_distance_filter.h>
#include <pcl_frontier/filters/plane_projection_filter.h>

#include <pcl/common/time.h>
#include <pcl/console/print.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl_frontier
{
  namespace
  {
    using Cloud = pcl::PointCloud<pcl::PointXYZ>;

    OrganizedStudyLabels
    scoreLabels (const std::string& name, const std::vector<std::uint8_t>& predicted,
                 const std::vector<std::uint8_t>& truth)
    {
      OrganizedStudyLabels out;
      out.name = name;
      out.labels = predicted;
      std::size_t tp = 0, fp = 0, p = 0, n = 0;
      for (std::size_t i = 0; i < truth.size (); ++i)
      {
        if (truth[i])
        {
          ++p;
          tp += predicted[i];
        }
        else
        {
          ++n;
          fp += predicted[i];
        }
      }
      out.tpr = static_cast<double> (tp) / static_cast<double> (p);
      out.fpr = static_cast<double> (fp) / static_cast<double> (n);
      out.auc = 0.5 * (1.0 + out.tpr - out.fpr);
      out.precision = tp + fp > 0 ? static_cast<double> (tp) / static_cast<double> (tp + fp)
                                  : std::numeric_limits<double>::quiet_NaN ();
      return (out);
    }

    using Tree = pcl::search::KdTree<pcl::PointXYZ>;

    /** The detector's labels on \a voxels with no filter and with each false-positive filter,
      * for the plain-score and the confidence decisions, scored against \a truth. */
    void
    detectorLabels (const Cloud::ConstPtr& voxels, const Tree::Ptr& tree, double mpd, double lnr,
                    unsigned int threads, const std::vector<std::uint8_t>& truth,
                    std::vector<OrganizedStudyLabels>& labels)
    {
      using Detection = FrontierDetection<pcl::PointXYZ>;
      using FilterPtr = Detection::FilterPtr;
      struct Setup
      {
          std::string name;
          FrontierDecision decision;
          FilterPtr filter;
      };
      const std::vector<Setup> setups = {
        {"plain > 0.22", FrontierDecision::PlainScore, nullptr},
        {"plain > 0.22 + NeighbourCountFilter", FrontierDecision::PlainScore,
         pcl::make_shared<NeighbourCountFilter<pcl::PointXYZ>> ()},
        {"plain > 0.22 + DensityRelativeCountFilter", FrontierDecision::PlainScore,
         pcl::make_shared<DensityRelativeCountFilter<pcl::PointXYZ>> ()},
        {"plain > 0.22 + PlaneDistanceFilter", FrontierDecision::PlainScore,
         pcl::make_shared<PlaneDistanceFilter<pcl::PointXYZ>> ()},
        {"plain > 0.22 + PlaneProjectionFilter", FrontierDecision::PlainScore,
         pcl::make_shared<PlaneProjectionFilter<pcl::PointXYZ>> ()},
        {"confidence > 0.5", FrontierDecision::Confidence, nullptr},
        {"confidence > 0.5 + NeighbourCountFilter", FrontierDecision::Confidence,
         pcl::make_shared<NeighbourCountFilter<pcl::PointXYZ>> ()}};
      for (const Setup& setup : setups)
      {
        Detection detection;
        detection.setInputCloud (voxels);
        detection.setSearchMethod (tree);
        detection.setMinPointDistance (mpd);
        detection.setRadiusSearch (lnr);
        detection.setNumberOfThreads (threads);
        detection.setDecision (setup.decision);
        if (setup.filter)
          detection.addFalsePositiveFilter (setup.filter);
        pcl::Indices frontiers;
        detection.filter (frontiers);
        std::vector<std::uint8_t> predicted (voxels->size (), 0);
        for (const auto index : frontiers)
          predicted[index] = 1;
        labels.push_back (scoreLabels (setup.name, predicted, truth));
      }
    }

    /** PCL's BoundaryEstimation test on \a voxels (normals at radius \a lnr) at each angle
      * threshold of \a angles, as one swept ROC against \a truth. */
    RocCurve
    boundaryRoc (const Cloud::ConstPtr& voxels, const Tree::Ptr& tree, double lnr,
                 unsigned int threads, const std::vector<double>& angles,
                 const std::vector<std::uint8_t>& truth, std::size_t positives,
                 std::size_t negatives)
    {
      const auto boundary = boundaryLabels (voxels, tree, lnr, threads, angles);
      std::vector<RocPoint> sweep;
      for (std::size_t a = 0; a < angles.size (); ++a)
      {
        std::size_t tp = 0, fp = 0;
        for (std::size_t i = 0; i < truth.size (); ++i)
          if (boundary[a][i])
            (truth[i] ? tp : fp)++;
        RocPoint point;
        point.threshold = angles[a];
        point.tpr = static_cast<double> (tp) / static_cast<double> (positives);
        point.fpr = static_cast<double> (fp) / static_cast<double> (negatives);
        sweep.push_back (point);
      }
      return (computeSweptRoc (sweep, positives, negatives));
    }

    /** The scan's voxels at MPD \a mpd (0: twice the median pixel spacing), the radius
      * \a ratio times that, and each voxel's truth, into \a result; false when the scan has no
      * pixel spacing, cannot be downsampled, or lacks frontier or interior voxels. */
    bool
    voxelsWithTruth (const Cloud::ConstPtr& scan, double mpd, double ratio, double depth_jump_ratio,
                     OrganizedStudyResult& result, std::size_t& positives, std::size_t& negatives)
    {
      OrganizedGroundTruth<pcl::PointXYZ> truth;
      truth.setInputCloud (scan);
      truth.setDepthJumpRatio (depth_jump_ratio);
      result.pixel_spacing = truth.medianPixelSpacing ();
      if (!std::isfinite (result.pixel_spacing))
        return (false);
      result.image_width = scan->width;
      result.min_point_distance = mpd > 0.0 ? mpd : 2.0 * result.pixel_spacing;
      result.radius = ratio * result.min_point_distance;
      result.voxels.reset (new Cloud);
      if (!truth.downsample (result.min_point_distance, *result.voxels, result.truth,
                             result.voxel_of_pixel))
        return (false);
      positives =
        static_cast<std::size_t> (std::count (result.truth.begin (), result.truth.end (), 1));
      negatives = result.truth.size () - positives;
      if (positives == 0 || negatives == 0)
      {
        PCL_ERROR ("[pcl_frontier::OrganizedStudy::compute] The downsampled scan has %zu frontier "
                   "and %zu interior voxels: both are needed.\n",
                   positives, negatives);
        return (false);
      }
      return (true);
    }
  } // namespace

  bool
  OrganizedStudy::compute (const Cloud::ConstPtr& scan, OrganizedStudyResult& result) const
  {
    result = OrganizedStudyResult ();
    if (!(ratio_ > 1.0) || !std::isfinite (ratio_) || !(mpd_ >= 0.0) || !std::isfinite (mpd_))
    {
      PCL_ERROR ("[pcl_frontier::OrganizedStudy::compute] Invalid parameters: r = LNR / MPD = %g "
                 "(it must exceed 1), MPD = %g m (0 or positive).\n",
                 ratio_, mpd_);
      return (false);
    }
    std::size_t positives = 0, negatives = 0;
    if (!voxelsWithTruth (scan, mpd_, ratio_, depth_jump_ratio_, result, positives, negatives))
      return (false);
    const Cloud::ConstPtr voxels = result.voxels;
    const double lnr = result.radius, mpd = result.min_point_distance;

    // The project's scores.
    pcl::StopWatch watch;
    computeConfidenceVariantScores<pcl::PointXYZ> (voxels, lnr, mpd, threads_, result.scores);
    const std::size_t size = voxels->size ();
    std::vector<float> plain (size), projected (size), confidence (size), confidence_rim (size),
      confidence_gap (size), missing (size), anisotropy (size), angular_gap (size);
    for (std::size_t i = 0; i < size; ++i)
    {
      const ConfidenceVariantScores& s = result.scores[i];
      plain[i] = s.score;
      projected[i] = s.projected_score;
      confidence[i] = s.confidence;
      confidence_rim[i] = s.confidence_rim;
      confidence_gap[i] = s.confidence_gap;
      angular_gap[i] = static_cast<float> (s.angular_gap);
      missing[i] = static_cast<float> (s.parts.missing_area);
      anisotropy[i] = static_cast<float> (s.parts.anisotropy);
    }
    result.project_ms = watch.getTime ();
    result.rocs.push_back ({"plain", computeRoc (plain, result.truth)});
    result.rocs.push_back ({"projected", computeRoc (projected, result.truth)});
    result.rocs.push_back ({"confidence", computeRoc (confidence, result.truth)});
    result.rocs.push_back ({"confidence_rim", computeRoc (confidence_rim, result.truth)});
    result.rocs.push_back ({"confidence_gap", computeRoc (confidence_gap, result.truth)});
    result.rocs.push_back ({"missing_area", computeRoc (missing, result.truth)});
    result.rocs.push_back ({"anisotropy", computeRoc (anisotropy, result.truth)});
    result.rocs.push_back ({"angular_gap", computeRoc (angular_gap, result.truth)});

    // The detector's final labels with each false-positive filter.
    Tree::Ptr tree (new Tree (false));
    tree->setInputCloud (voxels);
    detectorLabels (voxels, tree, mpd, lnr, threads_, result.truth, result.labels);

    // PCL's peer: normals, then BoundaryEstimation's test swept over its angle threshold, on the
    // same voxels with the same radius.
    watch.reset ();
    std::vector<double> angles = angles_;
    if (angles.empty ())
      for (int k = 1; k <= 62; ++k)
        angles.push_back (0.1 * k);
    const RocCurve boundary_roc =
      boundaryRoc (voxels, tree, lnr, threads_, angles, result.truth, positives, negatives);
    result.pcl_ms = watch.getTime ();
    result.rocs.push_back ({"pcl_boundary", boundary_roc});
    return (true);
  }

  std::vector<std::uint8_t>
  OrganizedStudy::classifyPixels (const OrganizedStudyResult& result,
                                  const std::vector<std::uint8_t>& predicted)
  {
    std::vector<std::uint8_t> classes (result.voxel_of_pixel.size (), 0);
    for (std::size_t p = 0; p < classes.size (); ++p)
    {
      const pcl::index_t voxel = result.voxel_of_pixel[p];
      if (voxel < 0 || static_cast<std::size_t> (voxel) >= predicted.size ())
        continue;
      const bool truth = result.truth[voxel] != 0, said = predicted[voxel] != 0;
      classes[p] = truth ? (said ? 2 : 4) : (said ? 3 : 1);
    }
    return (classes);
  }
} // namespace pcl_frontier
