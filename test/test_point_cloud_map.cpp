/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/common/thread_count.h>
#include <pcl_frontier/mapping/point_cloud_map.h>

#include <pcl/common/transforms.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace
{
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;

  double
  sqrDistance (const pcl::PointXYZ& a, const pcl::PointXYZ& b)
  {
    const double dx = static_cast<double> (a.x) - b.x;
    const double dy = static_cast<double> (a.y) - b.y;
    const double dz = static_cast<double> (a.z) - b.z;
    return (dx * dx + dy * dy + dz * dz);
  }

  /** Reference: the greedy sequential MPD filter, by brute force. */
  std::vector<std::size_t>
  greedyReference (const Cloud& existing, const Cloud& input, double mpd)
  {
    Cloud map = existing;
    std::vector<std::size_t> kept;
    for (std::size_t i = 0; i < input.size (); ++i)
    {
      const auto& p = input[i];
      if (!std::isfinite (p.x) || !std::isfinite (p.y) || !std::isfinite (p.z))
        continue;
      bool close = false;
      for (const auto& q : map)
        if (sqrDistance (p, q) < mpd * mpd)
        {
          close = true;
          break;
        }
      if (!close)
      {
        map.push_back (p);
        kept.push_back (i);
      }
    }
    return (kept);
  }

  Cloud
  randomCloud (std::size_t n, float extent, unsigned seed)
  {
    std::mt19937 rng (seed);
    std::uniform_real_distribution<float> u (-extent, extent);
    Cloud cloud;
    for (std::size_t i = 0; i < n; ++i)
      cloud.push_back (pcl::PointXYZ (u (rng), u (rng), 0.3f * u (rng)));
    return (cloud);
  }
} // namespace

TEST (PointCloudMap, DefaultsAndInvalidMinPointDistance)
{
  pcl_frontier::PointCloudMap<pcl::PointXYZ> map;
  EXPECT_DOUBLE_EQ (map.getMinPointDistance (), 0.1);
  EXPECT_EQ (map.size (), 0u);
  EXPECT_GE (map.getNumberOfThreads (), 1u);
  map.setMinPointDistance (-1.0);
  EXPECT_DOUBLE_EQ (map.getMinPointDistance (), 0.1);
  map.setMinPointDistance (std::numeric_limits<double>::quiet_NaN ());
  EXPECT_DOUBLE_EQ (map.getMinPointDistance (), 0.1);
  map.setMinPointDistance (0.05);
  EXPECT_DOUBLE_EQ (map.getMinPointDistance (), 0.05);
}

TEST (PointCloudMap, KeepsMinimalPointDistanceAndMatchesGreedyReference)
{
  // insert() tests the map as it was in parallel, then the points added before in scan order:
  // the same map as the sequential greedy filter for every thread count.
  for (const unsigned threads : {1u, 2u, 4u})
  {
    SCOPED_TRACE (threads);
    const double mpd = 0.1;
    pcl_frontier::PointCloudMap<pcl::PointXYZ> map;
    map.setMinPointDistance (mpd);
    map.setNumberOfThreads (threads);
    Cloud reference_map;
    for (unsigned scan = 0; scan < 4; ++scan)
    {
      // Dense scans (about 8 points per MPD-square) that overlap each other.
      const Cloud input = randomCloud (1500, 0.6f + 0.1f * scan, 17 + scan);
      const auto expected = greedyReference (reference_map, input, mpd);
      const std::size_t before = map.size ();
      const pcl::Indices added = map.insert (input);
      ASSERT_EQ (added.size (), expected.size ());
      for (std::size_t k = 0; k < added.size (); ++k)
      {
        EXPECT_EQ (static_cast<std::size_t> (added[k]), before + k);
        const auto& p = (*map.getCloud ())[added[k]];
        const auto& q = input[expected[k]];
        EXPECT_EQ (p.x, q.x);
        EXPECT_EQ (p.y, q.y);
        EXPECT_EQ (p.z, q.z);
        reference_map.push_back (q);
      }
      ASSERT_EQ (map.size (), reference_map.size ());
    }
    // No two map points closer than MPD.
    const Cloud& cloud = *map.getCloud ();
    double min_sqr = std::numeric_limits<double>::infinity ();
    for (std::size_t i = 0; i < cloud.size (); ++i)
      for (std::size_t j = i + 1; j < cloud.size (); ++j)
        min_sqr = std::min (min_sqr, sqrDistance (cloud[i], cloud[j]));
    EXPECT_GE (min_sqr, mpd * mpd);
    EXPECT_EQ (cloud.width, cloud.size ());
    EXPECT_TRUE (cloud.is_dense);
  }
}

