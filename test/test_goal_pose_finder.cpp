/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "floor_worlds.h"

#include <pcl_frontier/exploration/goal_pose_finder.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using pcl_frontier::FrontierCluster;
using pcl_frontier::GoalPose;
using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Grid = pcl_frontier::TraversabilityGrid<pcl::PointXYZ>;
using Planner = pcl_frontier::GridPlanner<pcl::PointXYZ>;
using Finder = pcl_frontier::GoalPoseFinder<pcl::PointXYZ>;
using pcl_frontier_test::addBox;
using pcl_frontier_test::addFlat;

namespace
{
  FrontierCluster
  cluster (const Eigen::Vector3f& centroid, const Eigen::Vector3f& goal, std::size_t size)
  {
    FrontierCluster c;
    c.centroid = centroid;
    c.goal = goal;
    c.indices.assign (size, 0);
    return (c);
  }

  // A floor of 6 x 3 m with a wall across it at x = 3 m (a door 1.4 m wide at its north end),
  // and an island of floor beyond a 2 m gap, which no path reaches.
  struct Room
  {
      Cloud::Ptr cloud{new Cloud};
      Grid grid;
      Planner planner;
      // The robot stands east of the wall.
      Eigen::Vector3f robot{3.9f, 0.5f, 0.f};

      Room ()
      {
        addFlat (*cloud, 0.f, 6.f, 0.f, 3.f, 0.f);
        addBox (*cloud, 3.f, 3.2f, 0.f, 1.6f, 0.f, 1.f);
        addFlat (*cloud, 8.f, 10.f, 0.f, 3.f, 0.f);
        grid.setInputCloud (cloud);
        grid.compute ();
        planner.setGrid (grid);
        planner.computeCosts (robot);
      }
  };

  void
  expectStandingPose (const GoalPose& pose, const FrontierCluster& c, const Room& room)
  {
    const auto cell = room.grid.cellOf (pose.position);
    EXPECT_TRUE (room.grid.isTraversable (cell));
    EXPECT_EQ (pose.position.z (), room.grid.floorHeight (cell));
    EXPECT_TRUE ((pose.position - room.grid.standPosition (cell)).norm () < 1e-6f);
    EXPECT_FLOAT_EQ (pose.path_cost, room.planner.costTo (cell));
    EXPECT_NEAR (
      pose.yaw,
      std::atan2 (c.centroid.y () - pose.position.y (), c.centroid.x () - pose.position.x ()),
      1e-5f);
    EXPECT_FLOAT_EQ (pose.utility, static_cast<float> (c.size ()) - pose.path_cost);
  }
} // namespace

TEST (GoalPoseFinder, PosesStandOnReachableFloorFacingTheirClusters)
{
  const Room room;
  ASSERT_GT (room.grid.traversableCount (), 0u);
  std::vector<FrontierCluster> clusters;
  // The east end of the floor: a goal 1 m beyond it and 0.17 m below the floor.
  clusters.push_back (cluster ({6.3f, 1.5f, 0.5f}, {7.3f, 1.5f, -0.17f}, 30));
  // The island: mapped and traversable, but unreachable.
  clusters.push_back (cluster ({9.f, 1.5f, 0.3f}, {9.f, 1.5f, 0.5f}, 100));
  // Behind the wall (1.4 m in a straight line, the path goes round through the door), in the air.
  clusters.push_back (cluster ({2.5f, 0.3f, 1.f}, {2.5f, 0.5f, 2.5f}, 20));
  // East, 2 m in a straight line and along the path.
  clusters.push_back (cluster ({6.3f, 0.5f, 0.4f}, {5.9f, 0.5f, 0.5f}, 20));
  Finder finder;
  std::vector<GoalPose> poses;
  ASSERT_TRUE (finder.compute (clusters, room.grid, room.planner, poses));
  ASSERT_EQ (poses.size (), 3u);
  for (std::size_t k = 0; k < poses.size (); ++k)
  {
    EXPECT_NE (poses[k].cluster, 1u); // the island is left out
    expectStandingPose (poses[k], clusters[poses[k].cluster], room);
    if (k > 0)
      EXPECT_GE (poses[k - 1].utility, poses[k].utility);
  }
  // The east end: the traversable cell nearest to the goal is the last column (centre x =
  // 5.5 m, two cells inside the floor's edge at 6 m), on the goal's row, on the floor.
  EXPECT_EQ (poses[0].cluster, 0u);
  EXPECT_NEAR (poses[0].position.x (), 5.5f, 1e-5f);
  EXPECT_NEAR (poses[0].position.y (), 1.5f, 1e-5f);
  EXPECT_EQ (poses[0].position.z (), 0.f);
  EXPECT_NEAR (poses[0].yaw, 0.f, 1e-6f);
  // Ranked by path cost: cluster 2 is nearer in a straight line, but cluster 3 nearer by path.
  const GoalPose& west = poses[1].cluster == 2 ? poses[1] : poses[2];
  const GoalPose& east = poses[1].cluster == 3 ? poses[1] : poses[2];
  ASSERT_EQ (west.cluster, 2u);
  ASSERT_EQ (east.cluster, 3u);
  EXPECT_LT ((clusters[2].goal - room.robot).head<2> ().norm (),
             (clusters[3].goal - room.robot).head<2> ().norm ());
  EXPECT_GT (west.path_cost, east.path_cost);
  EXPECT_EQ (poses[1].cluster, 3u);
}

