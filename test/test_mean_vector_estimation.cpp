/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "test_helpers.h"

#include <pcl_frontier/features/mean_vector_estimation.h>
#include <pcl_frontier/sim/shape_generator.h>

#include <pcl/search/kdtree.h>

#include <gtest/gtest.h>

#include <cmath>

using pcl_frontier::FrontierScore;
using pcl_frontier::MeanVectorEstimation;
using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Scores = pcl::PointCloud<FrontierScore>;

namespace
{
  constexpr double kRadius = 0.35;
  // Grid spacing of the analytic tests: R / h = 70. The discrete neighbourhood differs from the
  // continuous disc by the lattice points near the circle (Gauss's circle problem: a relative
  // error of the order of (h / R)^(4/3) = 0.004 in area and centroid), so 0.01 bounds the score
  // error with margin.
  constexpr double kSpacing = 0.005;
  constexpr double kTolerance = 0.01;

  /** Score of the point of \a cloud at (x, y, 0), computed against the whole cloud. */
  FrontierScore
  scoreAt (const Cloud::Ptr& cloud, float x, float y)
  {
    Cloud::Ptr query (new Cloud);
    query->push_back (pcl::PointXYZ (x, y, 0.0f));
    cloud->push_back (query->front ()); // the test point is part of the map
    MeanVectorEstimation<pcl::PointXYZ> mve;
    mve.setInputCloud (query);
    mve.setSearchSurface (cloud);
    mve.setRadiusSearch (kRadius);
    Scores scores;
    mve.compute (scores);
    cloud->points.pop_back ();
    cloud->width = static_cast<std::uint32_t> (cloud->size ());
    EXPECT_EQ (scores.size (), 1u);
    return (scores.front ());
  }
} // namespace

TEST (MeanVectorEstimation, StraightEdgeScoresFourOverThreePi)
{
  // Half plane y >= 0: the neighbourhood is a half disc whose centroid lies 4R / (3 pi) inwards.
  const auto plane = pcl_frontier_test::cellCentredGrid (-1.0, 1.0, 0.0, 1.0, kSpacing);
  const FrontierScore s = scoreAt (plane, 0.0f, 0.0f);
  EXPECT_NEAR (s.score, 4.0 / (3.0 * M_PI), kTolerance);
  // The direction points from P_m towards P_t: out of the surface, along -y.
  EXPECT_NEAR (s.direction_y, -1.0, 1e-3);
  EXPECT_NEAR (s.direction_x, 0.0, 1e-3);
  EXPECT_NEAR (s.direction_z, 0.0, 1e-6);
  // About half a disc of neighbours: pi R^2 / (2 h^2).
  EXPECT_NEAR (s.neighbours, M_PI * kRadius * kRadius / (2 * kSpacing * kSpacing), 100);
}

TEST (MeanVectorEstimation, RightAngleCornerScoresPointSix)
{
  // Quarter plane x, y >= 0: the centroid of a quarter disc is (4R / 3pi, 4R / 3pi).
  const auto plane = pcl_frontier_test::cellCentredGrid (0.0, 1.0, 0.0, 1.0, kSpacing);
  const FrontierScore s = scoreAt (plane, 0.0f, 0.0f);
  EXPECT_NEAR (s.score, 4.0 * std::sqrt (2.0) / (3.0 * M_PI), kTolerance);
  EXPECT_NEAR (s.direction_x, -std::sqrt (0.5), 1e-3);
  EXPECT_NEAR (s.direction_y, -std::sqrt (0.5), 1e-3);
}

TEST (MeanVectorEstimation, InteriorPointScoresNearZero)
{
  const auto plane = pcl_frontier_test::cellCentredGrid (-1.0, 1.0, -1.0, 1.0, kSpacing);
  const FrontierScore s = scoreAt (plane, 0.0f, 0.0f);
  EXPECT_NEAR (s.score, 0.0, kTolerance);
  EXPECT_NEAR (s.neighbours, M_PI * kRadius * kRadius / (kSpacing * kSpacing), 200);
}

