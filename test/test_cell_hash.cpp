/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/features/mean_vector_estimation.h>
#include <pcl_frontier/filters/neighbour_count_filter.h>
#include <pcl_frontier/common/neighbour_order.h>
#include <pcl_frontier/filters/plane_distance_filter.h>
#include <pcl_frontier/filters/plane_projection_filter.h>
#include <pcl_frontier/search/cell_hash.h>
#include <pcl_frontier/sim/shape_generator.h>

#include "test_helpers.h"

#include <pcl/features/normal_3d.h>
#include <pcl/search/kdtree.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace
{
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;

  Cloud::Ptr
  randomBox (std::size_t n, float extent, unsigned seed)
  {
    std::mt19937 rng (seed);
    std::uniform_real_distribution<float> u (-extent, extent);
    Cloud::Ptr cloud (new Cloud);
    for (std::size_t i = 0; i < n; ++i)
      cloud->push_back (pcl::PointXYZ (u (rng), u (rng), u (rng)));
    return (cloud);
  }

  /** A lattice of spacing h (a power of two, so every coordinate and distance is exact) whose
    * points lie on the cell borders of a CellHash of cell size h or 2h. */
  Cloud::Ptr
  lattice (int n, float h)
  {
    Cloud::Ptr cloud (new Cloud);
    for (int i = -n; i < n; ++i)
      for (int j = -n; j < n; ++j)
        for (int k = -2; k < 2; ++k)
          cloud->push_back (pcl::PointXYZ (i * h, j * h, k * h));
    return (cloud);
  }

  /** Sorted (index, distance) pairs of a radius search. */
  std::vector<std::pair<pcl::index_t, float> >
  neighbourSet (const pcl::search::Search<pcl::PointXYZ>& search, const pcl::PointXYZ& q, double r)
  {
    pcl::Indices indices;
    std::vector<float> distances;
    search.radiusSearch (q, r, indices, distances);
    std::vector<std::pair<pcl::index_t, float> > set;
    for (std::size_t k = 0; k < indices.size (); ++k)
      set.emplace_back (indices[k], distances[k]);
    std::sort (set.begin (), set.end ());
    return (set);
  }

  /** Compare the radius neighbour sets of CellHash and KdTreeFLANN for queries on the cloud and
    * off it; returns the number of neighbours compared (so a test can check it is not vacuous). */
  std::size_t
  expectSameRadiusSets (const Cloud::Ptr& cloud, const Cloud& queries, double cell, double radius)
  {
    pcl::search::KdTree<pcl::PointXYZ> kdtree;
    kdtree.setInputCloud (cloud);
    pcl_frontier::search::CellHash<pcl::PointXYZ> hash (cell);
    hash.setInputCloud (cloud);
    std::size_t compared = 0;
    for (std::size_t i = 0; i < queries.size (); ++i)
    {
      const auto expected = neighbourSet (kdtree, queries[i], radius);
      const auto actual = neighbourSet (hash, queries[i], radius);
      EXPECT_EQ (actual, expected) << "query " << i << " cell " << cell << " radius " << radius;
      if (actual != expected)
        return (compared);
      compared += expected.size ();
    }
    return (compared);
  }
} // namespace

TEST (CellHash, RadiusSearchMatchesKdTreeOnRandomClouds)
{
  const Cloud::Ptr cloud = randomBox (20000, 2.0f, 3);
  const Cloud::Ptr off = randomBox (300, 2.3f, 4);
  Cloud queries;
  for (std::size_t i = 0; i < cloud->size (); i += 67)
    queries.push_back ((*cloud)[i]);
  queries += *off;
  const std::size_t on_cloud = queries.size () - off->size (); // each finds itself at least
  for (const double cell : {0.35, 0.1, 1.0})
    for (const double radius : {0.05, 0.1, 0.2, 0.35, 0.5, 1.0})
      EXPECT_GE (expectSameRadiusSets (cloud, queries, cell, radius), on_cloud);
}

TEST (CellHash, RadiusSearchMatchesKdTreeOnCellBorders)
{
  // Every point lies on cell borders, and the radii equal lattice distances exactly, so many
  // neighbours are at exactly the radius (excluded by the strict test in both searches).
  const float h = 0.125f;
  const Cloud::Ptr cloud = lattice (12, h);
  Cloud queries;
  for (std::size_t i = 0; i < cloud->size (); i += 7)
    queries.push_back ((*cloud)[i]);
  // Queries on cell borders but between lattice points too.
  queries.push_back (pcl::PointXYZ (0.0625f, 0.0f, 0.0f));
  queries.push_back (pcl::PointXYZ (0.25f, 0.5f, 0.0625f));
  for (const double cell : {0.125, 0.25, 0.35})
    for (const double radius : {0.125, 0.25, std::sqrt (2.0) * 0.125, 0.35, 0.375})
      EXPECT_GT (expectSameRadiusSets (cloud, queries, cell, radius), queries.size ());
}