TEST (GoalPoseFinder, SearchRadiusLimitsHowFarAPoseMayLie)
{
  const Room room;
  // 1.8 m from the nearest traversable cell: kept with the default 2 m, left out with 1.5 m.
  const std::vector<FrontierCluster> clusters{
    cluster ({6.3f, 1.5f, 0.5f}, {7.3f, 1.5f, -0.17f}, 30)};
  Finder finder;
  std::vector<GoalPose> poses;
  ASSERT_TRUE (finder.compute (clusters, room.grid, room.planner, poses));
  EXPECT_EQ (poses.size (), 1u);
  finder.setSearchRadius (1.5f);
  ASSERT_TRUE (finder.compute (clusters, room.grid, room.planner, poses));
  EXPECT_TRUE (poses.empty ());
  // Weights: size only ranks the bigger cluster first whatever its distance.
  finder.setSearchRadius (2.f);
  finder.setWeights (1.f, 0.f);
  ASSERT_TRUE (finder.compute (clusters, room.grid, room.planner, poses));
  ASSERT_EQ (poses.size (), 1u);
  EXPECT_FLOAT_EQ (poses[0].utility, 30.f);
}

TEST (GoalPoseFinder, BadParametersGiveFalseAndNoPoses)
{
  const Room room;
  const std::vector<FrontierCluster> clusters{
    cluster ({6.3f, 1.5f, 0.5f}, {7.3f, 1.5f, -0.17f}, 30)};
  const float nan = std::numeric_limits<float>::quiet_NaN ();
  std::vector<GoalPose> poses (2);
  for (const float radius : {0.f, -1.f, nan})
  {
    Finder finder;
    finder.setSearchRadius (radius);
    EXPECT_FALSE (finder.compute (clusters, room.grid, room.planner, poses));
    EXPECT_TRUE (poses.empty ());
  }
  for (const float weight : {-1.f, nan})
  {
    Finder finder;
    finder.setWeights (weight, 1.f);
    EXPECT_FALSE (finder.compute (clusters, room.grid, room.planner, poses));
    finder.setWeights (1.f, weight);
    EXPECT_FALSE (finder.compute (clusters, room.grid, room.planner, poses));
  }
  // A planner that has no costs reaches nothing: no poses, but no error either.
  Planner idle;
  idle.setGrid (room.grid);
  Finder finder;
  EXPECT_TRUE (finder.compute (clusters, room.grid, idle, poses));
  EXPECT_TRUE (poses.empty ());
}

namespace
{
  // 20 frontier points in a row along x centred on (x, 1.5, z), 2 cm apart, in \a cloud.
  FrontierCluster
  rowCluster (Cloud& cloud, float x, float z, const Eigen::Vector3f& direction)
  {
    FrontierCluster c;
    for (int k = 0; k < 20; ++k)
    {
      c.indices.push_back (static_cast<pcl::index_t> (cloud.size ()));
      cloud.push_back (pcl::PointXYZ (x + 0.02f * static_cast<float> (k - 10), 1.5f, z));
    }
    c.centroid = Eigen::Vector3f (x - 0.01f, 1.5f, z);
    c.goal = c.centroid + direction; // FrontierClustering's goal, 1 m along the direction
    return (c);
  }
} // namespace

