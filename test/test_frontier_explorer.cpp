/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/exploration/frontier_clustering.h>
#include <pcl_frontier/exploration/frontier_explorer.h>
#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/filters/plane_projection_filter.h>
#include <pcl_frontier/sim/shape_generator.h>

#include <pcl/common/transforms.h>
#include <pcl/console/print.h>
#include <pcl/filters/voxel_grid.h>

#include "test_helpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

using pcl_frontier::ExplorerParameters;
using pcl_frontier::FrontierCluster;
using pcl_frontier::FrontierExplorer;
using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using MapUpdate = FrontierExplorer::MapUpdate;

namespace
{
  /** The shape generator's tunnel (4 m along x, open at both ends), as two scans in the sensor
    * frame of two poses, with the world-frame halves they came from. */
  struct TwoScans
  {
      Cloud::Ptr world[2];
      Cloud scan[2];
      Eigen::Affine3f pose[2];
  };

  TwoScans
  tunnelScans ()
  {
    const Cloud::Ptr tunnel =
      pcl_frontier::ShapeGenerator ().generate (pcl_frontier::Shape::Tunnel).cloud;
    TwoScans s;
    for (int k = 0; k < 2; ++k)
    {
      s.world[k].reset (new Cloud);
      for (const auto& p : *tunnel)
        if ((p.x < 2.2f) == (k == 0) || (k == 1 && p.x >= 1.8f)) // the halves overlap
          s.world[k]->push_back (p);
      s.pose[k] = Eigen::Translation3f (1.0f + 2.0f * k, 0.1f, 0.5f) *
                  Eigen::AngleAxisf (0.3f + 0.5f * k, Eigen::Vector3f::UnitZ ());
      pcl::transformPointCloud (*s.world[k], s.scan[k], s.pose[k].inverse ());
    }
    return (s);
  }

  /** A closed sphere of radius 1.5 m (Fibonacci lattice, about 0.04 m spacing): no border, so
    * no frontier cluster. */
  Cloud
  closedSphere ()
  {
    Cloud cloud;
    const int n = 18000;
    const double golden = M_PI * (3.0 - std::sqrt (5.0));
    for (int i = 0; i < n; ++i)
    {
      const double z = 1.0 - 2.0 * (i + 0.5) / n, r = std::sqrt (1.0 - z * z), a = golden * i;
      cloud.push_back (pcl::PointXYZ (static_cast<float> (1.5 * r * std::cos (a)),
                                      static_cast<float> (1.5 * r * std::sin (a)),
                                      static_cast<float> (1.5 * z)));
    }
    return (cloud);
  }

  ExplorerParameters
  withFilter (const char* filter)
  {
    ExplorerParameters p;
    p.filter = filter;
    return (p);
  }
} // namespace

TEST (FrontierExplorer, DefaultsAreTheLibrarysDefaults)
{
  const ExplorerParameters p;
  const pcl_frontier::FrontierDetection<pcl::PointXYZ> detector;
  const pcl_frontier::FrontierClustering<pcl::PointXYZ> clustering;
  EXPECT_EQ (p.min_point_distance, detector.getMinPointDistance ());
  EXPECT_EQ (p.radius, detector.getRadiusSearch ());
  EXPECT_EQ (p.threshold, detector.getThreshold ());
  EXPECT_EQ (static_cast<unsigned int> (p.min_cluster_size), clustering.getMinClusterSize ());
  EXPECT_EQ (p.cluster_tolerance, clustering.getClusterTolerance ());
  EXPECT_EQ (p.standoff, clustering.getStandOff ());
  EXPECT_EQ (FrontierExplorer::checkParameters (p), "");
  FrontierExplorer explorer;
  EXPECT_FALSE (explorer.isDone ());
  EXPECT_EQ (explorer.getMap ()->size (), 0u);
}

