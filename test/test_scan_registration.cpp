/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/mapping/point_cloud_map.h>
#include <pcl_frontier/mapping/scan_registration.h>

#include <pcl/common/transforms.h>
#include <pcl/point_types.h>

#include "test_helpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

namespace
{
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;
  using Map = pcl_frontier::PointCloudMap<pcl::PointXYZ>;

  constexpr double kMpd = 0.1;

  /** The room: the inside of the box [-6, 6] x [-4, 4] x [0, 3.5] m, with a pillar
    * [1, 2] x [-1, 0] x [0, 3.5] that breaks its symmetries. */
  const Eigen::Vector3f kLow (-6.f, -4.f, 0.f), kHigh (6.f, 4.f, 3.5f);
  const Eigen::Vector3f kPillarLow (1.f, -1.f, 0.f), kPillarHigh (2.f, 0.f, 3.5f);

  /** The distance from \a p (inside the room) to the nearest wall, floor, ceiling or pillar
    * face, in metres. */
  double
  surfaceDistance (const pcl::PointXYZ& p)
  {
    const Eigen::Vector3f q (p.x, p.y, p.z);
    double d = std::numeric_limits<double>::max ();
    for (int k = 0; k < 3; ++k)
      d = std::min ({d, static_cast<double> (std::abs (q[k] - kLow[k])),
                     static_cast<double> (std::abs (q[k] - kHigh[k]))});
    // The pillar: the distance to the box's surface, from outside it.
    const Eigen::Vector3f outside =
      (kPillarLow - q).cwiseMax (q - kPillarHigh).cwiseMax (Eigen::Vector3f::Zero ());
    const float inside = std::max ({kPillarLow.x () - q.x (), q.x () - kPillarHigh.x (),
                                    kPillarLow.y () - q.y (), q.y () - kPillarHigh.y ()});
    return (std::min (
      d, static_cast<double> (inside > 0.f ? outside.head<2> ().norm () : std::abs (inside))));
  }

  /** Points on a face: origin + u * a + v * b, u, v in [0, 1], one per \a step metres, from a
    * grid shifted by \a jitter (a fraction of the step, different per scan). */
  void
  face (const Eigen::Vector3f& origin, const Eigen::Vector3f& a, const Eigen::Vector3f& b,
        float step, float jitter, Cloud& out)
  {
    const int nu = static_cast<int> (a.norm () / step), nv = static_cast<int> (b.norm () / step);
    for (int i = 0; i < nu; ++i)
      for (int j = 0; j < nv; ++j)
      {
        const Eigen::Vector3f p = origin + a * ((i + jitter) / static_cast<float> (nu)) +
                                  b * ((j + jitter) / static_cast<float> (nv));
        out.push_back (pcl::PointXYZ (p.x (), p.y (), p.z ()));
      }
  }

  /** The room's surfaces seen from \a true_pose, in the sensor frame: every face, its points
    * \a step apart (a scan's returns, without occlusion). */
  Cloud
  roomScan (const Eigen::Affine3f& true_pose, float step, float jitter)
  {
    Cloud world;
    const Eigen::Vector3f size = kHigh - kLow;
    const Eigen::Vector3f x (size.x (), 0, 0), y (0, size.y (), 0), z (0, 0, size.z ());
    face (kLow, x, y, step, jitter, world);
    face (kLow + z, x, y, step, jitter, world);
    face (kLow, x, z, step, jitter, world);
    face (kLow + y, x, z, step, jitter, world);
    face (kLow, y, z, step, jitter, world);
    face (kLow + x, y, z, step, jitter, world);
    const Eigen::Vector3f p = kPillarHigh - kPillarLow;
    const Eigen::Vector3f px (p.x (), 0, 0), py (0, p.y (), 0), pz (0, 0, p.z ());
    face (kPillarLow, px, pz, step, jitter, world);
    face (kPillarLow + py, px, pz, step, jitter, world);
    face (kPillarLow, py, pz, step, jitter, world);
    face (kPillarLow + px, py, pz, step, jitter, world);
    Cloud scan;
    pcl::transformPointCloud (world, scan, true_pose.inverse ());
    return (scan);
  }

  Eigen::Affine3f
  pose (float x, float y, float z, float yaw_deg)
  {
    Eigen::Affine3f t = Eigen::Affine3f::Identity ();
    t.translate (Eigen::Vector3f (x, y, z));
    t.rotate (
      Eigen::AngleAxisf (yaw_deg * static_cast<float> (M_PI / 180.0), Eigen::Vector3f::UnitZ ()));
    return (t);
  }

  /** The odometry's error: true = error * odometry. */
  Eigen::Affine3f
  withError (const Eigen::Affine3f& truth, const Eigen::Affine3f& error)
  {
    return (error.inverse () * truth);
  }

