/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file test_simd.cpp
 *  \brief The AVX2 kernel of CellHash's block-wise loop against the scalar distance test, and
 *  every result of the block-wise path identical whichever level runs (search/simd.h).
 */
#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/filters/neighbour_count_filter.h>
#include <pcl_frontier/search/cell_hash.h>
#include <pcl_frontier/search/simd.h>
#include <pcl_frontier/sim/shape_generator.h>

#include "test_helpers.h"

#include <pcl/search/kdtree.h>

#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <string>
#include <vector>

namespace
{
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;
  using pcl_frontier::search::SimdLevel;

  /** Sets a level for the scope of a test and restores the one before. */
  class ScopedSimdLevel
  {
    public:
      explicit ScopedSimdLevel (SimdLevel level) : previous_ (pcl_frontier::search::getSimdLevel ())
      {
        EXPECT_TRUE (pcl_frontier::search::setSimdLevel (level));
      }
      ~ScopedSimdLevel () { pcl_frontier::search::setSimdLevel (previous_); }
      ScopedSimdLevel (const ScopedSimdLevel&) = delete;
      ScopedSimdLevel& operator= (const ScopedSimdLevel&) = delete;

    private:
      SimdLevel previous_;
  };

  /** Frontier indices and scores of the neighbour-count detector (or the plain score). */
  std::pair<pcl::Indices, pcl::PointCloud<pcl_frontier::FrontierScore> >
  detect (const Cloud::Ptr& cloud, const pcl::search::Search<pcl::PointXYZ>::Ptr& search,
          bool neighbour_count, const pcl::IndicesPtr& indices)
  {
    pcl_frontier::FrontierDetection<pcl::PointXYZ> fd;
    fd.setInputCloud (cloud);
    if (indices)
      fd.setIndices (indices);
    fd.setSearchMethod (search);
    fd.setNumberOfThreads (2);
    if (neighbour_count)
      fd.addFalsePositiveFilter (pcl::make_shared<pcl_frontier::NeighbourCountFilter<pcl::PointXYZ> > ());
    pcl::Indices frontiers;
    fd.filter (frontiers);
    return {frontiers, fd.getScores ()};
  }
} // namespace

TEST (Simd, LevelIsTheSupportedOneUntilLoweredAndNeverAboveIt)
{
  const SimdLevel supported = pcl_frontier::search::supportedSimdLevel ();
  EXPECT_EQ (pcl_frontier::search::getSimdLevel (), supported);
  {
    ScopedSimdLevel sse2 (SimdLevel::sse2);
    EXPECT_EQ (pcl_frontier::search::getSimdLevel (), SimdLevel::sse2);
  }
  EXPECT_EQ (pcl_frontier::search::getSimdLevel (), supported);
  if (supported == SimdLevel::sse2)
  {
    EXPECT_FALSE (pcl_frontier::search::setSimdLevel (SimdLevel::avx2));
    EXPECT_EQ (pcl_frontier::search::getSimdLevel (), SimdLevel::sse2);
  }
}

