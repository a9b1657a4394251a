/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
// FrontierScoreTrainer: the loss falls step by step, a separable set is separated, training is
// deterministic, and the weights header it writes is the one in the repository, read back to
// the bit.
#include <pcl_frontier/evaluation/frontier_score_trainer.h>
#include <pcl_frontier/evaluation/confidence_variants.h>

#include <gtest/gtest.h>

#include "test_helpers.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
  using Rows = std::vector<pcl_frontier::LearnedScoreFeatures>;
  using Labels = std::vector<std::uint8_t>;

  /** The features of a half plane sampled at MPD h on a grid (LNR 3.5 h), frontier = within h
    * of its open edge y = 0: a small set a frontier score must learn. */
  void
  halfPlaneSet (Rows& rows, Labels& labels)
  {
    const double h = 0.1, lnr = 3.5 * h;
    const auto grid = pcl_frontier_test::cellCentredGrid (-1.0, 1.0, -1.5, 0.0, h);
    std::vector<pcl_frontier::ConfidenceVariantScores> scores;
    pcl_frontier::computeConfidenceVariantScores<pcl::PointXYZ> (grid, lnr, h, 1, scores);
    for (std::size_t i = 0; i < grid->size (); ++i)
    {
      const auto& p = (*grid)[i];
      // Far enough from the other three sides that only y = 0 is open there.
      if (std::abs (p.x) > 1.0 - lnr || p.y < -1.5 + lnr)
        continue;
      rows.push_back (pcl_frontier::learnedScoreFeatures (scores[i]));
      labels.push_back (p.y > -h ? 1 : 0);
    }
  }

  bool
  sameBits (const pcl_frontier::LearnedFrontierScore& a,
            const pcl_frontier::LearnedFrontierScore& b)
  {
    const double ab = a.getBias (), bb = b.getBias ();
    return (std::memcmp (&ab, &bb, sizeof (double)) == 0 &&
            std::memcmp (a.getWeights ().data (), b.getWeights ().data (),
                         sizeof (pcl_frontier::LearnedScoreFeatures)) == 0);
  }
} // namespace

TEST (FrontierScoreTrainer, LossFallsAndTheEdgeIsLearned)
{
  Rows rows;
  Labels labels;
  halfPlaneSet (rows, labels);
  ASSERT_GT (rows.size (), 100u);
  pcl_frontier::FrontierScoreTraining training;
  ASSERT_TRUE (pcl_frontier::FrontierScoreTrainer ().train (rows, labels, training));
  ASSERT_GE (training.loss.size (), 3u);
  for (std::size_t k = 1; k < training.loss.size (); ++k)
    EXPECT_LE (training.loss[k], training.loss[k - 1]) << "step " << k;
  // Zero weights give the balanced log-loss ln 2; the trained model is far below it.
  EXPECT_NEAR (training.loss.front (), std::log (2.0), 1e-12);
  EXPECT_LT (training.loss.back (), 0.5 * std::log (2.0));
  EXPECT_TRUE (training.converged);
  // Every point of the open row outscores every point two rows or more inside.
  double lowest_edge = INFINITY, highest_inside = -INFINITY;
  for (std::size_t i = 0; i < rows.size (); ++i)
  {
    const double z = training.model.logit (rows[i]);
    if (labels[i])
      lowest_edge = std::min (lowest_edge, z);
    else if (rows[i][5] == 0.0 && rows[i][0] < 0.1) // open_ahead false, plain score low
      highest_inside = std::max (highest_inside, z);
  }
  EXPECT_GT (lowest_edge, highest_inside);
}

