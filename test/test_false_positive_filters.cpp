/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "test_helpers.h"

#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/features/mean_vector_estimation.h>
#include <pcl_frontier/filters/neighbour_count_filter.h>
#include <pcl_frontier/filters/plane_distance_filter.h>
#include <pcl_frontier/filters/plane_projection_filter.h>
#include <pcl_frontier/filters/density_relative_count_filter.h>
#include <pcl_frontier/search/cell_hash.h>
#include <pcl_frontier/sim/shape_generator.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

using namespace pcl_frontier;
using Point = pcl::PointXYZ;
using Cloud = pcl::PointCloud<Point>;
using FilterPtr = FrontierFilter<Point>::Ptr;

namespace
{
  /** What one detection run found, split by the ground truth of the shape. */
  struct Tally
  {
      std::size_t frontier = 0;        ///< true frontiers detected
      std::size_t edge = 0;            ///< detections on geometric edges that are not frontiers
      std::size_t corner = 0;          ///< detections at the box's closed three-face corners
      std::size_t crease_frontier = 0; ///< true frontiers within LNR of a crease of the box
      std::set<int> indices;
  };

  /** The two corners of the open box where three observed faces meet. */
  bool
  atClosedCorner (const Point& p)
  {
    const Eigen::Vector3f a (0.0f, 0.0f, 0.0f), b (0.0f, 2.0f, 0.0f);
    return ((p.getVector3fMap () - a).norm () < 0.2f || (p.getVector3fMap () - b).norm () < 0.2f);
  }

  /** Distance from \a p to the segment [a, b]. */
  float
  segmentDistance (const Eigen::Vector3f& p, const Eigen::Vector3f& a, const Eigen::Vector3f& b)
  {
    const Eigen::Vector3f ab = b - a;
    const float t = std::clamp ((p - a).dot (ab) / ab.squaredNorm (), 0.0f, 1.0f);
    return ((p - (a + t * ab)).norm ());
  }

  /** True when \a p lies within LNR of one of the open box's creases (ShapeGenerator's Cube:
    * floor and walls x = 0, y = 0, y = 2 of a 2 m box), so that its neighbourhood bends. */
  bool
  nearCrease (const Point& p)
  {
    using V = Eigen::Vector3f;
    const V q = p.getVector3fMap ();
    const std::pair<V, V> creases[] = {{V (0, 0, 0), V (2, 0, 0)},
                                       {V (0, 2, 0), V (2, 2, 0)},
                                       {V (0, 0, 0), V (0, 2, 0)},
                                       {V (0, 0, 0), V (0, 0, 2)},
                                       {V (0, 2, 0), V (0, 2, 2)}};
    for (const auto& c : creases)
      if (segmentDistance (q, c.first, c.second) < 0.35f)
        return (true);
    return (false);
  }

  Tally
  detect (const LabelledCloud& shape, const FilterPtr& filter, unsigned int threads = 0)
  {
    FrontierDetection<Point> detector;
    detector.setInputCloud (shape.cloud);
    detector.setNumberOfThreads (threads);
    detector.addFalsePositiveFilter (filter);
    pcl::Indices found;
    detector.filter (found);
    Tally t;
    for (const auto i : found)
    {
      t.indices.insert (i);
      const bool edge = shape.geometric_edge[i] && !shape.frontier[i];
      t.frontier += shape.frontier[i];
      t.crease_frontier += shape.frontier[i] && nearCrease ((*shape.cloud)[i]);
      t.edge += edge;
      t.corner += edge && atClosedCorner ((*shape.cloud)[i]);
    }
    return (t);
  }

  LabelledCloud
  make (Shape shape, std::uint32_t seed = 1)
  {
    ShapeGenerator generator;
    generator.setSeed (seed);
    return (generator.generate (shape));
  }

  FilterPtr
  count ()
  {
    return (pcl::make_shared<NeighbourCountFilter<Point> > ());
  }
  FilterPtr
  distance ()
  {
    return (pcl::make_shared<PlaneDistanceFilter<Point> > ());
  }
  FilterPtr
  projection ()
  {
    return (pcl::make_shared<PlaneProjectionFilter<Point> > ());
  }
} // namespace

