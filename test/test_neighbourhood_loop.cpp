/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file test_neighbourhood_loop.cpp
 *  \brief search::forEachNeighbourhood: the block path of a NeighbourhoodSearch and the point by
 *  point path of any other search give the same statistics bit for bit, for every thread count;
 *  a visitor that takes the neighbours gets them in the canonical order; out of memory inside
 *  the parallel region is thrown after it.
 */
#include "test_helpers.h"

#include <pcl_frontier/search/cell_hash.h>
#include <pcl_frontier/search/neighbourhood_loop.h>
#include <pcl_frontier/sim/shape_generator.h>

#include <pcl/search/kdtree.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>
#include <vector>

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using pcl_frontier::NeighbourhoodStatistics;

namespace
{
  constexpr double kRadius = 0.35;

  /** One slot per query: the statistics, or a neighbour count of -1 for a null visit. */
  struct Slot
  {
      long neighbours = -2;
      Eigen::Vector3d mean_offset = Eigen::Vector3d::Zero ();
      Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero ();
  };

  /** A map with a non-finite point and an isolated one, queried on every third point. */
  Cloud::Ptr
  map ()
  {
    pcl_frontier::ShapeGenerator generator;
    generator.setSeed (5);
    Cloud::Ptr cloud (new Cloud (*generator.generate (pcl_frontier::Shape::Cube).cloud));
    const float nan = std::numeric_limits<float>::quiet_NaN ();
    cloud->push_back (pcl::PointXYZ (nan, 0.0f, 0.0f));
    cloud->push_back (pcl::PointXYZ (50.0f, 50.0f, 50.0f));
    return (cloud);
  }

  pcl::Indices
  everyThird (const Cloud& cloud)
  {
    pcl::Indices queries;
    for (std::size_t i = 0; i < cloud.size (); i += 3)
      queries.push_back (static_cast<int> (i));
    queries.push_back (static_cast<int> (cloud.size () - 2));
    return (queries);
  }

  std::vector<Slot>
  run (const pcl::search::Search<pcl::PointXYZ>& search, const Cloud& cloud,
       const pcl::Indices& queries, bool with_covariance, unsigned int threads)
  {
    std::vector<Slot> slots (queries.size ());
    pcl_frontier::search::forEachNeighbourhood (
      search, cloud, queries, kRadius, with_covariance, threads,
      [&] (std::ptrdiff_t i, NeighbourhoodStatistics* stats)
      {
        slots[i].neighbours = stats ? static_cast<long> (stats->neighbours) : -1;
        if (stats)
        {
          slots[i].mean_offset = stats->mean_offset;
          slots[i].covariance = stats->covariance;
        }
      });
    return (slots);
  }

  bool
  sameBits (const std::vector<Slot>& a, const std::vector<Slot>& b)
  {
    if (a.size () != b.size ())
      return (false);
    for (std::size_t i = 0; i < a.size (); ++i)
      if (a[i].neighbours != b[i].neighbours ||
          std::memcmp (a[i].mean_offset.data (), b[i].mean_offset.data (), 3 * sizeof (double)) ||
          std::memcmp (a[i].covariance.data (), b[i].covariance.data (), 9 * sizeof (double)))
        return (false);
    return (true);
  }

  /** A kd-tree that runs out of memory for every query with x > 0. */
  class ExhaustedSearch : public pcl::search::KdTree<pcl::PointXYZ>
  {
    public:
      using pcl::search::KdTree<pcl::PointXYZ>::radiusSearch;

      ExhaustedSearch () : pcl::search::KdTree<pcl::PointXYZ> (false)
      {
      }

      int
      radiusSearch (const pcl::PointXYZ& point, double radius, pcl::Indices& k_indices,
                    std::vector<float>& k_sqr_distances, unsigned int max_nn = 0) const override
      {
        if (point.x > 0.0f)
          throw std::bad_alloc ();
        return (pcl::search::KdTree<pcl::PointXYZ>::radiusSearch (point, radius, k_indices,
                                                                  k_sqr_distances, max_nn));
      }
  };
} // namespace

