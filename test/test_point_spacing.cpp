/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "dense_tunnel.h"

#include <pcl_frontier/common/point_spacing.h>
#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/filters/neighbour_count_filter.h>

#include <pcl/search/kdtree.h>

#include <gtest/gtest.h>

#include <string>

namespace
{
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;

  /** A plane grid of nx x ny points, \a s apart. */
  Cloud::Ptr
  planeGrid (int nx, int ny, double s)
  {
    Cloud::Ptr cloud (new Cloud);
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j)
        cloud->push_back (
          pcl::PointXYZ (static_cast<float> (i * s), static_cast<float> (j * s), 0.0f));
    return (cloud);
  }

  pcl_frontier::PointSpacing
  estimate (const Cloud::Ptr& cloud, double radius)
  {
    pcl::search::KdTree<pcl::PointXYZ> search;
    search.setInputCloud (cloud);
    return (pcl_frontier::estimatePointSpacing (*cloud, search, radius));
  }
} // namespace

TEST (PointSpacing, RegularGridOfSpacingSGivesS)
{
  for (const double s : {0.005, 0.02, 0.1})
  {
    const double radius = 3.5 * s;
    const auto spacing = estimate (planeGrid (60, 60, s), radius);
    EXPECT_EQ (spacing.samples, 256u);
    EXPECT_NEAR (spacing.spacing, s, 1e-6 * s) << s;
    // Most samples lie 4 or more rows from the edge: the median count is the interior's, the
    // lattice points within 3.5 spacings of the origin.
    int interior = 0;
    for (int i = -4; i <= 4; ++i)
      for (int j = -4; j <= 4; ++j)
        interior += (i * i + j * j < 3.5 * 3.5) ? 1 : 0;
    EXPECT_EQ (spacing.neighbours, interior) << s;
  }
}

TEST (PointSpacing, DuplicatesAndIsolatedPoints)
{
  Cloud::Ptr doubled = planeGrid (20, 20, 0.1);
  *doubled += *planeGrid (20, 20, 0.1);
  EXPECT_EQ (estimate (doubled, 0.35).spacing, 0.0) << "every point has a duplicate";
  // Points farther apart than the radius: no neighbour, the spacing is unknown (infinite).
  const auto sparse = estimate (planeGrid (5, 5, 1.0), 0.35);
  EXPECT_EQ (sparse.samples, 25u);
  EXPECT_TRUE (std::isinf (sparse.spacing));
  EXPECT_EQ (sparse.neighbours, 1.0);
  EXPECT_EQ (estimate (Cloud::Ptr (new Cloud), 0.35).samples, 0u);
}

TEST (PointSpacing, DescribeDataFitNamesTheMeasuredValues)
{
  pcl_frontier::PointSpacing fits;
  fits.spacing = 0.1;
  fits.neighbours = 40;
  fits.samples = 256;
  EXPECT_EQ (pcl_frontier::describeDataFit (fits, 0.1, 0.35), "");
  // LNR 5 m on an MPD 0.1 m map: r = 50, far outside 1.5 to 4.
  const std::string ratio = pcl_frontier::describeDataFit (fits, 0.1, 5.0);
  EXPECT_NE (ratio.find ("LNR / MPD = 50"), std::string::npos) << ratio;
  EXPECT_NE (ratio.find ("between 0.15 and 0.4 m"), std::string::npos) << ratio;
  EXPECT_NE (pcl_frontier::describeDataFit (fits, 0.1, 0.14), "") << "r = 1.4";
  EXPECT_EQ (pcl_frontier::describeDataFit (fits, 0.1, 0.4), "") << "r = 4";
  // A scan at 5 mm: closer than MPD / 2, and 13 500 neighbours where MPD predicts 38.
  pcl_frontier::PointSpacing dense;
  dense.spacing = 0.005;
  dense.neighbours = 13500;
  dense.samples = 256;
  pcl_frontier::DataFitFixes fixes;
  fixes.voxel = "-voxel";
  fixes.mpd = "-mpd";
  fixes.radius = "-radius";
  const std::string text = pcl_frontier::describeDataFit (dense, 0.1, 0.35, fixes);
  for (const char* part :
       {"0.005 m", "13500", "about 38", "-voxel at 0.1 m", "-mpd 0.005", "-radius 0.0175"})
    EXPECT_NE (text.find (part), std::string::npos) << part << " in: " << text;
  // Crowded alone (spacing not below MPD / 2) warns too.
  pcl_frontier::PointSpacing crowded = fits;
  crowded.neighbours = 4.0 * M_PI * 12.25 + 1.0;
  EXPECT_NE (pcl_frontier::describeDataFit (crowded, 0.1, 0.35), "");
}

