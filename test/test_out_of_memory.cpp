/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file test_out_of_memory.cpp
 *  \brief A request that needs more memory than there is gives a PCL_ERROR and an empty result,
 *  never an abort: std::bad_alloc thrown inside the OpenMP region (by a neighbour search), and a
 *  real allocation failure under an address-space limit (RLIMIT_AS, in a child process).
 */
#include "test_helpers.h"

#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/filters/neighbour_count_filter.h>
#include <pcl_frontier/features/mean_vector_estimation.h>
#include <pcl_frontier/search/cell_hash.h>

#include <pcl/search/kdtree.h>

#include <gtest/gtest.h>

#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <new>
#include <string>
#include <vector>
#include <unistd.h>

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define PCL_FRONTIER_TEST_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
  __has_feature(memory_sanitizer)
#define PCL_FRONTIER_TEST_SANITIZED 1
#endif
#endif

namespace
{
  /** A kd-tree whose radius search runs out of memory (throws std::bad_alloc) for every query
    * with x > fail_above_x, as a search that cannot grow its result vectors does. */
  class ExhaustedSearch : public pcl::search::KdTree<pcl::PointXYZ>
  {
    public:
      using pcl::search::KdTree<pcl::PointXYZ>::radiusSearch;

      explicit ExhaustedSearch (float fail_above_x)
        : pcl::search::KdTree<pcl::PointXYZ> (false), fail_above_x_ (fail_above_x)
      {
      }

      int
      radiusSearch (const pcl::PointXYZ& point, double radius, pcl::Indices& k_indices,
                    std::vector<float>& k_sqr_distances, unsigned int max_nn = 0) const override
      {
        if (point.x > fail_above_x_)
          throw std::bad_alloc ();
        return (pcl::search::KdTree<pcl::PointXYZ>::radiusSearch (point, radius, k_indices,
                                                                  k_sqr_distances, max_nn));
      }

    private:
      float fail_above_x_;
  };

  /** A false-positive test that runs out of memory (throws std::bad_alloc) whenever it is
    * asked about a candidate: inside the detector's OpenMP region, on whichever search path. */
  class ExhaustedTest : public pcl_frontier::FrontierTest
  {
    public:
      bool
      needsCovariance () const override
      {
        return (false);
      }

      bool
      accept (pcl_frontier::NeighbourhoodStatistics&,
              const pcl_frontier::FrontierParameters&) const override
      {
        throw std::bad_alloc ();
      }

      bool
      checkParameters (const pcl_frontier::FrontierParameters&, const char*) const override
      {
        return (true);
      }
  };

  /** The grid of the detection tests: 4 m x 4 m at 0.1 m. */
  Cloud::Ptr
  grid ()
  {
    return (pcl_frontier_test::cellCentredGrid (0.0, 4.0, 0.0, 4.0, 0.1));
  }
} // namespace

TEST (OutOfMemory, FrontierDetectionInsideTheParallelRegion)
{
  const Cloud::Ptr cloud = grid ();
  // The reference: the same detector with a working search finds the border.
  pcl_frontier::FrontierDetection<pcl::PointXYZ> reference (true);
  reference.setInputCloud (cloud);
  pcl::Indices expected;
  reference.filter (expected);
  ASSERT_FALSE (expected.empty ());

  for (const unsigned int threads : {1u, 2u, 8u})
  {
    pcl_frontier::FrontierDetection<pcl::PointXYZ> detector (true);
    detector.setInputCloud (cloud);
    detector.setNumberOfThreads (threads);
    detector.setSearchMethod (pcl::make_shared<ExhaustedSearch> (2.0f)); // half the queries fail
    pcl::Indices frontiers{1, 2, 3};
    testing::internal::CaptureStderr ();
    detector.filter (frontiers);
    const std::string err = testing::internal::GetCapturedStderr ();
    EXPECT_TRUE (frontiers.empty ()) << threads << " threads";
    EXPECT_TRUE (detector.getScores ().empty ());
    EXPECT_TRUE (detector.getRemovedIndices ()->empty ());
    EXPECT_NE (err.find ("FrontierDetection"), std::string::npos) << err;
    EXPECT_NE (err.find ("Out of memory"), std::string::npos) << err;

    // The point-cloud overload gives an empty cloud too.
    Cloud out;
    out.push_back (pcl::PointXYZ (1.0f, 2.0f, 3.0f));
    testing::internal::CaptureStderr ();
    detector.filter (out);
    testing::internal::GetCapturedStderr ();
    EXPECT_TRUE (out.empty ());

    // The detector is still usable: with a working search it gives the reference result.
    detector.setSearchMethod (pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>> (false));
    detector.filter (frontiers);
    EXPECT_EQ (frontiers, expected);
    EXPECT_EQ (detector.getScores ().size (), cloud->size ());
  }
}

