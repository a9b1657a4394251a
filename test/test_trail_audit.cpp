/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** Tests of TrailAudit on hand-made maps: the static and trail labels of a known configuration,
 *  the share of a trail left five scans after the person moved on, the static points removed,
 *  the clusters on a trail, the door's frontier; and the scans' clock of ExplorationSimulation. */
#include <pcl_frontier/evaluation/exploration_simulation.h>
#include <pcl_frontier/evaluation/trail_audit.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

namespace
{
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;

  /** Samples of the floor z = 0 over [0, 10]^2, 0.05 m apart. */
  Cloud::Ptr
  floorSamples ()
  {
    Cloud::Ptr samples (new Cloud);
    for (int i = 0; i <= 200; ++i)
      for (int j = 0; j <= 200; ++j)
        samples->push_back (pcl::PointXYZ (0.05f * i, 0.05f * j, 0.f));
    return (samples);
  }

  /** A person at (5, 5) at t = 0 walking along +y at 1 m/s. */
  pcl_frontier::MovingObjects
  walker ()
  {
    pcl_frontier::MovingObjects moving;
    pcl_frontier::WalkingPerson person;
    person.path = {Eigen::Vector3f (5.f, 5.f, 0.f), Eigen::Vector3f (5.f, 9.f, 0.f)};
    person.speed = 1.0f;
    moving.people.push_back (person);
    return (moving);
  }

  pcl::Indices
  range (std::size_t begin, std::size_t end)
  {
    pcl::Indices indices (end - begin);
    std::iota (indices.begin (), indices.end (), static_cast<pcl::index_t> (begin));
    return (indices);
  }
} // namespace

TEST (TrailAudit, LabelsPointsByTheirDistanceToTheStaticSurface)
{
  pcl_frontier::TrailAudit audit;
  audit.setStaticSurface (floorSamples ());
  audit.setMinPointDistance (0.1);
  // Static within 2 MPD = 0.2 m of the floor, a trail point beyond.
  EXPECT_TRUE (audit.isStatic (pcl::PointXYZ (5.f, 5.f, 0.f)));
  EXPECT_TRUE (audit.isStatic (pcl::PointXYZ (5.f, 5.f, 0.15f)));
  EXPECT_TRUE (audit.isStatic (pcl::PointXYZ (5.f, 5.f, -0.19f)));
  EXPECT_FALSE (audit.isStatic (pcl::PointXYZ (5.f, 5.f, 0.25f)));
  EXPECT_FALSE (audit.isStatic (pcl::PointXYZ (5.f, 5.f, 1.0f)));
  // Beyond the surface's edge the distance is to its rim.
  EXPECT_TRUE (audit.isStatic (pcl::PointXYZ (10.1f, 5.f, 0.1f)));
  EXPECT_FALSE (audit.isStatic (pcl::PointXYZ (10.3f, 5.f, 0.f)));
  audit.setMinPointDistance (0.2);
  EXPECT_TRUE (audit.isStatic (pcl::PointXYZ (5.f, 5.f, 0.25f)));
}

TEST (TrailAudit, ShareOfATrailLeftFiveScansAfterThePersonMovedOn)
{
  pcl_frontier::TrailAudit audit;
  audit.setStaticSurface (floorSamples ());
  audit.setMovingObjects (walker ());
  // 100 floor points and 10 points on the person's side (radius 0.25 m, 1 m up) at t = 0.
  Cloud map;
  for (int i = 0; i < 100; ++i)
    map.push_back (pcl::PointXYZ (1.f + 0.08f * i, 2.f, 0.05f));
  for (int k = 0; k < 10; ++k)
  {
    const float a = static_cast<float> (k * 2.0 * M_PI / 10.0);
    map.push_back (pcl::PointXYZ (5.f + 0.25f * std::cos (a), 5.f + 0.25f * std::sin (a), 1.f));
  }
  audit.addScan (0, 0.0, map, range (0, map.size ()));
  // From t = 1 (scan 1) the person stands 1 m on: it moved on; the points are due at scan 6.
  Cloud kept = map;
  for (std::size_t scan = 1; scan <= 6; ++scan)
  {
    if (scan == 3) // three trail points removed
      kept.erase (kept.begin () + 100, kept.begin () + 103);
    audit.addScan (scan, static_cast<double> (scan), kept, pcl::Indices ());
    const pcl_frontier::TrailAuditResult r = audit.getResult (kept);
    EXPECT_EQ (r.trail_inserted, 10u);
    EXPECT_EQ (r.static_inserted, 100u);
    EXPECT_EQ (r.trail_checked, scan < 6 ? 0u : 10u) << "scan " << scan;
  }
  // Two floor points removed by the end.
  kept.erase (kept.begin (), kept.begin () + 2);
  const pcl_frontier::TrailAuditResult r = audit.getResult (kept);
  EXPECT_EQ (r.trail_left, 7u);
  EXPECT_DOUBLE_EQ (r.trailLeftShare (), 0.7);
  EXPECT_EQ (r.trail_present, 7u);
  EXPECT_EQ (r.static_removed, 2u);
  EXPECT_DOUBLE_EQ (r.staticRemovedShare (), 0.02);
}