#ifdef PCL_FRONTIER_AVX2_KERNEL
TEST (Simd, Avx2KernelCountsAndSumsTheCandidatesOfTheScalarTest)
{
  if (pcl_frontier::search::supportedSimdLevel () != SimdLevel::avx2)
    GTEST_SKIP () << "this processor has no AVX2";
  // Coordinates on a grid of 2^-10 within [-4, 4]: every double sum of up to 2^20 of them is
  // exact, so the reference's order does not matter. The radius is the distance of one of the
  // candidates, so every non-empty trial has a tie, which the strict test must exclude (a kernel
  // that compares "less or equal" fails the count).
  std::mt19937 rng (7);
  std::uniform_int_distribution<int> grid (-4096, 4096);
  std::uniform_int_distribution<int> size (0, 100);
  std::size_t inside = 0;
  for (int trial = 0; trial < 2000; ++trial)
  {
    const std::size_t count = static_cast<std::size_t> (size (rng));
    const std::size_t padded = (count + 7) / 8 * 8;
    const float far = std::numeric_limits<float>::infinity ();
    std::vector<float> x (padded, far), y (padded, far), z (padded, far);
    for (std::size_t k = 0; k < count; ++k)
    {
      x[k] = static_cast<float> (grid (rng)) / 1024.0f;
      y[k] = static_cast<float> (grid (rng)) / 1024.0f;
      z[k] = static_cast<float> (grid (rng)) / 1024.0f;
    }
    std::vector<double> xd (x.begin (), x.end ()), yd (y.begin (), y.end ()),
        zd (z.begin (), z.end ());
    const float qx = static_cast<float> (grid (rng)) / 1024.0f;
    const float qy = static_cast<float> (grid (rng)) / 1024.0f;
    const float qz = static_cast<float> (grid (rng)) / 1024.0f;
    const auto distance = [&] (std::size_t k)
    {
      const float dx = qx - x[k], dy = qy - y[k], dz = qz - z[k];
      return ((dx * dx + dy * dy) + dz * dz);
    };
    const float sqr_radius = count > 0 ? distance (static_cast<std::size_t> (trial) % count) : 1.0f;

    std::size_t expected_count = 0;
    double expected[3] = {0.0, 0.0, 0.0};
    for (std::size_t k = 0; k < count; ++k)
    {
      if (distance (k) < sqr_radius)
      {
        ++expected_count;
        expected[0] += xd[k];
        expected[1] += yd[k];
        expected[2] += zd[k];
      }
    }
    double sums[3];
    const std::size_t actual =
        pcl_frontier::search::detail::sumWithinRadiusAvx2 (x.data (), y.data (), z.data (),
                                                           xd.data (), yd.data (), zd.data (),
                                                           padded, qx, qy, qz, sqr_radius, sums);
    ASSERT_EQ (actual, expected_count) << "trial " << trial;
    for (int axis = 0; axis < 3; ++axis)
      ASSERT_EQ (sums[axis], expected[axis]) << "trial " << trial << " axis " << axis;
    inside += actual;
  }
  EXPECT_GT (inside, 10000u);  // many inside: the comparison of the sums is not vacuous
}
#endif

TEST (Simd, BlockWisePathIdenticalAtEveryLevel)
{
  // A tunnel far from the origin (a mine frame) and the same near it, where ExactSumCheck fails
  // for some queries and the sorted fallback runs; every query (the cells as blocks) and every
  // third one (the grouped path). Scores and frontiers identical to KdTreeFLANN at SSE2 and at
  // the supported level, with cells of one LNR and of kBlockCellSizeInRadii LNR.
  pcl_frontier::ShapeGenerator generator;
  generator.setNoiseStdDev (0.005);
  for (const float offset : {1000.0f, 0.0f})
  {
    Cloud::Ptr cloud = generator.generate (pcl_frontier::Shape::Tunnel).cloud;
    for (auto& p : *cloud)
      p.x += offset;
    pcl::IndicesPtr every_third (new pcl::Indices);
    for (pcl::index_t i = 0; i < static_cast<pcl::index_t> (cloud->size ()); i += 3)
      every_third->push_back (i);
    for (const bool neighbour_count : {false, true})
      for (const pcl::IndicesPtr& indices : {pcl::IndicesPtr (), every_third})
      {
        const auto reference = detect (cloud, pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ> > (),
                                       neighbour_count, indices);
        ASSERT_GT (reference.first.size (), 10u);
        for (const SimdLevel level : {SimdLevel::sse2, pcl_frontier::search::supportedSimdLevel ()})
          for (const double cell : {0.35, pcl_frontier::search::kBlockCellSizeInRadii * 0.35})
          {
            ScopedSimdLevel scoped (level);
            const auto hashed = detect (
                cloud, pcl::make_shared<pcl_frontier::search::CellHash<pcl::PointXYZ> > (cell),
                neighbour_count, indices);
            const std::string where = "offset " + std::to_string (offset) + " level " +
                                      std::to_string (static_cast<int> (level)) + " cell " +
                                      std::to_string (cell) + (indices ? " every third" : " all");
            EXPECT_EQ (hashed.first, reference.first) << where;
            EXPECT_TRUE (pcl_frontier_test::identical (hashed.second, reference.second)) << where;
          }
      }
  }
}