TEST (MeanVectorEstimation, IdenticalForEveryThreadCount)
{
  pcl_frontier::ShapeGenerator generator;
  generator.setSeed (3);
  generator.setNoiseStdDev (0.005);
  const auto tunnel = generator.generate (pcl_frontier::Shape::Tunnel);
  ASSERT_GT (tunnel.cloud->size (), 1000u);
  for (const bool projection : {false, true})
  {
    Scores reference;
    for (const unsigned int threads : {1u, 2u, 4u})
    {
      MeanVectorEstimation<pcl::PointXYZ> mve (threads);
      mve.setInputCloud (tunnel.cloud);
      mve.setRadiusSearch (kRadius);
      mve.setPlaneProjection (projection);
      Scores scores;
      mve.compute (scores);
      ASSERT_EQ (scores.size (), tunnel.cloud->size ());
      if (threads == 1)
        reference = scores;
      else
        EXPECT_TRUE (pcl_frontier_test::identical (scores, reference))
          << threads << " threads, projection " << projection;
    }
  }
}

TEST (MeanVectorEstimation, SearchSurfaceScoresASubsetAgainstTheWholeMap)
{
  pcl_frontier::ShapeGenerator generator;
  const auto sphere = generator.generate (pcl_frontier::Shape::Sphere);
  MeanVectorEstimation<pcl::PointXYZ> all;
  all.setInputCloud (sphere.cloud);
  all.setRadiusSearch (kRadius);
  Scores everything;
  all.compute (everything);

  pcl::IndicesPtr some (new pcl::Indices);
  Cloud::Ptr queries (new Cloud);
  for (std::size_t i = 0; i < sphere.cloud->size (); i += 37)
  {
    some->push_back (static_cast<int> (i));
    queries->push_back ((*sphere.cloud)[i]);
  }
  // Indices into the map itself...
  MeanVectorEstimation<pcl::PointXYZ> indexed;
  indexed.setInputCloud (sphere.cloud);
  indexed.setIndices (some);
  indexed.setRadiusSearch (kRadius);
  Scores by_index;
  indexed.compute (by_index);
  // ... and a separate query cloud against the map as search surface.
  MeanVectorEstimation<pcl::PointXYZ> surface;
  surface.setInputCloud (queries);
  surface.setSearchSurface (sphere.cloud);
  surface.setRadiusSearch (kRadius);
  Scores by_surface;
  surface.compute (by_surface);

  ASSERT_EQ (by_index.size (), some->size ());
  ASSERT_EQ (by_surface.size (), some->size ());
  for (std::size_t k = 0; k < some->size (); ++k)
  {
    const FrontierScore& expected = everything[(*some)[k]];
    EXPECT_EQ (by_index[k].score, expected.score);
    EXPECT_EQ (by_index[k].neighbours, expected.neighbours);
    EXPECT_EQ (by_surface[k].score, expected.score);
    EXPECT_EQ (by_surface[k].neighbours, expected.neighbours);
  }
}

TEST (MeanVectorEstimation, PlaneProjectionRemovesTheBendOfACrease)
{
  // Floor y >= 0 and wall z >= 0 meeting at a right angle along the x axis. At the crease the
  // mean vector points into the bend: offset (0, 2R / 3pi, 2R / 3pi), score 2 sqrt(2) / (3 pi),
  // entirely along the fitted plane's normal, so the projected score is about 0.
  Cloud::Ptr crease (new Cloud);
  const auto floor = pcl_frontier_test::cellCentredGrid (-1.0, 1.0, 0.0, 1.0, kSpacing);
  for (const auto& p : *floor)
  {
    crease->push_back (p);
    crease->push_back (pcl::PointXYZ (p.x, 0.0f, p.y));
  }
  crease->push_back (pcl::PointXYZ (0.0f, 0.0f, 0.0f));
  Cloud::Ptr query (new Cloud);
  query->push_back (crease->back ());
  for (const bool projection : {false, true})
  {
    MeanVectorEstimation<pcl::PointXYZ> mve;
    mve.setInputCloud (query);
    mve.setSearchSurface (crease);
    mve.setRadiusSearch (kRadius);
    mve.setPlaneProjection (projection);
    Scores s;
    mve.compute (s);
    ASSERT_EQ (s.size (), 1u);
    if (projection)
      EXPECT_NEAR (s[0].score, 0.0, kTolerance);
    else
      EXPECT_NEAR (s[0].score, 2.0 * std::sqrt (2.0) / (3.0 * M_PI), kTolerance);
  }
}

