/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/filters/hole_filter.h>
#include <pcl_frontier/filters/neighbour_count_filter.h>
#include <pcl_frontier/mapping/incremental_frontiers.h>
#include <pcl_frontier/mapping/point_cloud_map.h>

#include <pcl/common/transforms.h>

#include "test_helpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

namespace
{
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;
  using Map = pcl_frontier::PointCloudMap<pcl::PointXYZ>;

  constexpr float kDegree = static_cast<float> (M_PI / 180.0);

  /** The returns (sensor frame) of rays every \a step radians in azimuth [a0, a1] and elevation
    * [-10, 10] degrees on the plane n . p = d (n a unit normal, sensor at the origin), up to
    * 30 m. */
  Cloud
  planeScan (const Eigen::Vector3f& n, float d, float a0, float a1, float step)
  {
    Cloud scan;
    for (float e = -10.f * kDegree; e <= 10.f * kDegree + 1e-6f; e += step)
      for (float a = a0; a <= a1 + 1e-6f; a += step)
      {
        const Eigen::Vector3f ray (std::cos (e) * std::cos (a), std::cos (e) * std::sin (a),
                                   std::sin (e));
        const float along = n.dot (ray);
        if (!(along > 1e-6f) || d / along > 30.f)
          continue;
        const Eigen::Vector3f p = ray * (d / along);
        scan.push_back (pcl::PointXYZ (p.x (), p.y (), p.z ()));
      }
    return (scan);
  }

  /** The wall x = 5 seen from the origin, azimuth -30 to 30 degrees, a ray every half degree. */
  Cloud
  wallScan ()
  {
    return (
      planeScan (Eigen::Vector3f::UnitX (), 5.f, -30.f * kDegree, 30.f * kDegree, 0.5f * kDegree));
  }

  /** Points in front of the wall (x = 2.5, on rays of the wall scan): a trail left by
    * something that moved on. */
  Cloud
  ghosts ()
  {
    Cloud g;
    for (int i = 0; i < 20; ++i)
      g.push_back (pcl::PointXYZ (2.5f, -1.f + 0.1f * i, 0.05f * (i % 3)));
    return (g);
  }

  /** The points of \a map that lie on the plane x = 5 (within 1 cm). */
  std::size_t
  wallPoints (const Map& map)
  {
    std::size_t n = 0;
    for (const auto& p : *map.getCloud ())
      n += std::abs (p.x - 5.f) < 0.01f;
    return (n);
  }

  /** A scan (sensor frame) of the room [-6, 6] x [-4, 4] x [0, 3] from \a sensor, with a
    * person (a vertical cylinder of radius 0.3 m, 1.8 m tall) standing at (\a person_x, 0):
    * rays every degree in azimuth, every 2 degrees in elevation from -40 to 40. */
  Cloud
  roomScan (const Eigen::Vector3f& sensor, float person_x)
  {
    const Eigen::Vector3f lo (-6.f, -4.f, 0.f), hi (6.f, 4.f, 3.f);
    Cloud scan;
    for (int e = -20; e <= 20; ++e)
      for (int a = 0; a < 360; ++a)
      {
        const float el = 2.f * e * kDegree, az = a * kDegree;
        const Eigen::Vector3f d (std::cos (el) * std::cos (az), std::cos (el) * std::sin (az),
                                 std::sin (el));
        float t = 1e9f;
        for (int k = 0; k < 3; ++k)
          if (std::abs (d[k]) > 1e-6f)
            t = std::min (t, ((d[k] > 0.f ? hi[k] : lo[k]) - sensor[k]) / d[k]);
        // The person: |(o + t d - c)_xy| = r.
        const float ox = sensor.x () - person_x, oy = sensor.y ();
        const float qa = d.x () * d.x () + d.y () * d.y ();
        const float qb = 2.f * (ox * d.x () + oy * d.y ());
        const float qc = ox * ox + oy * oy - 0.09f;
        const float disc = qb * qb - 4.f * qa * qc;
        if (qa > 1e-9f && disc >= 0.f)
        {
          const float tc = (-qb - std::sqrt (disc)) / (2.f * qa);
          const float z = sensor.z () + tc * d.z ();
          if (tc > 0.f && tc < t && z >= 0.f && z <= 1.8f)
            t = tc;
        }
        const Eigen::Vector3f p = d * t;
        scan.push_back (pcl::PointXYZ (p.x (), p.y (), p.z ()));
      }
    return (scan);
  }