TEST (CellHash, RadiusSearchMatchesKdTreeOnShapes)
{
  pcl_frontier::ShapeGenerator generator;
  generator.setSeed (11);
  generator.setNoiseStdDev (0.01);
  for (const auto shape : pcl_frontier::allShapes ())
  {
    const auto labelled = generator.generate (shape);
    Cloud queries;
    for (std::size_t i = 0; i < labelled.cloud->size (); i += 13)
      queries.push_back ((*labelled.cloud)[i]);
    for (const double radius : {0.1, 0.35, 0.5})
      EXPECT_GT (expectSameRadiusSets (labelled.cloud, queries, 0.35, radius), queries.size ());
  }
}

TEST (CellHash, NearestKSearchMatchesKdTreeDistances)
{
  const Cloud::Ptr cloud = randomBox (5000, 1.0f, 8);
  const Cloud::Ptr queries = randomBox (200, 1.5f, 9);
  pcl::search::KdTree<pcl::PointXYZ> kdtree;
  kdtree.setInputCloud (cloud);
  pcl_frontier::search::CellHash<pcl::PointXYZ> hash (0.2);
  hash.setInputCloud (cloud);
  for (const int k : {1, 5, 32})
    for (const auto& q : *queries)
    {
      pcl::Indices ki, hi;
      std::vector<float> kd, hd;
      ASSERT_EQ (kdtree.nearestKSearch (q, k, ki, kd), k);
      ASSERT_EQ (hash.nearestKSearch (q, k, hi, hd), k);
      EXPECT_EQ (hd, kd); // ascending squared distances, bit for bit (ties may swap indices)
      for (std::size_t j = 0; j < hi.size (); ++j)
      {
        const auto& p = (*cloud)[hi[j]];
        const float dx = q.x - p.x, dy = q.y - p.y, dz = q.z - p.z;
        EXPECT_EQ (dx * dx + dy * dy + dz * dz, hd[j]);
      }
    }
  // More than there are points: all of them.
  pcl::Indices all;
  std::vector<float> d;
  EXPECT_EQ (hash.nearestKSearch ((*cloud)[0], 10000, all, d), 5000);
}

TEST (CellHash, SortedResultsAndMaxNeighbours)
{
  const Cloud::Ptr cloud = randomBox (3000, 1.0f, 12);
  pcl_frontier::search::CellHash<pcl::PointXYZ> hash (0.35, true);
  hash.setInputCloud (cloud);
  pcl::Indices indices;
  std::vector<float> distances;
  const int n = hash.radiusSearch ((*cloud)[5], 0.5, indices, distances);
  ASSERT_GT (n, 10);
  EXPECT_TRUE (std::is_sorted (distances.begin (), distances.end ()));
  pcl::Indices few;
  std::vector<float> few_distances;
  EXPECT_EQ (hash.radiusSearch ((*cloud)[5], 0.5, few, few_distances, 10), 10);
  EXPECT_EQ (std::vector<float> (distances.begin (), distances.begin () + 10), few_distances);
}

TEST (CellHash, IndicesNonFiniteAndGrowth)
{
  Cloud::Ptr cloud = randomBox (4000, 1.0f, 21);
  (*cloud)[3].x = std::numeric_limits<float>::quiet_NaN ();
  cloud->is_dense = false;
  pcl::IndicesPtr subset (new pcl::Indices);
  for (pcl::index_t i = 0; i < 4000; i += 3)
    subset->push_back (i);

  pcl::search::KdTree<pcl::PointXYZ> kdtree;
  kdtree.setInputCloud (cloud, subset);
  pcl_frontier::search::CellHash<pcl::PointXYZ> hash (0.3);
  hash.setInputCloud (cloud, subset);
  EXPECT_EQ (hash.size (), subset->size () - 1); // the NaN point is not indexed
  for (std::size_t i = 0; i < cloud->size (); i += 11)
    if (pcl::isXYZFinite ((*cloud)[i]))
      EXPECT_EQ (neighbourSet (hash, (*cloud)[i], 0.3), neighbourSet (kdtree, (*cloud)[i], 0.3));
  pcl::Indices nn;
  std::vector<float> d;
  EXPECT_EQ (hash.radiusSearch ((*cloud)[3], 0.3, nn, d), 0);

  // Growth: the cloud is appended to and the new points are indexed; same sets as a rebuild.
  pcl_frontier::search::CellHash<pcl::PointXYZ> grown (0.3);
  Cloud::Ptr growing (new Cloud);
  *growing = *randomBox (500, 1.0f, 30);
  grown.setInputCloud (growing);
  for (unsigned round = 0; round < 5; ++round)
  {
    *growing += *randomBox (700, 1.0f, 31 + round);
    EXPECT_EQ (grown.addAppendedPoints ().size (), 700u);
  }
  EXPECT_EQ (grown.size (), growing->size ());
  pcl_frontier::search::CellHash<pcl::PointXYZ> rebuilt (0.3);
  rebuilt.setInputCloud (growing);
  for (std::size_t i = 0; i < growing->size (); i += 17)
    EXPECT_EQ (neighbourSet (grown, (*growing)[i], 0.3),
               neighbourSet (rebuilt, (*growing)[i], 0.3));

  hash.setCellSize (-1.0);
  EXPECT_DOUBLE_EQ (hash.getCellSize (), 0.3);
}

