/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file frontier_confidence.h
 *  \brief The frontier confidence: one continuous score per point that combines what one LNR
 *  neighbourhood tells about an open edge (the projected mean vector, the area the neighbours
 *  cover against the disc their own density predicts, the anisotropy of their spread), and the
 *  scores of every point's neighbourhood (computeNeighbourhoodScores()). The research variants
 *  that did not win their selection rules (the rim-localised and the angular-gap confidence) are
 *  in the evaluation library, evaluation/confidence_variants.h.
 */
#pragma once

#include <pcl_frontier/common/neighbourhood_statistics.h>

#include <pcl/common/eigen.h>
#include <pcl/point_cloud.h>
#include <pcl/types.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace pcl_frontier
{
  /** \brief The parts of the frontier confidence, each an "edge evidence" scaled so that a point
    * inside a uniformly sampled plane gives 0 and a point on a straight open edge of it (its
    * neighbourhood a half disc of radius LNR) gives 1; larger values are possible (corners, ends,
    * isolated points).
    *
    * With lambda_0 <= lambda_1 <= lambda_2 the eigenvalues of the neighbours' covariance and
    * R = LNR, for a uniform disc lambda_1 = lambda_2 = R^2 / 4; for a half disc the mean moves by
    * 4 R / (3 pi) and the variance across the edge drops to R^2 (1/4 - 16 / (9 pi^2)).
    */
  struct FrontierConfidenceParts
  {
      /** \brief Projected score / (4 / (3 pi)): the in-plane mean vector against a half disc's. */
      double projected = 0.0;
      /** \brief (1 - coverage) / (1 - coverage of a half disc), coverage = 4 sqrt(lambda_1
        * lambda_2) / R^2: the area the neighbours spread over (a uniform ellipse's area is
        * 4 pi sqrt(lambda_1 lambda_2)) against the full disc pi R^2. Equivalently, the neighbour
        * count N against the count N_full = pi R^2 rho that the neighbourhood's own density
        * rho = N / area predicts for a full disc; it does not depend on the sampling density, so
        * it stays right where a depth sensor's points thin out with range. */
      double missing_area = 0.0;
      /** \brief (1 - lambda_1 / lambda_2) / (1 - lambda_1 / lambda_2 of a half disc): how much
        * narrower the spread is across the edge than along it. */
      double anisotropy = 0.0;
  };

  /** \brief The projected score of an ideal half disc, 4 / (3 pi). */
  constexpr double kHalfDiscScore = 4.0 / (3.0 * M_PI);
  /** \brief Variance across a half disc's straight edge, in units of R^2: 1/4 - 16 / (9 pi^2). */
  constexpr double kHalfDiscAcrossVariance = 0.25 - 16.0 / (9.0 * M_PI * M_PI);

  /** \brief The parts of the confidence of one neighbourhood. Needs the covariance; fits the
    * plane in place.
    * \param[in,out] stats the neighbourhood's statistics, computed with the covariance
    * \param[in] radius LNR, in metres */
  inline FrontierConfidenceParts
  frontierConfidenceParts (NeighbourhoodStatistics& stats, double radius)
  {
    FrontierConfidenceParts parts;
    stats.fitPlane ();
    Eigen::Matrix3d vectors;
    Eigen::Vector3d values;
    pcl::eigen33 (stats.covariance, vectors, values); // ascending
    const double l1 = std::max (values[1], 0.0), l2 = std::max (values[2], 0.0);
    const double r2 = radius * radius;
    const double half_coverage = 4.0 * std::sqrt (0.25 * kHalfDiscAcrossVariance);
    const double coverage = std::min (1.0, 4.0 * std::sqrt (l1 * l2) / r2);
    const double half_ratio = kHalfDiscAcrossVariance / 0.25;
    const double ratio = l2 > 0.0 ? l1 / l2 : 0.0;
    parts.projected = stats.projectedScore (radius) / kHalfDiscScore;
    parts.missing_area = (1.0 - coverage) / (1.0 - half_coverage);
    parts.anisotropy = (1.0 - ratio) / (1.0 - half_ratio);
    return (parts);
  }

  /** \brief The frontier confidence of one neighbourhood: the mean of the three parts of
    * FrontierConfidenceParts (0 for a point inside a plane, 1 on a straight open edge), so that
    * one weak cue (a noisy mean vector, a thin spread along a crease) does not decide alone
    * (doc/real_scans.md). Needs the covariance; fits the plane in place.
    * \param[in,out] stats the neighbourhood's statistics, computed with the covariance
    * \param[in] radius LNR, in metres */
  inline double
  frontierConfidence (NeighbourhoodStatistics& stats, double radius)
  {
    if (stats.neighbours == 0)
      return (std::numeric_limits<double>::quiet_NaN ());
    const FrontierConfidenceParts parts = frontierConfidenceParts (stats, radius);
    return ((parts.projected + parts.missing_area + parts.anisotropy) / 3.0);
  }

  /** \brief Every score of one point that its LNR neighbourhood gives (NaN scores and zero
    * neighbours for a non-finite point). */
  struct NeighbourhoodScores
  {
      /** \brief The plain score ||P_t - P_m|| / LNR. */
      float score = std::numeric_limits<float>::quiet_NaN ();
      /** \brief The plane-projected score (NeighbourhoodStatistics::projectedScore). */
      float projected_score = std::numeric_limits<float>::quiet_NaN ();
      /** \brief frontierConfidence(). */
      float confidence = std::numeric_limits<float>::quiet_NaN ();
      /** \brief The confidence's parts. */
      FrontierConfidenceParts parts;
      /** \brief Neighbour count N (the point included). */
      std::uint32_t neighbours = 0;
  };

  /** \brief The NeighbourhoodScores of one neighbourhood of \a stats.neighbours > 0 points.
    * Needs the covariance; fits the plane in place.
    * \param[in,out] stats the neighbourhood's statistics, computed with the covariance
    * \param[in] radius LNR, in metres */
  inline NeighbourhoodScores
  scoreNeighbourhood (NeighbourhoodStatistics& stats, double radius)
  {
    NeighbourhoodScores out;
    out.neighbours = stats.neighbours;
    out.score = static_cast<float> (stats.score (radius));
    out.confidence = static_cast<float> (frontierConfidence (stats, radius));
    out.parts = frontierConfidenceParts (stats, radius);
    out.projected_score = static_cast<float> (stats.projectedScore (radius));
    return (out);
  }

  /** \brief The NeighbourhoodScores of every point of \a cloud within LNR \a radius (the
    * neighbourhood loop of search/neighbourhood_loop.h over a search::CellHash of one-LNR cells:
    * the neighbour set of pcl::search::KdTree, neighbours in the canonical order of
    * neighbour_order.h, as FrontierFilter computes them), in cloud order; OpenMP over
    * \a threads (0: all cores), the same result for every thread count. Empty and a PCL_ERROR
    * when the radius is not positive or memory runs out.
    * \param[in] cloud the points scored, also the search surface
    * \param[in] radius LNR, in metres
    * \param[in] threads OpenMP threads (0: all cores)
    * \param[out] scores one entry per point of \a cloud, in cloud order */
  template <typename PointT>
  void
  computeNeighbourhoodScores (const typename pcl::PointCloud<PointT>::ConstPtr& cloud,
                              double radius, unsigned int threads,
                              std::vector<NeighbourhoodScores>& scores);
} // namespace pcl_frontier

#ifdef PCL_NO_PRECOMPILE
#include <pcl_frontier/features/impl/frontier_confidence.hpp>
#endif
