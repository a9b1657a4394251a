/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/roc.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace pcl_frontier;

TEST (Roc, PerfectSeparationHasAreaOneAndAThresholdBetweenTheClasses)
{
  const std::vector<float> scores{0.1f, 0.2f, 0.3f, 0.6f, 0.7f};
  const std::vector<std::uint8_t> labels{0, 0, 0, 1, 1};
  const RocCurve roc = computeRoc (scores, labels);
  EXPECT_DOUBLE_EQ (roc.auc, 1.0);
  EXPECT_DOUBLE_EQ (roc.best.tpr, 1.0);
  EXPECT_DOUBLE_EQ (roc.best.fpr, 0.0);
  EXPECT_NEAR (roc.best.threshold, 0.45, 1e-6); // midway between 0.3 and 0.6
  EXPECT_EQ (roc.positives, 2u);
  EXPECT_EQ (roc.negatives, 3u);
}

TEST (Roc, AreaIsTheProbabilityThatAPositiveOutscoresANegative)
{
  // The Mann-Whitney identity, with ties counted one half, checked on random data.
  std::mt19937 engine (5);
  std::normal_distribution<float> noise (0.0f, 1.0f);
  std::vector<float> scores;
  std::vector<std::uint8_t> labels;
  for (int i = 0; i < 400; ++i)
  {
    const bool positive = i % 3 == 0;
    labels.push_back (positive);
    scores.push_back (std::round ((noise (engine) + (positive ? 0.8f : 0.0f)) * 4.0f) / 4.0f);
  }
  double wins = 0.0, pairs = 0.0;
  for (std::size_t i = 0; i < scores.size (); ++i)
    for (std::size_t j = 0; j < scores.size (); ++j)
      if (labels[i] && !labels[j])
      {
        pairs += 1.0;
        wins += scores[i] > scores[j] ? 1.0 : (scores[i] == scores[j] ? 0.5 : 0.0);
      }
  const RocCurve roc = computeRoc (scores, labels);
  EXPECT_NEAR (roc.auc, wins / pairs, 1e-12);
  // The curve runs from (0, 0) to (1, 1), monotone, with decreasing thresholds.
  ASSERT_GE (roc.points.size (), 3u);
  EXPECT_EQ (roc.points.front ().tpr, 0.0);
  EXPECT_EQ (roc.points.front ().fpr, 0.0);
  EXPECT_EQ (roc.points.back ().tpr, 1.0);
  EXPECT_EQ (roc.points.back ().fpr, 1.0);
  for (std::size_t i = 1; i < roc.points.size (); ++i)
  {
    EXPECT_GE (roc.points[i].tpr, roc.points[i - 1].tpr);
    EXPECT_GE (roc.points[i].fpr, roc.points[i - 1].fpr);
    EXPECT_LT (roc.points[i].threshold, roc.points[i - 1].threshold);
  }
  // Youden's J at the best point is the largest over the curve, and its threshold reproduces
  // the rates it reports.
  std::size_t tp = 0, fp = 0;
  for (std::size_t i = 0; i < scores.size (); ++i)
    if (scores[i] > roc.best.threshold)
      (labels[i] ? tp : fp)++;
  EXPECT_DOUBLE_EQ (tp / static_cast<double> (roc.positives), roc.best.tpr);
  EXPECT_DOUBLE_EQ (fp / static_cast<double> (roc.negatives), roc.best.fpr);
  for (const auto& p : roc.points)
    EXPECT_LE (p.tpr - p.fpr, roc.best.tpr - roc.best.fpr + 1e-12);
}

TEST (Roc, NaNScoresAreNeverPositiveAndOneClassGivesNoCurve)
{
  const float nan = std::numeric_limits<float>::quiet_NaN ();
  const RocCurve roc = computeRoc ({nan, 0.5f, 0.1f, nan}, {1, 1, 0, 0});
  // Positive scores: NaN (never positive), 0.5; negative: 0.1, NaN.
  EXPECT_DOUBLE_EQ (roc.auc, 0.625);
  EXPECT_TRUE (std::isnan (computeRoc ({0.1f, 0.2f}, {1, 1}).auc));
  EXPECT_TRUE (computeRoc ({0.1f, 0.2f}, {0, 0}).points.empty ());
}

TEST (Roc, ThinningKeepsEndsAndBest)
{
  std::vector<float> scores;
  std::vector<std::uint8_t> labels;
  for (int i = 0; i < 1000; ++i)
  {
    scores.push_back (static_cast<float> (i));
    labels.push_back ((i * 7919) % 1000 < i ? 1 : 0);
  }
  const RocCurve roc = computeRoc (scores, labels);
  const auto thin = thinRoc (roc, 50);
  EXPECT_LE (thin.size (), 51u);
  EXPECT_EQ (thin.front ().fpr, 0.0);
  EXPECT_EQ (thin.back ().tpr, 1.0);
  bool has_best = false;
  for (const auto& p : thin)
    has_best = has_best || (p.threshold == roc.best.threshold);
  EXPECT_TRUE (has_best);
}