TEST (FalsePositiveFilters, OpenBox)
{
  const auto box = make (Shape::Cube);
  const Tally plain = detect (box, nullptr);
  // The plain score fires on the box's own edges and corners: that is what the filters are for.
  ASSERT_GT (plain.edge, 50u);
  ASSERT_GT (plain.corner, 2u);

  const Tally by_count = detect (box, count ());
  std::printf ("plain: %zu frontier, %zu edge, %zu corner; count: %zu, %zu, %zu\n", plain.frontier,
               plain.edge, plain.corner, by_count.frontier, by_count.edge, by_count.corner);
  EXPECT_LT (by_count.edge, plain.edge / 2) << "count removes most geometric-edge detections";
  EXPECT_GT (by_count.corner, 0u) << "but not every corner detection (its documented weakness)";

  const Tally by_projection = detect (box, projection ());
  std::printf ("projection: %zu frontier, %zu edge, %zu corner\n", by_projection.frontier,
               by_projection.edge, by_projection.corner);
  EXPECT_LE (by_projection.edge, plain.edge / 10)
    << "at least 90% of edge and corner detections go";
  EXPECT_GE (by_projection.frontier, 0.9 * plain.frontier) << "at least 90% of true frontiers stay";

  const Tally by_distance = detect (box, distance ());
  std::printf ("distance: %zu frontier, %zu edge, %zu corner, crease frontiers %zu of %zu\n",
               by_distance.frontier, by_distance.edge, by_distance.corner,
               by_distance.crease_frontier, plain.crease_frontier);
  EXPECT_LE (by_distance.edge, plain.edge / 10) << "distance removes geometric edges";
  // Its documented weakness: frontier points near a crease go too (their neighbourhood bends),
  // while flat frontier points stay. Pooled over three boxes.
  std::size_t crease_before = 0, crease_after = 0, flat_before = 0, flat_after = 0;
  for (const std::uint32_t seed : {1u, 2u, 3u})
  {
    const auto b = make (Shape::Cube, seed);
    const Tally before = detect (b, nullptr), after = detect (b, distance ());
    crease_before += before.crease_frontier;
    crease_after += after.crease_frontier;
    flat_before += before.frontier - before.crease_frontier;
    flat_after += after.frontier - after.crease_frontier;
  }
  std::printf ("distance, 3 boxes: crease frontiers %zu -> %zu, flat frontiers %zu -> %zu\n",
               crease_before, crease_after, flat_before, flat_after);
  ASSERT_GT (crease_before, 30u);
  EXPECT_LT (crease_after, 0.7 * crease_before);
  EXPECT_GE (flat_after, 0.95 * flat_before);

  // Filtering only ever removes.
  for (const Tally* t : {&by_count, &by_projection, &by_distance})
    for (const auto i : t->indices)
      EXPECT_EQ (plain.indices.count (i), 1u);
}

TEST (FalsePositiveFilters, KeepTheFrontiersOfAFlatPlane)
{
  for (const std::uint32_t seed : {1u, 2u})
  {
    const auto plane = make (Shape::Plane, seed);
    const Tally plain = detect (plane, nullptr);
    ASSERT_GT (plain.frontier, 50u);
    for (const auto& filter : {count (), distance (), projection ()})
    {
      const Tally filtered = detect (plane, filter);
      EXPECT_GE (filtered.frontier, 0.95 * plain.frontier) << filter->getClassName ();
    }
  }
}