  pcl_frontier::FrontierDetection<pcl::PointXYZ>::Ptr
  makeDetector (unsigned int threads)
  {
    auto fd = pcl::make_shared<pcl_frontier::FrontierDetection<pcl::PointXYZ> > ();
    fd->addFalsePositiveFilter (
      pcl::make_shared<pcl_frontier::NeighbourCountFilter<pcl::PointXYZ> > ());
    fd->addFalsePositiveFilter (pcl::make_shared<pcl_frontier::HoleFilter<pcl::PointXYZ> > ());
    fd->setNumberOfThreads (threads);
    return (fd);
  }

  /** A map with the wall, then the ghosts in front of it, see-through removal on. */
  void
  wallWithGhosts (Map& map, unsigned int min_scans)
  {
    map.setSeeThroughRemoval (true);
    pcl_frontier::SeeThroughParameters p;
    p.min_scans = min_scans;
    map.setSeeThroughParameters (p);
    map.insert (wallScan (), Eigen::Affine3f::Identity ());
    map.insert (ghosts ());
  }
} // namespace

TEST (SeeThroughRemoval, DefaultsAndInvalidParameters)
{
  Map map;
  EXPECT_FALSE (map.getSeeThroughRemoval ());
  const pcl_frontier::SeeThroughParameters& p = map.getSeeThroughParameters ();
  EXPECT_DOUBLE_EQ (p.angular_resolution, 0.0175);
  EXPECT_DOUBLE_EQ (p.range_noise, 0.02);
  EXPECT_DOUBLE_EQ (p.margin, 0.1);
  EXPECT_EQ (p.min_scans, 3u);
  for (int k = 0; k < 4; ++k)
  {
    pcl_frontier::SeeThroughParameters bad;
    if (k == 0)
      bad.angular_resolution = 0.0;
    if (k == 1)
      bad.range_noise = std::numeric_limits<double>::quiet_NaN ();
    if (k == 2)
      bad.margin = -0.1;
    if (k == 3)
      bad.min_scans = 0;
    testing::internal::CaptureStderr ();
    map.setSeeThroughParameters (bad);
    const std::string error = testing::internal::GetCapturedStderr ();
    EXPECT_NE (error.find ("PointCloudMap::setSeeThroughParameters"), std::string::npos) << k;
    EXPECT_EQ (map.getSeeThroughParameters ().min_scans, 3u) << k;
    EXPECT_DOUBLE_EQ (map.getSeeThroughParameters ().margin, 0.1) << k;
  }
}

TEST (SeeThroughRemoval, RemovesPointsInFrontOfAWallAndLeavesTheWall)
{
  Map map;
  wallWithGhosts (map, 3);
  const std::size_t wall = wallPoints (map);
  ASSERT_GT (wall, 500u);
  ASSERT_EQ (map.size (), wall + ghosts ().size ());
  // Seen through by two scans: kept; by the third: gone, every one, and no wall point.
  for (int scan = 1; scan <= 3; ++scan)
  {
    map.insert (wallScan (), Eigen::Affine3f::Identity ());
    EXPECT_EQ (wallPoints (map), wall) << scan;
    EXPECT_EQ (map.size (), wall + (scan < 3 ? ghosts ().size () : 0u)) << scan;
    EXPECT_EQ (map.getLastRemoval ().removed.size (), scan < 3 ? 0u : ghosts ().size ()) << scan;
  }
  EXPECT_EQ (map.getRemovedCount (), ghosts ().size ());
  // The ghosts were the last points: the removal names them, in order, with their positions.
  const auto& removal = map.getLastRemoval ();
  EXPECT_EQ (removal.size_before, wall + ghosts ().size ());
  for (std::size_t k = 0; k < removal.removed.size (); ++k)
  {
    EXPECT_EQ (removal.removed[k], static_cast<pcl::index_t> (wall + k));
    EXPECT_FLOAT_EQ (removal.points[k].y, ghosts ()[k].y);
    EXPECT_EQ (removal.newIndex (removal.removed[k]), -1);
  }
  EXPECT_EQ (removal.newIndex (0), 0);
  // The map still keeps MPD: a point inserted at a wall point is refused.
  Cloud again;
  again.push_back (map.getCloud ()->front ());
  EXPECT_TRUE (map.insert (again).empty ());
  // Off, nothing is removed.
  Map off;
  off.insert (wallScan (), Eigen::Affine3f::Identity ());
  off.insert (ghosts ());
  for (int scan = 0; scan < 4; ++scan)
    off.insert (wallScan (), Eigen::Affine3f::Identity ());
  EXPECT_EQ (off.size (), wall + ghosts ().size ());
  EXPECT_TRUE (off.getLastRemoval ().empty ());
}