TEST (PointCloudMap, LargeScansOnSeveralThreadsGiveTheOneThreadMap)
{
  // A scan runs on one thread per kMinPointsPerThread points: small ones on one, these on
  // several, and the map is the one-thread map (which the test above checks against the greedy
  // reference).
  EXPECT_EQ (pcl_frontier::threadCountForWork (2, 20000), 1u);
  EXPECT_EQ (pcl_frontier::threadCountForWork (2, 2 * pcl_frontier::kMinPointsPerThread), 2u);
  EXPECT_EQ (pcl_frontier::threadCountForWork (8, 3 * pcl_frontier::kMinPointsPerThread), 3u);
  EXPECT_EQ (pcl_frontier::threadCountForWork (0, 1u << 20), 1u);
  pcl_frontier::PointCloudMap<pcl::PointXYZ> one, four;
  one.setNumberOfThreads (1);
  four.setNumberOfThreads (4);
  for (unsigned scan = 0; scan < 3; ++scan)
  {
    const Cloud input = randomCloud (5 * pcl_frontier::kMinPointsPerThread, 4.0f + scan, 40 + scan);
    EXPECT_EQ (one.insert (input), four.insert (input)) << scan;
  }
  ASSERT_GT (one.size (), 10000u);
  for (std::size_t i = 0; i < one.size (); ++i)
    ASSERT_EQ ((*one.getCloud ())[i].getVector3fMap (), (*four.getCloud ())[i].getVector3fMap ());
}

