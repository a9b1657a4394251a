/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file test_simd.cpp
 *  \brief The kernels of CellHash's block path (search/detail/) against their scalar references on
 *  random inputs, and every result of the block path identical whichever level runs
 *  (search/simd.h).
 */
#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/filters/neighbour_count_filter.h>
#include <pcl_frontier/search/cell_hash.h>
#include <pcl_frontier/search/detail/distance_test.h>
#include <pcl_frontier/search/detail/exponent_span.h>
#include <pcl_frontier/search/detail/gather.h>
#include <pcl_frontier/search/simd.h>
#include <pcl_frontier/sim/shape_generator.h>

#include "test_helpers.h"

#include <pcl/search/kdtree.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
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
      ~ScopedSimdLevel ()
      {
        pcl_frontier::search::setSimdLevel (previous_);
      }
      ScopedSimdLevel (const ScopedSimdLevel&) = delete;
      ScopedSimdLevel&
      operator= (const ScopedSimdLevel&) = delete;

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
      fd.addFalsePositiveFilter (
        pcl::make_shared<pcl_frontier::NeighbourCountFilter<pcl::PointXYZ> > ());
    pcl::Indices frontiers;
    fd.filter (frontiers);
    return {frontiers, fd.getScores ()};
  }
  /** One random trial of the distance kernels: candidates on a grid of 2^-10 within [-4, 4]
    * (every double sum of up to 2^20 of them is exact, so any order gives the reference's bits),
    * padded with +infinity to a multiple of 8, and a query. The radius is the distance of one of
    * the candidates, so every non-empty trial has a tie, which the strict test must exclude. */
  struct DistanceTrial
  {
      DistanceTrial (std::mt19937& rng, int trial)
      {
        std::uniform_int_distribution<int> grid (-4096, 4096);
        std::uniform_int_distribution<int> size (0, 100);
        count = static_cast<std::size_t> (size (rng));
        const std::size_t padded = (count + 7) / 8 * 8;
        const float far = std::numeric_limits<float>::infinity ();
        x.assign (padded, far);
        y.assign (padded, far);
        z.assign (padded, far);
        for (std::size_t k = 0; k < count; ++k)
        {
          x[k] = static_cast<float> (grid (rng)) / 1024.0f;
          y[k] = static_cast<float> (grid (rng)) / 1024.0f;
          z[k] = static_cast<float> (grid (rng)) / 1024.0f;
        }
        xd.assign (x.begin (), x.end ());
        yd.assign (y.begin (), y.end ());
        zd.assign (z.begin (), z.end ());
        qx = static_cast<float> (grid (rng)) / 1024.0f;
        qy = static_cast<float> (grid (rng)) / 1024.0f;
        qz = static_cast<float> (grid (rng)) / 1024.0f;
        sqr_radius = count > 0 ? distance (static_cast<std::size_t> (trial) % count) : 1.0f;
      }

      /** FLANN's L2_Simple distance of candidate k. */
      float
      distance (std::size_t k) const
      {
        const float dx = qx - x[k], dy = qy - y[k], dz = qz - z[k];
        return ((dx * dx + dy * dy) + dz * dz);
      }

      /** The count and the sums of the candidates within the radius, by the scalar reference. */
      std::size_t
      sumScalar (double sums[3]) const
      {
        return (pcl_frontier::search::detail::sumWithinRadiusScalar (
          x.data (), y.data (), z.data (), xd.data (), yd.data (), zd.data (), count, qx, qy, qz,
          sqr_radius, sums));
      }

      std::size_t count = 0;
      std::vector<float> x, y, z;
      std::vector<double> xd, yd, zd;
      float qx = 0.0f, qy = 0.0f, qz = 0.0f, sqr_radius = 0.0f;
  };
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
  for (const SimdLevel above : {SimdLevel::avx2, SimdLevel::avx512})
    if (static_cast<int> (supported) < static_cast<int> (above))
    {
      EXPECT_FALSE (pcl_frontier::search::setSimdLevel (above));
      EXPECT_EQ (pcl_frontier::search::getSimdLevel (), supported);
    }
}

#ifdef PCL_FRONTIER_AVX2_KERNEL
namespace
{
  /** The wide kernel \a kernel (sumWithinRadiusAvx2 or sumWithinRadiusAvx512) against the scalar
    * reference on 2000 trials: the same count, and on these exact sums the same bits. */
  template <typename Kernel>
  void
  expectKernelMatchesTheScalarTest (Kernel kernel)
  {
    std::mt19937 rng (7);
    std::size_t inside = 0;
    for (int trial = 0; trial < 2000; ++trial)
    {
      const DistanceTrial t (rng, trial);
      double expected[3], sums[3];
      const std::size_t expected_count = t.sumScalar (expected);
      const std::size_t actual =
        kernel (t.x.data (), t.y.data (), t.z.data (), t.xd.data (), t.yd.data (), t.zd.data (),
                t.x.size (), t.qx, t.qy, t.qz, t.sqr_radius, sums);
      ASSERT_EQ (actual, expected_count) << "trial " << trial;
      for (int axis = 0; axis < 3; ++axis)
        ASSERT_EQ (sums[axis], expected[axis]) << "trial " << trial << " axis " << axis;
      inside += actual;
    }
    EXPECT_GT (inside, 10000u); // many inside: the comparison of the sums is not vacuous
  }
} // namespace

