/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file learned_frontier_score.h
 *  \brief LearnedFrontierScore: a logistic model of the features one LNR neighbourhood gives
 *  (the plain score, the confidence's parts, the angular gap, openAhead(), the neighbour count),
 *  its weights trained on simulated organized scans and compiled in. A research score that did
 *  not win its selection rule (doc/real_scans.md, "A learned score"): the organized study and
 *  tools/analysis use it; no detector decides with it.
 */
#pragma once

#include <pcl_frontier/evaluation/confidence_variants.h>
#include <pcl_frontier/evaluation/learned_frontier_score_weights.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

namespace pcl_frontier
{
  /** \brief Number of features of the learned score. */
  constexpr std::size_t kLearnedScoreFeatures = 7;

  /** \brief The features of one point, in the order of the weights. */
  using LearnedScoreFeatures = std::array<double, kLearnedScoreFeatures>;

  /** \brief The threshold of the learned score's probability that calls a point a frontier:
    * 0.5, the decision of a model trained with both classes weighted equally (logit 0). */
  constexpr double kDefaultLearnedThreshold = 0.5;

  /** \brief The features of one point from its ConfidenceVariantScores
    * (computeConfidenceVariantScores()): the plain score, the parts projected, missing_area and
    * anisotropy, angular_gap, open_ahead (0 or 1) and ln N. */
  inline LearnedScoreFeatures
  learnedScoreFeatures (const ConfidenceVariantScores& s)
  {
    return {static_cast<double> (s.score),
            s.parts.projected,
            s.parts.missing_area,
            s.parts.anisotropy,
            s.angular_gap,
            s.open_ahead ? 1.0 : 0.0,
            std::log (static_cast<double> (s.neighbours))};
  }

  /** \brief LearnedFrontierScore is a logistic model of learnedScoreFeatures(): probability
    * 1 / (1 + exp (-(bias + w . x))) that a point is a frontier. The default-constructed model
    * holds the weights of learned_frontier_score_weights.h, trained on simulated organized scans
    * with tools/analysis/train_frontier_score (doc/real_scans.md, "A learned score").
    * \ingroup evaluation
    * \beyondmethod{the project's own research score (a logistic model)} */
  class LearnedFrontierScore
  {
    public:
      /** \brief The compiled-in model. */
      LearnedFrontierScore () : bias_ (learned_score_weights::kBias)
      {
        for (std::size_t k = 0; k < kLearnedScoreFeatures; ++k)
          weights_[k] = learned_score_weights::kWeights[k];
      }

      /** \brief A model with \a weights (one per feature, on the raw features) and \a bias. */
      LearnedFrontierScore (const LearnedScoreFeatures& weights, double bias)
        : weights_ (weights), bias_ (bias)
      {
      }

      /** \brief The logit bias + w . x (NaN when a feature is not finite). */
      inline double
      logit (const LearnedScoreFeatures& x) const
      {
        double z = bias_;
        for (std::size_t k = 0; k < kLearnedScoreFeatures; ++k)
          z += weights_[k] * x[k];
        return (std::isfinite (z) ? z : std::numeric_limits<double>::quiet_NaN ());
      }

      /** \brief The probability 1 / (1 + exp (-logit)), in [0, 1]. */
      inline double
      probability (const LearnedScoreFeatures& x) const
      {
        return (1.0 / (1.0 + std::exp (-logit (x))));
      }

      /** \brief The weights, one per feature. */
      inline const LearnedScoreFeatures&
      getWeights () const
      {
        return (weights_);
      }

      /** \brief The bias. */
      inline double
      getBias () const
      {
        return (bias_);
      }

    private:
      LearnedScoreFeatures weights_{};
      double bias_ = 0.0;
  };
} // namespace pcl_frontier
