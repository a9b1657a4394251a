/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/evaluation/roc.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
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

TEST (AveragePrecision, HandDerivedRankingWithTies)
{
  // Scores (label): 0.9 (1); 0.7 (1), 0.7 (0), 0.7 (1); 0.4 (0); 0.3 (1), 0.3 (0); 0.1 (0).
  // P = 4. Distinct thresholds, TP / (TP + FP) of "score >= s" and the recall each adds:
  //   0.9: 1/1, +1/4;  0.7: 3/4, +2/4;  0.4: 3/5, +0;  0.3: 4/7, +1/4;  0.1: 4/8, +0.
  // AP = 1/4 + (2/4)(3/4) + (1/4)(4/7) = 43/56. Breaking the tie at 0.7 negative-first would
  // give (1 + 2/3 + 3/4 + 4/7) / 4 = 251/336, positive-first (1 + 1 + 1 + 2/3) / 4 = 11/12:
  // the tie group counts once, at the precision of the whole group.
  const std::vector<float> scores{0.7f, 0.1f, 0.3f, 0.9f, 0.7f, 0.4f, 0.7f, 0.3f};
  const std::vector<std::uint8_t> labels{1, 0, 1, 1, 0, 0, 1, 0};
  const RocCurve roc = computeRoc (scores, labels);
  EXPECT_NEAR (roc.average_precision, 43.0 / 56.0, 1e-12);
  // The same step sum over the curve's operating points (the sweep path).
  EXPECT_NEAR (averagePrecision (roc.points, roc.positives, roc.negatives), 43.0 / 56.0, 1e-12);
  const auto pr = precisionRecall (roc.points, roc.positives, roc.negatives);
  ASSERT_EQ (pr.size (), 5u); // the origin (nothing positive) has no precision
  EXPECT_NEAR (pr[1].recall, 0.75, 1e-12);
  EXPECT_NEAR (pr[1].precision, 0.75, 1e-12);
  EXPECT_NEAR (pr[2].precision, 0.6, 1e-12);

  // NaN scores enter only at the closing point, where everything is positive: positives
  // {NaN, 0.5}, negatives {0.1, NaN}: 0.5 gives 1/1 at recall 1/2, 0.1 adds no recall, the
  // closing point adds recall 1/2 at precision P / (P + N) = 1/2: AP = 1/2 + 1/4.
  const float nan = std::numeric_limits<float>::quiet_NaN ();
  EXPECT_NEAR (computeRoc ({nan, 0.5f, 0.1f, nan}, {1, 1, 0, 0}).average_precision, 0.75, 1e-12);
  EXPECT_TRUE (std::isnan (computeRoc ({0.1f, 0.2f}, {1, 1}).average_precision));
  EXPECT_TRUE (std::isnan (averagePrecision ({}, 0, 3)));
}

TEST (AveragePrecision, PerfectRankingGivesOneAndTheWorstTheHarmonicMean)
{
  // All P positives above all N negatives: precision 1 at every recall.
  std::vector<float> scores;
  std::vector<std::uint8_t> labels;
  for (int i = 0; i < 50; ++i)
  {
    scores.push_back (static_cast<float> (i));
    labels.push_back (i >= 40);
  }
  EXPECT_NEAR (computeRoc (scores, labels).average_precision, 1.0, 1e-12);
  // Reversed, the k-th positive comes at rank N + k: AP = (1/P) sum_k k / (N + k).
  for (auto& l : labels)
    l = !l;
  double worst = 0.0;
  for (int k = 1; k <= 40; ++k)
    worst += k / (10.0 + k) / 40.0;
  // Now 40 positives (scores 0..39) below 10 negatives.
  EXPECT_NEAR (computeRoc (scores, labels).average_precision, worst, 1e-12);
}

TEST (AveragePrecision, RandomRankingApproachesThePositiveFraction)
{
  // For a uniformly random ranking of n samples with P positives, a positive at rank r has
  // 1 + (r - 1)(P - 1)/(n - 1) positives at or above it on average, and r is uniform on 1..n:
  //   E[AP] = (1/n) sum_r [1 + (r - 1)(P - 1)/(n - 1)] / r = pi + (1 - pi)(H_n - 1)/(n - 1),
  // pi = P / n, H_n the harmonic number: the excess over pi falls like ln(n) / n. The mean of M
  // independent trials must lie within 4 standard errors (estimated from the trials) of it.
  std::mt19937 engine (11);
  for (const std::size_t n : {200u, 5000u})
  {
    const std::size_t P = n / 10;
    std::vector<std::uint8_t> labels (n, 0);
    std::fill (labels.begin (), labels.begin () + static_cast<std::ptrdiff_t> (P), 1);
    std::vector<float> scores (n);
    for (std::size_t i = 0; i < n; ++i)
      scores[i] = static_cast<float> (i); // distinct, exact in float
    const int M = 200;
    double sum = 0.0, sum2 = 0.0;
    for (int t = 0; t < M; ++t)
    {
      std::shuffle (scores.begin (), scores.end (), engine);
      const double ap = computeRoc (scores, labels).average_precision;
      sum += ap;
      sum2 += ap * ap;
    }
    const double mean = sum / M;
    const double sd = std::sqrt ((sum2 - sum * sum / M) / (M - 1));
    double harmonic = 0.0;
    for (std::size_t k = 1; k <= n; ++k)
      harmonic += 1.0 / static_cast<double> (k);
    const double pi = static_cast<double> (P) / static_cast<double> (n);
    const double expected = pi + (1.0 - pi) * (harmonic - 1.0) / static_cast<double> (n - 1);
    EXPECT_NEAR (mean, expected, 4.0 * sd / std::sqrt (static_cast<double> (M))) << "n = " << n;
    EXPECT_GT (sd, 0.0);
    if (n == 5000u) // the excess over pi is below 0.002 here (0.9 * 8.09 / 4999)
      EXPECT_NEAR (mean, pi, 0.002 + 4.0 * sd / std::sqrt (static_cast<double> (M)));
  }
}