TEST (SeeThroughRemoval, OneScanOrOneNoisyRayDoesNotRemove)
{
  // One scan that sees the ghosts through does not take them at the default count.
  Map map;
  wallWithGhosts (map, 3);
  const std::size_t size = map.size ();
  map.insert (wallScan (), Eigen::Affine3f::Identity ());
  EXPECT_EQ (map.size (), size);

  // A scan that sees a ghost again (a return at it) sets its count back: at a count of 2, two
  // see-through scans around one that sees them are not enough, a second in a row is.
  Map counted;
  wallWithGhosts (counted, 2);
  Cloud seeing = wallScan ();
  for (const auto& g : ghosts ())
    seeing.push_back (g);
  counted.insert (wallScan (), Eigen::Affine3f::Identity ());
  counted.insert (seeing, Eigen::Affine3f::Identity ());
  counted.insert (wallScan (), Eigen::Affine3f::Identity ());
  EXPECT_EQ (counted.size (), size);
  counted.insert (wallScan (), Eigen::Affine3f::Identity ());
  EXPECT_EQ (counted.size (), size - ghosts ().size ());

  // A noisy ray far behind the wall, in every scan, removes no wall point even at a count of 1:
  // the bins around it hold the wall's returns.
  Map noisy;
  noisy.setSeeThroughRemoval (true);
  pcl_frontier::SeeThroughParameters p;
  p.min_scans = 1;
  noisy.setSeeThroughParameters (p);
  noisy.insert (wallScan (), Eigen::Affine3f::Identity ());
  const std::size_t wall = noisy.size ();
  Cloud scan = wallScan ();
  for (std::size_t k = 0; k < scan.size (); k += 97)
  {
    scan[k].x *= 1.6f;
    scan[k].y *= 1.6f;
    scan[k].z *= 1.6f;
  }
  for (int s = 0; s < 3; ++s)
    noisy.insert (scan, Eigen::Affine3f::Identity ());
  EXPECT_EQ (wallPoints (noisy), wall);
  EXPECT_EQ (noisy.getRemovedCount (), 0u);
}

TEST (SeeThroughRemoval, AWallSeenAtAGrazingAngleIsNotEaten)
{
  // The wall y = 1 along the x axis, seen from the origin: at x = 15 the rays meet it at less
  // than 4 degrees, and a degree of azimuth spans metres of it. A dense map of it (every 0.1 m), then scans of it at a count of 1, from
  // sensors along it.
  Map map;
  map.setSeeThroughRemoval (true);
  pcl_frontier::SeeThroughParameters p;
  p.min_scans = 1;
  map.setSeeThroughParameters (p);
  Cloud wall;
  for (float x = 0.f; x <= 20.f; x += 0.1f)
    for (float z = -1.5f; z <= 1.5f; z += 0.1f)
      wall.push_back (pcl::PointXYZ (x, 1.f, z));
  map.insert (wall);
  const std::size_t size = map.size ();
  for (float sensor_x = 0.f; sensor_x <= 4.f; sensor_x += 1.f)
  {
    Eigen::Affine3f pose = Eigen::Affine3f::Identity ();
    pose.translation ().x () = sensor_x;
    // One ray per bin, at the far end of its bin: the bin's own return lies behind most of
    // the wall points of its bin, the next bin's in front of them.
    const auto resolution = static_cast<float> (p.angular_resolution);
    map.insert (
      planeScan (Eigen::Vector3f::UnitY (), 1.f, 2.1f * resolution, 80.f * kDegree, resolution),
      pose);
  }
  EXPECT_EQ (map.getRemovedCount (), 0u);
  EXPECT_GE (map.size (), size);
}