// A set separated by the first feature with a margin: the trained model labels every row right
// (logit sign), whatever the other, unrelated features do.
TEST (FrontierScoreTrainer, SeparatesASeparableSet)
{
  Rows rows;
  Labels labels;
  std::uint32_t state = 12345u;
  auto next = [&state] ()
  {
    state = state * 1664525u + 1013904223u;
    return (static_cast<double> (state >> 8) / 16777216.0 - 0.5);
  };
  for (int k = 0; k < 400; ++k)
  {
    pcl_frontier::LearnedScoreFeatures x{};
    const bool positive = k % 10 == 0; // unbalanced, as frontiers are
    x[0] = (positive ? 1.0 : -1.0) * (0.5 + std::abs (next ()));
    for (std::size_t j = 1; j < x.size (); ++j)
      x[j] = next ();
    rows.push_back (x);
    labels.push_back (positive ? 1 : 0);
  }
  pcl_frontier::FrontierScoreTraining training;
  ASSERT_TRUE (pcl_frontier::FrontierScoreTrainer ().train (rows, labels, training));
  for (std::size_t i = 0; i < rows.size (); ++i)
    EXPECT_EQ (training.model.probability (rows[i]) > pcl_frontier::kDefaultLearnedThreshold,
               labels[i] == 1)
      << "row " << i;
  EXPECT_GT (training.model.getWeights ()[0], 0.0);
}

TEST (FrontierScoreTrainer, DeterministicAndBadInput)
{
  Rows rows;
  Labels labels;
  halfPlaneSet (rows, labels);
  pcl_frontier::FrontierScoreTraining a, b;
  const pcl_frontier::FrontierScoreTrainer trainer;
  ASSERT_TRUE (trainer.train (rows, labels, a));
  ASSERT_TRUE (trainer.train (rows, labels, b));
  EXPECT_TRUE (sameBits (a.model, b.model));
  // A non-finite row is skipped: the same model.
  Rows with_nan = rows;
  Labels with_nan_labels = labels;
  with_nan.push_back (pcl_frontier::LearnedScoreFeatures{});
  with_nan.back ()[4] = std::numeric_limits<double>::quiet_NaN ();
  with_nan_labels.push_back (1);
  ASSERT_TRUE (trainer.train (with_nan, with_nan_labels, b));
  EXPECT_TRUE (sameBits (a.model, b.model));

  EXPECT_FALSE (trainer.train (rows, Labels (rows.size () - 1, 0), b));
  EXPECT_FALSE (trainer.train (rows, Labels (rows.size (), 0), b)); // one class
  pcl_frontier::FrontierScoreTrainer bad;
  bad.setPenalty (0.0);
  EXPECT_FALSE (bad.train (rows, labels, b));
}

// The header training writes reads back to the same bits; the repository's header is exactly
// what training writes for the compiled-in model.
TEST (FrontierScoreTrainer, WeightsHeaderRoundTrip)
{
  Rows rows;
  Labels labels;
  halfPlaneSet (rows, labels);
  pcl_frontier::FrontierScoreTraining training;
  ASSERT_TRUE (pcl_frontier::FrontierScoreTrainer ().train (rows, labels, training));
  const std::string text = pcl_frontier::FrontierScoreTrainer::formatWeights (training.model);
  pcl_frontier::LearnedFrontierScore parsed;
  ASSERT_TRUE (pcl_frontier::FrontierScoreTrainer::parseWeights (text, parsed));
  EXPECT_TRUE (sameBits (parsed, training.model));
  EXPECT_FALSE (pcl_frontier::FrontierScoreTrainer::parseWeights ("kBias = 1;", parsed));
  EXPECT_FALSE (pcl_frontier::FrontierScoreTrainer::parseWeights (
    "kBias = 1; kWeights[7] = {1, 2, 3};", parsed));

  std::ifstream in (PCL_FRONTIER_WEIGHTS_HEADER);
  ASSERT_TRUE (in) << PCL_FRONTIER_WEIGHTS_HEADER;
  std::stringstream file;
  file << in.rdbuf ();
  pcl_frontier::LearnedFrontierScore repository;
  ASSERT_TRUE (pcl_frontier::FrontierScoreTrainer::parseWeights (file.str (), repository));
  EXPECT_TRUE (sameBits (repository, pcl_frontier::LearnedFrontierScore ()));
  EXPECT_EQ (pcl_frontier::FrontierScoreTrainer::formatWeights (repository), file.str ());
}
