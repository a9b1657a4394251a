/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** Tests of the moving objects: the lidar sees a walking person at its position at the scan's
 *  time and a door while it is closed, at the analytic ranges, the same for every thread count;
 *  people and a door placed on a procedural world's main route stand on its floor and close its
 *  passage. */
#include <pcl_frontier/sim/lidar_simulator.h>
#include <pcl_frontier/sim/moving_objects.h>
#include <pcl_frontier/sim/moving_placement.h>
#include <pcl_frontier/sim/trajectory.h>
#include <pcl_frontier/sim/world_generator.h>

#include "box_world.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
  using pcl_frontier::World;
  using pcl_frontier_test::boxWorld;

  /** A level lidar of four beams (+x, +y, -x, -y) without noise in a 40 m box, sensor at
    * (0, 0, 1). */
  pcl_frontier::LidarSimulator
  fourBeamLidar (const World& world)
  {
    pcl_frontier::BeamPattern pattern;
    pattern.rings = 1;
    pattern.columns = 4;
    pattern.min_elevation_deg = pattern.max_elevation_deg = 0.0;
    pattern.max_range = 50.0;
    pcl_frontier::LidarSimulator lidar;
    lidar.setBeamPattern (pattern);
    lidar.setRangeNoiseStdDev (0.0);
    lidar.setNumberOfThreads (1);
    lidar.setWorld (world);
    return (lidar);
  }

  /** The range of the +x beam of a scan from (0, 0, 1) at time \a t; NaN without a return. */
  float
  forwardRange (pcl_frontier::LidarSimulator& lidar, double t)
  {
    lidar.setTime (t);
    Eigen::Affine3f pose = Eigen::Affine3f::Identity ();
    pose.translate (Eigen::Vector3f (0.f, 0.f, 1.f));
    pcl::PointCloud<pcl::PointXYZ> scan;
    EXPECT_TRUE (lidar.scan (pose, scan));
    for (const auto& p : scan)
      if (p.x > 0.f && std::abs (p.y) < 1e-3f)
        return (p.x);
    return (std::numeric_limits<float>::quiet_NaN ());
  }

  World
  roomWithPerson ()
  {
    World world = boxWorld (Eigen::Vector3f (-20.f, -20.f, 0.f), Eigen::Vector3f (20.f, 20.f, 4.f));
    pcl_frontier::WalkingPerson person;
    person.path = {Eigen::Vector3f (5.f, 0.f, 0.f), Eigen::Vector3f (5.f, 10.f, 0.f)};
    person.speed = 1.0f;
    world.moving.people.push_back (person);
    return (world);
  }
} // namespace

TEST (WalkingPerson, WalksBackAndForthAlongItsPath)
{
  pcl_frontier::WalkingPerson person;
  person.path = {Eigen::Vector3f (0.f, 0.f, 0.f), Eigen::Vector3f (4.f, 0.f, 0.f),
                 Eigen::Vector3f (4.f, 2.f, 0.f)};
  person.speed = 2.0f;
  EXPECT_FLOAT_EQ (person.pathLength (), 6.0f);
  EXPECT_TRUE (person.position (1.0).isApprox (Eigen::Vector3f (2.f, 0.f, 0.f)));
  EXPECT_TRUE (person.position (2.5).isApprox (Eigen::Vector3f (4.f, 1.f, 0.f)));
  // 8 m walked: at the end (6 m), then 2 m back.
  EXPECT_TRUE (person.position (4.0).isApprox (Eigen::Vector3f (4.f, 0.f, 0.f)));
  EXPECT_TRUE (person.position (6.0).isApprox (Eigen::Vector3f (0.f, 0.f, 0.f), 1e-5f));
}

TEST (LidarSimulator, SeesAPersonWhereItStandsAtTheScansTime)
{
  const World world = roomWithPerson ();
  pcl_frontier::LidarSimulator lidar = fourBeamLidar (world);
  // At t = 0 the person's axis is at (5, 0): the +x beam meets its side at 5 - 0.25 m.
  EXPECT_NEAR (forwardRange (lidar, 0.0), 4.75f, 1e-4f);
  // At t = 5 it stands at (5, 5): the beam passes and meets the wall at 20 m.
  EXPECT_NEAR (forwardRange (lidar, 5.0), 20.0f, 1e-4f);
  // Back at t = 20 (10 m there, 10 m back).
  EXPECT_NEAR (forwardRange (lidar, 20.0), 4.75f, 1e-3f);
}