TEST (NeighbourhoodLoop, BlockPathAndPointByPointGiveTheSameBitsForEveryThreadCount)
{
  const auto cloud = map ();
  const pcl::Indices queries = everyThird (*cloud);
  pcl::search::KdTree<pcl::PointXYZ> kdtree (false);
  kdtree.setInputCloud (cloud);
  pcl_frontier::search::CellHash<pcl::PointXYZ> hash (2.0 * kRadius);
  hash.setInputCloud (cloud);
  for (const bool with_covariance : {false, true})
  {
    const auto expected = run (kdtree, *cloud, queries, with_covariance, 1);
    EXPECT_EQ (expected[queries.size () - 1].neighbours, -1); // the non-finite query
    EXPECT_GT (std::count_if (expected.begin (), expected.end (),
                              [] (const Slot& s)
                              {
                                return (s.neighbours > 10);
                              }),
               static_cast<long> (queries.size () / 2));
    for (const unsigned int threads : {1u, 2u, 3u})
    {
      EXPECT_TRUE (sameBits (run (kdtree, *cloud, queries, with_covariance, threads), expected));
      EXPECT_TRUE (sameBits (run (hash, *cloud, queries, with_covariance, threads), expected));
    }
  }
}

TEST (NeighbourhoodLoop, AVisitorOfTheNeighboursGetsTheSortedRadiusSearchSet)
{
  const auto cloud = map ();
  const pcl::Indices queries = everyThird (*cloud);
  pcl_frontier::search::CellHash<pcl::PointXYZ> hash (kRadius);
  hash.setInputCloud (cloud);
  pcl::search::KdTree<pcl::PointXYZ> kdtree (false);
  kdtree.setInputCloud (cloud);
  std::vector<pcl::Indices> lists (queries.size ());
  std::vector<Slot> slots (queries.size ());
  pcl_frontier::search::forEachNeighbourhood (
    hash, *cloud, queries, kRadius, true, 2,
    [&] (std::ptrdiff_t i, NeighbourhoodStatistics* stats, const pcl::Indices& neighbours)
    {
      lists[i] = neighbours;
      slots[i].neighbours = stats ? static_cast<long> (stats->neighbours) : -1;
      if (stats)
      {
        slots[i].mean_offset = stats->mean_offset;
        slots[i].covariance = stats->covariance;
      }
    });
  EXPECT_TRUE (sameBits (slots, run (kdtree, *cloud, queries, true, 1)));
  pcl::Indices expected;
  std::vector<float> distances;
  for (std::size_t i = 0; i < queries.size (); ++i)
  {
    const auto& query = (*cloud)[queries[i]];
    if (!pcl::isXYZFinite (query))
    {
      EXPECT_TRUE (lists[i].empty ());
      continue;
    }
    kdtree.radiusSearch (query, kRadius, expected, distances);
    std::sort (expected.begin (), expected.end ());
    EXPECT_EQ (lists[i], expected);
    EXPECT_EQ (static_cast<long> (expected.size ()), slots[i].neighbours);
  }
}

TEST (NeighbourhoodLoop, OutOfMemoryInsideTheRegionIsThrownAfterIt)
{
  const auto cloud = map ();
  const pcl::Indices queries = everyThird (*cloud);
  ExhaustedSearch search;
  search.setInputCloud (cloud);
  std::vector<char> visited (queries.size (), 0);
  const auto visit = [&] (std::ptrdiff_t i, NeighbourhoodStatistics*)
  {
    visited[i] = 1;
  };
  EXPECT_THROW (
    pcl_frontier::search::forEachNeighbourhood (search, *cloud, queries, kRadius, false, 2, visit),
    std::bad_alloc);
  // The queries the search could serve were visited; the loop did not stop at the first
  // failure on another thread before the region ended.
  for (std::size_t i = 0; i < queries.size (); ++i)
  {
    const auto& query = (*cloud)[queries[i]];
    if (!(query.x > 0.0f))
      EXPECT_EQ (visited[i], 1) << "query " << i;
  }

  // A visitor that throws std::bad_alloc is handled the same way, on the block path too.
  pcl_frontier::search::CellHash<pcl::PointXYZ> hash (2.0 * kRadius);
  hash.setInputCloud (cloud);
  const auto exhausted = [] (std::ptrdiff_t i, NeighbourhoodStatistics*)
  {
    if (i % 7 == 3)
      throw std::bad_alloc ();
  };
  EXPECT_THROW (
    pcl_frontier::search::forEachNeighbourhood (hash, *cloud, queries, kRadius, true, 2, exhausted),
    std::bad_alloc);
}
