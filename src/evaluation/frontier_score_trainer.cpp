/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/evaluation/frontier_score_trainer.h>

#include <pcl/console/print.h>

#include <Eigen/Dense>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace
{
  constexpr int kDims = static_cast<int> (pcl_frontier::kLearnedScoreFeatures);
  using Vector = Eigen::Matrix<double, kDims + 1, 1>;
  using Matrix = Eigen::Matrix<double, kDims + 1, kDims + 1>;

  /** Standardised rows with a leading 1 (the bias), their labels and class weights. */
  struct Design
  {
      std::vector<Vector> x;
      std::vector<double> y, w;
      pcl_frontier::LearnedScoreFeatures mean{}, scale{};
  };

  bool
  finiteRow (const pcl_frontier::LearnedScoreFeatures& row)
  {
    for (const double v : row)
      if (!std::isfinite (v))
        return (false);
    return (true);
  }

  void
  buildDesign (const std::vector<pcl_frontier::LearnedScoreFeatures>& rows,
               const std::vector<std::uint8_t>& labels, std::size_t positives,
               std::size_t negatives, Design& d)
  {
    const double n = static_cast<double> (positives + negatives);
    for (std::size_t i = 0; i < rows.size (); ++i)
      if (finiteRow (rows[i]))
        for (int k = 0; k < kDims; ++k)
          d.mean[k] += rows[i][k] / n;
    for (std::size_t i = 0; i < rows.size (); ++i)
      if (finiteRow (rows[i]))
        for (int k = 0; k < kDims; ++k)
          d.scale[k] += (rows[i][k] - d.mean[k]) * (rows[i][k] - d.mean[k]) / n;
    for (int k = 0; k < kDims; ++k)
      d.scale[k] = d.scale[k] > 0.0 ? std::sqrt (d.scale[k]) : 1.0;
    for (std::size_t i = 0; i < rows.size (); ++i)
    {
      if (!finiteRow (rows[i]))
        continue;
      Vector v;
      v[0] = 1.0;
      for (int k = 0; k < kDims; ++k)
        v[k + 1] = (rows[i][k] - d.mean[k]) / d.scale[k];
      d.x.push_back (v);
      const bool positive = labels[i] != 0;
      d.y.push_back (positive ? 1.0 : 0.0);
      d.w.push_back (0.5 / static_cast<double> (positive ? positives : negatives));
    }
  }

  /** log (1 + exp (z)) without overflow. */
  double
  softplus (double z)
  {
    return (z > 0.0 ? z + std::log1p (std::exp (-z)) : std::log1p (std::exp (z)));
  }

  double
  loss (const Design& d, const Vector& beta, double penalty)
  {
    double sum = 0.0;
    for (std::size_t i = 0; i < d.x.size (); ++i)
    {
      const double z = d.x[i].dot (beta);
      sum += d.w[i] * (softplus (z) - d.y[i] * z);
    }
    return (sum + 0.5 * penalty * beta.tail<kDims> ().squaredNorm ());
  }
} // namespace