TEST (Simd, Avx2KernelCountsAndSumsTheCandidatesOfTheScalarTest)
{
  if (static_cast<int> (pcl_frontier::search::supportedSimdLevel ()) <
      static_cast<int> (SimdLevel::avx2))
    GTEST_SKIP () << "this processor has no AVX2";
  expectKernelMatchesTheScalarTest (pcl_frontier::search::detail::sumWithinRadiusAvx2);
}

TEST (Simd, Avx512KernelCountsAndSumsTheCandidatesOfTheScalarTest)
{
  // Blocks of 8, 16, 24, ... candidates: the last eight of an odd multiple under the load mask.
  if (pcl_frontier::search::supportedSimdLevel () != SimdLevel::avx512)
    GTEST_SKIP () << "this processor has no AVX-512F";
  expectKernelMatchesTheScalarTest (pcl_frontier::search::detail::sumWithinRadiusAvx512);
}
#endif

TEST (Simd, SelectAndSumKernelsMatchTheScalarReference)
{
  // The kernels the code path runs (SSE2 on x86-64) against the scalar references: the same
  // selection, in the same order, and on exact sums the same bits.
  namespace detail = pcl_frontier::search::detail;
  std::mt19937 rng (11);
  std::size_t inside = 0;
  for (int trial = 0; trial < 2000; ++trial)
  {
    const DistanceTrial t (rng, trial);
    std::vector<std::uint32_t> expected_selected (t.x.size () + 1), selected (t.x.size () + 1);
    const std::size_t expected_count =
      detail::selectWithinRadiusScalar (t.x.data (), t.y.data (), t.z.data (), t.count, t.qx, t.qy,
                                        t.qz, t.sqr_radius, expected_selected.data ());
    const std::size_t count =
      detail::selectWithinRadius (t.x.data (), t.y.data (), t.z.data (), t.count, t.qx, t.qy, t.qz,
                                  t.sqr_radius, selected.data ());
    ASSERT_EQ (count, expected_count) << "trial " << trial;
    for (std::size_t k = 0; k < count; ++k)
      ASSERT_EQ (selected[k], expected_selected[k]) << "trial " << trial << " neighbour " << k;

    double expected[3], sums[3];
    ASSERT_EQ (t.sumScalar (expected), expected_count) << "trial " << trial;
    detail::CandidateBlock block;
    block.x = t.x.data ();
    block.y = t.y.data ();
    block.z = t.z.data ();
    block.x_double = t.xd.data ();
    block.y_double = t.yd.data ();
    block.z_double = t.zd.data ();
    block.count = t.count;
    block.padded = t.x.size ();
    ASSERT_EQ (
      detail::sumWithinRadius (block, t.qx, t.qy, t.qz, t.sqr_radius, SimdLevel::sse2, sums),
      expected_count)
      << "trial " << trial;
    for (int axis = 0; axis < 3; ++axis)
      ASSERT_EQ (sums[axis], expected[axis]) << "trial " << trial << " axis " << axis;
    inside += count;
  }
  EXPECT_GT (inside, 10000u);
}