TEST (SeeThroughRemoval, BadInputIsSkippedAndLeavesTheMap)
{
  for (bool registering : {false, true})
  {
    Map map;
    wallWithGhosts (map, 1);
    map.setScanRegistration (registering);
    const Cloud before = *map.getCloud ();
    // A non-finite pose: a warning naming the class, nothing removed, nothing added.
    Eigen::Affine3f nan_pose = Eigen::Affine3f::Identity ();
    nan_pose.translation ().y () = std::numeric_limits<float>::quiet_NaN ();
    testing::internal::CaptureStderr ();
    EXPECT_TRUE (map.insert (wallScan (), nan_pose).empty ());
    const std::string warning = testing::internal::GetCapturedStderr ();
    if (!registering)
      EXPECT_NE (warning.find ("PointCloudMap::insert] Non-finite sensor pose"), std::string::npos)
        << warning;
    EXPECT_TRUE (pcl_frontier_test::sameXyz (*map.getCloud (), before)) << registering;
    EXPECT_TRUE (map.getLastRemoval ().empty ());
    // An empty scan and a scan of nothing but NaN points: nothing happens.
    EXPECT_TRUE (map.insert (Cloud (), Eigen::Affine3f::Identity ()).empty ());
    Cloud nan_scan;
    nan_scan.push_back (pcl::PointXYZ (std::numeric_limits<float>::quiet_NaN (), 0.f, 0.f));
    nan_scan.is_dense = false;
    EXPECT_TRUE (map.insert (nan_scan, Eigen::Affine3f::Identity ()).empty ());
    EXPECT_TRUE (pcl_frontier_test::sameXyz (*map.getCloud (), before)) << registering;
    // A scan from far outside the map removes nothing of it.
    Eigen::Affine3f far = Eigen::Affine3f::Identity ();
    far.translation () = Eigen::Vector3f (1000.f, 1000.f, 0.f);
    map.insert (wallScan (), far);
    EXPECT_EQ (map.getRemovedCount (), 0u) << registering;
    ASSERT_GE (map.size (), before.size ());
    Cloud head;
    head.assign (map.getCloud ()->begin (), map.getCloud ()->begin () + before.size (),
                 static_cast<pcl::index_t> (before.size ()));
    EXPECT_TRUE (pcl_frontier_test::sameXyz (head, before)) << registering;
    // NaN points among the returns are skipped; the finite returns still see the ghosts
    // through.
    map.setScanRegistration (false);
    Cloud with_nan = wallScan ();
    with_nan[0].x = std::numeric_limits<float>::quiet_NaN ();
    with_nan.is_dense = false;
    map.insert (with_nan, Eigen::Affine3f::Identity ());
    EXPECT_EQ (map.getRemovedCount (), ghosts ().size ()) << registering;
  }
}

TEST (SeeThroughRemoval, IncrementalFrontiersStayIdenticalToAFullRecompute)
{
  // A person walks through a room past a sensor that moves: each scan removes some of the
  // person's trail and adds new points, in the same insert. After every one, the incremental
  // scores and labels are those of a FrontierDetection on the map that remains, bit for bit,
  // on 1, 2 and 4 threads.
  std::vector<std::vector<std::uint8_t> > labels_of_threads;
  for (unsigned int threads : {1u, 2u, 4u})
  {
    Map map;
    map.setSeeThroughRemoval (true);
    pcl_frontier::SeeThroughParameters p;
    p.min_scans = 2;
    map.setSeeThroughParameters (p);
    map.setNumberOfThreads (threads);
    pcl_frontier::IncrementalFrontiers<pcl::PointXYZ> incremental;
    incremental.setDetector (makeDetector (threads));
    incremental.setInputCloud (map.getCloud ());
    std::size_t steps_removing_and_adding = 0;
    for (int step = 0; step < 8; ++step)
    {
      const Eigen::Vector3f sensor (-2.f + 0.5f * step, -2.f, 1.2f);
      Eigen::Affine3f pose = Eigen::Affine3f::Identity ();
      pose.translation () = sensor;
      const Cloud scan = roomScan (sensor, -4.f + 1.2f * step);
      const pcl::Indices added = map.insert (scan, pose);
      const auto& removal = map.getLastRemoval ();
      steps_removing_and_adding += !removal.empty () && !added.empty ();
      const auto changes = incremental.update (removal);

      auto reference = makeDetector (1);
      reference->setInputCloud (map.getCloud ());
      pcl::Indices expected;
      reference->filter (expected);
      ASSERT_EQ (incremental.getScores ().size (), map.size ());
      EXPECT_EQ (incremental.getFrontiers (), expected) << threads << " " << step;
      const auto& scores = incremental.getScores ();
      const auto& expected_scores = reference->getScores ();
      ASSERT_EQ (expected_scores.size (), map.size ());
      std::size_t different = 0;
      for (std::size_t i = 0; i < scores.size (); ++i)
        different += std::memcmp (&scores[i], &expected_scores[i], sizeof (scores[i])) != 0;
      EXPECT_EQ (different, 0u) << threads << " " << step;
      if (step > 0)
        EXPECT_LT (changes.rescored.size (), map.size ()) << step; // not a full recompute
    }
    EXPECT_GT (map.getRemovedCount (), 0u) << threads;
    EXPECT_GT (steps_removing_and_adding, 0u) << threads;
    labels_of_threads.push_back (incremental.getLabels ());
  }
  EXPECT_EQ (labels_of_threads[0], labels_of_threads[1]);
  EXPECT_EQ (labels_of_threads[0], labels_of_threads[2]);
}

