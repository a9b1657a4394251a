/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file test_frontier_confidence.cpp
 *  \brief The frontier confidence: its analytic values on a plane and a straight edge, its AUC
 *  against the plain score's on simulated organized scans with known truth, its use as
 *  FrontierDetection's decision, the density-relative count test, the rim-localised
 *  confidence, and the angular gap and the gap confidence.
 */
#include <pcl_frontier/filters/density_relative_count_filter.h>
#include <pcl_frontier/features/frontier_confidence.h>
#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/filters/neighbour_count_filter.h>
#include <pcl_frontier/evaluation/organized_ground_truth.h>
#include <pcl_frontier/sim/organized_scan_simulator.h>
#include <pcl_frontier/evaluation/roc.h>
#include <pcl_frontier/sim/shape_generator.h>

#include <pcl/search/kdtree.h>

#include <gtest/gtest.h>

#include "test_helpers.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

namespace
{
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;

  /** The index of the point of \a cloud nearest to (x, y, 0). */
  std::size_t
  nearest (const Cloud& cloud, double x, double y)
  {
    std::size_t best = 0;
    double best_d = 1e30;
    for (std::size_t i = 0; i < cloud.size (); ++i)
    {
      const double d = std::hypot (cloud[i].x - x, cloud[i].y - y);
      if (d < best_d)
      {
        best_d = d;
        best = i;
      }
    }
    return (best);
  }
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
namespace
{
  /** A simulated organized scan (320 x 240) of the table scene \a seed, downsampled at MPD =
    * twice its median pixel spacing: \a voxels, their frontier \a labels and \a mpd. */
  bool
  simulatedTableVoxels (std::uint32_t seed, Cloud& voxels, std::vector<std::uint8_t>& labels,
                        double& mpd)
  {
    pcl_frontier::OrganizedScanSimulator simulator;
    simulator.setImageSize (320, 240);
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

namespace
{
  /** A small organized scan (160 x 120, focal length 131.25 px) of the simulator's table scene
    * 4, downsampled at MPD = twice its median pixel spacing: \a voxels and \a mpd. */
  bool
  smallTableScan (Cloud& voxels, double& mpd)
  {
    pcl_frontier::OrganizedScanSimulator simulator;
    simulator.setImageSize (160, 120);
    simulator.setFocalLength (131.25);
    simulator.setScene (pcl_frontier::OrganizedScanSimulator::tableScene (4));
    Cloud::Ptr scan (new Cloud);
    simulator.scan (*scan);
    pcl_frontier::OrganizedGroundTruth<pcl::PointXYZ> truth;
    truth.setInputCloud (scan);
    mpd = 2.0 * truth.medianPixelSpacing ();
    std::vector<std::uint8_t> labels;
    pcl::Indices voxel_of_pixel;
    return (truth.downsample (mpd, voxels, labels, voxel_of_pixel));
  }
} // namespace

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

// The rim-localised confidence on an ideal half plane sampled at MPD (a square grid, the open
// edge half a cell beyond the last row): the outermost row faces unobserved space and no other
// row does (row k > 0 has row k - 1 one step ahead), so the score peaks at the outermost row of
// every column, which the confidence alone ranks less than 1 above the row inside it.
TEST (RimConfidence, PeaksAtTheOutermostRowOfAHalfPlane)
{
  const double mpd = 0.1, lnr = 3.5 * mpd;
  const Cloud::Ptr grid = pcl_frontier_test::cellCentredGrid (-2.0, 2.0, -2.0, 0.0, mpd);
  std::vector<pcl_frontier::NeighbourhoodScores> scores;
  pcl_frontier::computeNeighbourhoodScores<pcl::PointXYZ> (grid, lnr, mpd, 1, scores);
  ASSERT_EQ (scores.size (), grid->size ());
  std::size_t columns = 0;
  for (double x = -1.45; x < 1.5; x += mpd)
  {
    // Rows from the edge inwards, farther than LNR from the other borders.
    std::vector<std::size_t> column;
    for (double y = -0.05; y > -1.6; y -= mpd)
      column.push_back (nearest (*grid, x, y));
    const auto& rim = scores[column[0]];
    EXPECT_TRUE (rim.open_ahead) << "x " << x;
    EXPECT_FLOAT_EQ (rim.confidence_rim,
                     static_cast<float> (rim.confidence + pcl_frontier::kRimBonus));
    EXPECT_LT (scores[column[1]].confidence, rim.confidence + 1.0f);
    for (std::size_t k = 1; k < column.size (); ++k)
    {
      const auto& inside = scores[column[k]];
      EXPECT_FALSE (inside.open_ahead) << "x " << x << ", row " << k;
      EXPECT_EQ (inside.confidence_rim, inside.confidence) << "x " << x << ", row " << k;
      EXPECT_LT (inside.confidence_rim, rim.confidence_rim) << "x " << x << ", row " << k;
    }
    ++columns;
  }
  EXPECT_EQ (columns, 30u);
}

// A crease (where two faces of the open box and of the tunnel meet) is not an open rim: the
// plane fitted there is tilted between the two faces, and the sector ahead, measured in that
// plane, still holds the neighbours on the faces. (Measured in 3D instead, the sector misses
// them at 97 of the 941 crease points of these clouds: doc/real_scans.md.)
TEST (RimConfidence, CreaseIsNotOpen)
{
  const double mpd = 0.1, lnr = 3.5 * mpd;
  std::size_t creases = 0, rims = 0, open_rims = 0;
  for (const pcl_frontier::Shape shape : {pcl_frontier::Shape::Cube, pcl_frontier::Shape::Tunnel})
    for (unsigned int seed = 1; seed <= 5; ++seed)
    {
      pcl_frontier::ShapeGenerator generator;
      generator.setMinPointDistance (mpd);
      generator.setSeed (seed);
      const pcl_frontier::LabelledCloud labelled = generator.generate (shape);
      std::vector<pcl_frontier::NeighbourhoodScores> scores;
      pcl_frontier::computeNeighbourhoodScores<pcl::PointXYZ> (labelled.cloud, lnr, mpd, 1, scores);
      ASSERT_EQ (scores.size (), labelled.cloud->size ());
      for (std::size_t i = 0; i < scores.size (); ++i)
        if (labelled.frontier[i])
        {
          ++rims;
          open_rims += scores[i].open_ahead;
        }
        else if (labelled.geometric_edge[i])
        {
          ++creases;
          EXPECT_FALSE (scores[i].open_ahead)
            << pcl_frontier::shapeName (shape) << " seed " << seed << " point " << i;
        }
    }
  EXPECT_GT (creases, 500u);
  // Most of the true frontiers (within MPD of an open edge) face unobserved space.
  EXPECT_GT (open_rims, rims * 8 / 10);
}

// The same bits for every thread count; the overload without MPD gives the same confidence and
// leaves the rim fields unset; confidence_rim is the confidence plus kRimBonus exactly where the
// point faces unobserved space; MPD outside (0, LNR) gives an empty result.
TEST (RimConfidence, SameForEveryThreadCountAndBadInput)
{
  Cloud::Ptr voxels (new Cloud);
  double mpd = 0.0;
  ASSERT_TRUE (smallTableScan (*voxels, mpd));
  const double lnr = 3.5 * mpd;
  std::vector<pcl_frontier::NeighbourhoodScores> without, one;
  pcl_frontier::computeNeighbourhoodScores<pcl::PointXYZ> (voxels, lnr, 1, without);
  pcl_frontier::computeNeighbourhoodScores<pcl::PointXYZ> (voxels, lnr, mpd, 1, one);
  ASSERT_EQ (one.size (), voxels->size ());
  std::size_t open = 0;
  for (std::size_t i = 0; i < one.size (); ++i)
  {
    EXPECT_EQ (without[i].confidence, one[i].confidence);
    EXPECT_FALSE (without[i].open_ahead);
    EXPECT_TRUE (std::isnan (without[i].confidence_rim));
    EXPECT_EQ (one[i].confidence_rim,
               static_cast<float> (pcl_frontier::rimConfidence (
                 static_cast<double> (one[i].confidence), one[i].open_ahead)));
    open += one[i].open_ahead;
  }
  EXPECT_GT (open, 0u);
  EXPECT_LT (open, one.size () / 2);
  for (const unsigned int threads : {2u, 8u})
  {
    std::vector<pcl_frontier::NeighbourhoodScores> many;
    pcl_frontier::computeNeighbourhoodScores<pcl::PointXYZ> (voxels, lnr, mpd, threads, many);
    ASSERT_EQ (many.size (), one.size ());
    for (std::size_t i = 0; i < one.size (); ++i)
    {
      EXPECT_EQ (many[i].open_ahead, one[i].open_ahead) << "threads " << threads;
      EXPECT_EQ (std::memcmp (&many[i].confidence_rim, &one[i].confidence_rim, sizeof (float)), 0)
        << "threads " << threads;
    }
  }
  for (const double bad : {0.0, -mpd, lnr, 2.0 * lnr, std::numeric_limits<double>::quiet_NaN ()})
  {
    std::vector<pcl_frontier::NeighbourhoodScores> none (3);
    pcl_frontier::computeNeighbourhoodScores<pcl::PointXYZ> (voxels, lnr, bad, 1, none);
    EXPECT_TRUE (none.empty ()) << "MPD " << bad;
  }
}

namespace
{
  /** On simulated organized scans with known truth (seeds 1 and 2, 320 x 240 table scenes, MPD
    * twice the median pixel spacing, LNR 3.5 MPD), the score \a better ranks the frontiers at
    * least as well as the score \a base, in AUC and in average precision. */
  void
  expectRanksAtLeastAsWell (float pcl_frontier::NeighbourhoodScores::*better,
                            float pcl_frontier::NeighbourhoodScores::*base)
  {
    for (const std::uint32_t seed : {1u, 2u})
    {
      Cloud::Ptr voxels (new Cloud);
      std::vector<std::uint8_t> labels;
      double mpd = 0.0;
      ASSERT_TRUE (simulatedTableVoxels (seed, *voxels, labels, mpd));
      std::vector<pcl_frontier::NeighbourhoodScores> scores;
      pcl_frontier::computeNeighbourhoodScores<pcl::PointXYZ> (voxels, 3.5 * mpd, mpd, 0, scores);
      std::vector<float> better_scores, base_scores;
      for (const auto& s : scores)
      {
        better_scores.push_back (s.*better);
        base_scores.push_back (s.*base);
      }
      const pcl_frontier::RocCurve base_roc = pcl_frontier::computeRoc (base_scores, labels);
      const pcl_frontier::RocCurve better_roc = pcl_frontier::computeRoc (better_scores, labels);
      EXPECT_GE (better_roc.auc, base_roc.auc) << "seed " << seed;
      EXPECT_GE (better_roc.average_precision, base_roc.average_precision) << "seed " << seed;
    }
  }
} // namespace

// On simulated organized scans with known truth, the rim-localised confidence ranks the
// frontiers at least as well as the confidence, in AUC and in average precision.
TEST (RimConfidence, AtLeastTheConfidenceOnSimulatedOrganizedScans)
{
  expectRanksAtLeastAsWell (&pcl_frontier::NeighbourhoodScores::confidence_rim,
                            &pcl_frontier::NeighbourhoodScores::confidence);
}

namespace
{
  /** The angular gap of the point of \a cloud at the origin (which must hold one), from its LNR
    * neighbourhood as computeNeighbourhoodScores forms it (statistics with the covariance,
    * plane fitted). */
  double
  gapAtOrigin (const Cloud::Ptr& cloud, double lnr)
  {
    pcl::search::KdTree<pcl::PointXYZ> tree (false);
    tree.setInputCloud (cloud);
    const pcl::PointXYZ origin (0.0f, 0.0f, 0.0f);
    pcl::Indices nn;
    std::vector<float> sqr;
    tree.radiusSearch (origin, lnr, nn, sqr);
    pcl_frontier::NeighbourhoodStatistics stats;
    pcl_frontier::computeNeighbourhoodStatistics (*cloud, nn, origin, true, stats);
    stats.fitPlane ();
    return (pcl_frontier::angularGap (*cloud, nn, origin, stats));
  }

  /** A square grid of spacing \a mpd, rows k = k0..k1 at y = k mpd, columns -6..6, each point
    * but the origin moved by up to \a jitter in x and y (uniform), y clipped to at most 0 where
    * \a half_plane (so every point lies in the half plane y <= 0). */
  Cloud::Ptr
  jitteredGrid (double mpd, double jitter, int k0, int k1, bool half_plane)
  {
    std::mt19937 random (7);
    std::uniform_real_distribution<double> shift (-jitter, jitter);
    Cloud::Ptr cloud (new Cloud);
    for (int k = k0; k <= k1; ++k)
      for (int i = -6; i <= 6; ++i)
      {
        double x = i * mpd, y = k * mpd;
        if (i != 0 || k != 0)
        {
          x += shift (random);
          y += shift (random);
        }
        if (half_plane)
          y = std::min (y, 0.0);
        cloud->push_back (pcl::PointXYZ (static_cast<float> (x), static_cast<float> (y), 0.0f));
      }
    return (cloud);
  }
} // namespace

// The angular gap on a half disc and inside a plane sampled at MPD, with the bounds the
// sampling gives. Grid of spacing MPD, every point but the test point moved by up to j = MPD / 4
// in x and y, LNR = 3.5 MPD.
// Half disc (the test point on the edge y = 0, every point at y <= 0): the half y > 0 is empty,
// so the gap is at least pi; the next points along the edge on either side (columns +-1 of the
// edge row) lie within angle atan (j / (MPD - j)) below the edge line, so the gap is at most
// pi + 2 atan (j / (MPD - j)), i.e. in units of pi in [1, 1 + 2 atan (1/3) / pi] = [1, 1.205].
// Interior: the 8 nearest grid neighbours lie 45 deg apart; a shift of up to j sqrt 2 turns the
// direction of one at distance D by at most asin (j sqrt 2 / D), so no gap between consecutive
// directions exceeds pi / 4 + asin (sqrt 2 / 4) + asin (1 / 4) = 1.400 rad, below pi / 2.
TEST (AngularGap, HalfDiscAndInteriorSampledAtMpd)
{
  const double mpd = 0.1, lnr = 3.5 * mpd, j = 0.25 * mpd;
  const double half_disc = gapAtOrigin (jitteredGrid (mpd, j, -6, 0, true), lnr);
  EXPECT_GE (half_disc, 1.0 - 1e-9);
  EXPECT_LE (half_disc, 1.0 + 2.0 * std::atan (j / (mpd - j)) / M_PI);
  const double interior = gapAtOrigin (jitteredGrid (mpd, j, -6, 6, false), lnr);
  const double bound = M_PI / 4.0 + std::asin (j * std::sqrt (2.0) / mpd) + std::asin (j / mpd);
  EXPECT_LT (bound, M_PI / 2.0);
  EXPECT_GT (interior, 0.0);
  EXPECT_LE (interior * M_PI, bound);
}

// The analytic values on exact samplings: a straight edge of a grid 1 (pi), a 90 deg corner 1.5,
// the end of a line of samples 2, a point alone kAngularGapNoDirections = 2, and so is a point
// with a second one at the same place (no direction) or an exactly straight line through it (no
// plane: the covariance has two zero eigenvalues). A line through the point whose samples lie
// e = MPD / 1000 off it, alternately on either side, has a plane; every direction is within
// atan (e / MPD) of the line's, so the gap is within 2 atan (1 / 1000) / pi of 1.
TEST (AngularGap, AnalyticValues)
{
  const double mpd = 0.1, lnr = 3.5 * mpd;
  auto grid = [&] (int x0, int x1, int y0, int y1)
  {
    Cloud::Ptr cloud (new Cloud);
    for (int i = x0; i <= x1; ++i)
      for (int k = y0; k <= y1; ++k)
        cloud->push_back (
          pcl::PointXYZ (static_cast<float> (i * mpd), static_cast<float> (k * mpd), 0.0f));
    return (cloud);
  };
  EXPECT_NEAR (gapAtOrigin (grid (-6, 6, -6, 0), lnr), 1.0, 1e-9);
  EXPECT_NEAR (gapAtOrigin (grid (0, 6, -6, 0), lnr), 1.5, 1e-9);
  EXPECT_NEAR (gapAtOrigin (grid (0, 6, 0, 0), lnr), 2.0, 1e-9);
  const Cloud::Ptr line = grid (-6, 6, 0, 0);
  EXPECT_EQ (gapAtOrigin (line, lnr), pcl_frontier::kAngularGapNoDirections);
  for (std::size_t k = 0; k < line->size (); ++k)
    if ((*line)[k].x != 0.0f)
      (*line)[k].y = static_cast<float> ((k % 2 == 0 ? 1e-3 : -1e-3) * mpd);
  EXPECT_NEAR (gapAtOrigin (line, lnr), 1.0, 2.0 * std::atan (1e-3) / M_PI);
  const Cloud::Ptr alone = grid (0, 0, 0, 0);
  EXPECT_EQ (gapAtOrigin (alone, lnr), pcl_frontier::kAngularGapNoDirections);
  alone->push_back (pcl::PointXYZ (0.0f, 0.0f, 0.0f));
  EXPECT_EQ (gapAtOrigin (alone, lnr), pcl_frontier::kAngularGapNoDirections);
}

// The same bits for every thread count; the overload without MPD leaves the gap fields unset;
// confidence_gap is gapConfidence() of the stored parts, angular gap and open_ahead.
TEST (GapConfidence, SameForEveryThreadCount)
{
  Cloud::Ptr voxels (new Cloud);
  double mpd = 0.0;
  ASSERT_TRUE (smallTableScan (*voxels, mpd));
  const double lnr = 3.5 * mpd;
  std::vector<pcl_frontier::NeighbourhoodScores> without, one;
  pcl_frontier::computeNeighbourhoodScores<pcl::PointXYZ> (voxels, lnr, 1, without);
  pcl_frontier::computeNeighbourhoodScores<pcl::PointXYZ> (voxels, lnr, mpd, 1, one);
  ASSERT_EQ (one.size (), voxels->size ());
  std::size_t edges = 0;
  for (std::size_t i = 0; i < one.size (); ++i)
  {
    EXPECT_TRUE (std::isnan (without[i].angular_gap));
    EXPECT_TRUE (std::isnan (without[i].confidence_gap));
    ASSERT_GE (one[i].angular_gap, 0.0);
    ASSERT_LE (one[i].angular_gap, 2.0);
    EXPECT_EQ (one[i].confidence_gap, static_cast<float> (pcl_frontier::gapConfidence (
                                        one[i].parts, one[i].angular_gap, one[i].open_ahead)));
    edges += one[i].angular_gap >= 1.0;
  }
  EXPECT_GT (edges, 0u);
  EXPECT_LT (edges, one.size () / 2);
  for (const unsigned int threads : {2u, 8u})
  {
    std::vector<pcl_frontier::NeighbourhoodScores> many;
    pcl_frontier::computeNeighbourhoodScores<pcl::PointXYZ> (voxels, lnr, mpd, threads, many);
    ASSERT_EQ (many.size (), one.size ());
    for (std::size_t i = 0; i < one.size (); ++i)
    {
      EXPECT_EQ (std::memcmp (&many[i].angular_gap, &one[i].angular_gap, sizeof (double)), 0)
        << "threads " << threads;
      EXPECT_EQ (std::memcmp (&many[i].confidence_gap, &one[i].confidence_gap, sizeof (float)), 0)
        << "threads " << threads;
    }
  }
}

// On simulated organized scans with known truth, the gap confidence ranks the frontiers at
// least as well as the rim-localised confidence, in AUC and in average precision.
TEST (GapConfidence, AtLeastTheRimConfidenceOnSimulatedOrganizedScans)
{
  expectRanksAtLeastAsWell (&pcl_frontier::NeighbourhoodScores::confidence_gap,
                            &pcl_frontier::NeighbourhoodScores::confidence_rim);
}