TEST (Simd, BoxTestMatchesTheScalarReference)
{
  namespace detail = pcl_frontier::search::detail;
  std::mt19937 rng (13);
  std::uniform_real_distribution<float> coordinate (-1.0f, 1.0f);
  std::uniform_int_distribution<int> size (0, 60);
  std::size_t kept_total = 0, dropped_total = 0;
  for (int trial = 0; trial < 1000; ++trial)
  {
    double lo[3], hi[3];
    for (int axis = 0; axis < 3; ++axis)
    {
      const float a = coordinate (rng) * 0.3f, b = coordinate (rng) * 0.3f;
      lo[axis] = std::min (a, b);
      hi[axis] = std::max (a, b);
    }
    const detail::ReachBox box = detail::reachBox (lo, hi, 0.35);
    std::vector<detail::CellEntry> entries (static_cast<std::size_t> (size (rng)));
    for (std::size_t k = 0; k < entries.size (); ++k)
      entries[k] = detail::CellEntry{coordinate (rng), coordinate (rng), coordinate (rng),
                                     static_cast<std::uint32_t> (k)};
    std::vector<detail::CellEntry> expected = entries;
    const std::size_t expected_kept =
      detail::keepReachableScalar (box, expected.data (), 0, expected.size ());
    for (const SimdLevel level : {SimdLevel::sse2, SimdLevel::avx2, SimdLevel::avx512})
    {
      if (static_cast<int> (level) > static_cast<int> (pcl_frontier::search::supportedSimdLevel ()))
        continue;
      std::vector<detail::CellEntry> tested = entries;
      const std::size_t kept = detail::keepReachable (box, tested.data (), tested.size (), level);
      ASSERT_EQ (kept, expected_kept) << "trial " << trial << " level " << static_cast<int> (level);
      for (std::size_t k = 0; k < kept; ++k)
        ASSERT_EQ (tested[k].index, expected[k].index) << "trial " << trial << " entry " << k;
      kept_total += kept;
      dropped_total += entries.size () - kept;
    }
  }
  EXPECT_GT (kept_total, 1000u); // both outcomes happen often
  EXPECT_GT (dropped_total, 1000u);
}

