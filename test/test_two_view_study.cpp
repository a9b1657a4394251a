/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "two_view_scene.h"

#include <pcl_frontier/evaluation/two_view_study.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

using pcl_frontier::TwoViewClass;
using pcl_frontier_test::RoomCorner;

namespace
{
  pcl_frontier::TwoViewStudyResult
  studyOfTheRoom (unsigned int threads)
  {
    pcl_frontier::TwoViewStudy study;
    study.setNumberOfThreads (threads);
    pcl_frontier::TwoViewStudyResult result;
    EXPECT_TRUE (study.compute (pcl_frontier_test::viewA (), pcl_frontier_test::viewB (), result));
    return (result);
  }

  /** The classes of the points of the map within the box [lo, hi]. */
  std::vector<TwoViewClass>
  classesIn (const pcl_frontier::TwoViewStudyResult& result, const Eigen::Vector3f& lo,
             const Eigen::Vector3f& hi)
  {
    std::vector<TwoViewClass> out;
    for (std::size_t i = 0; i < result.map->size (); ++i)
    {
      const Eigen::Vector3f p = (*result.map)[i].getVector3fMap ();
      if ((p.array () >= lo.array ()).all () && (p.array () <= hi.array ()).all ())
        out.push_back (result.classes[i]);
    }
    return (out);
  }

  std::size_t
  countOf (const std::vector<TwoViewClass>& classes, TwoViewClass value)
  {
    return (static_cast<std::size_t> (std::count (classes.begin (), classes.end (), value)));
  }

  constexpr float kLnr = 0.35f, kMpd = 0.1f, kWide = 10.0f;
} // namespace

// The registration recovers the move of B's frame to within a quarter of the thinning step, and
// the turn to within the angle that moves the far end of the 4 m room by as much.
TEST (TwoViewStudy, RegistrationRecoversTheKnownTransform)
{
  const auto result = studyOfTheRoom (0);
  const Eigen::Matrix4f truth = pcl_frontier_test::bToA ();
  const Eigen::Matrix4f found = result.registration.transform;
  EXPECT_TRUE (result.registration.converged);
  EXPECT_LT ((found.block<3, 1> (0, 3) - truth.block<3, 1> (0, 3)).norm (), RoomCorner::mpd / 4);
  const Eigen::AngleAxisf error (
    Eigen::Matrix3f (found.block<3, 3> (0, 0) * truth.block<3, 3> (0, 0).transpose ()));
  EXPECT_LT (std::abs (error.angle ()), std::atan ((RoomCorner::mpd / 4) / 4.0));
  EXPECT_LE (result.registration.rmse, RoomCorner::mpd / 2);
  EXPECT_GT (result.registration.fitness, 0.5);
}

// Where B's floor and wall continue past A's end at x = 0, A's outermost row is a frontier; no
// point farther than LNR from that end is one.
TEST (TwoViewStudy, APointsAtTheCoverageEndAreFrontiers)
{
  const auto result = studyOfTheRoom (0);
  const auto floor_row = classesIn (result, {-kMpd, -2 + kLnr, -1}, {0, 2 - kLnr, 1});
  const auto wall_row = classesIn (result, {-kMpd, -kWide, kLnr}, {0, -2, 1.5f - kLnr});
  ASSERT_GT (floor_row.size (), 20u);
  ASSERT_GT (wall_row.size (), 5u);
  EXPECT_EQ (countOf (floor_row, TwoViewClass::Frontier), floor_row.size ());
  EXPECT_EQ (countOf (wall_row, TwoViewClass::Frontier), wall_row.size ());
  const auto far = classesIn (result, {-kWide, -kWide, -kWide}, {-kLnr, kWide, kWide});
  EXPECT_EQ (countOf (far, TwoViewClass::Frontier), 0u);
}

// Where both views end (the floor's border at y = 2, wall 1's top), A's points are physical
// edges; the floor's inside is covered.
TEST (TwoViewStudy, BordersBothViewsShareArePhysicalEdgesAndTheInsideIsCovered)
{
  const auto result = studyOfTheRoom (0);
  const float x_lo = -2 + kLnr + kMpd, x_hi = -kLnr - kMpd;
  const auto floor_border = classesIn (result, {x_lo, 2 - kMpd, -1}, {x_hi, 2, 1});
  const auto wall_top = classesIn (result, {x_lo, -kWide, 1.5f - kMpd}, {x_hi, -2, 1.5f});
  ASSERT_GT (floor_border.size (), 5u);
  ASSERT_GT (wall_top.size (), 5u);
  EXPECT_EQ (countOf (floor_border, TwoViewClass::PhysicalEdge), floor_border.size ());
  EXPECT_EQ (countOf (wall_top, TwoViewClass::PhysicalEdge), wall_top.size ());
  const auto inside =
    classesIn (result, {x_lo, -2 + kLnr + kMpd, -1}, {x_hi, 2 - kLnr - kMpd, 0.1f});
  ASSERT_GT (inside.size (), 100u);
  EXPECT_EQ (countOf (inside, TwoViewClass::Covered), inside.size ());
}

