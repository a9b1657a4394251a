/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file two_view_study.h
 *  \brief TwoViewStudy: two views A and B of one scene, B registered into A's frame with PCL's
 *  registration module, A's points labelled by TwoViewGroundTruth, and the project's scores,
 *  its detector with each false-positive filter and PCL's BoundaryEstimation judged against
 *  that truth (part of the pcl_frontier::sim library).
 */
#pragma once

#include <pcl_frontier/evaluation/roc.h>
#include <pcl_frontier/evaluation/two_view_ground_truth.h>
#include <pcl_frontier/features/frontier_confidence.h>
#include <pcl_frontier/filters/frontier_defaults.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace pcl_frontier
{
  /** \brief How B was registered into A's frame. */
  struct TwoViewRegistration
  {
      /** \brief The rigid transform that maps B's points into A's frame. */
      Eigen::Matrix4f transform = Eigen::Matrix4f::Identity ();
      /** \brief Whether pcl::GeneralizedIterativeClosestPoint reported convergence. */
      bool converged = false;
      /** \brief Share of B's registered, thinned points that have a point of thinned A within the
        * coverage distance (TwoViewGroundTruth::coverageDistance()): the inliers, in [0, 1]. */
      double fitness = 0.0;
      /** \brief Root mean square point-to-plane distance of the inliers from A (the plane of
        * A's nearest point, its normal from pcl::NormalEstimationOMP at LNR; the point distance
        * where that normal is undefined), in metres; NaN without inliers. */
      double rmse = std::numeric_limits<double>::quiet_NaN ();
      /** \brief Inlier count and B's thinned point count. */
      std::size_t inliers = 0, points = 0;
  };

  /** \brief One continuous score of the study against the two-view truth. */
  struct TwoViewScore
  {
      /** \brief Name: plain, projected, confidence, pcl_boundary. */
      std::string name;
      /** \brief Its ROC over the points that are not unknown (for pcl_boundary one point per
        * angle threshold of the sweep, the threshold in radians). */
      RocCurve roc;
      /** \brief Its default threshold (T for plain, T_p for projected, 0.5 for confidence,
        * pi / 2 for pcl_boundary, PCL's default angle). */
      double threshold = std::numeric_limits<double>::quiet_NaN ();
      /** \brief Precision and recall of "score > threshold" (NaN precision when it labels
        * nothing). */
      double precision = std::numeric_limits<double>::quiet_NaN (), recall = 0.0;
  };

  /** \brief The final labels of the detector with one false-positive filter. */
  struct TwoViewLabels
  {
      /** \brief Name of the chain: none, count, density_relative, plane_distance,
        * plane_projection, hole, free_space. */
      std::string name;
      /** \brief Precision TP / (TP + FP) (NaN when it labels nothing) and recall TP / P over the
        * points that are not unknown. */
      double precision = 0.0, recall = 0.0;
      /** \brief False positive rate FP / N and the AUC of the single operating point,
        * (1 + recall - fpr) / 2. */
      double fpr = 0.0, auc = 0.0;
      /** \brief 1 where it says frontier, per point of the thinned A. */
      std::vector<std::uint8_t> labels;
  };

  /** \brief Everything TwoViewStudy::compute measured on one pair. */
  struct TwoViewStudyResult
  {
      /** \brief MPD and LNR, in metres. */
      double min_point_distance = 0.0, radius = 0.0;
      /** \brief The truth's coverage distance (metres) and evidence count (points). */
      double coverage_distance = 0.0;
      /** \brief See TwoViewGroundTruth::evidenceCount(). */
      std::size_t evidence_count = 0;
      /** \brief The registration of B into A's frame. */
      TwoViewRegistration registration;
      /** \brief A within the range limits, thinned with pcl::VoxelGrid at MPD: the map judged. */
      pcl::PointCloud<pcl::PointXYZ>::Ptr map;
      /** \brief B within the range limits, registered into A's frame, thinned at MPD there. */
      pcl::PointCloud<pcl::PointXYZ>::Ptr second;
      /** \brief The truth of every point of #map, and the count of each class. */
      std::vector<TwoViewClass> classes;
      /** \brief See TwoViewGroundTruth::countClasses(). */
      TwoViewClassCounts counts;
      /** \brief The project's scores of every point of #map (computeNeighbourhoodScores at LNR). */
      std::vector<NeighbourhoodScores> scores;
      /** \brief plain, projected, confidence, then pcl_boundary. */
      std::vector<TwoViewScore> rocs;
      /** \brief The detector at its defaults (FrontierDefaults) with no filter, then with each
        * false-positive filter at its defaults. */
      std::vector<TwoViewLabels> labels;
  };

  /** \brief TwoViewStudy measures the project on two views of one scene (doc/real_scans.md,
    * "Two-view ground truth"):
    * - both clouds are cut to the range limits (distance from each cloud's sensor_origin_, in
    *   its own frame) and thinned with pcl::VoxelGrid at MPD, as pcl_frontier_detect -voxel MPD
    *   does;
    * - B is registered into A's frame with pcl::GeneralizedIterativeClosestPoint from the
    *   initial guess, first with a maximum correspondence distance of 3 LNR, then of LNR; the
    *   pair is refused (a PCL_ERROR, compute() false) when the RMSE of the inliers exceeds
    *   MPD / 2 or there is none;
    * - B's points in A's frame are thinned at MPD again there, and TwoViewGroundTruth labels A;
    * - on the points of A that are not unknown: the ROC, AUC, average precision and Youden's J
    *   of the plain score, the projected score and the frontier confidence
    *   (computeNeighbourhoodScores), with precision and recall at their defaults; the final labels
    *   of FrontierDetection at FrontierDefaults with no filter and with NeighbourCountFilter,
    *   DensityRelativeCountFilter, PlaneDistanceFilter, PlaneProjectionFilter, HoleFilter and
    *   FreeSpaceFilter (its viewpoint A's sensor_origin_, its rays thinned A's points);
    *   PCL's pcl::NormalEstimationOMP (radius LNR) and pcl::BoundaryEstimation (radius LNR)
    *   swept over its angle threshold, on the same thinned A.
    * \ingroup evaluation
    * \beyondmethod{the project's own}
    */
  class TwoViewStudy
  {
    public:
      /** \brief Set MPD in metres (default FrontierDefaults::min_point_distance, 0.1). */
      inline void
      setMinPointDistance (double mpd)
      {
        mpd_ = mpd;
      }

      /** \brief Set r = LNR / MPD, above 1.5 (default FrontierDefaults::radius /
        * FrontierDefaults::min_point_distance, 3.5). */
      inline void
      setRatio (double ratio)
      {
        ratio_ = ratio;
      }

      /** \brief Set the number of OpenMP threads (default 0: all cores). */
      inline void
      setNumberOfThreads (unsigned int threads)
      {
        threads_ = threads;
      }

      /** \brief Set the initial guess of the transform from B's frame into A's (default the
        * identity). */
      inline void
      setInitialGuess (const Eigen::Matrix4f& guess)
      {
        guess_ = guess;
      }

      /** \brief Keep only the points whose distance from their cloud's sensor_origin_ lies in
        * [\a min_range, \a max_range], in metres (default 0 and infinity: every point). */
      inline void
      setRangeLimits (double min_range, double max_range)
      {
        min_range_ = min_range;
        max_range_ = max_range;
      }

      /** \brief Set the angle thresholds of BoundaryEstimation's sweep, in radians (default 0.1
        * to 6.2 in steps of 0.1, and pi / 2). */
      inline void
      setBoundaryAngles (const std::vector<double>& angles)
      {
        angles_ = angles;
      }

      /** \brief Register \a second (B, thinned) into the frame of \a map (A, thinned) from the
        * initial guess into \a registration, with the fitness and RMSE of \a second transformed
        * against \a map (TwoViewRegistration). False with a PCL_ERROR when a parameter is
        * invalid or a cloud is empty. */
      bool
      registerViews (const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& map,
                     const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& second,
                     TwoViewRegistration& registration) const;

      /** \brief Run the study on the views \a map (A) and \a second (B); false (and a PCL_ERROR)
        * when a parameter is invalid, a cloud has no finite point within the range limits, the
        * registration's RMSE exceeds MPD / 2 (then \a result holds the registration), or A has
        * no true frontier or no true non-frontier. */
      bool
      compute (const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& map,
               const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& second,
               TwoViewStudyResult& result) const;

    private:
      /** The parameters' check, with a PCL_ERROR naming the first invalid one. */
      bool
      checkParameters () const;

      /** The scores, the detector's labels and BoundaryEstimation on \a result's map. */
      void
      judge (TwoViewStudyResult& result) const;

      double mpd_ = FrontierDefaults::min_point_distance;
      double ratio_ = FrontierDefaults::radius / FrontierDefaults::min_point_distance;
      unsigned int threads_ = 0;
      Eigen::Matrix4f guess_ = Eigen::Matrix4f::Identity ();
      double min_range_ = 0.0;
      double max_range_ = std::numeric_limits<double>::infinity ();
      std::vector<double> angles_;
  };
} // namespace pcl_frontier