TEST (PointSpacing, FrontierDetectionWarnsOnceAndTheWarningChangesNothing)
{
  // A tunnel sampled at 1 cm, ten times denser than MPD 0.1 m.
  const Cloud::Ptr tunnel = pcl_frontier_test::denseTunnel (0.01);
  const auto detect = [&] (bool warn, unsigned int threads, std::string& warning)
  {
    pcl_frontier::FrontierDetection<pcl::PointXYZ> detector;
    detector.setInputCloud (tunnel);
    detector.setNumberOfThreads (threads);
    detector.addFalsePositiveFilter (
      pcl::make_shared<pcl_frontier::NeighbourCountFilter<pcl::PointXYZ> > ());
    detector.setWarnOnUnfitData (warn);
    pcl::Indices frontiers, again;
    testing::internal::CaptureStderr ();
    detector.filter (frontiers);
    detector.filter (again);
    warning = testing::internal::GetCapturedStderr ();
    EXPECT_EQ (frontiers, again);
    return (std::make_pair (frontiers, detector.getScores ()));
  };
  std::string warning, quiet, two_threads;
  const auto warned = detect (true, 1, warning);
  const auto silent = detect (false, 1, quiet);
  const auto parallel = detect (true, 2, two_threads);
  EXPECT_NE (warning.find ("[pcl_frontier::FrontierDetection::filter]"), std::string::npos)
    << warning;
  EXPECT_NE (warning.find ("median point spacing is 0.01 m"), std::string::npos) << warning;
  EXPECT_EQ (warning.find ("filter]", warning.find ("filter]") + 1), std::string::npos)
    << "one warning for two calls on the same input";
  EXPECT_EQ (quiet, "");
  EXPECT_EQ (two_threads, warning) << "the same estimate on every thread count";
  EXPECT_EQ (warned.first, silent.first);
  EXPECT_EQ (warned.first, parallel.first);
  ASSERT_EQ (warned.second.size (), silent.second.size ());
  for (std::size_t i = 0; i < warned.second.size (); ++i)
  {
    EXPECT_EQ (warned.second[i].score, silent.second[i].score);
    EXPECT_EQ (warned.second[i].neighbours, silent.second[i].neighbours);
  }
}

TEST (PointSpacing, FrontierDetectionWarnsOnLnrOutsideTheMethodsRange)
{
  const Cloud::Ptr map = planeGrid (30, 30, 0.1);
  pcl_frontier::FrontierDetection<pcl::PointXYZ> detector;
  detector.setInputCloud (map);
  detector.setRadiusSearch (5.0);
  pcl::Indices frontiers;
  testing::internal::CaptureStderr ();
  detector.filter (frontiers);
  const std::string warning = testing::internal::GetCapturedStderr ();
  EXPECT_NE (warning.find ("LNR / MPD = 50"), std::string::npos) << warning;
  detector.setRadiusSearch (0.35);
  testing::internal::CaptureStderr ();
  detector.filter (frontiers);
  EXPECT_EQ (testing::internal::GetCapturedStderr (), "") << "a grid at MPD with r = 3.5 fits";
}