TEST (FrontierExplorer, BadParametersNameTheFieldAndValue)
{
  pcl::console::setVerbosityLevel (pcl::console::L_ALWAYS);
  const auto error = [] (void (*change) (ExplorerParameters&))
  {
    ExplorerParameters p;
    change (p);
    return (FrontierExplorer::checkParameters (p));
  };
  EXPECT_EQ (error (
               [] (ExplorerParameters& p)
               {
                 p.min_point_distance = -1;
               })
               .rfind ("mpd = -1:", 0),
             0u);
  EXPECT_EQ (error (
               [] (ExplorerParameters& p)
               {
                 p.radius = 0.05;
               })
               .rfind ("radius = 0.05:", 0),
             0u);
  EXPECT_EQ (error (
               [] (ExplorerParameters& p)
               {
                 p.threshold = 1.5;
               })
               .rfind ("threshold = 1.5:", 0),
             0u);
  EXPECT_EQ (error (
               [] (ExplorerParameters& p)
               {
                 p.filter = "count,edge";
               })
               .rfind ("filter = 'count,edge': unknown filter 'edge'", 0),
             0u);
  EXPECT_EQ (error (
               [] (ExplorerParameters& p)
               {
                 p.min_cluster_size = 0;
               })
               .rfind ("min_cluster_size = 0:", 0),
             0u);
  EXPECT_EQ (error (
               [] (ExplorerParameters& p)
               {
                 p.standoff = NAN;
               })
               .rfind ("standoff = nan:", 0),
             0u);
  EXPECT_EQ (error (
               [] (ExplorerParameters& p)
               {
                 p.blacklist_radius = -2;
               })
               .rfind ("blacklist_radius = -2:", 0),
             0u);
  EXPECT_EQ (error (
               [] (ExplorerParameters& p)
               {
                 p.threads = -1;
               })
               .rfind ("threads = -1:", 0),
             0u);
  FrontierExplorer explorer;
  ExplorerParameters bad;
  bad.min_point_distance = 0.0;
  EXPECT_FALSE (explorer.setParameters (bad));
  EXPECT_EQ (explorer.getParameters ().min_point_distance, 0.1); // unchanged
  EXPECT_TRUE (explorer.setParameters (withFilter ("count,plane_distance,plane_projection")));
  pcl::console::setVerbosityLevel (pcl::console::L_INFO);
}

TEST (FrontierExplorer, ScansGiveTheChainsMapAndTheDetectorsFrontiers)
{
  const TwoScans s = tunnelScans ();
  FrontierExplorer explorer;
  ASSERT_TRUE (explorer.setParameters (withFilter ("plane_projection")));
  // The chain by hand: VoxelGrid at MPD in the sensor frame, PointCloudMap at MPD.
  pcl_frontier::PointCloudMap<pcl::PointXYZ> reference;
  for (int k = 0; k < 2; ++k)
  {
    explorer.insertScan (s.scan[k], s.pose[k]);
    pcl::VoxelGrid<pcl::PointXYZ> voxel;
    voxel.setLeafSize (0.1f, 0.1f, 0.1f);
    voxel.setInputCloud (s.scan[k].makeShared ());
    Cloud filtered;
    voxel.filter (filtered);
    reference.insert (filtered, s.pose[k]);
  }
  ASSERT_GT (reference.size (), 1000u);
  EXPECT_TRUE (pcl_frontier_test::sameXyz (*explorer.getMap (), *reference.getCloud ()));

  // Frontiers: a FrontierDetection over the whole final map.
  pcl_frontier::FrontierDetection<pcl::PointXYZ> detector;
  detector.setInputCloud (reference.getCloud ());
  detector.addFalsePositiveFilter (
    pcl::make_shared<pcl_frontier::PlaneProjectionFilter<pcl::PointXYZ> > ());
  pcl::IndicesPtr frontiers (new pcl::Indices);
  detector.filter (*frontiers);
  ASSERT_GT (frontiers->size (), 50u);
  EXPECT_EQ (explorer.getFrontiers (), *frontiers);

  // Goals: FrontierClustering on those frontiers, ranked from the robot position.
  const Eigen::Vector3f robot (1.0f, 0.0f, 0.5f);
  explorer.setRobotPosition (robot);
  const auto& goals = explorer.computeGoals ();
  pcl_frontier::FrontierClustering<pcl::PointXYZ> clustering;
  clustering.setInputCloud (reference.getCloud ());
  clustering.setIndices (frontiers);
  clustering.setScores (detector);
  clustering.setRobotPosition (robot);
  std::vector<FrontierCluster> expected;
  clustering.extract (expected);
  ASSERT_GE (expected.size (), 2u); // the two open ends
  ASSERT_EQ (goals.size (), expected.size ());
  for (std::size_t i = 0; i < goals.size (); ++i)
  {
    EXPECT_EQ (goals[i].indices, expected[i].indices);
    EXPECT_EQ (goals[i].goal, expected[i].goal);
    if (i > 0)
      EXPECT_GE (goals[i - 1].utility, goals[i].utility);
  }
  EXPECT_FALSE (explorer.isDone ());
}