// Wall 2 above B's view (z > 0.8 m) is unknown, left out of the scores, and its share reported.
TEST (TwoViewStudy, WhatBDoesNotSeeIsUnknownAndLeftOut)
{
  const auto result = studyOfTheRoom (0);
  const auto high =
    classesIn (result, {-kWide, -2 + kLnr + kMpd, 0.8f + kLnr + kMpd}, {-2, kWide, kWide});
  ASSERT_GT (high.size (), 20u);
  EXPECT_EQ (countOf (high, TwoViewClass::Unknown), high.size ());
  EXPECT_GE (result.counts.count[0], high.size ());
  EXPECT_GT (result.counts.share (TwoViewClass::Unknown), 0.0);
  const std::size_t known = result.counts.total - result.counts.count[0];
  for (const auto& score : result.rocs)
    EXPECT_EQ (score.roc.positives + score.roc.negatives, known) << score.name;
}

// The study's table: each score's ROC and each chain's labels, the same for any thread count.
TEST (TwoViewStudy, ScoresAndLabelsForEveryScoreAndFilterIndependentOfThreads)
{
  const auto one = studyOfTheRoom (1), two = studyOfTheRoom (2);
  EXPECT_EQ (one.classes, two.classes);
  std::vector<std::string> names;
  for (const auto& score : one.rocs)
    names.push_back (score.name);
  EXPECT_EQ (names, (std::vector<std::string>{"plain", "projected", "confidence", "pcl_boundary"}));
  ASSERT_EQ (one.labels.size (), 7u);
  ASSERT_EQ (one.rocs.size (), two.rocs.size ());
  for (std::size_t k = 0; k < one.rocs.size (); ++k)
  {
    EXPECT_GT (one.rocs[k].roc.auc, 0.5) << one.rocs[k].name;
    EXPECT_EQ (one.rocs[k].roc.auc, two.rocs[k].roc.auc) << one.rocs[k].name;
  }
  for (std::size_t k = 0; k < one.labels.size (); ++k)
    EXPECT_EQ (one.labels[k].labels, two.labels[k].labels) << one.labels[k].name;
}

// B = A with noise of several MPD has no surface within MPD / 2 of A's: refused.
TEST (TwoViewStudy, NoisySecondViewIsRefused)
{
  const auto a = pcl_frontier_test::viewA ();
  pcl::PointCloud<pcl::PointXYZ>::Ptr noisy (new pcl::PointCloud<pcl::PointXYZ> (*a));
  std::mt19937 random (5);
  std::normal_distribution<float> noise (0.0f, 3 * kMpd);
  for (auto& p : *noisy)
    p.getVector3fMap () += Eigen::Vector3f (noise (random), noise (random), noise (random));
  pcl_frontier::TwoViewStudy study;
  pcl_frontier::TwoViewStudyResult result;
  EXPECT_FALSE (study.compute (a, noisy, result));
  EXPECT_FALSE (result.registration.rmse <= RoomCorner::mpd / 2);
  EXPECT_TRUE (result.classes.empty ());
}

// A second view of something else, far away, has no correspondence: refused.
TEST (TwoViewStudy, UnrelatedSecondViewIsRefused)
{
  pcl::PointCloud<pcl::PointXYZ>::Ptr ball (new pcl::PointCloud<pcl::PointXYZ>);
  for (int i = 0; i < 60; ++i)
    for (int j = 0; j < 120; ++j)
    {
      const double theta = M_PI * (i + 0.5) / 60, phi = 2 * M_PI * j / 120;
      ball->push_back (pcl::PointXYZ (50 + std::sin (theta) * std::cos (phi),
                                      std::sin (theta) * std::sin (phi), std::cos (theta)));
    }
  pcl_frontier::TwoViewStudy study;
  pcl_frontier::TwoViewStudyResult result;
  EXPECT_FALSE (study.compute (pcl_frontier_test::viewA (), ball, result));
  EXPECT_EQ (result.registration.inliers, 0u);
}

// The range limits keep what lies between them, measured from each cloud's sensor origin.
TEST (TwoViewStudy, RangeLimitsCutEachViewInItsOwnFrame)
{
  pcl_frontier::TwoViewStudy study;
  study.setRangeLimits (0.0, 2.5);
  pcl_frontier::TwoViewStudyResult result;
  ASSERT_TRUE (study.compute (pcl_frontier_test::viewA (), pcl_frontier_test::viewB (), result));
  for (const auto& p : *result.map)
    EXPECT_LE (p.getVector3fMap ().norm (), 2.5f + kMpd);
  // B is cut around its own sensor, which lies at bToA()'s translation in A's frame.
  const Eigen::Vector3f b_origin = pcl_frontier_test::bToA ().block<3, 1> (0, 3);
  for (const auto& p : *result.second)
    EXPECT_LE ((p.getVector3fMap () - b_origin).norm (), 2.5f + kMpd);
  const auto full = studyOfTheRoom (0);
  EXPECT_LT (result.map->size (), full.map->size ());
  EXPECT_FALSE (pcl_frontier::TwoViewStudy ().compute (nullptr, full.map, result));
}