bool
pcl_frontier::FrontierScoreTrainer::train (const std::vector<LearnedScoreFeatures>& rows,
                                           const std::vector<std::uint8_t>& labels,
                                           FrontierScoreTraining& result) const
{
  result = FrontierScoreTraining ();
  if (rows.size () != labels.size () || !(penalty_ > 0.0) || !std::isfinite (penalty_) ||
      max_iterations_ < 1 || !(tolerance_ > 0.0))
  {
    PCL_ERROR ("[pcl_frontier::FrontierScoreTrainer::train] Invalid input: %zu rows, %zu labels, "
               "penalty %g, %d iterations, tolerance %g.\n",
               rows.size (), labels.size (), penalty_, max_iterations_, tolerance_);
    return (false);
  }
  std::size_t positives = 0, negatives = 0;
  for (std::size_t i = 0; i < rows.size (); ++i)
    if (finiteRow (rows[i]))
      ++(labels[i] ? positives : negatives);
  if (positives == 0 || negatives == 0)
  {
    PCL_ERROR ("[pcl_frontier::FrontierScoreTrainer::train] Both classes are needed: %zu "
               "frontier and %zu interior rows.\n",
               positives, negatives);
    return (false);
  }
  Design d;
  buildDesign (rows, labels, positives, negatives, d);
  Vector beta = Vector::Zero ();
  double current = loss (d, beta, penalty_);
  result.loss.push_back (current);
  for (int iteration = 0; iteration < max_iterations_ && !result.converged; ++iteration)
  {
    Vector gradient = Vector::Zero ();
    Matrix hessian = Matrix::Zero ();
    for (std::size_t i = 0; i < d.x.size (); ++i)
    {
      const double p = 1.0 / (1.0 + std::exp (-d.x[i].dot (beta)));
      gradient += d.w[i] * (p - d.y[i]) * d.x[i];
      hessian += (d.w[i] * p * (1.0 - p)) * (d.x[i] * d.x[i].transpose ());
    }
    gradient.tail<kDims> () += penalty_ * beta.tail<kDims> ();
    hessian.bottomRightCorner<kDims, kDims> () +=
      penalty_ * Matrix::Identity ().bottomRightCorner<kDims, kDims> ();
    Vector step = hessian.ldlt ().solve (gradient);
    double next = loss (d, beta - step, penalty_);
    for (int halving = 0; halving < 30 && !(next <= current); ++halving)
    {
      step *= 0.5;
      next = loss (d, beta - step, penalty_);
    }
    if (!(next <= current))
      break;
    beta -= step;
    current = next;
    result.loss.push_back (current);
    result.converged = step.cwiseAbs ().maxCoeff () < tolerance_;
  }
  // Back to the raw features: z = b0 + sum_k b_k (x_k - mean_k) / scale_k.
  LearnedScoreFeatures weights{};
  double bias = beta[0];
  for (int k = 0; k < kDims; ++k)
  {
    weights[k] = beta[k + 1] / d.scale[k];
    bias -= weights[k] * d.mean[k];
  }
  result.model = LearnedFrontierScore (weights, bias);
  return (true);
}

std::string
pcl_frontier::FrontierScoreTrainer::formatWeights (const LearnedFrontierScore& model)
{
  std::ostringstream out;
  char number[40];
  out << "/*\n * pcl_frontier: exploration frontiers on sparse point-cloud maps.\n"
         " * SPDX-License-Identifier: BSD-3-Clause\n */\n"
         "/** \\file learned_frontier_score_weights.h\n"
         " *  \\brief The weights of LearnedFrontierScore, written by "
         "tools/analysis/train_frontier_score\n"
         " *  (doc/real_scans.md, \"A learned score\"); do not edit by hand.\n */\n"
         "#pragma once\n\n// clang-format off\nnamespace pcl_frontier\n{\n  namespace "
         "learned_score_weights\n  {\n"
         "    /** \\brief Bias of the logit. */\n";
  std::snprintf (number, sizeof (number), "%.17g", model.getBias ());
  out << "    constexpr double kBias = " << number << ";\n"
      << "    /** \\brief Weight of each feature of learnedScoreFeatures(), in its order. */\n"
      << "    constexpr double kWeights[" << kLearnedScoreFeatures << "] = {";
  for (std::size_t k = 0; k < kLearnedScoreFeatures; ++k)
  {
    std::snprintf (number, sizeof (number), "%.17g", model.getWeights ()[k]);
    out << (k ? ", " : "") << number;
  }
  out << "};\n  } // namespace learned_score_weights\n} // namespace pcl_frontier\n// clang-format "
         "on\n";
  return (out.str ());
}

bool
pcl_frontier::FrontierScoreTrainer::parseWeights (const std::string& text,
                                                  LearnedFrontierScore& model)
{
  const std::size_t bias_at = text.find ("kBias = ");
  const std::size_t weights_at = text.find ("kWeights[");
  if (bias_at == std::string::npos || weights_at == std::string::npos)
    return (false);
  char* end = nullptr;
  const double bias = std::strtod (text.c_str () + bias_at + 8, &end);
  if (end == text.c_str () + bias_at + 8 || !std::isfinite (bias))
    return (false);
  const std::size_t open = text.find ('{', weights_at);
  if (open == std::string::npos)
    return (false);
  LearnedScoreFeatures weights{};
  const char* cursor = text.c_str () + open + 1;
  for (std::size_t k = 0; k < kLearnedScoreFeatures; ++k)
  {
    weights[k] = std::strtod (cursor, &end);
    if (end == cursor || !std::isfinite (weights[k]))
      return (false);
    cursor = end;
    while (*cursor == ',' || *cursor == ' ')
      ++cursor;
  }
  if (*cursor != '}')
    return (false);
  model = LearnedFrontierScore (weights, bias);
  return (true);
}
