/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file test_default_search.cpp
 *  \brief The default search of FrontierDetection, the false-positive filters and
 *  MeanVectorEstimation (a search::CellHash sized from the radius) against pcl::search::KdTree,
 *  bit for bit; CellHash's cell sizing, its own blocking grid and its parallel build.
 */
#include <pcl_frontier/features/mean_vector_estimation.h>
#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/filters/neighbour_count_filter.h>
#include <pcl_frontier/filters/plane_distance_filter.h>
#include <pcl_frontier/filters/plane_projection_filter.h>
#include <pcl_frontier/search/cell_hash.h>
#include <pcl_frontier/sim/shape_generator.h>

#include "test_helpers.h"

#include <pcl/search/kdtree.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace
{
  using Point = pcl::PointXYZ;
  using Cloud = pcl::PointCloud<Point>;
  using Scores = pcl::PointCloud<pcl_frontier::FrontierScore>;

  /** The clouds the comparisons run on: three shapes with noise (one far from the origin, one
    * with a non-finite point) and a jittered grid around the origin. */
  std::vector<Cloud::Ptr>
  clouds ()
  {
    pcl_frontier::ShapeGenerator generator;
    generator.setNoiseStdDev (0.005);
    std::vector<Cloud::Ptr> result;
    for (const auto shape :
         {pcl_frontier::Shape::Tunnel, pcl_frontier::Shape::Cube, pcl_frontier::Shape::Sphere})
      result.push_back (generator.generate (shape).cloud);
    for (auto& p : *result[0])
      p.x += 1000.0f;
    (*result[1])[5].z = std::numeric_limits<float>::quiet_NaN ();
    result[1]->is_dense = false;
    // A jittered 0.1 m grid on a bumpy square around the origin (coordinates crossing 0).
    Cloud::Ptr scatter (new Cloud);
    std::mt19937 rng (7);
    std::uniform_real_distribution<float> u (-0.03f, 0.03f);
    for (int i = -15; i < 15; ++i)
      for (int j = -15; j < 15; ++j)
        scatter->push_back (Point (0.1f * i + u (rng), 0.1f * j + u (rng), u (rng)));
    result.push_back (scatter);
    return (result);
  }

  pcl_frontier::FrontierFilter<Point>::Ptr
  makeFilter (int filter)
  {
    if (filter == 1)
      return (pcl::make_shared<pcl_frontier::NeighbourCountFilter<Point> > ());
    if (filter == 2)
      return (pcl::make_shared<pcl_frontier::PlaneDistanceFilter<Point> > ());
    if (filter == 3)
      return (pcl::make_shared<pcl_frontier::PlaneProjectionFilter<Point> > ());
    return (pcl_frontier::FrontierFilter<Point>::Ptr ());
  }

  struct Detection
  {
      pcl::Indices frontiers;
      pcl::Indices removed;
      Scores scores;
  };

  /** FrontierDetection with the given search (null: none set, the default) and filter chain. */
  Detection
  detect (const Cloud::Ptr& cloud, const pcl::search::Search<Point>::Ptr& search, unsigned threads,
          int filter)
  {
    pcl_frontier::FrontierDetection<Point> fd (true);
    fd.setInputCloud (cloud);
    if (search)
      fd.setSearchMethod (search);
    fd.setNumberOfThreads (threads);
    fd.addFalsePositiveFilter (makeFilter (filter));
    Detection d;
    fd.filter (d.frontiers);
    d.removed = *fd.getRemovedIndices ();
    d.scores = fd.getScores ();
    return (d);
  }

  void
  expectSame (const Detection& a, const Detection& b, const std::string& what)
  {
    EXPECT_EQ (a.frontiers, b.frontiers) << what;
    EXPECT_EQ (a.removed, b.removed) << what;
    EXPECT_TRUE (pcl_frontier_test::identical (a.scores, b.scores)) << what;
  }

  pcl::search::Search<Point>::Ptr
  kdtree ()
  {
    return (pcl::make_shared<pcl::search::KdTree<Point> > (false));
  }
} // namespace

TEST (DefaultSearch, FrontierDetectionWithoutASearchIsKdTreeBitForBit)
{
  const auto all = clouds ();
  for (std::size_t c = 0; c < all.size (); ++c)
    for (int filter = 0; filter < 4; ++filter)
    {
      const Detection reference = detect (all[c], kdtree (), 1, filter);
      ASSERT_GT (reference.frontiers.size (), 5u) << "cloud " << c;
      for (const unsigned threads : {1u, 2u, 3u})
        expectSame (detect (all[c], nullptr, threads, filter), reference,
                    "cloud " + std::to_string (c) + " filter " + std::to_string (filter) +
                      " threads " + std::to_string (threads));
    }
}