TEST (MeanVectorEstimation, NonFinitePointsGetNaNAndMarkTheOutput)
{
  pcl_frontier::ShapeGenerator generator;
  const auto plane = generator.generate (pcl_frontier::Shape::Plane);
  Cloud::Ptr holed (new Cloud (*plane.cloud));
  const float nan = std::numeric_limits<float>::quiet_NaN ();
  holed->push_back (pcl::PointXYZ (nan, nan, nan));
  holed->push_back (pcl::PointXYZ (std::numeric_limits<float>::infinity (), 0.0f, 0.0f));
  holed->is_dense = false;

  Scores clean, with_holes;
  MeanVectorEstimation<pcl::PointXYZ> mve;
  mve.setRadiusSearch (kRadius);
  mve.setInputCloud (plane.cloud);
  mve.compute (clean);
  mve.setInputCloud (holed);
  mve.compute (with_holes);
  ASSERT_EQ (with_holes.size (), holed->size ());
  EXPECT_FALSE (with_holes.is_dense);
  EXPECT_TRUE (clean.is_dense);
  EXPECT_TRUE (std::isnan (with_holes[holed->size () - 1].score));
  EXPECT_TRUE (std::isnan (with_holes[holed->size () - 2].score));
  EXPECT_EQ (with_holes[holed->size () - 1].neighbours, 0u);
  // The finite points do not see the holes.
  for (std::size_t i = 0; i < clean.size (); ++i)
    ASSERT_EQ (with_holes[i].score, clean[i].score);
}

TEST (MeanVectorEstimation, RefusesKSearchAndBadRadius)
{
  pcl_frontier::ShapeGenerator generator;
  const auto plane = generator.generate (pcl_frontier::Shape::Plane);
  MeanVectorEstimation<pcl::PointXYZ> mve;
  mve.setInputCloud (plane.cloud);
  Scores scores;

  mve.setKSearch (10); // a k-search is not the method
  scores.resize (5);
  mve.compute (scores);
  EXPECT_TRUE (scores.empty ());

  mve.setKSearch (0);
  for (const double radius : {0.0, -0.35, std::numeric_limits<double>::quiet_NaN ()})
  {
    mve.setRadiusSearch (radius);
    scores.resize (5);
    mve.compute (scores);
    EXPECT_TRUE (scores.empty ()) << radius;
  }

  MeanVectorEstimation<pcl::PointXYZ> no_input;
  no_input.setRadiusSearch (kRadius);
  scores.resize (5);
  no_input.compute (scores);
  EXPECT_TRUE (scores.empty ());
}

TEST (MeanVectorEstimation, OutOfRangeIndicesGiveNoOutput)
{
  pcl_frontier::ShapeGenerator generator;
  const auto plane = generator.generate (pcl_frontier::Shape::Plane);
  pcl::IndicesPtr bad (new pcl::Indices{0, 1, static_cast<int> (plane.cloud->size ())});
  MeanVectorEstimation<pcl::PointXYZ> mve;
  mve.setInputCloud (plane.cloud);
  mve.setIndices (bad);
  mve.setRadiusSearch (kRadius);
  Scores scores;
  mve.compute (scores);
  EXPECT_TRUE (scores.empty ());
}

