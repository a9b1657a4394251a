/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/common/growing_array.h>
#include <pcl_frontier/common/point_types.h>

#include <gtest/gtest.h>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

#include <cstdint>
#include <random>
#include <vector>

using pcl_frontier::FrontierScore;
using pcl_frontier::GrowingArray;

namespace
{
  FrontierScore
  record (std::uint32_t i)
  {
    return (
      FrontierScore{0.5f * static_cast<float> (i), i, 1.0f, -2.0f, static_cast<float> (i % 7)});
  }

  bool
  same (const FrontierScore& a, const FrontierScore& b)
  {
    return (a.score == b.score && a.neighbours == b.neighbours && a.direction_x == b.direction_x &&
            a.direction_y == b.direction_y && a.direction_z == b.direction_z);
  }
} // namespace

TEST (GrowingArray, KeepsEveryRecordThroughGrowthAsVectorDoes)
{
  // Grown in random steps far past several capacities (the storage moves), the array holds what
  // a std::vector given the same operations holds; new records are zero.
  std::mt19937 rng (3);
  std::uniform_int_distribution<std::uint32_t> step (1, 5000);
  GrowingArray<FrontierScore> array;
  std::vector<FrontierScore> reference;
  EXPECT_TRUE (array.empty ());
  std::size_t moves = 0;
  const FrontierScore* last = array.data ();
  while (reference.size () < 300000)
  {
    const std::size_t n = reference.size () + step (rng);
    array.resize (n);
    reference.resize (n, FrontierScore{0.0f, 0u, 0.0f, 0.0f, 0.0f});
    if (array.data () != last)
      ++moves;
    last = array.data ();
    for (std::size_t i = n - 10; i < n; ++i)
    {
      array[i] = record (static_cast<std::uint32_t> (i));
      reference[i] = array[i];
    }
    ASSERT_GE (array.capacity (), array.size ());
  }
  EXPECT_GT (moves, 1u);
  ASSERT_EQ (array.size (), reference.size ());
  for (std::size_t i = 0; i < reference.size (); ++i)
    ASSERT_TRUE (same (array[i], reference[i])) << i;
  std::size_t visited = 0;
  for (const auto& r : array)
    EXPECT_TRUE (same (r, reference[visited++]));
  EXPECT_EQ (visited, reference.size ());
}

TEST (GrowingArray, AppendPushCopySwapAndShrink)
{
  std::vector<std::uint32_t> source (1000);
  for (std::size_t i = 0; i < source.size (); ++i)
    source[i] = static_cast<std::uint32_t> (3 * i + 1);
  GrowingArray<std::uint32_t> a;
  a.append (source.data (), 600);
  a.append (source.data () + 600, 400);
  ASSERT_EQ (a.size (), source.size ());
  for (std::size_t i = 0; i < source.size (); ++i)
    ASSERT_EQ (a[i], source[i]);

  GrowingArray<std::uint32_t> pushed;
  for (const auto v : source)
    pushed.push_back (v);
  ASSERT_EQ (pushed.size (), source.size ());
  for (std::size_t i = 0; i < source.size (); ++i)
    ASSERT_EQ (pushed[i], source[i]);

  GrowingArray<std::uint32_t> copy (a);
  ASSERT_EQ (copy.size (), a.size ());
  EXPECT_NE (copy.data (), a.data ());
  for (std::size_t i = 0; i < source.size (); ++i)
    ASSERT_EQ (copy[i], source[i]);

  GrowingArray<std::uint32_t> b;
  b.resize (3);
  a.swap (b);
  EXPECT_EQ (a.size (), 3u);
  EXPECT_EQ (a[0], 0u);
  EXPECT_EQ (b.size (), source.size ());
  EXPECT_EQ (b[999], source[999]);

  // Shrinking and growing again zero-fills the records added back.
  b.resize (10);
  b.resize (20);
  EXPECT_EQ (b[9], source[9]);
  for (std::size_t i = 10; i < 20; ++i)
    EXPECT_EQ (b[i], 0u);

  GrowingArray<std::uint32_t> moved (std::move (b));
  EXPECT_EQ (moved.size (), 20u);
  EXPECT_TRUE (b.empty ());
  moved.release ();
  EXPECT_TRUE (moved.empty ());
  EXPECT_EQ (moved.capacity (), 0u);
  EXPECT_EQ (moved.memoryBytes (), 0u);
}

TEST (GrowingArray, MemoryCountsTheWrittenPagesNotTheCapacity)
{
  std::size_t page = 4096;
#if defined(__linux__)
  page = static_cast<std::size_t> (sysconf (_SC_PAGESIZE));
#endif
  GrowingArray<std::uint32_t> a;
  a.reserve (1 << 22); // 16 MiB of address space
  EXPECT_GE (a.capacity (), static_cast<std::size_t> (1 << 22));
  EXPECT_EQ (a.memoryBytes (), 0u);
  a.resize (10);
  EXPECT_EQ (a.memoryBytes (), page);
  a.resize (3 * page); // 3 pages of records of 4 bytes: 12 pages written
  EXPECT_EQ (a.memoryBytes (), 12 * page);
  a.clear (); // the pages stay written
  EXPECT_EQ (a.memoryBytes (), 12 * page);
  EXPECT_LE (a.memoryBytes (), a.capacity () * sizeof (std::uint32_t));
}