  /** A map at MPD with the room scanned from the true first pose. */
  void
  seed (Map& map, bool registering, unsigned int threads = 1)
  {
    map.setMinPointDistance (kMpd);
    map.setNumberOfThreads (threads);
    map.setScanRegistration (registering);
    map.insert (roomScan (pose (-2.f, 0.f, 1.f, 0.f), 0.1f, 0.5f), pose (-2.f, 0.f, 1.f, 0.f));
  }

  double
  largestSurfaceDistance (const Cloud& map, const pcl::Indices& indices)
  {
    double largest = 0.0;
    for (const auto i : indices)
      largest = std::max (largest, surfaceDistance (map[i]));
    return (largest);
  }
} // namespace

TEST (ScanRegistration, RecoversAKnownOffsetToTheSurface)
{
  // A pose error of 0.3 m and 3 degrees of yaw, within the bounds (0.5 m, 5 degrees).
  const Eigen::Affine3f truth = pose (1.f, 2.f, 1.2f, 20.f);
  const Eigen::Affine3f odometry = withError (truth, pose (0.2f, -0.2f, 0.1f, 3.f));
  const Cloud scan = roomScan (truth, 0.1f, 0.25f);

  Map plain;
  seed (plain, false);
  const pcl::Indices drifted = plain.insert (scan, odometry);
  ASSERT_FALSE (drifted.empty ());
  EXPECT_GT (largestSurfaceDistance (*plain.getCloud (), drifted), 0.2);

  Map map;
  seed (map, true);
  EXPECT_FALSE (map.getLastRegistration ().attempted); // the first scan has no map to meet
  const pcl::Indices added = map.insert (scan, odometry);
  const pcl_frontier::RegistrationResult& r = map.getLastRegistration ();
  ASSERT_TRUE (r.attempted);
  EXPECT_TRUE (r.converged);
  EXPECT_LT (r.iterations, map.getRegistration ().getMaximumIterations ());
  EXPECT_TRUE (r.accepted);
  EXPECT_LT ((r.pose.translation () - truth.translation ()).norm (), 0.5 * kMpd);
  const Eigen::AngleAxisf turn (Eigen::Matrix3f (r.pose.linear () * truth.linear ().transpose ()));
  EXPECT_LT (std::abs (turn.angle ()) * 180.0 / M_PI, 0.5);
  // Every point the scan added lies within MPD / 2 of the true surface.
  EXPECT_LT (largestSurfaceDistance (*map.getCloud (), added), 0.5 * kMpd);
  EXPECT_EQ (map.getRegistration ().getAcceptedCount (), 1u);
  EXPECT_EQ (map.getRegistration ().getRejectedCount (), 0u);
}

TEST (ScanRegistration, TheCorrectionCarriesForward)
{
  // The odometry keeps its error: after one accepted alignment the next scan starts where the
  // correction puts it, near the truth.
  const Eigen::Affine3f error = pose (0.25f, 0.15f, 0.f, 2.f);
  Map map;
  seed (map, true);
  const Eigen::Affine3f first = pose (0.f, 1.f, 1.f, 10.f);
  map.insert (roomScan (first, 0.1f, 0.25f), withError (first, error));
  ASSERT_TRUE (map.getLastRegistration ().accepted);
  const Eigen::Affine3f second = pose (2.5f, -2.f, 1.f, -15.f);
  map.insert (roomScan (second, 0.1f, 0.75f), withError (second, error));
  const pcl_frontier::RegistrationResult& r = map.getLastRegistration ();
  EXPECT_LT ((r.initial_pose.translation () - second.translation ()).norm (), 0.5 * kMpd);
  EXPECT_LT (r.translation, 0.5 * kMpd);
  EXPECT_TRUE (r.accepted);
  // clear() forgets it.
  map.clear ();
  EXPECT_TRUE (map.getRegistration ().getCorrection ().matrix ().isIdentity ());
}

TEST (ScanRegistration, AnErrorBeyondTheBoundIsRejectedAndInsertedAtTheOdometryPose)
{
  // 1 m of error: the alignment would move the sensor beyond the 0.5 m bound.
  const Eigen::Affine3f truth = pose (1.f, 2.f, 1.2f, 20.f);
  const Eigen::Affine3f odometry = withError (truth, pose (0.9f, -0.4f, 0.f, 1.f));
  const Cloud scan = roomScan (truth, 0.1f, 0.25f);
  Map map;
  seed (map, true);
  const pcl::Indices added = map.insert (scan, odometry);
  const pcl_frontier::RegistrationResult& r = map.getLastRegistration ();
  ASSERT_TRUE (r.attempted);
  EXPECT_FALSE (r.accepted);
  EXPECT_EQ (map.getRegistration ().getRejectedCount (), 1u);
  EXPECT_EQ (map.getRegistration ().getAcceptedCount (), 0u);
  EXPECT_TRUE (r.pose.matrix () == odometry.matrix ());
  EXPECT_TRUE (map.getRegistration ().getCorrection ().matrix ().isIdentity ());
  // The same map as the plain insert at the odometry pose.
  Map plain;
  seed (plain, false);
  EXPECT_EQ (plain.insert (scan, odometry), added);
  EXPECT_TRUE (pcl_frontier_test::sameXyz (*plain.getCloud (), *map.getCloud ()));
}

