/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file test_confidence_variants.cpp
 *  \brief The research variants of the frontier confidence (evaluation/confidence_variants.h):
 *  the rim-localised confidence, the angular gap and the gap confidence, and their scores of
 *  every point, whose core fields are computeNeighbourhoodScores()'s.
 */
#include <pcl_frontier/evaluation/confidence_variants.h>
#include <pcl_frontier/evaluation/roc.h>
#include <pcl_frontier/features/frontier_confidence.h>
#include <pcl_frontier/sim/shape_generator.h>

#include <pcl/search/kdtree.h>

#include <gtest/gtest.h>

#include "confidence_test_scans.h"
#include "test_helpers.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace
{
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;
  using pcl_frontier_test::nearest;
  using pcl_frontier_test::simulatedTableVoxels;
  using pcl_frontier_test::smallTableScan;

  /** Whether two floats (or doubles) hold the same bits. */
  template <typename T>
  bool
  sameBits (T a, T b)
  {
    return (std::memcmp (&a, &b, sizeof (T)) == 0);
  }
} // namespace

// The rim-localised confidence on an ideal half plane sampled at MPD (a square grid, the open
// edge half a cell beyond the last row): the outermost row faces unobserved space and no other
// row does (row k > 0 has row k - 1 one step ahead), so the score peaks at the outermost row of
// every column, which the confidence alone ranks less than 1 above the row inside it.
TEST (RimConfidence, PeaksAtTheOutermostRowOfAHalfPlane)
{
  const double mpd = 0.1, lnr = 3.5 * mpd;
  const Cloud::Ptr grid = pcl_frontier_test::cellCentredGrid (-2.0, 2.0, -2.0, 0.0, mpd);
  std::vector<pcl_frontier::ConfidenceVariantScores> scores;
  pcl_frontier::computeConfidenceVariantScores<pcl::PointXYZ> (grid, lnr, mpd, 1, scores);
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
      std::vector<pcl_frontier::ConfidenceVariantScores> scores;
      pcl_frontier::computeConfidenceVariantScores<pcl::PointXYZ> (labelled.cloud, lnr, mpd, 1,
                                                                   scores);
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

// The same bits for every thread count; the core fields are those of the core's
// computeNeighbourhoodScores(), bit for bit; confidence_rim is the confidence plus kRimBonus
// exactly where the point faces unobserved space; MPD outside (0, LNR) gives an empty result.
TEST (RimConfidence, SameForEveryThreadCountAndBadInput)
{
  Cloud::Ptr voxels (new Cloud);
  double mpd = 0.0;
  ASSERT_TRUE (smallTableScan (*voxels, mpd));
  const double lnr = 3.5 * mpd;
  std::vector<pcl_frontier::NeighbourhoodScores> core;
  std::vector<pcl_frontier::ConfidenceVariantScores> one;
  pcl_frontier::computeNeighbourhoodScores<pcl::PointXYZ> (voxels, lnr, 1, core);
  pcl_frontier::computeConfidenceVariantScores<pcl::PointXYZ> (voxels, lnr, mpd, 1, one);
  ASSERT_EQ (one.size (), voxels->size ());
  ASSERT_EQ (core.size (), one.size ());
  std::size_t open = 0;
  for (std::size_t i = 0; i < one.size (); ++i)
  {
    EXPECT_TRUE (sameBits (core[i].score, one[i].score)) << i;
    EXPECT_TRUE (sameBits (core[i].projected_score, one[i].projected_score)) << i;
    EXPECT_TRUE (sameBits (core[i].confidence, one[i].confidence)) << i;
    EXPECT_TRUE (sameBits (core[i].parts.projected, one[i].parts.projected)) << i;
    EXPECT_TRUE (sameBits (core[i].parts.missing_area, one[i].parts.missing_area)) << i;
    EXPECT_TRUE (sameBits (core[i].parts.anisotropy, one[i].parts.anisotropy)) << i;
    EXPECT_EQ (core[i].neighbours, one[i].neighbours) << i;
    EXPECT_EQ (one[i].confidence_rim,
               static_cast<float> (pcl_frontier::rimConfidence (
                 static_cast<double> (one[i].confidence), one[i].open_ahead)));
    open += one[i].open_ahead;
  }
  EXPECT_GT (open, 0u);
  EXPECT_LT (open, one.size () / 2);
  for (const unsigned int threads : {2u, 8u})
  {
    std::vector<pcl_frontier::ConfidenceVariantScores> many;
    pcl_frontier::computeConfidenceVariantScores<pcl::PointXYZ> (voxels, lnr, mpd, threads, many);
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
    std::vector<pcl_frontier::ConfidenceVariantScores> none (3);
    pcl_frontier::computeConfidenceVariantScores<pcl::PointXYZ> (voxels, lnr, bad, 1, none);
    EXPECT_TRUE (none.empty ()) << "MPD " << bad;
  }
}

namespace
{
  /** On simulated organized scans with known truth (seeds 1 and 2, 320 x 240 table scenes, MPD
    * twice the median pixel spacing, LNR 3.5 MPD), the score \a better ranks the frontiers at
    * least as well as the score \a base, in AUC and in average precision. */
  void
  expectRanksAtLeastAsWell (float pcl_frontier::ConfidenceVariantScores::*better,
                            float pcl_frontier::ConfidenceVariantScores::*base)
  {
    for (const std::uint32_t seed : {1u, 2u})
    {
      Cloud::Ptr voxels (new Cloud);
      std::vector<std::uint8_t> labels;
      double mpd = 0.0;
      ASSERT_TRUE (simulatedTableVoxels (seed, *voxels, labels, mpd));
      std::vector<pcl_frontier::ConfidenceVariantScores> scores;
      pcl_frontier::computeConfidenceVariantScores<pcl::PointXYZ> (voxels, 3.5 * mpd, mpd, 0,
                                                                   scores);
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
  expectRanksAtLeastAsWell (&pcl_frontier::ConfidenceVariantScores::confidence_rim,
                            &pcl_frontier::ConfidenceVariantScores::confidence);
}

namespace
{
  /** The angular gap of the point of \a cloud at the origin (which must hold one), from its LNR
    * neighbourhood as computeConfidenceVariantScores forms it (statistics with the covariance,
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

// The same bits for every thread count; the angular gap is in [0, 2]; confidence_gap is
// gapConfidence() of the stored parts, angular gap and open_ahead.
TEST (GapConfidence, SameForEveryThreadCount)
{
  Cloud::Ptr voxels (new Cloud);
  double mpd = 0.0;
  ASSERT_TRUE (smallTableScan (*voxels, mpd));
  const double lnr = 3.5 * mpd;
  std::vector<pcl_frontier::ConfidenceVariantScores> one;
  pcl_frontier::computeConfidenceVariantScores<pcl::PointXYZ> (voxels, lnr, mpd, 1, one);
  ASSERT_EQ (one.size (), voxels->size ());
  std::size_t edges = 0;
  for (std::size_t i = 0; i < one.size (); ++i)
  {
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
    std::vector<pcl_frontier::ConfidenceVariantScores> many;
    pcl_frontier::computeConfidenceVariantScores<pcl::PointXYZ> (voxels, lnr, mpd, threads, many);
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
  expectRanksAtLeastAsWell (&pcl_frontier::ConfidenceVariantScores::confidence_gap,
                            &pcl_frontier::ConfidenceVariantScores::confidence_rim);
}