TEST (LidarSimulator, PersonsHeightAndCapsBoundIt)
{
  World world = roomWithPerson ();
  world.moving.people[0].height = 0.9f; // below the sensor at 1 m: the level beam passes over
  pcl_frontier::LidarSimulator lidar = fourBeamLidar (world);
  EXPECT_NEAR (forwardRange (lidar, 0.0), 20.0f, 1e-4f);
  // A beam straight down from above the person meets its top cap.
  float distance = 0.f;
  ASSERT_TRUE (world.moving.intersect (Eigen::Vector3f (5.1f, 0.f, 3.f), -Eigen::Vector3f::UnitZ (),
                                       10.f, 0.0, distance));
  EXPECT_NEAR (distance, 3.f - 0.9f, 1e-5f);
  EXPECT_FALSE (world.moving.intersect (Eigen::Vector3f (5.3f, 0.f, 3.f),
                                        -Eigen::Vector3f::UnitZ (), 10.f, 0.0, distance));
}

TEST (LidarSimulator, DoorBlocksRaysUntilItOpens)
{
  World world = boxWorld (Eigen::Vector3f (-20.f, -20.f, 0.f), Eigen::Vector3f (20.f, 20.f, 4.f));
  pcl_frontier::Door door;
  door.centre = Eigen::Vector3f (3.f, 0.f, 2.f);
  door.normal = Eigen::Vector3f::UnitX ();
  door.width = 2.f;
  door.height = 4.f;
  door.open_time = 10.0;
  world.moving.doors.push_back (door);
  pcl_frontier::LidarSimulator lidar = fourBeamLidar (world);
  EXPECT_NEAR (forwardRange (lidar, 0.0), 3.0f, 1e-5f);
  EXPECT_NEAR (forwardRange (lidar, 9.99), 3.0f, 1e-5f);
  EXPECT_NEAR (forwardRange (lidar, 10.0), 20.0f, 1e-4f);
  // Beside the panel (1 m to each side of its centre) the ray passes even while it is closed.
  float distance = 0.f;
  EXPECT_FALSE (world.moving.intersect (Eigen::Vector3f (0.f, 1.2f, 1.f), Eigen::Vector3f::UnitX (),
                                        50.f, 0.0, distance));
  EXPECT_TRUE (world.moving.covers (Eigen::Vector3f (3.1f, 0.5f, 1.f), 0.0, 0.2f));
  EXPECT_FALSE (world.moving.covers (Eigen::Vector3f (3.1f, 0.5f, 1.f), 10.0, 0.2f));
}

TEST (LidarSimulator, NearestOfStaticAndMovingHits)
{
  // A person behind a wall is not seen: the wall at 4 m is nearer than the person at 5 m.
  World world = boxWorld (Eigen::Vector3f (-20.f, -20.f, 0.f), Eigen::Vector3f (4.f, 20.f, 4.f));
  pcl_frontier::WalkingPerson person;
  person.path = {Eigen::Vector3f (5.f, 0.f, 0.f)};
  world.moving.people.push_back (person);
  pcl_frontier::LidarSimulator lidar = fourBeamLidar (world);
  EXPECT_NEAR (forwardRange (lidar, 0.0), 4.0f, 1e-5f);
}

