/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file roc.h
 *  \brief Receiver operating characteristic of a score against a ground truth: the curve, its
 *  area, the best threshold by Youden's J, and the precision-recall curve with its average
 *  precision (part of the pcl_frontier::sim library).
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
      /** \brief Average precision, the area under the precision-recall curve as the step sum
        * AP = sum_k (R_k - R_{k-1}) P_k over the distinct thresholds k in decreasing order (R_0 = 0;
        * R_k recall TP / P and P_k precision TP / (TP + FP) of "score >= s_k"; tied scores are
        * one threshold, so a tie group counts at the precision of the whole group). The NaN tail
        * enters only at the curve's closing point, where everything is positive, as in the ROC.
        * 1 for a perfect ranking; about the positive fraction P / (P + N) for a random one; NaN
        * when the curve is empty. Not interpolated: no precision is taken from a lower threshold. */
      double average_precision = 0.0;
  };

  /** \brief One point of a precision-recall curve. */
  struct PrPoint
  {
      /** \brief The threshold, as in RocPoint (the score's units, or a sweep's parameter). */
      double threshold = 0.0;
      /** \brief Recall TP / P (the true positive rate). */
      double recall = 0.0;
      /** \brief Precision TP / (TP + FP). */
      double precision = 0.0;
  };

  /** \brief The ROC of \a scores against \a labels (1 = positive). A NaN score counts as never
    * positive. Both vectors must have the same length; with no positive or no negative sample,
    * the curve is empty and auc and average_precision are NaN. */
  RocCurve
  computeRoc (const std::vector<float>& scores, const std::vector<std::uint8_t>& labels);

  /** \brief The precision-recall points of ROC operating points \a points (in order of
    * non-decreasing tpr and fpr, as computeRoc gives them or a sweep of nested binary labellings
    * sorted so), with \a positives and \a negatives samples: TP = tpr P, FP = fpr N, one PR
    * point per operating point that labels at least one sample positive (precision is undefined
    * at TP + FP = 0). */
  std::vector<PrPoint>
  precisionRecall (const std::vector<RocPoint>& points, std::size_t positives,
                   std::size_t negatives);

  /** \brief The step-sum average precision sum_k (R_k - R_{k-1}) P_k over the PR points of
    * \a points (see precisionRecall; R_0 = 0), each operating point one threshold: the same
    * definition as RocCurve::average_precision, for the operating points of a sweep (e.g. a
    * detector's parameter). NaN when \a positives or \a negatives is 0. For computeRoc's own
    * points it equals the curve's average_precision up to rounding. */
  double
  averagePrecision (const std::vector<RocPoint>& points, std::size_t positives,
                    std::size_t negatives);

  /** \brief The ROC of a sweep of binary labellings (e.g. a detector's parameter), one operating
    * point each in \a points, of \a positives and \a negatives samples: the points closed by
    * (0, 0) and (1, 1) and sorted by fpr, then tpr; the trapezoidal area; the best point by
    * Youden's J (the first of equal ones in that order); the average precision as
    * averagePrecision() gives it, the closing point (everything positive) at the precision
    * P / (P + N). */
  RocCurve
  computeSweptRoc (std::vector<RocPoint> points, std::size_t positives, std::size_t negatives);

  /** \brief At most \a count points of \a curve, evenly spread along its index, always keeping
    * the end points and the best point (for writing and plotting). */
  std::vector<RocPoint>
  thinRoc (const RocCurve& curve, std::size_t count);
} // namespace pcl_frontier