TEST (FalsePositiveFilters, IdenticalForOneAndFourThreads)
{
  ShapeGenerator generator;
  generator.setNoiseStdDev (0.01);
  const auto tunnel = generator.generate (Shape::Tunnel);
  for (const auto& filter : {count (), distance (), projection ()})
  {
    const Tally one = detect (tunnel, filter, 1);
    const Tally four = detect (tunnel, filter, 4);
    EXPECT_EQ (one.indices, four.indices) << filter->getClassName ();
    // ... and as stand-alone FilterIndices over the map.
    for (const unsigned int threads : {1u, 4u})
    {
      filter->setInputCloud (tunnel.cloud);
      filter->setNumberOfThreads (threads);
      pcl::Indices alone;
      filter->filter (alone);
      EXPECT_EQ (std::set<int> (alone.begin (), alone.end ()), one.indices)
        << filter->getClassName () << " alone, " << threads << " threads";
    }
  }
}

TEST (FalsePositiveFilters, StandAloneOnCandidatesEqualsTheChain)
{
  const auto box = make (Shape::Cube, 4);
  FrontierDetection<Point> detector;
  detector.setInputCloud (box.cloud);
  pcl::IndicesPtr candidates (new pcl::Indices);
  detector.filter (*candidates);

  for (const auto& filter : {count (), distance (), projection ()})
  {
    filter->setInputCloud (box.cloud);
    filter->setIndices (candidates);
    pcl::Indices kept;
    filter->filter (kept);
    const auto removed = filter->getRemovedIndices ();
    EXPECT_EQ (std::set<int> (kept.begin (), kept.end ()), detect (box, filter).indices)
      << filter->getClassName ();
    for (const auto i : kept)
      EXPECT_TRUE (std::binary_search (candidates->begin (), candidates->end (), i));
  }

  // The chain of all three keeps what each keeps.
  FrontierDetection<Point> chain;
  chain.setInputCloud (box.cloud);
  chain.setFalsePositiveFilters ({count (), distance (), projection ()});
  pcl::Indices all_three;
  chain.filter (all_three);
  for (const auto i : all_three)
    for (const auto& filter : {count (), distance (), projection ()})
      EXPECT_EQ (detect (box, filter).indices.count (i), 1u);
}

TEST (FalsePositiveFilters, SameIndicesThroughAFilterIndicesReference)
{
  const auto box = make (Shape::Cube, 2);
  const FilterPtr filters[] = {count (), distance (), projection (),
                               pcl::make_shared<DensityRelativeCountFilter<Point> > ()};
  for (const FilterPtr& filter : filters)
  {
    filter->setInputCloud (box.cloud);
    pcl::Indices direct, through_base;
    filter->filter (direct);
    pcl::FilterIndices<Point>& base = *filter;
    base.filter (through_base);
    EXPECT_FALSE (direct.empty ()) << filter->getClassName ();
    EXPECT_EQ (through_base, direct) << filter->getClassName ();
  }
}

TEST (FalsePositiveFilters, ATestAloneGivesTheLabelsOfItsFilter)
{
  const auto box = make (Shape::Cube, 3);
  auto filter = pcl::make_shared<NeighbourCountFilter<Point> > ();
  filter->setCountThreshold (15);
  auto test = pcl::make_shared<NeighbourCountTest> ();
  test->setCountThreshold (15);
  FrontierDetection<Point> with_filter, with_test, plain;
  with_filter.addFalsePositiveFilter (filter);
  with_test.addFrontierTest (test);
  pcl::Indices by_filter, by_test, by_plain;
  for (auto* detector : {&with_filter, &with_test, &plain})
    detector->setInputCloud (box.cloud);
  with_filter.filter (by_filter);
  with_test.filter (by_test);
  plain.filter (by_plain);
  EXPECT_EQ (by_test, by_filter);
  EXPECT_LT (by_test.size (), by_plain.size ());

  // The chain shares the filter's test: a later threshold is seen, the filter's LNR is not.
  filter->setCountThreshold (1000);
  filter->setRadiusSearch (0.6);
  with_filter.filter (by_filter);
  EXPECT_EQ (by_filter, by_plain);

  // Block-wise (CellHash) and point by point give the same labels.
  with_test.setSearchMethod (pcl::make_shared<pcl_frontier::search::CellHash<Point> > (0.7));
  pcl::Indices block;
  with_test.filter (block);
  EXPECT_EQ (block, by_test);
}