TEST (CellHash, WorksInPclNormalEstimation)
{
  pcl_frontier::ShapeGenerator generator;
  const auto labelled = generator.generate (pcl_frontier::Shape::Sphere);
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
  ne.setInputCloud (labelled.cloud);
  ne.setRadiusSearch (0.35);
  pcl::PointCloud<pcl::Normal> with_kdtree, with_hash;
  ne.setSearchMethod (pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ> > ());
  ne.compute (with_kdtree);
  ne.setSearchMethod (pcl::make_shared<pcl_frontier::search::CellHash<pcl::PointXYZ> > (0.35));
  ne.compute (with_hash);
  ASSERT_EQ (with_hash.size (), with_kdtree.size ());
  for (std::size_t i = 0; i < with_hash.size (); ++i)
  {
    // PCL's covariance depends on the neighbour order, so only to rounding.
    const float dot =
      with_hash[i].getNormalVector3fMap ().dot (with_kdtree[i].getNormalVector3fMap ());
    EXPECT_NEAR (std::abs (dot), 1.0f, 1e-4f) << i;
    EXPECT_NEAR (with_hash[i].curvature, with_kdtree[i].curvature, 1e-4f) << i;
  }
}

TEST (NeighbourOrder, ExactSumCheck)
{
  pcl_frontier::ExactSumCheck ordinary;
  for (int i = 0; i < 64; ++i)
    ordinary.add (100.0f + 0.001f * i, -3.0f, 0.0f);
  EXPECT_TRUE (ordinary.exact (64));
  // 1e-12 next to 0.3 needs more than 53 bits: the order would matter.
  pcl_frontier::ExactSumCheck tiny;
  tiny.add (0.3f, 1.0f, 1.0f);
  tiny.add (1e-12f, 1.0f, 1.0f);
  EXPECT_FALSE (tiny.exact (2));
  // And indeed: a sum of such values in double differs between orders.
  const float a = 16777216.0f, b = 1e-12f, c = -16777216.0f;
  pcl_frontier::ExactSumCheck check;
  check.add (a, 0, 0);
  check.add (b, 0, 0);
  check.add (c, 0, 0);
  EXPECT_FALSE (check.exact (3));
  EXPECT_NE ((static_cast<double> (a) + b) + c, (static_cast<double> (a) + c) + b);
}

namespace
{
  /** Run a detector with a search and thread count; the frontier indices and scores. */
  std::pair<pcl::Indices, pcl::PointCloud<pcl_frontier::FrontierScore> >
  detect (const Cloud::Ptr& cloud, const pcl::search::Search<pcl::PointXYZ>::Ptr& search,
          unsigned threads, int filter, const pcl::IndicesPtr& indices = pcl::IndicesPtr ())
  {
    pcl_frontier::FrontierDetection<pcl::PointXYZ> fd;
    fd.setInputCloud (cloud);
    if (indices)
      fd.setIndices (indices);
    fd.setSearchMethod (search);
    fd.setNumberOfThreads (threads);
    if (filter == 1)
      fd.addFalsePositiveFilter (
        pcl::make_shared<pcl_frontier::NeighbourCountFilter<pcl::PointXYZ> > ());
    if (filter == 2)
      fd.addFalsePositiveFilter (
        pcl::make_shared<pcl_frontier::PlaneDistanceFilter<pcl::PointXYZ> > ());
    if (filter == 3)
      fd.addFalsePositiveFilter (
        pcl::make_shared<pcl_frontier::PlaneProjectionFilter<pcl::PointXYZ> > ());
    pcl::Indices frontiers;
    fd.filter (frontiers);
    return {frontiers, fd.getScores ()};
  }
} // namespace