TEST (PlaceMovingObjects, PeopleStandOnTheFloorAndTheDoorClosesThePassage)
{
  pcl_frontier::WorldGenerator generator;
  generator.setSeed (1);
  World world = generator.generate (pcl_frontier::WorldType::Tunnel);
  ASSERT_FALSE (world.empty ());
  pcl_frontier::MovingPlacement placement;
  placement.people = 2;
  placement.door = true;
  placement.door_open_time = 30.0;
  ASSERT_TRUE (pcl_frontier::placeMovingObjects (world, placement));
  ASSERT_EQ (world.moving.people.size (), 2u);
  ASSERT_EQ (world.moving.doors.size (), 1u);
  const pcl_frontier::PoseVector route =
    pcl_frontier::centreLineTrajectory (world.centre_line, 0.1);
  for (const auto& person : world.moving.people)
  {
    EXPECT_NEAR (person.pathLength (), placement.people_stretch, 0.3);
    // The centre line runs at sensor height, 1 m above the floor.
    for (const auto& foot : person.path)
    {
      float nearest = 1e9f;
      for (const auto& pose : route)
        nearest =
          std::min (nearest, (pose.translation () - foot - Eigen::Vector3f (0, 0, 1)).norm ());
      EXPECT_LT (nearest, 0.15f);
    }
  }
  // From the route 2 m before the door, looking along it, the lidar meets the door (closed)
  // and passes it once open.
  const Eigen::Vector3f eye = route[180].translation ();
  const Eigen::Vector3f ahead = (route[200].translation () - eye).normalized ();
  pcl_frontier::TriangleBvh bvh;
  bvh.build (world);
  float to_door = 0.f, to_mesh = 0.f;
  ASSERT_TRUE (world.moving.intersect (eye, ahead, 30.f, 0.0, to_door));
  EXPECT_NEAR (to_door, 2.0f, 0.1f);
  EXPECT_FALSE (world.moving.intersect (eye, ahead, 30.f, 30.0, to_door));
  EXPECT_TRUE (!bvh.intersect (eye, ahead, 30.f, to_mesh) || to_mesh > 2.5f);
  // Rays through the cross-section just before the door all end on the door or the mesh before
  // it: the panel closes the passage.
  const pcl_frontier::Door& door = world.moving.doors[0];
  const Eigen::Vector3f before = door.centre - 0.5f * door.normal;
  for (int k = 0; k < 36; ++k)
  {
    const float a = static_cast<float> (k * M_PI / 18.0);
    const Eigen::Vector3f d = (door.normal + 0.8f * (std::cos (a) * door.across () +
                                                     std::sin (a) * Eigen::Vector3f::UnitZ ()))
                                .normalized ();
    float mesh = 30.f, moving = 30.f;
    const bool hit_mesh = bvh.intersect (before, d, 30.f, mesh);
    const bool hit_door = world.moving.intersect (before, d, 30.f, 0.0, moving);
    EXPECT_TRUE (hit_door || (hit_mesh && mesh < 1.0f)) << "ray " << k;
  }
}

TEST (PlaceMovingObjects, FailsWithoutARoute)
{
  World world = boxWorld (Eigen::Vector3f (-2.f, -2.f, 0.f), Eigen::Vector3f (2.f, 2.f, 2.f));
  pcl_frontier::MovingPlacement placement;
  placement.people = 1;
  EXPECT_FALSE (pcl_frontier::placeMovingObjects (world, placement));
  placement.people = 0;
  EXPECT_TRUE (pcl_frontier::placeMovingObjects (world, placement));
  EXPECT_TRUE (world.moving.empty ());
}

TEST (LidarSimulator, ScansWithPeopleAreTheSameForEveryThreadCount)
{
  const World world = roomWithPerson ();
  pcl::PointCloud<pcl::PointXYZ> scans[2];
  for (int k = 0; k < 2; ++k)
  {
    pcl_frontier::LidarSimulator lidar;
    pcl_frontier::BeamPattern pattern;
    pattern.rings = 16;
    pattern.columns = 256;
    lidar.setBeamPattern (pattern);
    lidar.setNumberOfThreads (k + 1);
    lidar.setWorld (world);
    lidar.setTime (1.5);
    Eigen::Affine3f pose = Eigen::Affine3f::Identity ();
    pose.translate (Eigen::Vector3f (0.f, 1.f, 1.f));
    ASSERT_TRUE (lidar.scan (pose, scans[k]));
  }
  ASSERT_EQ (scans[0].size (), scans[1].size ());
  std::size_t on_person = 0;
  for (std::size_t i = 0; i < scans[0].size (); ++i)
  {
    EXPECT_EQ (scans[0][i].getVector3fMap (), scans[1][i].getVector3fMap ());
    // The person stands at (5, 1.5) at t = 1.5: (5, 0.5) in the sensor frame.
    const Eigen::Vector3f p = scans[0][i].getVector3fMap ();
    on_person += (p.head<2> () - Eigen::Vector2f (5.f, 0.5f)).norm () < 0.35f ? 1 : 0;
  }
  EXPECT_GT (on_person, 10u);
}
