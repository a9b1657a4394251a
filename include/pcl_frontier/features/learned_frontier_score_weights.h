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
    constexpr double kBias = -4.7944966030102769;
    /** \brief Weight of each feature of learnedScoreFeatures(), in its order. */
    constexpr double kWeights[7] = {7.0091084591497923, 2.7229912034055008, -0.24980823941296218, 1.929824848385929, 3.5210934781696213, -0.94349769015315244, 0.093485340951067822};
  } // namespace learned_score_weights
} // namespace pcl_frontier
// clang-format on