TEST (GrowingArray, StorageOfTwoMebibytesOrMoreStartsAtAHugePageBoundary)
{
  // Whole huge pages (Linux): the storage starts at a 2 MiB boundary from its first allocation
  // of 2 MiB on, and still does after it has moved to grow, with every record kept.
  GrowingArray<std::uint32_t> a;
  const std::uintptr_t huge = std::uintptr_t (2) << 20;
  for (std::uint32_t i = 0; i < (3u << 20); ++i)
  {
    a.push_back (i);
#if defined(__linux__)
    if (a.capacity () * sizeof (std::uint32_t) >= huge)
      ASSERT_EQ (reinterpret_cast<std::uintptr_t> (a.data ()) % huge, 0u) << a.capacity ();
#endif
  }
  for (std::uint32_t i = 0; i < (3u << 20); ++i)
    ASSERT_EQ (a[i], i);
}

TEST (GrowingArray, ReleasingTheUnusedPagesKeepsTheRecordsAndZeroFillsRegrowth)
{
  std::size_t page = 4096;
#if defined(__linux__)
  page = static_cast<std::size_t> (sysconf (_SC_PAGESIZE));
#endif
  const std::size_t per_page = page / sizeof (std::uint32_t);
  GrowingArray<std::uint32_t> a;
  a.resize (8 * per_page);
  for (std::size_t i = 0; i < a.size (); ++i)
    a[i] = static_cast<std::uint32_t> (i + 1);
  a.resize (2 * per_page + 1); // three pages hold the records left
  a.releaseUnusedPages ();
  for (std::size_t i = 0; i < a.size (); ++i)
    ASSERT_EQ (a[i], static_cast<std::uint32_t> (i + 1)) << i;
#if defined(__linux__)
  EXPECT_EQ (a.memoryBytes (), 3 * page);
  // And the system has the pages back: none of the five past the records is resident.
  unsigned char resident[8] = {};
  ASSERT_EQ (mincore (static_cast<void*> (a.data ()), 8 * page, resident), 0);
  EXPECT_TRUE (resident[0] & 1u);
  for (int k = 3; k < 8; ++k)
    EXPECT_FALSE (resident[k] & 1u) << "page " << k;
#else
  EXPECT_EQ (a.memoryBytes (), 8 * page);
#endif
  a.resize (8 * per_page); // over the released pages again: zero-filled, as resize promises
  for (std::size_t i = 2 * per_page + 1; i < a.size (); ++i)
    ASSERT_EQ (a[i], 0u) << i;
  EXPECT_EQ (a.memoryBytes (), 8 * page);
}

TEST (ReserveFreshPages, GivesAnEmptyVectorOfTheCapacityOrKeepsOneLargeEnough)
{
  std::vector<std::uint32_t> v (10, 7u);
  pcl_frontier::reserveFreshPages (v, 5, 2);
  EXPECT_EQ (v, std::vector<std::uint32_t> (10, 7u)); // capacity enough: untouched
  constexpr std::size_t n = std::size_t (3) << 20;    // 12 MiB: huge pages and 4 KiB ends
  pcl_frontier::reserveFreshPages (v, n, 2);
  EXPECT_TRUE (v.empty ());
  ASSERT_GE (v.capacity (), n);
  v.resize (n);
  for (std::size_t i = 0; i < n; ++i)
    ASSERT_EQ (v[i], 0u) << "at " << i;
}

TEST (GrowInFreshPages, KeepsTheContentAndGivesTheCapacityOrKeepsOneLargeEnough)
{
  std::vector<std::uint32_t> v (1000);
  for (std::size_t i = 0; i < v.size (); ++i)
    v[i] = static_cast<std::uint32_t> (3 * i + 1);
  const std::vector<std::uint32_t> content = v;
  const std::uint32_t* const before = v.data ();
  pcl_frontier::growInFreshPages (v, 500, 500, 2);
  EXPECT_EQ (v.data (), before);                   // capacity enough: untouched
  constexpr std::size_t n = std::size_t (3) << 20; // 12 MiB: huge pages and 4 KiB ends
  pcl_frontier::growInFreshPages (v, n, n / 2, 2);
  ASSERT_GE (v.capacity (), n);
  EXPECT_EQ (v, content);
  v.resize (n, 5u);
  for (std::size_t i = 0; i < content.size (); ++i)
    ASSERT_EQ (v[i], content[i]) << i;
  for (std::size_t i = content.size (); i < n; ++i)
    ASSERT_EQ (v[i], 5u) << i;
}
