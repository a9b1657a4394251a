/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
// LearnedFrontierScore (evaluation/learned_frontier_score.h): the compiled-in model separates
// the open row of a half plane from its interior, and ranks frontiers at least as well as the
// plain score on a simulated scan it was not trained on.
#include <pcl_frontier/evaluation/learned_frontier_score.h>
#include <pcl_frontier/evaluation/organized_ground_truth.h>
#include <pcl_frontier/evaluation/roc.h>
#include <pcl_frontier/sim/organized_scan_simulator.h>

#include <gtest/gtest.h>

#include "test_helpers.h"

#include <cmath>
#include <cstdint>
#include <vector>

namespace
{
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;

  /** A small simulated organized scan of the table scene \a seed, downsampled at twice its
    * median pixel spacing: \a voxels, their frontier \a labels and \a mpd. */
  bool
  tableVoxels (std::uint32_t seed, unsigned int width, Cloud& voxels,
               std::vector<std::uint8_t>& labels, double& mpd)
  {
    pcl_frontier::OrganizedScanSimulator simulator;
    simulator.setImageSize (width, width * 3 / 4);
    simulator.setFocalLength (525.0 * width / 640.0);
    simulator.setSeed (seed);
    simulator.setScene (pcl_frontier::OrganizedScanSimulator::tableScene (seed));
    Cloud::Ptr scan (new Cloud);
    simulator.scan (*scan);
    pcl_frontier::OrganizedGroundTruth<pcl::PointXYZ> truth;
    truth.setInputCloud (scan);
    mpd = 2.0 * truth.medianPixelSpacing ();
    pcl::Indices voxel_of_pixel;
    return (truth.downsample (mpd, voxels, labels, voxel_of_pixel));
  }
} // namespace

// On a half plane sampled at MPD the compiled-in model calls the open row a frontier and the
// interior not (its default threshold lies between them).
TEST (LearnedFrontierScore, HalfPlaneEdgeAndInterior)
{
  const double h = 0.1, lnr = 3.5 * h;
  const Cloud::Ptr grid = pcl_frontier_test::cellCentredGrid (-1.0, 1.0, -1.5, 0.0, h);
  std::vector<pcl_frontier::ConfidenceVariantScores> scores;
  pcl_frontier::computeConfidenceVariantScores<pcl::PointXYZ> (grid, lnr, h, 1, scores);
  const pcl_frontier::LearnedFrontierScore model;
  for (std::size_t i = 0; i < grid->size (); ++i)
  {
    const auto& p = (*grid)[i];
    if (std::abs (p.x) > 1.0 - lnr || p.y < -1.5 + lnr)
      continue;
    const double probability = model.probability (pcl_frontier::learnedScoreFeatures (scores[i]));
    if (p.y > -h)
      EXPECT_GT (probability, pcl_frontier::kDefaultLearnedThreshold) << p.x;
    else if (p.y < -lnr)
      EXPECT_LT (probability, pcl_frontier::kDefaultLearnedThreshold) << p.x << " " << p.y;
  }
}

// The property on a scan the model never saw (the weights come from table scenes 1 to
// 11 and the depthsim families' seeds 1 and 2): AUC and AP at least the plain score's.
TEST (LearnedFrontierScore, AtLeastPlainOnAnUnseenSimulatedScan)
{
  Cloud::Ptr voxels (new Cloud);
  std::vector<std::uint8_t> labels;
  double mpd = 0.0;
  ASSERT_TRUE (tableVoxels (12, 320, *voxels, labels, mpd));
  std::vector<pcl_frontier::ConfidenceVariantScores> scores;
  pcl_frontier::computeConfidenceVariantScores<pcl::PointXYZ> (voxels, 3.5 * mpd, mpd, 0, scores);
  const pcl_frontier::LearnedFrontierScore model;
  std::vector<float> plain, learned;
  for (const auto& s : scores)
  {
    plain.push_back (s.score);
    learned.push_back (static_cast<float> (model.logit (pcl_frontier::learnedScoreFeatures (s))));
  }
  const pcl_frontier::RocCurve a = pcl_frontier::computeRoc (learned, labels);
  const pcl_frontier::RocCurve b = pcl_frontier::computeRoc (plain, labels);
  EXPECT_GE (a.auc, b.auc);
  EXPECT_GE (a.average_precision, b.average_precision);
}
