/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file roc.h
 *  \brief Receiver operating characteristic of a score against a ground truth: the curve, its
 *  area and the best threshold by Youden's J (part of the pcl_frontier::sim library).
 */
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace pcl_frontier
{
  /** \brief One operating point: classify "score > threshold" as positive. */
  struct RocPoint
  {
    /** \brief The threshold (dimensionless, in the score's units). */
    double threshold = 0.0;
    /** \brief True positive rate TP / P. */
    double tpr = 0.0;
    /** \brief False positive rate FP / N. */
    double fpr = 0.0;
  };

  /** \brief A ROC curve. */
  struct RocCurve
  {
    /** \brief Operating points from (0, 0) (threshold above every score) to (1, 1), with fpr
      * and tpr non-decreasing and the threshold decreasing; one per distinct score. */
    std::vector<RocPoint> points;
    /** \brief Area under the curve (trapezoidal rule); 0.5 for a score without information. */
    double auc = 0.0;
    /** \brief The point that maximises Youden's J = tpr - fpr (the highest threshold on ties);
      * its threshold lies midway between two adjacent distinct scores. */
    RocPoint best;
    /** \brief Number of positive and negative samples. */
    std::size_t positives = 0, negatives = 0;
  };

  /** \brief The ROC of \a scores against \a labels (1 = positive). A NaN score counts as never
    * positive. Both vectors must have the same length; with no positive or no negative sample,
    * the curve is empty and auc is NaN. */
  RocCurve
  computeRoc (const std::vector<float>& scores, const std::vector<std::uint8_t>& labels);

  /** \brief At most \a count points of \a curve, evenly spread along its index, always keeping
    * the end points and the best point (for writing and plotting). */
  std::vector<RocPoint>
  thinRoc (const RocCurve& curve, std::size_t count);
} // namespace pcl_frontier