TEST (FrontierExplorer, WholeMapAndNewPointsGiveTheScansResult)
{
  const TwoScans s = tunnelScans ();
  FrontierExplorer scans, whole, appended;
  Cloud map_after_first;
  for (int k = 0; k < 2; ++k)
  {
    scans.insertScan (s.scan[k], s.pose[k]);
    // A SLAM front end: the whole map so far, or just the points this scan added.
    whole.insertMap (*scans.getMap (), MapUpdate::Whole);
    Cloud added (*scans.getMap (), pcl::Indices ());
    for (std::size_t i = appended.getMap ()->size (); i < scans.getMap ()->size (); ++i)
      added.push_back ((*scans.getMap ())[i]);
    appended.insertMap (added, MapUpdate::NewPoints);
  }
  EXPECT_TRUE (pcl_frontier_test::sameXyz (*whole.getMap (), *scans.getMap ()));
  EXPECT_TRUE (pcl_frontier_test::sameXyz (*appended.getMap (), *scans.getMap ()));
  EXPECT_EQ (whole.getFrontiers (), scans.getFrontiers ());
  EXPECT_EQ (appended.getFrontiers (), scans.getFrontiers ());
  // The whole map again: rebuilt, not doubled; a smaller map replaces the larger one.
  whole.insertMap (*scans.getMap (), MapUpdate::Whole);
  EXPECT_EQ (whole.getMap ()->size (), scans.getMap ()->size ());
  whole.insertMap (*s.world[0], MapUpdate::Whole);
  FrontierExplorer first;
  first.insertMap (*s.world[0], MapUpdate::NewPoints);
  EXPECT_TRUE (pcl_frontier_test::sameXyz (*whole.getMap (), *first.getMap ()));
}

TEST (FrontierExplorer, BlacklistedGoalDisappearsAndComesBackAfterClear)
{
  const TwoScans s = tunnelScans ();
  FrontierExplorer explorer;
  ASSERT_TRUE (explorer.setParameters (withFilter ("plane_projection")));
  for (int k = 0; k < 2; ++k)
    explorer.insertScan (s.scan[k], s.pose[k]);
  const std::vector<FrontierCluster> all = explorer.computeGoals ();
  ASSERT_GE (all.size (), 2u);
  ASSERT_TRUE (explorer.blacklist (all[0].goal + Eigen::Vector3f (0.0f, 0.5f, 0.0f)));
  const auto& left = explorer.computeGoals ();
  ASSERT_EQ (left.size (), all.size () - 1);
  for (std::size_t i = 0; i < left.size (); ++i)
    EXPECT_EQ (left[i].goal, all[i + 1].goal);
  // Every goal blacklisted: exploration is done.
  for (const auto& goal : all)
    explorer.blacklist (goal.goal);
  EXPECT_TRUE (explorer.computeGoals ().empty ());
  EXPECT_TRUE (explorer.isDone ());
  explorer.clearBlacklist ();
  const auto& back = explorer.computeGoals ();
  ASSERT_EQ (back.size (), all.size ());
  EXPECT_EQ (back[0].goal, all[0].goal);
  EXPECT_FALSE (explorer.isDone ());
}