TEST (GoalPoseFinder, SensorViewStandsWhereTheBeamsReachTheCluster)
{
  // A corridor floor 14 x 3 m, the robot at its west end; an OS1-64 (+-22.5 deg) 0.6 m up.
  Cloud::Ptr floor (new Cloud);
  addFlat (*floor, 0.f, 14.f, 0.f, 3.f, 0.f);
  Grid grid;
  grid.setInputCloud (floor);
  grid.compute ();
  Planner planner;
  planner.setGrid (grid);
  ASSERT_TRUE (planner.computeCosts (Eigen::Vector3f (0.5f, 1.5f, 0.f)));
  const float height = 0.6f, band = static_cast<float> (22.5 * M_PI / 180.0);
  Cloud::Ptr frontier (new Cloud);
  // A ceiling rim 3 m up (its goal 1 m above it) and a floor gap (its goal 1 m below the floor).
  const std::vector<FrontierCluster> clusters{
    rowCluster (*frontier, 12.f, 3.f, Eigen::Vector3f::UnitZ ()),
    rowCluster (*frontier, 6.f, 0.f, -Eigen::Vector3f::UnitZ ())};
  // Without the view test each pose stands under its cluster, where no beam reaches it.
  Finder finder;
  finder.setSearchRadius (7.f);
  std::vector<GoalPose> poses;
  ASSERT_TRUE (finder.compute (clusters, grid, planner, poses));
  ASSERT_EQ (poses.size (), 2u);
  for (const auto& pose : poses)
    EXPECT_LT ((pose.position - clusters[pose.cluster].centroid).head<2> ().norm (), 0.3f);
  // With it, the nearest cell from which the points' elevation lies within the band: the
  // ceiling from (3 - 0.6) / tan (22.5 deg) = 5.79 m away, the floor from 0.6 / tan = 1.45 m
  // (a point 0.1 m beyond the centroid is in view one row of cells later: 0.1 + 0.3 m of slack).
  finder.setSensorView (frontier, height, -band, band, 0.3f, 30.f, 0.5f);
  ASSERT_TRUE (finder.compute (clusters, grid, planner, poses));
  ASSERT_EQ (poses.size (), 2u);
  for (const auto& pose : poses)
  {
    const FrontierCluster& c = clusters[pose.cluster];
    const float rise = std::abs (c.centroid.z () - height);
    const float d = (pose.position - c.centroid).head<2> ().norm ();
    EXPECT_GE (d, rise / std::tan (band) - 0.2f) << "cluster " << pose.cluster;
    EXPECT_LE (d, rise / std::tan (band) + 0.4f) << "cluster " << pose.cluster;
  }
  // Within 2 m of its goal no cell sees the ceiling rim: it is left out, the floor gap is not.
  finder.setSearchRadius (2.f);
  ASSERT_TRUE (finder.compute (clusters, grid, planner, poses));
  ASSERT_EQ (poses.size (), 1u);
  EXPECT_EQ (poses[0].cluster, 1u);
  // Bad views: no poses and false.
  for (const float share : {0.f, 1.5f})
  {
    finder.setSensorView (frontier, height, -band, band, 0.3f, 30.f, share);
    EXPECT_FALSE (finder.compute (clusters, grid, planner, poses));
    EXPECT_TRUE (poses.empty ());
  }
  finder.setSensorView (frontier, height, band, -band, 0.3f, 30.f, 0.5f);
  EXPECT_FALSE (finder.compute (clusters, grid, planner, poses));
  // Cleared, the finder is the plain one again.
  finder.clearSensorView ();
  ASSERT_TRUE (finder.compute (clusters, grid, planner, poses));
  EXPECT_EQ (poses.size (), 2u);
}

