/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file frontier_decision.h
 *  \brief FrontierDecision: which score makes a point a frontier candidate.
 */
#pragma once

namespace pcl_frontier
{
  /** \brief Which score a FrontierFilter (FrontierDetection) compares with its threshold. */
  enum class FrontierDecision
  {
    /** The plain score ||P_t - P_m|| / LNR against T (the method's test; the default). */
    PlainScore,
    /** frontierConfidence() (features/frontier_confidence.h) against the confidence threshold
      * (default kDefaultConfidenceThreshold). */
    Confidence
  };

  /** \brief The default threshold of the confidence: 0.5, halfway between the confidence of an
    * ideal interior point (0) and of an ideal straight open edge (1). */
  constexpr double kDefaultConfidenceThreshold = 0.5;
} // namespace pcl_frontier