TEST (FrontierExplorer, ClosedSurfaceIsDone)
{
  FrontierExplorer explorer;
  EXPECT_TRUE (explorer.computeGoals ().empty ());
  EXPECT_FALSE (explorer.isDone ()); // no map yet: not done
  explorer.insertScan (closedSphere (), Eigen::Affine3f::Identity ());
  ASSERT_GT (explorer.getMap ()->size (), 1000u);
  // The map's irregular sampling at MPD leaves a few isolated points over T, too few for a
  // cluster: no goal.
  EXPECT_LT (explorer.getFrontiers ().size (),
             static_cast<std::size_t> (explorer.getParameters ().min_cluster_size));
  EXPECT_TRUE (explorer.computeGoals ().empty ());
  EXPECT_TRUE (explorer.isDone ());
}

TEST (FrontierExplorer, NewParametersRescoreTheMap)
{
  const TwoScans s = tunnelScans ();
  FrontierExplorer explorer;
  for (int k = 0; k < 2; ++k)
    explorer.insertScan (s.scan[k], s.pose[k]);
  ASSERT_TRUE (explorer.setParameters (withFilter ("plane_projection")));
  FrontierExplorer reference;
  ASSERT_TRUE (reference.setParameters (withFilter ("plane_projection")));
  for (int k = 0; k < 2; ++k)
    reference.insertScan (s.scan[k], s.pose[k]);
  EXPECT_EQ (explorer.getFrontiers (), reference.getFrontiers ());
}

TEST (FrontierExplorer, SameResultOnEveryThreadCount)
{
  const TwoScans s = tunnelScans ();
  std::vector<pcl::Indices> frontiers;
  std::vector<std::vector<FrontierCluster> > goals;
  for (const int threads : {1, 2, 3})
  {
    ExplorerParameters p = withFilter ("plane_projection");
    p.threads = threads;
    FrontierExplorer explorer;
    ASSERT_TRUE (explorer.setParameters (p));
    for (int k = 0; k < 2; ++k)
      explorer.insertScan (s.scan[k], s.pose[k]);
    frontiers.push_back (explorer.getFrontiers ());
    goals.push_back (explorer.computeGoals ());
  }
  for (std::size_t t = 1; t < frontiers.size (); ++t)
  {
    EXPECT_EQ (frontiers[t], frontiers[0]);
    ASSERT_EQ (goals[t].size (), goals[0].size ());
    for (std::size_t i = 0; i < goals[0].size (); ++i)
      EXPECT_EQ (goals[t][i].goal, goals[0][i].goal);
  }
}

TEST (FrontierExplorer, NonFiniteReturnsAreSkipped)
{
  const TwoScans s = tunnelScans ();
  Cloud with_nan = s.scan[0];
  const float nan = std::numeric_limits<float>::quiet_NaN ();
  for (std::size_t i = 0; i < with_nan.size (); i += 7)
    with_nan.insert (with_nan.begin () + static_cast<long> (i), pcl::PointXYZ (nan, 0.0f, nan));
  with_nan.is_dense = true; // a driver that says so wrongly
  FrontierExplorer clean, noisy;
  clean.insertScan (s.scan[0], s.pose[0]);
  noisy.insertScan (with_nan, s.pose[0]);
  EXPECT_TRUE (pcl_frontier_test::sameXyz (*noisy.getMap (), *clean.getMap ()));
  EXPECT_EQ (noisy.getFrontiers (), clean.getFrontiers ());
}