TEST (OutOfMemory, CellHashBlockPathInsideTheParallelRegion)
{
  // FrontierDetection over a CellHash takes the block path (CellHash::forEachNeighbourhood),
  // whose OpenMP region must not let the filter's bad_alloc escape (that would abort).
  const Cloud::Ptr cloud = grid ();
  for (const unsigned int threads : {1u, 2u, 8u})
  {
    pcl_frontier::FrontierDetection<pcl::PointXYZ> detector (true);
    detector.setInputCloud (cloud);
    detector.setNumberOfThreads (threads);
    detector.setSearchMethod (
      pcl::make_shared<pcl_frontier::search::CellHash<pcl::PointXYZ> > (0.35));
    detector.addFrontierTest (pcl::make_shared<ExhaustedTest> ());
    pcl::Indices frontiers{1, 2, 3};
    testing::internal::CaptureStderr ();
    detector.filter (frontiers);
    const std::string err = testing::internal::GetCapturedStderr ();
    EXPECT_TRUE (frontiers.empty ()) << threads << " threads";
    EXPECT_TRUE (detector.getScores ().empty ());
    EXPECT_NE (err.find ("FrontierDetection"), std::string::npos) << err;
    EXPECT_NE (err.find ("Out of memory"), std::string::npos) << err;

    // Usable again once memory is there: without the filter it finds the grid's border.
    detector.setFalsePositiveFilters ({});
    detector.filter (frontiers);
    EXPECT_FALSE (frontiers.empty ());
    EXPECT_EQ (detector.getScores ().size (), cloud->size ());
  }
}

TEST (OutOfMemory, ThroughAFilterIndicesReference)
{
  // filter() is PCL's non-virtual one: the handling must sit in applyFilter to be reached from
  // a pcl::FilterIndices reference, for the detector and for a false-positive filter alone.
  const Cloud::Ptr cloud = grid ();
  pcl_frontier::FrontierDetection<pcl::PointXYZ> detector (true);
  pcl_frontier::NeighbourCountFilter<pcl::PointXYZ> count (true);
  for (pcl::FilterIndices<pcl::PointXYZ>* filter :
       std::vector<pcl::FilterIndices<pcl::PointXYZ>*>{&detector, &count})
  {
    pcl::FilterIndices<pcl::PointXYZ>& base = *filter;
    base.setInputCloud (cloud);
    auto& frontier_filter = dynamic_cast<pcl_frontier::FrontierFilter<pcl::PointXYZ>&> (base);
    const std::string name = frontier_filter.getClassName ();
    frontier_filter.setSearchMethod (pcl::make_shared<ExhaustedSearch> (2.0f));
    pcl::Indices frontiers{1, 2, 3};
    testing::internal::CaptureStderr ();
    base.filter (frontiers);
    std::string err = testing::internal::GetCapturedStderr ();
    EXPECT_TRUE (frontiers.empty ()) << name;
    EXPECT_TRUE (base.getRemovedIndices ()->empty ()) << name;
    EXPECT_TRUE (frontier_filter.getScores ().empty ()) << name;
    EXPECT_NE (err.find (name), std::string::npos) << err;
    EXPECT_NE (err.find ("Out of memory"), std::string::npos) << err;

    Cloud out;
    out.push_back (pcl::PointXYZ (1.0f, 2.0f, 3.0f));
    testing::internal::CaptureStderr ();
    base.filter (out);
    err = testing::internal::GetCapturedStderr ();
    EXPECT_TRUE (out.empty ()) << name;
    EXPECT_NE (err.find ("Out of memory"), std::string::npos) << err;
  }
}

