/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file frontier_score_trainer.h
 *  \brief FrontierScoreTrainer: trains LearnedFrontierScore (class-balanced, L2-penalised
 *  logistic regression by Newton's method) and writes and reads its weights header (part of the
 *  pcl_frontier::sim library).
 */
#pragma once

#include <pcl_frontier/evaluation/learned_frontier_score.h>

#include <cstdint>
#include <string>
#include <vector>

namespace pcl_frontier
{
  /** \brief What one training run gives. */
  struct FrontierScoreTraining
  {
      /** \brief The model, its weights on the raw features. */
      LearnedFrontierScore model;
      /** \brief The penalised, class-weighted mean log-loss before the first Newton step and
        * after each one (non-increasing: each step is halved until the loss does not rise). */
      std::vector<double> loss;
      /** \brief Whether the last step was below the tolerance. */
      bool converged = false;
  };

  /** \brief FrontierScoreTrainer fits LearnedFrontierScore to labelled feature rows: each
    * feature is standardised with the rows' mean and standard deviation, the classes are weighted
    * to equal total weight, an L2 penalty (setPenalty) acts on the standardised weights but not
    * on the bias, and Newton's method with step halving runs from zero weights. Single threaded,
    * sums in row order: the same bits on every run.
    * \ingroup evaluation
    * \beyondmethod{based on L2-penalised logistic regression fitted by Newton's method} */
  class FrontierScoreTrainer
  {
    public:
      /** \brief Set the L2 penalty on the standardised weights (dimensionless, default 1e-3). */
      inline void
      setPenalty (double penalty)
      {
        penalty_ = penalty;
      }

      /** \brief Set the largest number of Newton steps (default 100). */
      inline void
      setMaxIterations (int iterations)
      {
        max_iterations_ = iterations;
      }

      /** \brief Set the tolerance on the largest standardised parameter change of a step
        * (default 1e-10). */
      inline void
      setTolerance (double tolerance)
      {
        tolerance_ = tolerance;
      }

      /** \brief Train on \a rows (their features) and \a labels (1 = frontier). Rows with a
        * non-finite feature are skipped. False (and a PCL_ERROR) when the sizes differ, a class
        * is missing, or a parameter is invalid. */
      bool
      train (const std::vector<LearnedScoreFeatures>& rows, const std::vector<std::uint8_t>& labels,
             FrontierScoreTraining& result) const;

      /** \brief The text of learned_frontier_score_weights.h for \a model (17 significant
        * digits, so that parseWeights() gives the same bits back). */
      static std::string
      formatWeights (const LearnedFrontierScore& model);

      /** \brief Read a model from the text formatWeights() writes; false when the text does not
        * hold a bias and kLearnedScoreFeatures finite weights. */
      static bool
      parseWeights (const std::string& text, LearnedFrontierScore& model);

    private:
      double penalty_ = 1e-3;
      int max_iterations_ = 100;
      double tolerance_ = 1e-10;
  };
} // namespace pcl_frontier