TEST (FalsePositiveFilters, CountThresholdFollowsEquationThreePointTwo)
{
  NeighbourCountFilter<Point> filter;
  FrontierParameters params; // MPD 0.1, LNR 0.35
  // pi * 0.35^2 / (2 * 0.1^2) = 19.24: the method's 19 points.
  EXPECT_NEAR (filter.countThreshold (params), 19.242, 1e-3);
  NeighbourhoodStatistics stats;
  stats.neighbours = 19;
  EXPECT_TRUE (filter.isFrontier (stats, params));
  stats.neighbours = 20;
  EXPECT_FALSE (filter.isFrontier (stats, params));
  filter.setCountThreshold (25);
  EXPECT_TRUE (filter.isFrontier (stats, params));
  params.radius = 0.7; // four times the area
  filter.setCountThreshold (0);
  EXPECT_NEAR (filter.countThreshold (params), 4 * 19.242, 4e-3);
}

TEST (FalsePositiveFilters, ScoreDecomposesIntoProjectedAndPlaneDistance)
{
  // score^2 = projected^2 + (plane distance / LNR)^2 at every point.
  ShapeGenerator generator;
  generator.setNoiseStdDev (0.01);
  const auto box = generator.generate (Shape::Cube);
  MeanVectorEstimation<Point> plain, projected;
  for (auto* mve : {&plain, &projected})
  {
    mve->setInputCloud (box.cloud);
    mve->setRadiusSearch (0.35);
  }
  projected.setPlaneProjection (true);
  pcl::PointCloud<FrontierScore> s, p;
  plain.compute (s);
  projected.compute (p);
  pcl::search::KdTree<Point> tree;
  tree.setInputCloud (box.cloud);
  for (std::size_t i = 0; i < box.cloud->size (); i += 7)
  {
    pcl::Indices nn;
    std::vector<float> d;
    tree.radiusSearch ((*box.cloud)[i], 0.35, nn, d);
    NeighbourhoodStatistics stats;
    computeNeighbourhoodStatistics (*box.cloud, nn, (*box.cloud)[i], true, stats);
    stats.fitPlane ();
    const double distance = stats.planeDistance () / 0.35;
    EXPECT_NEAR (s[i].score * s[i].score, p[i].score * p[i].score + distance * distance, 1e-5);
    EXPECT_LE (p[i].score, s[i].score + 1e-6);
  }
}

TEST (FalsePositiveFilters, OwnParameterErrorsGiveEmptyResults)
{
  const auto plane = make (Shape::Plane);
  auto bad_count = pcl::make_shared<NeighbourCountFilter<Point> > ();
  bad_count->setCountThreshold (-3);
  auto bad_distance = pcl::make_shared<PlaneDistanceFilter<Point> > ();
  bad_distance->setPlaneDistanceThreshold (0.0);
  auto bad_projection = pcl::make_shared<PlaneProjectionFilter<Point> > ();
  bad_projection->setProjectedThreshold (1.5);
  for (const FilterPtr& filter :
       {FilterPtr (bad_count), FilterPtr (bad_distance), FilterPtr (bad_projection)})
  {
    // Alone ...
    filter->setInputCloud (plane.cloud);
    pcl::Indices indices{1, 2};
    filter->filter (indices);
    EXPECT_TRUE (indices.empty ()) << filter->getClassName ();
    // ... and in a detector's chain.
    FrontierDetection<Point> detector;
    detector.setInputCloud (plane.cloud);
    detector.addFalsePositiveFilter (filter);
    EXPECT_FALSE (detector.checkParameters ());
    indices = {1, 2};
    detector.filter (indices);
    EXPECT_TRUE (indices.empty ()) << filter->getClassName ();
  }
  // The shared parameters are checked by the filters too.
  auto filter = projection ();
  filter->setInputCloud (plane.cloud);
  filter->setRadiusSearch (0.05); // below MPD
  pcl::Indices indices{1};
  filter->filter (indices);
  EXPECT_TRUE (indices.empty ());
}