TEST (PointCloudMap, PairsJustInsideAndOutsideMpdAcrossCellBoundaries)
{
  // The map looks at 1 to 2 x 2 x 2 cells of 4 MPD: along an axis the next cell only when the
  // point lies in the quarter of its cell beside it. Pairs whose first point lies just beside a
  // plane of the grid of 2 MPD (1 + 1e-5) or of its mid-planes (so beside every face, quarter
  // plane and mid-plane of the map's cells), on each axis and on both sides, and whose second point is 0.999 MPD (rejected) or 1.001 MPD (kept) away in a
  // random direction, far from every other pair; also 1 km from the origin, where float spacing
  // is 6e-5 m (the margins below are 10 times that).
  const double mpd = 0.1;
  const double cell = 2.0 * mpd * (1.0 + 1e-5);
  std::mt19937 rng (5);
  std::uniform_real_distribution<double> unit (-1.0, 1.0);
  for (const double origin : {0.0, 1000.0})
  {
    pcl_frontier::PointCloudMap<pcl::PointXYZ> map;
    map.setMinPointDistance (mpd);
    Cloud firsts, seconds;
    std::vector<bool> close;
    int pair = 0;
    for (int axis = 0; axis < 3; ++axis)
      for (const double fraction : {0.0, 0.5})
        for (const double side : {-1.0, 1.0})
          for (const double factor : {0.999, 1.001})
            for (int repeat = 0; repeat < 20; ++repeat, ++pair)
            {
              // Pair number -> its own region, 2 m apart, on a cell boundary of the map's grid.
              double p[3] = {origin + std::floor (2.0 * pair / cell) * cell, 0.0, 0.0};
              p[1] = std::floor (unit (rng) * 5.0) * cell + 0.3 * cell * (unit (rng) + 1.0);
              p[2] = std::floor (unit (rng) * 5.0) * cell + 0.3 * cell * (unit (rng) + 1.0);
              p[axis] = std::floor (p[axis] / cell) * cell + fraction * cell + side * 1e-4;
              double v[3] = {unit (rng), unit (rng), unit (rng)};
              const double norm = std::sqrt (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
              const pcl::PointXYZ a (static_cast<float> (p[0]), static_cast<float> (p[1]),
                                     static_cast<float> (p[2]));
              pcl::PointXYZ b (static_cast<float> (a.x + factor * mpd * v[0] / norm),
                               static_cast<float> (a.y + factor * mpd * v[1] / norm),
                               static_cast<float> (a.z + factor * mpd * v[2] / norm));
              firsts.push_back (a);
              seconds.push_back (b);
              close.push_back (sqrDistance (a, b) < mpd * mpd);
              ASSERT_NEAR (std::sqrt (sqrDistance (a, b)), factor * mpd, 6e-4);
            }
    ASSERT_EQ (map.insert (firsts).size (), firsts.size ());
    const pcl::Indices added = map.insert (seconds);
    std::size_t expected = 0;
    for (std::size_t k = 0; k < close.size (); ++k)
      expected += close[k] ? 0 : 1;
    EXPECT_EQ (added.size (), expected) << "origin " << origin;
    std::size_t k = 0;
    for (std::size_t i = 0; i < seconds.size (); ++i)
      if (!close[i])
      {
        ASSERT_LT (k, added.size ());
        EXPECT_EQ ((*map.getCloud ())[added[k]].x, seconds[i].x);
        ++k;
      }
  }
}

TEST (PointCloudMap, ExactlyMinPointDistanceApartIsKept)
{
  // 0.125 is exact in binary, so the distances below are exact too.
  pcl_frontier::PointCloudMap<pcl::PointXYZ> map;
  map.setMinPointDistance (0.125);
  Cloud input;
  input.push_back (pcl::PointXYZ (0.0f, 0.0f, 0.0f));
  input.push_back (pcl::PointXYZ (0.125f, 0.0f, 0.0f));  // exactly MPD: kept
  input.push_back (pcl::PointXYZ (0.0f, 0.0f, -0.125f)); // exactly MPD across a cell border
  input.push_back (pcl::PointXYZ (0.0f, 0.124f, 0.0f));  // closer than MPD: rejected
  input.push_back (pcl::PointXYZ (0.0f, 0.0f, 0.0f));    // duplicate within the same scan
  const pcl::Indices added = map.insert (input);
  ASSERT_EQ (added.size (), 3u);
  EXPECT_EQ (map.size (), 3u);
  EXPECT_EQ ((*map.getCloud ())[2].z, -0.125f);
}

TEST (PointCloudMap, SkipsNonFinitePoints)
{
  pcl_frontier::PointCloudMap<pcl::PointXYZ> map;
  Cloud input;
  const float nan = std::numeric_limits<float>::quiet_NaN ();
  const float inf = std::numeric_limits<float>::infinity ();
  input.push_back (pcl::PointXYZ (nan, 0.0f, 0.0f));
  input.push_back (pcl::PointXYZ (1.0f, inf, 0.0f));
  input.push_back (pcl::PointXYZ (1.0f, 2.0f, 3.0f));
  input.is_dense = false;
  const pcl::Indices added = map.insert (input);
  ASSERT_EQ (added.size (), 1u);
  EXPECT_EQ ((*map.getCloud ())[0].z, 3.0f);
}

TEST (PointCloudMap, InsertWithPoseEqualsTransformedInsert)
{
  const Cloud scan = randomCloud (2000, 2.0f, 5);
  Eigen::Affine3f pose = Eigen::Affine3f::Identity ();
  pose.translate (Eigen::Vector3f (10.0f, -3.0f, 1.5f));
  pose.rotate (Eigen::AngleAxisf (0.7f, Eigen::Vector3f (0.2f, 0.3f, 1.0f).normalized ()));
  Cloud world;
  pcl::transformPointCloud (scan, world, pose);

  pcl_frontier::PointCloudMap<pcl::PointXYZ> with_pose, without_pose;
  const auto a = with_pose.insert (scan, pose);
  const auto b = without_pose.insert (world);
  ASSERT_EQ (a, b);
  for (std::size_t i = 0; i < with_pose.size (); ++i)
  {
    EXPECT_EQ ((*with_pose.getCloud ())[i].x, (*without_pose.getCloud ())[i].x);
    EXPECT_EQ ((*with_pose.getCloud ())[i].y, (*without_pose.getCloud ())[i].y);
    EXPECT_EQ ((*with_pose.getCloud ())[i].z, (*without_pose.getCloud ())[i].z);
  }
  // The map is in the world frame: its points are near the pose's translation.
  for (const auto& p : *with_pose.getCloud ())
    EXPECT_LT ((p.getVector3fMap () - pose.translation ()).norm (), 4.0f);
}

TEST (PointCloudMap, NormalsAreRotatedWithThePose)
{
  pcl::PointCloud<pcl::PointNormal> scan;
  pcl::PointNormal p;
  p.x = 1.0f;
  p.y = 0.0f;
  p.z = 0.0f;
  p.normal_x = 1.0f;
  p.normal_y = 0.0f;
  p.normal_z = 0.0f;
  scan.push_back (p);
  Eigen::Affine3f pose (
    Eigen::AngleAxisf (static_cast<float> (M_PI / 2), Eigen::Vector3f::UnitZ ()));
  pcl_frontier::PointCloudMap<pcl::PointNormal> map;
  ASSERT_EQ (map.insert (scan, pose).size (), 1u);
  const auto& q = (*map.getCloud ())[0];
  EXPECT_NEAR (q.y, 1.0f, 1e-6f);
  EXPECT_NEAR (q.normal_y, 1.0f, 1e-6f);
  EXPECT_NEAR (q.normal_x, 0.0f, 1e-6f);
}

TEST (PointCloudMap, ClearAndChangingMinPointDistance)
{
  pcl_frontier::PointCloudMap<pcl::PointXYZ> map;
  const Cloud input = randomCloud (500, 1.0f, 9);
  map.insert (input);
  const auto cloud = map.getCloud ();
  EXPECT_GT (map.size (), 0u);
  map.clear ();
  EXPECT_EQ (map.size (), 0u);
  EXPECT_EQ (map.getCloud (), cloud); // the same cloud object
  // After a change of MPD the existing points still reject close newcomers at the new MPD.
  map.insert (input);
  const std::size_t n = map.size ();
  map.setMinPointDistance (0.3);
  EXPECT_TRUE (map.insert (input).empty ());
  EXPECT_EQ (map.size (), n);
  const auto expected = greedyReference (*map.getCloud (), randomCloud (500, 3.0f, 10), 0.3);
  EXPECT_EQ (map.insert (randomCloud (500, 3.0f, 10)).size (), expected.size ());
}
