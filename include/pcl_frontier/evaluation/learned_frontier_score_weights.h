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
    constexpr double kBias = -5.2730645166022807;
    /** \brief Weight of each feature of learnedScoreFeatures(), in its order. */
    constexpr double kWeights[7] = {7.5460466196591032, 2.0375981830207852, -0.17869407177316526, 1.9102700218120015, 3.8038391928133182, -0.84962732584908096, 0.22912236984616899};
  } // namespace learned_score_weights
} // namespace pcl_frontier
// clang-format on
