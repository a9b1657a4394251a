/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file learned_frontier_score_weights.h
 *  \brief The weights of LearnedFrontierScore, written by tools/analysis/train_frontier_score
 *  (doc/real_scans.md, "A learned score"); do not edit by hand.
 */
#pragma once

// clang-format off
namespace pcl_frontier
{
  namespace learned_score_weights
  {
    /** \brief Bias of the logit. */
    constexpr double kBias = -5.958489327534318;
    /** \brief Weight of each feature of learnedScoreFeatures(), in its order. */
    constexpr double kWeights[7] = {8.9269834641864243, 2.6722005918333562, -0.90066733595327086, 2.1143389092902054, 9.628973267493766, -0.018176016255272112, -0.55995994561799323};
  } // namespace learned_score_weights
} // namespace pcl_frontier
// clang-format on