TEST (SeeThroughRemoval, AMismatchedRemovalScoresTheMapAgain)
{
  Map map;
  wallWithGhosts (map, 1);
  pcl_frontier::IncrementalFrontiers<pcl::PointXYZ> incremental;
  incremental.setInputCloud (map.getCloud ());
  incremental.update ();
  pcl_frontier::MapRemoval<pcl::PointXYZ> wrong;
  wrong.size_before = map.size () + 5;
  wrong.removed.push_back (0);
  wrong.points.push_back (map.getCloud ()->front ());
  testing::internal::CaptureStderr ();
  incremental.update (wrong);
  const std::string warning = testing::internal::GetCapturedStderr ();
  EXPECT_NE (warning.find ("IncrementalFrontiers::update] The removal"), std::string::npos);
  EXPECT_EQ (incremental.getScores ().size (), map.size ());
}

TEST (SeeThroughRemoval, APersonsTrailGoesWithinFiveScansButNearTheFloor)
{
  // A person walks along y = 0, 1 m per scan, past a sensor that moves along y = -2. With bins
  // as large as the scan's ring spacing (2 degrees), no point of the trail higher than 0.5 m is
  // left 5 scans after the person moved on (lower down, the floor's returns in the bins around
  // a point lie within the clearance of it); without removal the trail stays.
  for (bool on : {false, true})
  {
    Map map;
    map.setSeeThroughRemoval (on);
    pcl_frontier::SeeThroughParameters p;
    p.angular_resolution = 2.0 * M_PI / 180.0;
    map.setSeeThroughParameters (p);
    const int scans = 11;
    for (int step = 0; step < scans; ++step)
    {
      const Eigen::Vector3f sensor (-2.f + 0.4f * step, -2.f, 1.2f);
      Eigen::Affine3f pose = Eigen::Affine3f::Identity ();
      pose.translation () = sensor;
      map.insert (roomScan (sensor, -5.f + 1.f * step), pose);
    }
    const float passed = -5.f + 1.f * (scans - 1) - 5.f - 0.3f;
    std::size_t trail = 0;
    for (const auto& q : *map.getCloud ())
      trail += std::abs (q.y) < 0.4f && q.z > 0.5f && q.z < 1.75f && q.x > -5.4f && q.x < passed;
    if (on)
      EXPECT_EQ (trail, 0u);
    else
      EXPECT_GT (trail, 50u);
  }
}

TEST (SeeThroughRemoval, AScanThatRemovesMoreThanItAddsKeepsTheScoresExact)
{
  // The wall, then the ghosts in front of it (the newest points), then the wall's scan again:
  // it adds nothing and, at the third, removes the ghosts, so the map shrinks below the indices
  // the last update scored. The scores and labels still follow the map, one per point, equal
  // to a full recomputation.
  for (unsigned int threads : {1u, 2u})
  {
    Map map;
    wallWithGhosts (map, 3);
    pcl_frontier::IncrementalFrontiers<pcl::PointXYZ> incremental;
    incremental.setDetector (makeDetector (threads));
    incremental.setInputCloud (map.getCloud ());
    incremental.update ();
    const std::size_t before = map.size ();
    for (int scan = 0; scan < 4; ++scan)
    {
      const pcl::Indices added = map.insert (wallScan (), Eigen::Affine3f::Identity ());
      EXPECT_TRUE (added.empty ());
      incremental.update (map.getLastRemoval ());
      auto reference = makeDetector (1);
      reference->setInputCloud (map.getCloud ());
      pcl::Indices expected;
      reference->filter (expected);
      ASSERT_EQ (incremental.getScores ().size (), map.size ()) << threads << " " << scan;
      ASSERT_EQ (incremental.getLabels ().size (), map.size ()) << threads << " " << scan;
      EXPECT_EQ (incremental.getFrontiers (), expected) << threads << " " << scan;
    }
    EXPECT_EQ (map.size (), before - ghosts ().size ()) << threads;
  }
}