TEST (OutOfMemory, MeanVectorEstimationInsideTheParallelRegion)
{
  const Cloud::Ptr cloud = grid ();
  for (const unsigned int threads : {1u, 2u, 8u})
  {
    pcl_frontier::MeanVectorEstimation<pcl::PointXYZ, pcl_frontier::FrontierScore> estimation;
    estimation.setInputCloud (cloud);
    estimation.setRadiusSearch (0.35);
    estimation.setNumberOfThreads (threads);
    estimation.setSearchMethod (pcl::make_shared<ExhaustedSearch> (3.9f)); // only the last rows
    pcl::PointCloud<pcl_frontier::FrontierScore> scores;
    testing::internal::CaptureStderr ();
    estimation.compute (scores);
    const std::string err = testing::internal::GetCapturedStderr ();
    EXPECT_TRUE (scores.empty ()) << threads << " threads";
    EXPECT_EQ (scores.width * scores.height, 0u);
    EXPECT_NE (err.find ("MeanVectorEstimation"), std::string::npos) << err;
    EXPECT_NE (err.find ("Out of memory"), std::string::npos) << err;

    estimation.setSearchMethod (pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>> (false));
    estimation.compute (scores);
    EXPECT_EQ (scores.size (), cloud->size ());
  }
}

namespace
{
  /** Bytes of address space this process maps now (/proc/self/statm, first field in pages). */
  std::size_t
  mappedBytes ()
  {
    std::ifstream statm ("/proc/self/statm");
    std::size_t pages = 0;
    statm >> pages;
    return (pages * static_cast<std::size_t> (sysconf (_SC_PAGESIZE)));
  }

  /** Runs in the death-test child: a map of 8 M points (128 MB, allocated first) through
    * FrontierDetection with the address space capped 64 MB above what is mapped, so that its
    * per-point scores (160 MB) cannot be allocated. Exits 0 when the result is empty and the
    * process is alive, 3 when a non-empty result came back. */
  [[noreturn]] void
  detectUnderAddressSpaceLimit ()
  {
    Cloud::Ptr cloud (new Cloud);
    cloud->resize (8000000);
    for (std::size_t i = 0; i < cloud->size (); ++i)
      (*cloud)[i] = pcl::PointXYZ (static_cast<float> (i % 4000) * 0.1f,
                                   static_cast<float> (i / 4000) * 0.1f, 0.0f);
    pcl_frontier::FrontierDetection<pcl::PointXYZ> detector (true);
    detector.setNumberOfThreads (2);
    {
      // Start the OpenMP threads (their stacks) before the cap.
      pcl_frontier::FrontierDetection<pcl::PointXYZ> warm;
      warm.setInputCloud (grid ());
      warm.setNumberOfThreads (2);
      pcl::Indices unused;
      warm.filter (unused);
    }
    detector.setInputCloud (cloud);
    rlimit limit;
    limit.rlim_cur = limit.rlim_max = mappedBytes () + (64u << 20);
    if (setrlimit (RLIMIT_AS, &limit) != 0)
      std::exit (4);
    pcl::Indices frontiers{1};
    detector.filter (frontiers);
    std::exit (frontiers.empty () && detector.getScores ().empty () ? 0 : 3);
  }
} // namespace

TEST (OutOfMemory, FrontierDetectionUnderAnAddressSpaceLimit)
{
#ifdef PCL_FRONTIER_TEST_SANITIZED
  GTEST_SKIP () << "Sanitizers reserve terabytes of address space and abort on a failed "
                   "allocation by design; this runs in the normal build.";
#else
  GTEST_FLAG_SET (death_test_style, "threadsafe"); // a fresh process, not a fork of this one
  EXPECT_EXIT (detectUnderAddressSpaceLimit (), testing::ExitedWithCode (0),
               "FrontierDetection.*Out of memory");
#endif
}