#ifdef PCL_FRONTIER_TEST_WITH_SIM
#include <pcl_frontier/evaluation/exploration_simulation.h>
#include <pcl_frontier/exploration/frontier_clustering.h>
#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/sim/world_generator.h>

TEST (GoalPoseFinder, TunnelGoalsBecomePosesOnTheFloor)
{
  // A 3 m tunnel along x with a branch at x = 10 (its floor undulates about z = 0, the sensor
  // 1 m above it), scanned every 2 m along the trunk up to x = 6.
  pcl_frontier::CentreLine line;
  line.nodes = {Eigen::Vector3f (0, 0, 1), Eigen::Vector3f (10, 0, 1), Eigen::Vector3f (18, 0, 1),
                Eigen::Vector3f (10, 9, 1)};
  line.edges = {{0, 1, {line.nodes[0], line.nodes[1]}},
                {1, 2, {line.nodes[1], line.nodes[2]}},
                {1, 3, {line.nodes[1], line.nodes[3]}}};
  pcl_frontier::WorldGenerator generator;
  generator.setSeed (2);
  const pcl_frontier::World world = generator.generateTunnels (line, {3.0f, 3.0f, 3.0f});
  pcl_frontier::ExplorationSimulation simulation;
  pcl_frontier::BeamPattern pattern; // OS1 field of view, a quarter of the beams
  pattern.rings = 32;
  pattern.columns = 512;
  simulation.getLidar ().setBeamPattern (pattern);
  ASSERT_TRUE (simulation.setWorld (world));
  for (int i = 0; i <= 6; i += 2)
  {
    Eigen::Affine3f pose = Eigen::Affine3f::Identity ();
    pose.translation () = Eigen::Vector3f (static_cast<float> (i), 0.0f, 1.0f);
    pcl_frontier::ScanRecord record;
    simulation.step (pose, record);
  }
  const auto map = simulation.getMap ().getCloud ();

  pcl_frontier::FrontierDetection<pcl::PointXYZ> detector;
  detector.setInputCloud (map);
  pcl::IndicesPtr frontiers (new pcl::Indices);
  detector.filter (*frontiers);
  pcl_frontier::FrontierClustering<pcl::PointXYZ> clustering;
  clustering.setInputCloud (map);
  clustering.setIndices (frontiers);
  clustering.setScores (detector);
  const Eigen::Vector3f robot (6.f, 0.f, 0.f);
  clustering.setRobotPosition (robot + Eigen::Vector3f (0.f, 0.f, 1.f));
  std::vector<FrontierCluster> clusters;
  clustering.extract (clusters);
  ASSERT_FALSE (clusters.empty ());

  Grid grid;
  grid.setInputCloud (map);
  ASSERT_TRUE (grid.compute ());
  Planner planner;
  planner.setGrid (grid);
  ASSERT_TRUE (planner.computeCosts (robot));
  Finder finder;
  std::vector<GoalPose> poses;
  ASSERT_TRUE (finder.compute (clusters, grid, planner, poses));
  ASSERT_GE (poses.size (), 3u);
  // The world's floor under a point: a ray cast down onto the mesh from sensor height.
  const auto floor_under = [&] (const Eigen::Vector3f& p)
  {
    float distance = 0.f;
    const bool hit = simulation.getLidar ().getBvh ().intersect (
      Eigen::Vector3f (p.x (), p.y (), 1.f), Eigen::Vector3f (0.f, 0.f, -1.f), 3.f, distance);
    return (hit ? 1.f - distance : std::numeric_limits<float>::quiet_NaN ());
  };
  float worst_goal = 0.f;
  for (const auto& c : clusters)
    worst_goal = std::max (worst_goal, std::abs (c.goal.z () - floor_under (c.goal)));
  EXPECT_GT (worst_goal,
             0.5f); // the stand-off goals lie far off the floor: the problem solved here
  for (const auto& p : poses)
  {
    EXPECT_TRUE (grid.isTraversable (grid.cellOf (p.position)));
    EXPECT_TRUE (std::isfinite (p.path_cost));
    // On the floor within the lidar's range noise and the floor band, neither below nor above.
    EXPECT_NEAR (p.position.z (), floor_under (p.position), 0.05f) << p.position.transpose ();
  }
}
#endif
