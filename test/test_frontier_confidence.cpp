/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file test_frontier_confidence.cpp
 *  \brief The frontier confidence: its analytic values on a plane and a straight edge, its AUC
 *  against the plain score's on simulated organized scans with known truth, its use as
 *  FrontierDetection's decision, and the density-relative count test. The confidence's research
 *  variants are tested in test_confidence_variants.cpp.
 */
#include <pcl_frontier/filters/density_relative_count_filter.h>
#include <pcl_frontier/features/frontier_confidence.h>
#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/filters/neighbour_count_filter.h>
#include <pcl_frontier/evaluation/roc.h>

#include <pcl/search/kdtree.h>

#include <gtest/gtest.h>

#include "confidence_test_scans.h"
#include "test_helpers.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace
{
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;
  using pcl_frontier_test::nearest;
  using pcl_frontier_test::simulatedTableVoxels;
  using pcl_frontier_test::smallTableScan;
} // namespace

// A fine grid (h = LNR / 20) approximates the uniform disc the parts are scaled on: inside the
// plane every part is 0, on the straight open edge every part is 1.
TEST (FrontierConfidence, AnalyticPlaneAndStraightEdge)
{
  const double lnr = 0.4, h = lnr / 20.0;
  const Cloud::Ptr grid = pcl_frontier_test::cellCentredGrid (-0.6, 0.6, -1.0, 0.0, h);
  std::vector<pcl_frontier::NeighbourhoodScores> scores;
  pcl_frontier::computeNeighbourhoodScores<pcl::PointXYZ> (grid, lnr, 1, scores);
  ASSERT_EQ (scores.size (), grid->size ());
  const auto& inside = scores[nearest (*grid, 0.0, -0.5)];
  EXPECT_NEAR (inside.parts.projected, 0.0, 0.02);
  EXPECT_NEAR (inside.parts.missing_area, 0.0, 0.05);
  EXPECT_NEAR (inside.parts.anisotropy, 0.0, 0.05);
  EXPECT_NEAR (inside.confidence, 0.0, 0.05);
  // The edge y = 0 lies half a cell beyond the last row.
  const auto& edge = scores[nearest (*grid, 0.0, 0.0)];
  EXPECT_NEAR (edge.parts.projected, 1.0, 0.05);
  EXPECT_NEAR (edge.parts.missing_area, 1.0, 0.08);
  EXPECT_NEAR (edge.parts.anisotropy, 1.0, 0.08);
  EXPECT_NEAR (edge.confidence, 1.0, 0.06);
  EXPECT_GT (edge.confidence, pcl_frontier::kDefaultConfidenceThreshold);
  EXPECT_LT (inside.confidence, pcl_frontier::kDefaultConfidenceThreshold);
}

// The property: on simulated organized scans with known truth, the confidence ranks
// the frontiers at least as well as the plain score.

TEST (FrontierConfidence, AucAtLeastPlainOnSimulatedOrganizedScans)
{
  for (const std::uint32_t seed : {1u, 2u})
  {
    Cloud::Ptr voxels (new Cloud);
    std::vector<std::uint8_t> labels;
    double mpd = 0.0;
    ASSERT_TRUE (simulatedTableVoxels (seed, *voxels, labels, mpd));
    std::vector<pcl_frontier::NeighbourhoodScores> scores;
    pcl_frontier::computeNeighbourhoodScores<pcl::PointXYZ> (voxels, 3.5 * mpd, 0, scores);
    std::vector<float> plain, confidence;
    for (const auto& s : scores)
    {
      plain.push_back (s.score);
      confidence.push_back (s.confidence);
    }
    const double plain_auc = pcl_frontier::computeRoc (plain, labels).auc;
    const double confidence_auc = pcl_frontier::computeRoc (confidence, labels).auc;
    EXPECT_GT (plain_auc, 0.5) << "seed " << seed;
    EXPECT_GE (confidence_auc, plain_auc) << "seed " << seed;
  }
}