TEST (Simd, BoxTestKeepsEveryNeighbourOfTheBox)
{
  // Queries at the corners and inside of a box, candidates around it at about one radius: every
  // candidate that the distance test selects for a query of the box survives the box test.
  namespace detail = pcl_frontier::search::detail;
  std::mt19937 rng (17);
  std::uniform_real_distribution<float> unit (0.0f, 1.0f);
  std::uniform_real_distribution<float> direction (-1.0f, 1.0f);
  const double radius = 0.35;
  const float sqr_radius = static_cast<float> (radius * radius);
  std::size_t neighbours = 0;
  for (int trial = 0; trial < 300; ++trial)
  {
    const float base = 1000.0f * direction (rng);
    const double lo[3] = {base, base + 1.0f, base - 2.0f};
    const double hi[3] = {base + 0.7f * unit (rng), base + 1.0f + 0.7f * unit (rng),
                          base - 2.0f + 0.7f * unit (rng)};
    std::vector<std::array<float, 3> > queries;
    for (int corner = 0; corner < 8; ++corner)
      queries.push_back ({static_cast<float> ((corner & 1) ? hi[0] : lo[0]),
                          static_cast<float> ((corner & 2) ? hi[1] : lo[1]),
                          static_cast<float> ((corner & 4) ? hi[2] : lo[2])});
    // Candidates at one radius (up to a few float steps) from a query, in a random direction.
    std::vector<detail::CellEntry> entries;
    for (int k = 0; k < 64; ++k)
    {
      const auto& q = queries[static_cast<std::size_t> (k) % queries.size ()];
      float d[3] = {direction (rng), direction (rng), direction (rng)};
      const float length = std::sqrt (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      const float scale = static_cast<float> (radius) * (0.99999f + 2e-5f * unit (rng)) / length;
      entries.push_back (detail::CellEntry{q[0] + d[0] * scale, q[1] + d[1] * scale,
                                           q[2] + d[2] * scale, static_cast<std::uint32_t> (k)});
    }
    std::vector<detail::CellEntry> kept_entries = entries;
    const std::size_t kept =
      detail::keepReachable (detail::reachBox (lo, hi, radius), kept_entries.data (),
                             kept_entries.size (), pcl_frontier::search::getSimdLevel ());
    std::vector<bool> is_kept (entries.size (), false);
    for (std::size_t k = 0; k < kept; ++k)
      is_kept[kept_entries[k].index] = true;
    for (const auto& q : queries)
      for (const auto& e : entries)
      {
        const float dx = q[0] - e.x, dy = q[1] - e.y, dz = q[2] - e.z;
        if ((dx * dx + dy * dy) + dz * dz < sqr_radius)
        {
          ++neighbours;
          ASSERT_TRUE (is_kept[e.index]) << "trial " << trial << " candidate " << e.index;
        }
      }
  }
  EXPECT_GT (neighbours, 1000u);
}

TEST (Simd, TransposeAndWidenMatchTheScalarReference)
{
  namespace detail = pcl_frontier::search::detail;
  std::mt19937 rng (19);
  std::uniform_real_distribution<float> coordinate (-1e4f, 1e4f);
  std::uniform_int_distribution<std::uint32_t> index;
  for (std::size_t count = 0; count < 40; ++count)
  {
    std::vector<detail::CellEntry> entries (count);
    for (auto& e : entries)
      e = detail::CellEntry{coordinate (rng), coordinate (rng), coordinate (rng), index (rng)};
    std::vector<float> x (count), y (count), z (count), ex (count), ey (count), ez (count);
    std::vector<std::uint32_t> i (count), ei (count);
    detail::transposeEntries (entries.data (), count, x.data (), y.data (), z.data (), i.data ());
    detail::transposeEntriesScalar (entries.data (), 0, count, ex.data (), ey.data (), ez.data (),
                                    ei.data ());
    EXPECT_EQ (x, ex) << count;
    EXPECT_EQ (y, ey) << count;
    EXPECT_EQ (z, ez) << count;
    EXPECT_EQ (i, ei) << count;
    std::vector<double> wide (count), expected (count);
    detail::widenToDouble (x.data (), count, wide.data ());
    detail::widenToDoubleScalar (x.data (), 0, count, expected.data ());
    EXPECT_EQ (wide, expected) << count;
    for (std::size_t k = 0; k < count; ++k)
      ASSERT_EQ (x[k], entries[k].x);
  }
}

TEST (Simd, ExponentScanMatchesTheScalarReference)
{
  // Zeros (ignored), subnormals (E = 1), signs and magnitudes from 1e-40 to 1e30; the span
  // checked against the biased exponents computed by std::ilogb.
  namespace detail = pcl_frontier::search::detail;
  std::mt19937 rng (23);
  std::uniform_real_distribution<float> mantissa (1.0f, 2.0f);
  std::uniform_int_distribution<int> exponent (-135, 100);
  std::uniform_int_distribution<int> kind (0, 9);
  for (int trial = 0; trial < 2000; ++trial)
  {
    const std::size_t count = static_cast<std::size_t> (trial % 37);
    std::vector<float> values (count);
    int e_min = 1000, e_max = -1000;
    for (auto& v : values)
    {
      const int k = kind (rng);
      v = k == 0 ? 0.0f : std::ldexp (mantissa (rng), exponent (rng)) * (k % 2 ? -1.0f : 1.0f);
      if (v != 0.0f)
      {
        const int e = std::fpclassify (v) == FP_SUBNORMAL ? 1 : std::ilogb (v) + 127;
        e_min = std::min (e_min, e);
        e_max = std::max (e_max, e);
      }
    }
    detail::MagnitudeRange expected;
    detail::magnitudeRangeScalar (values.data (), 0, count, expected);
    const detail::MagnitudeRange range = detail::magnitudeRange (values.data (), count);
    ASSERT_EQ (range.max_bits, expected.max_bits) << "trial " << trial;
    ASSERT_EQ (range.min_bits, expected.min_bits) << "trial " << trial;
    ASSERT_EQ (range.span (), e_max >= e_min ? e_max - e_min : 0) << "trial " << trial;
  }
}

TEST (Simd, ExponentSpanOfCellsBoundsTheirPoints)
{
  // Points of cells lo .. hi (as CellTable assigns them) have an exponent span of at most the
  // cells' bound; cells that reach 0 have none.
  namespace detail = pcl_frontier::search::detail;
  std::mt19937 rng (29);
  std::uniform_int_distribution<std::int32_t> first (-3000, 3000);
  std::uniform_int_distribution<std::int32_t> width (0, 4);
  std::uniform_real_distribution<double> unit (0.0, 1.0);
  const double size = 0.7, inverse = 1.0 / size;
  int bounded = 0;
  for (int trial = 0; trial < 2000; ++trial)
  {
    const std::int32_t lo = first (rng), hi = lo + width (rng);
    const int bound = detail::exponentSpanOfCells (lo, hi, size);
    if (lo <= 0 && hi >= -1)
    {
      EXPECT_EQ (bound, -1) << lo << " " << hi;
      continue;
    }
    ASSERT_GE (bound, 0) << lo << " " << hi;
    ++bounded;
    std::vector<float> values;
    // The cells' extreme points and random ones, kept when their cell is in the range.
    for (int k = 0; k < 20; ++k)
    {
      const double t = k == 0 ? 0.0 : k == 1 ? 1.0 : unit (rng);
      const auto v = static_cast<float> ((lo + t * (hi + 1 - lo)) * size);
      std::int32_t cell;
      if (pcl_frontier::CellTable::cellIndex (v, inverse, cell) && cell >= lo && cell <= hi)
        values.push_back (v);
    }
    EXPECT_LE (detail::magnitudeRange (values.data (), values.size ()).span (), bound)
      << lo << " " << hi;
  }
  EXPECT_GT (bounded, 1000);
}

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
        const auto reference =
          detect (cloud, pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ> > (), neighbour_count,
                  indices);
        ASSERT_GT (reference.first.size (), 10u);
        for (const SimdLevel level : {SimdLevel::sse2, SimdLevel::avx2, SimdLevel::avx512})
        {
          if (static_cast<int> (level) >
              static_cast<int> (pcl_frontier::search::supportedSimdLevel ()))
            continue;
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
}