TEST (MeanVectorEstimation, DegenerateCloudsDoNotCrash)
{
  MeanVectorEstimation<pcl::PointXYZ> mve;
  mve.setRadiusSearch (kRadius);
  Scores scores;

  Cloud::Ptr one (new Cloud);
  one->push_back (pcl::PointXYZ (1.0f, 2.0f, 3.0f));
  mve.setInputCloud (one);
  mve.compute (scores);
  ASSERT_EQ (scores.size (), 1u);
  EXPECT_EQ (scores[0].score, 0.0f); // alone: P_m = P_t
  EXPECT_EQ (scores[0].neighbours, 1u);
  EXPECT_EQ (scores[0].direction_x, 0.0f);

  Cloud::Ptr copies (new Cloud);
  for (int i = 0; i < 1000; ++i)
    copies->push_back (pcl::PointXYZ (1.0f, 2.0f, 3.0f));
  mve.setInputCloud (copies);
  mve.compute (scores);
  ASSERT_EQ (scores.size (), 1000u);
  for (const auto& s : scores)
  {
    EXPECT_EQ (s.score, 0.0f);
    EXPECT_EQ (s.neighbours, 1000u);
  }

  Cloud::Ptr empty (new Cloud);
  mve.setInputCloud (empty);
  mve.compute (scores);
  EXPECT_TRUE (scores.empty ());
}

TEST (MeanVectorEstimation, OneEstimatorOverCloudsOfChangingSizeAndIndicesEqualsFreshOnes)
{
  // compute () sizes the whole cloud's indices and the output before PCL does; a smaller, a
  // larger cloud and a set of indices in turn must each give a fresh estimator's scores.
  pcl_frontier::ShapeGenerator generator;
  const auto large = generator.generate (pcl_frontier::Shape::Plane).cloud;
  Cloud::Ptr small (new Cloud);
  for (std::size_t i = 0; i < large->size (); i += 2)
    small->push_back ((*large)[i]);
  auto indices = pcl::make_shared<pcl::Indices> ();
  for (std::size_t i = 0; i < large->size (); i += 3)
    indices->push_back (static_cast<int> (i));
  const auto fresh = [] (const Cloud::ConstPtr& cloud, const pcl::IndicesPtr& subset)
  {
    MeanVectorEstimation<pcl::PointXYZ> mve (2);
    mve.setInputCloud (cloud);
    if (subset)
      mve.setIndices (subset);
    mve.setRadiusSearch (0.35);
    Scores scores;
    mve.compute (scores);
    return (scores);
  };
  MeanVectorEstimation<pcl::PointXYZ> reused (2);
  reused.setRadiusSearch (0.35);
  Scores scores;
  reused.setInputCloud (small);
  reused.compute (scores);
  EXPECT_TRUE (pcl_frontier_test::identical (scores, fresh (small, nullptr)));
  reused.setInputCloud (large);
  reused.compute (scores);
  EXPECT_TRUE (pcl_frontier_test::identical (scores, fresh (large, nullptr)));
  reused.setIndices (indices);
  reused.compute (scores);
  EXPECT_TRUE (pcl_frontier_test::identical (scores, fresh (large, indices)));
  EXPECT_EQ (scores.size (), indices->size ());
}

TEST (MeanVectorEstimation, ThroughTheFeatureBaseEqualsTheDirectCall)
{
  // PCL code holds an estimator as a pcl::Feature, whose compute() is not virtual: the same
  // scores, bit for bit, on the whole cloud and on a set of indices.
  pcl_frontier::ShapeGenerator generator;
  const auto cloud = generator.generate (pcl_frontier::Shape::Plane).cloud;
  auto indices = pcl::make_shared<pcl::Indices> ();
  for (std::size_t i = 0; i < cloud->size (); i += 2)
    indices->push_back (static_cast<int> (i));
  for (const auto& subset : {pcl::IndicesPtr (), indices})
  {
    MeanVectorEstimation<pcl::PointXYZ> direct (2), held (2);
    for (auto* mve : {&direct, &held})
    {
      mve->setInputCloud (cloud);
      if (subset)
        mve->setIndices (subset);
      mve->setRadiusSearch (0.35);
    }
    Scores expected, scores;
    direct.compute (expected);
    pcl::Feature<pcl::PointXYZ, FrontierScore>& base = held;
    base.compute (scores);
    ASSERT_EQ (expected.size (), subset ? subset->size () : cloud->size ());
    EXPECT_TRUE (pcl_frontier_test::identical (scores, expected));
  }
}