TEST (ScanRegistration, OffGivesThePlainInsert)
{
  const Eigen::Affine3f truth = pose (1.f, 2.f, 1.2f, 20.f);
  const Eigen::Affine3f odometry = withError (truth, pose (0.2f, -0.2f, 0.1f, 3.f));
  const Cloud scan = roomScan (truth, 0.1f, 0.25f);
  Map off;
  seed (off, false);
  off.insert (scan, odometry);
  // The insert of points transformed as before registration existed.
  Map reference;
  reference.setMinPointDistance (kMpd);
  Cloud world;
  const Eigen::Affine3f first = pose (-2.f, 0.f, 1.f, 0.f);
  pcl::transformPointCloud (roomScan (first, 0.1f, 0.5f), world, first, true);
  reference.insert (world);
  pcl::transformPointCloud (scan, world, odometry, true);
  reference.insert (world);
  EXPECT_TRUE (pcl_frontier_test::sameXyz (*off.getCloud (), *reference.getCloud ()));
  EXPECT_FALSE (off.getLastRegistration ().attempted);
}

TEST (ScanRegistration, TheSameForEveryThreadCount)
{
  const Eigen::Affine3f error = pose (0.2f, 0.1f, 0.05f, 2.f);
  Map reference;
  for (const unsigned int threads : {1u, 2u, 4u})
  {
    Map map;
    seed (map, true, threads);
    for (const Eigen::Affine3f& truth : {pose (0.f, 1.f, 1.f, 10.f), pose (3.f, -2.f, 1.f, -30.f)})
      map.insert (roomScan (truth, 0.1f, 0.3f), withError (truth, error));
    if (threads == 1)
    {
      reference = map;
      continue;
    }
    EXPECT_TRUE (pcl_frontier_test::sameXyz (*map.getCloud (), *reference.getCloud ())) << threads;
    EXPECT_TRUE (map.getRegistration ().getCorrection ().matrix () ==
                 reference.getRegistration ().getCorrection ().matrix ())
      << threads;
  }
}

TEST (ScanRegistration, BadInputAlignsNothingAndLeavesTheMap)
{
  Map map;
  seed (map, true);
  const std::size_t size = map.size ();
  const Eigen::Affine3f truth = pose (1.f, 2.f, 1.2f, 20.f);
  Eigen::Affine3f nan_pose = truth;
  nan_pose.translation ().x () = std::numeric_limits<float>::quiet_NaN ();
  EXPECT_TRUE (map.insert (roomScan (truth, 0.1f, 0.25f), nan_pose).empty ());
  EXPECT_FALSE (map.getLastRegistration ().attempted);
  EXPECT_TRUE (map.insert (Cloud (), truth).empty ());
  EXPECT_FALSE (map.getLastRegistration ().attempted);
  EXPECT_EQ (map.size (), size);
  EXPECT_EQ (map.getRegistration ().getRejectedCount (), 0u);
}

TEST (ScanRegistration, InvalidParametersAreRefused)
{
  pcl_frontier::ScanRegistration registration;
  registration.setMaxTranslation (-1.0);
  registration.setMaxRotation (std::numeric_limits<double>::quiet_NaN ());
  registration.setMaximumIterations (0);
  registration.setSourceLeaf (0.0);
  registration.setMinPoints (2);
  EXPECT_EQ (registration.getMaxTranslation (), 0.5);
  EXPECT_EQ (registration.getMaxRotation (), 5.0);
  EXPECT_EQ (registration.getMaximumIterations (), 30);
  EXPECT_EQ (registration.getSourceLeaf (), 0.25);
  EXPECT_EQ (registration.getMinPoints (), 50u);
}

TEST (ScanRegistration, AnAlignmentStoppedByTheIterationCapIsRejected)
{
  const Eigen::Affine3f truth = pose (1.f, 2.f, 1.2f, 20.f);
  const Eigen::Affine3f odometry = withError (truth, pose (0.2f, -0.2f, 0.1f, 3.f));
  Map map;
  seed (map, true);
  map.getRegistration ().setMaximumIterations (1);
  map.insert (roomScan (truth, 0.1f, 0.25f), odometry);
  const pcl_frontier::RegistrationResult& r = map.getLastRegistration ();
  ASSERT_TRUE (r.attempted);
  EXPECT_EQ (r.iterations, 1);
  EXPECT_FALSE (r.converged);
  EXPECT_FALSE (r.accepted);
  EXPECT_TRUE (r.pose.matrix () == odometry.matrix ());
  EXPECT_EQ (map.getRegistration ().getRejectedCount (), 1u);
}
