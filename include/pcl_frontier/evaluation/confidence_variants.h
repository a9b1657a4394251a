/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file confidence_variants.h
 *  \brief Research variants of the frontier confidence (features/frontier_confidence.h) that
 *  did not win their selection rules and are not part of the supported core: the rim-localised
 *  confidence (openAhead(), rimConfidence()), the confidence with the neighbours' angular gap
 *  (angularGap(), gapConfidence()), and their scores of every point
 *  (computeConfidenceVariantScores()). The organized study and tools/analysis report them
 *  (doc/real_scans.md).
 */
#pragma once

#include <pcl_frontier/common/neighbourhood_statistics.h>
#include <pcl_frontier/features/frontier_confidence.h>

#include <pcl/common/point_tests.h>
#include <pcl/point_cloud.h>
#include <pcl/types.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace pcl_frontier
{
  /** \brief What the rim-localised confidence adds to the confidence of a point that faces
    * unobserved space (openAhead()): 1, the confidence of an ideal straight open edge, so that
    * such a point ranks as if one more straight edge's evidence spoke for it. */
  constexpr double kRimBonus = 1.0;

  /** \brief Whether the point \a query faces unobserved space: no neighbour lies ahead of it
    * along its in-plane outward direction d (the unit vector of P_m -> P_t projected into the
    * fitted plane, -tangentialOffset() normalised).
    *
    * A neighbour P_j, offset o = P_j - P_t, o_t its part in the fitted plane, lies ahead when
    * a = o . d > MPD / 2 and a >= |o_t| cos 45 deg: at least half a sampling step ahead (so
    * that neighbours along the rim, a about 0, never count) and within the sector of +-45 deg
    * around d measured in the plane (half the angle between two of the 8 grid directions, as
    * Canny's non-maximum suppression looks along the gradient; measured in the plane so that at
    * a crease, where the fitted plane is tilted between the two faces, the neighbours on the
    * faces still count). Inside a surface sampled at MPD some neighbour always lies there; on
    * the outermost row of an open edge none does; one row inside it, the outermost row does.
    * The constants are the sampling's (MPD, 1/2, 45 deg), not fitted (doc/real_scans.md,
    * "Rim localisation").
    * \param[in] surface the cloud the neighbours index
    * \param[in] nn_indices the LNR neighbours of \a query (non-finite ones are skipped)
    * \param[in] query the test point P_t
    * \param[in] stats its NeighbourhoodStatistics, with the plane fitted (fitPlane())
    * \param[in] min_point_distance MPD, in metres
    * \return false when d is undefined (P_m - P_t has no in-plane part) or the plane is not
    * fitted */
  template <typename PointT>
  inline bool
  openAhead (const pcl::PointCloud<PointT>& surface, const pcl::Indices& nn_indices,
             const PointT& query, const NeighbourhoodStatistics& stats, double min_point_distance)
  {
    if (!stats.plane_fitted)
      return (false);
    const Eigen::Vector3d tangential = stats.tangentialOffset ();
    const double length = tangential.norm ();
    if (!(length > 0.0) || !std::isfinite (length))
      return (false);
    const Eigen::Vector3d d = -tangential / length;
    const Eigen::Vector3d& n = stats.normal;
    const double half_step = 0.5 * min_point_distance, cos45 = std::sqrt (0.5);
    const Eigen::Vector3d origin (query.x, query.y, query.z);
    for (const auto index : nn_indices)
    {
      const PointT& p = surface[index];
      if (!pcl::isXYZFinite (p))
        continue;
      const Eigen::Vector3d o = Eigen::Vector3d (p.x, p.y, p.z) - origin;
      const double along = o.dot (d);
      if (along > half_step && along >= cos45 * (o - o.dot (n) * n).norm ())
        return (false);
    }
    return (true);
  }

  /** \brief The rim-localised confidence: \a confidence + kRimBonus when the point faces
    * unobserved space (openAhead()), \a confidence otherwise. It ranks the outermost row of a
    * rim above the row one step inside it, which the confidence alone scores about as high
    * (doc/real_scans.md, "Why BoundaryEstimation leads"). */
  inline double
  rimConfidence (double confidence, bool open_ahead)
  {
    return (open_ahead ? confidence + kRimBonus : confidence);
  }

  /** \brief The angular gap of a point that has fewer than 2 neighbours with a direction in the
    * fitted plane: 2, the full circle in units of pi (nothing is seen around it). */
  constexpr double kAngularGapNoDirections = 2.0;

  /** \brief The largest angle between consecutive directions of the neighbours around the point
    * \a query, in units of pi (so in [0, 2]): the offsets o = P_j - P_t are projected into the
    * fitted plane (NeighbourhoodStatistics::normal), their directions sorted by atan2, and the
    * largest difference of consecutive ones, the wrap-around included, is divided by pi.
    *
    * It is PCL's BoundaryEstimation test (the largest gap) as a continuous part, on the
    * project's fitted plane instead of a separate normal estimation. It depends on the
    * neighbours' directions only, not on their distances, so it does not change where the
    * sampling is stretched (surfaces seen obliquely) or line-shaped. An ideal straight open edge
    * (a half disc of neighbours) gives 1, a 90 deg corner 1.5, a line of samples through the
    * point 1 (an exactly straight one has no fitted plane: kAngularGapNoDirections), its end 2,
    * an interior of N evenly spread neighbours 2 / N. Neighbours whose projected offset
    * is at most 1e-6 of the longest projected offset of the neighbourhood (the point itself,
    * duplicates, a neighbour straight along the normal) have no direction and are skipped;
    * non-finite neighbours too. No parameter (doc/real_scans.md, "Angular gap").
    * \param[in] surface the cloud the neighbours index
    * \param[in] nn_indices the LNR neighbours of \a query
    * \param[in] query the test point P_t
    * \param[in] stats its NeighbourhoodStatistics, with the plane fitted (fitPlane())
    * \return kAngularGapNoDirections when fewer than 2 neighbours have a direction, or when the
    * plane is not fitted or its normal is undefined */
  template <typename PointT>
  inline double
  angularGap (const pcl::PointCloud<PointT>& surface, const pcl::Indices& nn_indices,
              const PointT& query, const NeighbourhoodStatistics& stats)
  {
    const Eigen::Vector3d& n = stats.normal;
    if (!stats.plane_fitted || !(n.squaredNorm () > 0.0))
      return (kAngularGapNoDirections);
    const Eigen::Vector3d u = n.unitOrthogonal (), v = n.cross (u);
    const Eigen::Vector3d origin (query.x, query.y, query.z);
    std::vector<double> angles, lengths;
    angles.reserve (nn_indices.size ());
    lengths.reserve (nn_indices.size ());
    double longest = 0.0;
    for (const auto index : nn_indices)
    {
      const PointT& p = surface[index];
      if (!pcl::isXYZFinite (p))
        continue;
      const Eigen::Vector3d o = Eigen::Vector3d (p.x, p.y, p.z) - origin;
      const double x = o.dot (u), y = o.dot (v);
      const double length = std::hypot (x, y);
      longest = std::max (longest, length);
      angles.push_back (std::atan2 (y, x));
      lengths.push_back (length);
    }
    std::size_t usable = 0;
    for (std::size_t k = 0; k < angles.size (); ++k)
      if (lengths[k] > 1e-6 * longest)
        angles[usable++] = angles[k];
    angles.resize (usable);
    if (usable < 2)
      return (kAngularGapNoDirections);
    std::sort (angles.begin (), angles.end ());
    double largest = 2.0 * M_PI - (angles.back () - angles.front ());
    for (std::size_t k = 1; k < usable; ++k)
      largest = std::max (largest, angles[k] - angles[k - 1]);
    return (largest / M_PI);
  }

  /** \brief The gap confidence: the mean of the confidence's three parts and angularGap(), plus
    * kRimBonus when the point faces unobserved space (openAhead()), as rimConfidence() adds it.
    * Like the confidence it is 0 inside a uniformly sampled plane and 1 on a straight open edge
    * (before the bonus). The fourth part weighs the neighbours' directions beside their moments,
    * where the moments misjudge stretched or line-shaped neighbourhoods of a depth scan
    * (doc/real_scans.md, "Angular gap").
    * \param[in] parts the confidence's parts (frontierConfidenceParts())
    * \param[in] angular_gap angularGap(), in units of pi
    * \param[in] open_ahead openAhead() */
  inline double
  gapConfidence (const FrontierConfidenceParts& parts, double angular_gap, bool open_ahead)
  {
    return (rimConfidence (
      (parts.projected + parts.missing_area + parts.anisotropy + angular_gap) / 4.0, open_ahead));
  }

  /** \brief The NeighbourhoodScores of one point and the research variants of its confidence,
    * from the same neighbourhood (NaN scores, zero neighbours and open_ahead false for a
    * non-finite point).
    * \ingroup evaluation
    * \beyondmethod{the project's own research variants of the confidence} */
  struct ConfidenceVariantScores : NeighbourhoodScores
  {
      /** \brief openAhead(): no neighbour ahead along the in-plane outward direction. */
      bool open_ahead = false;
      /** \brief rimConfidence() of the stored confidence and #open_ahead. */
      float confidence_rim = std::numeric_limits<float>::quiet_NaN ();
      /** \brief angularGap(), in units of pi. */
      double angular_gap = std::numeric_limits<double>::quiet_NaN ();
      /** \brief gapConfidence() of the parts, #angular_gap and #open_ahead. */
      float confidence_gap = std::numeric_limits<float>::quiet_NaN ();
  };

  /** \brief The ConfidenceVariantScores of every point of \a cloud within LNR \a radius: the
    * NeighbourhoodScores exactly as computeNeighbourhoodScores() gives them, and the variants
    * from the same neighbourhoods (the neighbourhood loop of search/neighbourhood_loop.h over a
    * search::CellHash of one-LNR cells, neighbours in the canonical order; these need the
    * neighbours themselves, so the loop runs one radiusSearch() per point), in cloud order;
    * OpenMP over \a threads, the same result for every thread count. Empty and a PCL_ERROR when
    * the radius is not positive, MPD is not in (0, LNR) or memory runs out.
    * \param[in] cloud the points scored, also the search surface
    * \param[in] radius LNR, in metres
    * \param[in] min_point_distance MPD, in metres
    * \param[in] threads OpenMP threads (0: all cores)
    * \param[out] scores one entry per point of \a cloud, in cloud order */
  template <typename PointT>
  void
  computeConfidenceVariantScores (const typename pcl::PointCloud<PointT>::ConstPtr& cloud,
                                  double radius, double min_point_distance, unsigned int threads,
                                  std::vector<ConfidenceVariantScores>& scores);
} // namespace pcl_frontier

#ifdef PCL_NO_PRECOMPILE
#include <pcl_frontier/evaluation/impl/confidence_variants.hpp>
#endif