TEST (AveragePrecision, SweepOfNestedLabellingsEqualsTheQuantisedScore)
{
  // A detector swept over a parameter gives nested binary labellings; their step-sum AP (as
  // OrganizedStudy computes it for BoundaryEstimation) equals the AP of the score quantised to
  // the sweep's levels, computed by computeRoc from the counts.
  std::mt19937 engine (3);
  std::normal_distribution<float> noise (0.0f, 1.0f);
  std::vector<float> scores, levels;
  std::vector<std::uint8_t> labels;
  for (int i = 0; i < 600; ++i)
  {
    const bool positive = i % 7 == 0;
    labels.push_back (positive);
    scores.push_back (noise (engine) + (positive ? 1.2f : 0.0f));
  }
  std::vector<double> thresholds;
  for (int j = 0; j <= 8; ++j)
    thresholds.push_back (-1.0 + 0.4 * j); // the lowest leaves some samples negative
  std::size_t P = 0, N = 0;
  for (const auto l : labels)
    (l ? P : N)++;
  std::vector<RocPoint> sweep{RocPoint{std::numeric_limits<double>::infinity (), 0.0, 0.0}};
  for (auto t = thresholds.rbegin (); t != thresholds.rend (); ++t)
  {
    std::size_t tp = 0, fp = 0;
    for (std::size_t i = 0; i < scores.size (); ++i)
      if (scores[i] > *t)
        (labels[i] ? tp : fp)++;
    sweep.push_back (RocPoint{*t, tp / static_cast<double> (P), fp / static_cast<double> (N)});
  }
  sweep.push_back (RocPoint{-std::numeric_limits<double>::infinity (), 1.0, 1.0});
  for (const float s : scores)
  {
    float level = 0.0f;
    for (const double t : thresholds)
      level += s > t ? 1.0f : 0.0f;
    levels.push_back (level);
  }
  const RocCurve quantised = computeRoc (levels, labels);
  EXPECT_NEAR (averagePrecision (sweep, P, N), quantised.average_precision, 1e-12);
  // Coarser than the score itself; the finest sweep is computeRoc's own curve.
  EXPECT_NEAR (averagePrecision (computeRoc (scores, labels).points, P, N),
               computeRoc (scores, labels).average_precision, 1e-12);
}

TEST (SweptRoc, TheOperatingPointsOfAScoreGiveItsCurve)
{
  // A score's own operating points, unsorted and without the end points, are a sweep whose
  // swept ROC has the score's area, average precision and best point.
  std::mt19937 engine (5);
  std::normal_distribution<float> noise (0.0f, 1.0f);
  std::vector<float> scores;
  std::vector<std::uint8_t> labels;
  for (int i = 0; i < 400; ++i)
  {
    const bool positive = i % 5 == 0;
    labels.push_back (positive);
    scores.push_back (noise (engine) + (positive ? 1.0f : 0.0f));
  }
  const RocCurve curve = computeRoc (scores, labels);
  std::vector<RocPoint> sweep (curve.points.begin () + 1, curve.points.end () - 1);
  std::shuffle (sweep.begin (), sweep.end (), engine);
  const RocCurve swept = computeSweptRoc (sweep, curve.positives, curve.negatives);
  EXPECT_NEAR (swept.auc, curve.auc, 1e-12);
  EXPECT_NEAR (swept.average_precision, curve.average_precision, 1e-12);
  EXPECT_DOUBLE_EQ (swept.best.tpr - swept.best.fpr, curve.best.tpr - curve.best.fpr);
  EXPECT_EQ (swept.points.size (), curve.points.size ());
  // One point on the diagonal: no information.
  EXPECT_DOUBLE_EQ (computeSweptRoc ({RocPoint{0.5, 0.3, 0.3}}, 10, 10).auc, 0.5);
}
