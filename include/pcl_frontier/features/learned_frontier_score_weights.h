/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file learned_frontier_score_weights.h
 *  \brief The weights of LearnedFrontierScore, written by tools/analysis/train_frontier_score
 *  (doc/real_scans.md, "A learned score"); do not edit by hand.
 */
#pragma once

namespace pcl_frontier
{
  namespace learned_score_weights
  {
    /** \brief Bias of the logit. */
    constexpr double kBias = 0;
    /** \brief Weight of each feature of learnedScoreFeatures(), in its order. */
    constexpr double kWeights[7] = {0, 0, 0, 0, 0, 0, 0};
  } // namespace learned_score_weights
} // namespace pcl_frontier
