/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/evaluation/odometry_drift.h>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace
{
  /** The error after driving \a steps metre-long steps along x from the origin. */
  pcl_frontier::OdometryDrift
  driven (std::uint32_t seed, double sigma_t, double sigma_r, int steps)
  {
    pcl_frontier::OdometryDrift drift (seed, sigma_t, sigma_r);
    for (int k = 0; k < steps; ++k)
      drift.advance (1.0, drift.error () * Eigen::Vector3f (static_cast<float> (k), 0.f, 0.f));
    return (drift);
  }
} // namespace

TEST (OdometryDrift, NoSigmaNoDistanceNoError)
{
  EXPECT_TRUE (driven (1, 0.0, 0.0, 10).error ().isApprox (Eigen::Affine3f::Identity ()));
  pcl_frontier::OdometryDrift drift (1, 0.1, 1.0);
  drift.advance (0.0, Eigen::Vector3f::Zero ());
  drift.advance (-1.0, Eigen::Vector3f::Zero ());
  EXPECT_TRUE (drift.error ().isApprox (Eigen::Affine3f::Identity ()));
}

TEST (OdometryDrift, SameSeedSameWalkAndCopiesContinueAlike)
{
  const auto a = driven (7, 0.05, 0.5, 5), b = driven (7, 0.05, 0.5, 5);
  EXPECT_TRUE (a.error ().matrix () == b.error ().matrix ());
  EXPECT_FALSE (a.error ().isApprox (driven (8, 0.05, 0.5, 5).error ()));
  pcl_frontier::OdometryDrift copy = a, original = a;
  copy.advance (2.0, Eigen::Vector3f::Zero ());
  original.advance (2.0, Eigen::Vector3f::Zero ());
  EXPECT_TRUE (copy.error ().matrix () == original.error ().matrix ());
}

TEST (OdometryDrift, YawTurnsAboutTheTruePosition)
{
  // Rotation drift only: the robot's true position before the step stays where it is.
  pcl_frontier::OdometryDrift drift (3, 0.0, 5.0);
  const Eigen::Vector3f truth (4.f, -2.f, 1.f);
  drift.advance (4.0, truth);
  EXPECT_LT ((drift.error () * truth - truth).norm (), 1e-5f);
  EXPECT_GT (Eigen::AngleAxisf (drift.error ().rotation ()).angle (), 1e-4f);
  EXPECT_NEAR ((drift.error ().rotation () * Eigen::Vector3f::UnitZ ()).z (), 1.f, 1e-6f);
}

TEST (OdometryDrift, TranslationSpreadsWithTheSquareRootOfTheDistance)
{
  // 16 m in 1 m steps at 0.05 m per sqrt metre: each axis' spread 0.05 * 4 = 0.2 m.
  const int walks = 2000;
  double sum = 0.0, squares = 0.0;
  for (int w = 0; w < walks; ++w)
  {
    const double y =
      driven (static_cast<std::uint32_t> (w + 1), 0.05, 0.0, 16).error ().translation ().y ();
    sum += y;
    squares += y * y;
  }
  const double mean = sum / walks, spread = std::sqrt (squares / walks - mean * mean);
  EXPECT_NEAR (mean, 0.0, 0.02);
  EXPECT_NEAR (spread, 0.2, 0.02);
}