// FrontierDetection with the confidence decision keeps exactly the points whose confidence
// exceeds its threshold (no filter), with every thread count.
TEST (FrontierConfidence, DecisionOfFrontierDetection)
{
  Cloud::Ptr voxels (new Cloud);
  double mpd = 0.0;
  ASSERT_TRUE (smallTableScan (*voxels, mpd));
  const double lnr = 3.5 * mpd;
  std::vector<pcl_frontier::NeighbourhoodScores> scores;
  pcl_frontier::computeNeighbourhoodScores<pcl::PointXYZ> (voxels, lnr, 1, scores);

  for (const double threshold : {pcl_frontier::kDefaultConfidenceThreshold, 0.8})
  {
    pcl::Indices expected;
    for (std::size_t i = 0; i < scores.size (); ++i)
      if (static_cast<double> (scores[i].confidence) > threshold)
        expected.push_back (static_cast<pcl::index_t> (i));
    ASSERT_FALSE (expected.empty ());
    for (const unsigned int threads : {1u, 2u})
    {
      pcl_frontier::FrontierDetection<pcl::PointXYZ> detection;
      detection.setInputCloud (voxels);
      detection.setMinPointDistance (mpd);
      detection.setRadiusSearch (lnr);
      detection.setNumberOfThreads (threads);
      detection.setDecision (pcl_frontier::FrontierDecision::Confidence, threshold);
      EXPECT_EQ (detection.getDecision (), pcl_frontier::FrontierDecision::Confidence);
      pcl::Indices frontiers;
      detection.filter (frontiers);
      EXPECT_EQ (frontiers, expected) << "threshold " << threshold << ", threads " << threads;
    }
  }
  pcl_frontier::FrontierDetection<pcl::PointXYZ> bad;
  bad.setInputCloud (voxels);
  bad.setMinPointDistance (mpd);
  bad.setRadiusSearch (lnr);
  bad.setDecision (pcl_frontier::FrontierDecision::Confidence,
                   std::numeric_limits<double>::quiet_NaN ());
  pcl::Indices frontiers{1};
  bad.filter (frontiers);
  EXPECT_TRUE (frontiers.empty ());
}

// Item 4: where the density is a quarter of 1 / MPD^2 (points 2 MPD apart, as far from a depth
// sensor), the fixed count test keeps an interior point of a plane as a frontier; the count
// against the neighbourhood's own density removes it at both densities, and keeps the edge.
TEST (DensityRelativeCountFilter, IndependentOfDensity)
{
  pcl_frontier::FrontierParameters params; // MPD 0.1 m, LNR 0.35 m
  pcl_frontier::DensityRelativeCountFilter<pcl::PointXYZ> relative;
  pcl_frontier::NeighbourCountFilter<pcl::PointXYZ> fixed;
  std::vector<double> inside_ratio;
  for (const double spacing : {params.min_point_distance, 2.0 * params.min_point_distance})
  {
    const Cloud::Ptr plane = pcl_frontier_test::cellCentredGrid (-2.0, 2.0, -2.0, 0.0, spacing);
    pcl::search::KdTree<pcl::PointXYZ> search;
    search.setInputCloud (plane);
    auto statistics = [&] (std::size_t index)
    {
      pcl::Indices nn;
      std::vector<float> sqr;
      search.radiusSearch ((*plane)[index], params.radius, nn, sqr);
      pcl_frontier::NeighbourhoodStatistics stats;
      pcl_frontier::computeNeighbourhoodStatistics (*plane, nn, (*plane)[index], true, stats);
      return (stats);
    };
    auto inside = statistics (nearest (*plane, 0.0, -1.0));
    auto edge = statistics (nearest (*plane, 0.0, 0.0));
    EXPECT_FALSE (relative.isFrontier (inside, params)) << "spacing " << spacing;
    EXPECT_TRUE (relative.isFrontier (edge, params)) << "spacing " << spacing;
    inside_ratio.push_back (relative.countRatio (inside, params.radius));
    if (spacing > params.min_point_distance)
      EXPECT_TRUE (fixed.isFrontier (inside, params)) << "the fixed count misfires";
    else
      EXPECT_FALSE (fixed.isFrontier (inside, params));
  }
  // N / N_full of an interior point is about 1 at either density.
  EXPECT_NEAR (inside_ratio[0], 1.0, 0.15);
  EXPECT_NEAR (inside_ratio[1], 1.0, 0.25);
  pcl_frontier::DensityRelativeCountFilter<pcl::PointXYZ> bad;
  bad.setCountFraction (1.5);
  EXPECT_FALSE (bad.checkOwnParameters (params));
}