TEST (DefaultSearch, TheDefaultIsACellHashSizedForTheBlockPathAndKeptForTheNextCall)
{
  const auto cloud = clouds ()[2];
  pcl_frontier::FrontierDetection<Point> fd;
  fd.setInputCloud (cloud);
  fd.setRadiusSearch (0.3);
  EXPECT_FALSE (fd.getSearchMethod ());
  pcl::Indices first, second;
  fd.filter (first);
  const auto search = fd.getSearchMethod ();
  const auto* hash = dynamic_cast<const pcl_frontier::search::CellHash<Point>*> (search.get ());
  ASSERT_NE (hash, nullptr);
  EXPECT_DOUBLE_EQ (hash->getCellSize (), pcl_frontier::search::kBlockCellSizeInRadii * 0.3);
  EXPECT_EQ (hash->size (), cloud->size ());
  fd.filter (second);
  EXPECT_EQ (fd.getSearchMethod (), search); // the same index, not rebuilt
  EXPECT_EQ (second, first);
}

TEST (DefaultSearch, FalsePositiveFiltersWithoutASearchAreKdTreeBitForBit)
{
  const auto all = clouds ();
  for (std::size_t c = 0; c < all.size (); ++c)
    for (int filter = 1; filter < 4; ++filter)
    {
      Detection with[2];
      for (int k = 0; k < 2; ++k)
      {
        const auto f = makeFilter (filter);
        f->setInputCloud (all[c]);
        f->setNumberOfThreads (k == 0 ? 1 : 2);
        if (k == 0)
          f->setSearchMethod (kdtree ());
        f->filter (with[k].frontiers);
        with[k].scores = f->getScores ();
      }
      ASSERT_FALSE (with[0].frontiers.empty ());
      expectSame (with[1], with[0],
                  "cloud " + std::to_string (c) + " filter " + std::to_string (filter));
    }
}

TEST (DefaultSearch, AnyCellSizeGivesTheKdTreeResult)
{
  // From below MPD to above 4 LNR: radiusSearch scans cells of that size (below half the LNR
  // of 0.35 m, cells of one LNR, with a warning), the block path its own grid where the size
  // does not suit it; the result is the kd-tree's either way.
  const auto all = clouds ();
  for (std::size_t c = 0; c < all.size (); ++c)
  {
    const Detection reference = detect (all[c], kdtree (), 1, 1);
    for (const double cell : {0.07, 0.1, 0.35, 0.7, 1.0, 1.4, 2.0})
    {
      const auto hash = pcl::make_shared<pcl_frontier::search::CellHash<Point> > (cell);
      expectSame (detect (all[c], hash, 2, 1), reference,
                  "cloud " + std::to_string (c) + " cell " + std::to_string (cell));
      EXPECT_DOUBLE_EQ (hash->getCellSize (),
                        cell < pcl_frontier::search::kMinCellSizeInRadii * 0.35 ? 0.35 : cell);
    }
  }
}

TEST (DefaultSearch, CellHashWithoutACellSizeTakesItFromTheFirstRadius)
{
  const auto cloud = clouds ()[1];
  pcl_frontier::search::CellHash<Point> point_by_point;
  point_by_point.setInputCloud (cloud);
  EXPECT_EQ (point_by_point.getCellSize (), 0.0);
  EXPECT_EQ (point_by_point.size (), 0u); // not built before the first query
  pcl::Indices nn;
  std::vector<float> d;
  point_by_point.radiusSearch ((*cloud)[0], 0.3, nn, d);
  EXPECT_DOUBLE_EQ (point_by_point.getCellSize (), 0.3);
  EXPECT_EQ (point_by_point.size (), cloud->size () - 1); // all but the NaN point

  pcl_frontier::search::CellHash<Point> nearest;
  nearest.setInputCloud (cloud);
  nearest.nearestKSearch ((*cloud)[0], 4, nn, d);
  EXPECT_DOUBLE_EQ (nearest.getCellSize (), pcl_frontier::search::kDefaultCellSize);
  EXPECT_EQ (nn.size (), 4u);

  // An explicit size is kept, and a bad one leaves the automatic sizing in place.
  pcl_frontier::search::CellHash<Point> bad (-1.0);
  EXPECT_EQ (bad.getCellSize (), 0.0);
}