TEST (CellHash, FrontierDetectionIdenticalToKdTreeForEveryFilterAndThreadCount)
{
  pcl_frontier::ShapeGenerator generator;
  generator.setNoiseStdDev (0.005);
  for (const auto shape : {pcl_frontier::Shape::Tunnel, pcl_frontier::Shape::Cube})
  {
    auto labelled = generator.generate (shape);
    Cloud::Ptr cloud = labelled.cloud;
    // Far from the origin (a mine frame) and with a non-finite point.
    for (auto& p : *cloud)
      p.x += 1000.0f;
    (*cloud)[7].y = std::numeric_limits<float>::quiet_NaN ();
    cloud->is_dense = false;
    for (int filter = 0; filter < 4; ++filter)
    {
      const auto reference =
        detect (cloud, pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ> > (), 1, filter);
      ASSERT_GT (reference.first.size (), 10u);
      for (const unsigned threads : {1u, 2u, 4u})
      {
        const auto hashed =
          detect (cloud, pcl::make_shared<pcl_frontier::search::CellHash<pcl::PointXYZ> > (0.35),
                  threads, filter);
        EXPECT_EQ (hashed.first, reference.first) << "filter " << filter << " threads " << threads;
        EXPECT_TRUE (pcl_frontier_test::identical (hashed.second, reference.second))
          << "filter " << filter;
        const auto kd =
          detect (cloud, pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ> > (), threads, filter);
        EXPECT_EQ (kd.first, reference.first);
        EXPECT_TRUE (pcl_frontier_test::identical (kd.second, reference.second));
      }
      // A subset of indices (the grouped path) and a cell size unlike the LNR.
      pcl::IndicesPtr subset (new pcl::Indices);
      for (pcl::index_t i = 0; i < static_cast<pcl::index_t> (cloud->size ()); i += 3)
        subset->push_back (i);
      const auto ref_subset =
        detect (cloud, pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ> > (), 2, filter, subset);
      const auto hash_subset =
        detect (cloud, pcl::make_shared<pcl_frontier::search::CellHash<pcl::PointXYZ> > (0.2), 2,
                filter, subset);
      EXPECT_EQ (hash_subset.first, ref_subset.first);
      EXPECT_TRUE (pcl_frontier_test::identical (hash_subset.second, ref_subset.second));
    }
  }
}

TEST (CellHash, FrontierDetectionNearTheOriginUsesTheSortedOrder)
{
  // Coordinates crossing zero (values like 1e-9 next to 0.3) defeat ExactSumCheck, so the sorted
  // order decides; results must still agree between searches.
  const Cloud::Ptr cloud (new Cloud);
  std::mt19937 rng (2);
  std::uniform_real_distribution<float> u (-1.0f, 1.0f);
  for (int i = 0; i < 3000; ++i)
  {
    float x = u (rng), y = u (rng);
    if (i % 10 == 0)
      x = 1e-9f * u (rng);
    cloud->push_back (pcl::PointXYZ (x, y, 0.0f));
  }
  const auto reference =
    detect (cloud, pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ> > (), 2, 0);
  const auto hashed =
    detect (cloud, pcl::make_shared<pcl_frontier::search::CellHash<pcl::PointXYZ> > (0.35), 2, 0);
  EXPECT_EQ (hashed.first, reference.first);
  EXPECT_TRUE (pcl_frontier_test::identical (hashed.second, reference.second));
}

TEST (CellHash, MeanVectorEstimationIdenticalToKdTree)
{
  pcl_frontier::ShapeGenerator generator;
  const auto labelled = generator.generate (pcl_frontier::Shape::Sphere);
  for (const bool projection : {false, true})
  {
    pcl_frontier::MeanVectorEstimation<pcl::PointXYZ> mve;
    mve.setInputCloud (labelled.cloud);
    mve.setRadiusSearch (0.35);
    mve.setPlaneProjection (projection);
    pcl::PointCloud<pcl_frontier::FrontierScore> with_kdtree, with_hash;
    mve.compute (with_kdtree);
    mve.setSearchMethod (pcl::make_shared<pcl_frontier::search::CellHash<pcl::PointXYZ> > (0.35));
    mve.compute (with_hash);
    EXPECT_TRUE (pcl_frontier_test::identical (with_hash, with_kdtree))
      << "projection " << projection;
  }
}