TEST (TrailAudit, APointStillCoveredWaitsForThePersonToMoveOn)
{
  pcl_frontier::MovingObjects moving;
  pcl_frontier::WalkingPerson person;
  person.path = {Eigen::Vector3f (5.f, 5.f, 0.f)}; // stands still
  moving.people.push_back (person);
  pcl_frontier::TrailAudit audit;
  audit.setStaticSurface (floorSamples ());
  audit.setMovingObjects (moving);
  Cloud map;
  map.push_back (pcl::PointXYZ (5.25f, 5.f, 1.f));
  audit.addScan (0, 0.0, map, range (0, 1));
  for (std::size_t scan = 1; scan <= 20; ++scan)
    audit.addScan (scan, static_cast<double> (scan), map, pcl::Indices ());
  const pcl_frontier::TrailAuditResult r = audit.getResult (map);
  EXPECT_EQ (r.trail_inserted, 1u);
  EXPECT_EQ (r.trail_checked, 0u);
  EXPECT_TRUE (std::isnan (r.trailLeftShare ()));
}

TEST (TrailAudit, ClustersOnATrailAndTheDoorsFrontier)
{
  pcl_frontier::MovingObjects moving = walker ();
  pcl_frontier::Door door;
  door.centre = Eigen::Vector3f (8.f, 5.f, 1.5f);
  door.normal = Eigen::Vector3f::UnitX ();
  door.width = 3.f;
  door.height = 3.f;
  door.open_time = 2.0;
  moving.doors.push_back (door);
  pcl_frontier::TrailAudit audit;
  audit.setStaticSurface (floorSamples ());
  audit.setMovingObjects (moving);
  Cloud map;
  map.push_back (pcl::PointXYZ (5.25f, 5.f, 1.f)); // the person's side
  map.push_back (pcl::PointXYZ (8.05f, 4.f, 1.f)); // on the closed door
  audit.addScan (0, 0.0, map, range (0, 2));
  EXPECT_EQ (audit.getResult (map).door_inserted, 1u);
  EXPECT_EQ (audit.getResult (map).door_present, 1u);
  EXPECT_EQ (audit.getResult (map).trail_inserted, 2u);
  // The frontier cloud: one cluster 0.2 m beside the trail point, one 2 m away, one at the door.
  Cloud frontier;
  frontier.push_back (pcl::PointXYZ (5.45f, 5.f, 1.f));
  frontier.push_back (pcl::PointXYZ (7.25f, 5.f, 1.f));
  frontier.push_back (pcl::PointXYZ (9.f, 5.5f, 2.f));
  std::vector<pcl_frontier::FrontierCluster> clusters (3);
  for (int k = 0; k < 3; ++k)
  {
    clusters[k].indices = {k};
    clusters[k].centroid = frontier[k].getVector3fMap ();
  }
  audit.addClusters (1, 1.0, frontier, clusters);
  pcl_frontier::TrailAuditResult r = audit.getResult (map);
  EXPECT_EQ (r.clusters, 3u);
  EXPECT_EQ (r.trail_clusters, 1u);
  EXPECT_EQ (r.trail_cluster_cycles, 1u);
  EXPECT_EQ (r.door_frontier_scan, -1); // closed at t = 1
  audit.addScan (1, 2.5, map, pcl::Indices ());
  // In front of the door (the side it was closed from) is no doorway.
  audit.addClusters (2, 2.5, frontier, {clusters[0], clusters[1]});
  EXPECT_EQ (audit.getResult (map).door_frontier_scan, -1);
  audit.addClusters (2, 2.5, frontier, clusters);
  r = audit.getResult (map);
  EXPECT_EQ (r.door_open_scan, 1);
  EXPECT_EQ (r.door_frontier_scan, 2);
  EXPECT_EQ (r.trail_clusters, 3u);
}

TEST (ExplorationSimulation, ScansClockIsTheDistanceTravelledOverTheSpeed)
{
  pcl_frontier::World world;
  world.vertices = {Eigen::Vector3f (-10, -10, 0), Eigen::Vector3f (10, -10, 0),
                    Eigen::Vector3f (0, 10, 0)};
  world.triangles = {{0, 1, 2}};
  pcl_frontier::ExplorationSimulation simulation;
  pcl_frontier::ExplorationParameters parameters;
  parameters.sensor_speed = 2.0;
  parameters.voxel_baseline = false;
  parameters.threads = 1;
  simulation.setParameters (parameters);
  pcl_frontier::BeamPattern pattern;
  pattern.rings = 4;
  pattern.columns = 16;
  simulation.getLidar ().setBeamPattern (pattern);
  ASSERT_TRUE (simulation.setWorld (world));
  const float xs[] = {0.f, 3.f, 3.f, 7.f};
  const double times[] = {0.0, 1.5, 1.5, 3.5};
  for (int k = 0; k < 4; ++k)
  {
    Eigen::Affine3f pose = Eigen::Affine3f::Identity ();
    pose.translate (Eigen::Vector3f (xs[k], 0.f, 1.f));
    pcl_frontier::ScanRecord record;
    ASSERT_TRUE (simulation.step (pose, record));
    EXPECT_DOUBLE_EQ (simulation.getLastScanTime (), times[k]);
    EXPECT_DOUBLE_EQ (simulation.getLidar ().getTime (), times[k]);
  }
}