TEST (DefaultSearch, TheIndexIsTheSameForEveryThreadCount)
{
  // Large enough for several build chunks; the unsorted radiusSearch order is the entry order of
  // the cells, so equal answers, order included, mean equal indexes.
  pcl_frontier::ShapeGenerator generator;
  generator.setNoiseStdDev (0.002);
  Cloud::Ptr cloud (new Cloud);
  // The generated shape is held here: a range-for over a temporary's member would outlive it.
  const pcl_frontier::LabelledCloud tunnel = generator.generate (pcl_frontier::Shape::Tunnel);
  for (int copy = 0; copy < 30; ++copy)
    for (const auto& p : *tunnel.cloud)
      cloud->push_back (Point (p.x + 4.0f * copy, p.y, p.z));
  ASSERT_GT (cloud->size (), 3u * 16384u);
  pcl::IndicesPtr subset (new pcl::Indices);
  for (pcl::index_t i = 0; i < static_cast<pcl::index_t> (cloud->size ()); i += 2)
    subset->push_back (i);
  for (const bool with_subset : {false, true})
    for (const double cell : {0.1, 0.35, 0.7})
    {
      std::vector<pcl::Indices> answers[3];
      std::size_t cells[3], bytes[3];
      for (unsigned t = 1; t <= 3; ++t)
      {
        pcl_frontier::search::CellHash<Point> hash (cell);
        hash.setNumberOfThreads (t);
        hash.setInputCloud (cloud, with_subset ? subset : pcl::IndicesPtr ());
        cells[t - 1] = hash.cellCount ();
        bytes[t - 1] = hash.memoryBytes ();
        pcl::Indices nn;
        std::vector<float> d;
        for (std::size_t i = 0; i < cloud->size (); i += 97)
        {
          hash.radiusSearch ((*cloud)[i], 0.35, nn, d);
          answers[t - 1].push_back (nn);
        }
      }
      for (int t = 1; t < 3; ++t)
      {
        EXPECT_EQ (cells[t], cells[0]) << cell;
        EXPECT_EQ (bytes[t], bytes[0]) << cell;
        EXPECT_EQ (answers[t], answers[0]) << "cell " << cell << " threads " << t + 1;
      }
    }
}

TEST (DefaultSearch, GrownCellHashOfSmallCellsStillGivesTheKdTreeResult)
{
  // addPoints() on a hash whose cells do not suit the block path: its grid is rebuilt from the
  // indexed points.
  const auto full = clouds ()[0];
  Cloud::Ptr growing (new Cloud);
  const std::size_t half = full->size () / 2;
  growing->insert (growing->end (), full->begin (), full->begin () + half);
  const auto hash = pcl::make_shared<pcl_frontier::search::CellHash<Point> > (0.1);
  hash->setInputCloud (growing);
  const Detection before = detect (growing, hash, 2, 1);
  expectSame (before, detect (growing, kdtree (), 1, 1), "half");
  growing->insert (growing->end (), full->begin () + half, full->end ());
  EXPECT_EQ (hash->addAppendedPoints ().size (), full->size () - half);
  expectSame (detect (growing, hash, 2, 1), detect (growing, kdtree (), 1, 1), "grown");
}

namespace
{
  Scores
  meanVector (const Cloud::Ptr& cloud, const pcl::search::Search<Point>::Ptr& search,
              unsigned threads, bool projection, const Cloud::Ptr& surface = Cloud::Ptr (),
              const pcl::IndicesPtr& indices = pcl::IndicesPtr ())
  {
    pcl_frontier::MeanVectorEstimation<Point> mve (threads);
    mve.setInputCloud (cloud);
    if (surface)
      mve.setSearchSurface (surface);
    if (indices)
      mve.setIndices (indices);
    mve.setRadiusSearch (0.35);
    mve.setPlaneProjection (projection);
    if (search)
      mve.setSearchMethod (search);
    Scores scores;
    mve.compute (scores);
    return (scores);
  }
} // namespace

TEST (DefaultSearch, MeanVectorEstimationBlockPathIsThePointByPointPathBitForBit)
{
  // The reference: the per-point loop over a KdTree (the path the Feature took before it had a
  // block path); the default is the block path over a CellHash.
  const auto all = clouds ();
  for (std::size_t c = 0; c < all.size (); ++c)
    for (const bool projection : {false, true})
    {
      const Scores reference = meanVector (all[c], kdtree (), 1, projection);
      ASSERT_EQ (reference.size (), all[c]->size ());
      for (const unsigned threads : {1u, 2u, 3u})
        EXPECT_TRUE (pcl_frontier_test::identical (
          meanVector (all[c], nullptr, threads, projection), reference))
          << "cloud " << c << " projection " << projection << " threads " << threads;
    }
}

TEST (DefaultSearch, MeanVectorEstimationWithASurfaceAndIndices)
{
  // Queries off the surface (a subset of the points, shifted) and a subset of indices: the
  // grouped block path.
  const auto surface = clouds ()[2];
  Cloud::Ptr queries (new Cloud);
  for (std::size_t i = 0; i < surface->size (); i += 3)
  {
    Point p = (*surface)[i];
    p.z += 0.03f;
    queries->push_back (p);
  }
  pcl::IndicesPtr indices (new pcl::Indices);
  for (pcl::index_t i = 0; i < static_cast<pcl::index_t> (queries->size ()); i += 2)
    indices->push_back (i);
  for (const bool projection : {false, true})
  {
    const Scores reference = meanVector (queries, kdtree (), 1, projection, surface, indices);
    ASSERT_EQ (reference.size (), indices->size ());
    EXPECT_TRUE (pcl_frontier_test::identical (
      meanVector (queries, nullptr, 2, projection, surface, indices), reference))
      << projection;
  }
}
