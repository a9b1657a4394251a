/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file neighbourhood_statistics.h
 *  \brief The first and second moments of one local neighbourhood, and every quantity of the
 *  mean-vector method that derives from them: the plain score, the fitted plane, the distance of
 *  the test point from that plane and the score after projection onto it.
 *
 *  The estimator, the detector and the three false-positive filters all read the same
 *  neighbourhood; computing its moments once lets each of them decide without searching again.
 */
#pragma once

#include <pcl/common/centroid.h>
#include <pcl/common/eigen.h>
#include <pcl/common/point_tests.h>
#include <pcl/point_cloud.h>
#include <pcl/types.h>

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <limits>

namespace pcl_frontier
{
  /** \brief Moments of the points P_i within LNR of a test point P_t, kept relative to P_t so
    * that maps far from the origin (mine or UTM frames) lose no precision.
    *
    * With P_m the mean of the P_i, the method's quantities decompose along the normal n of the
    * plane fitted to the P_i (through P_m, normal = eigenvector of the smallest eigenvalue of the
    * covariance):
    *   P_t - P_m = (P_t - P_m)_tangential + ((P_t - P_m) . n) n
    * - score():          ||P_t - P_m|| / LNR                       (the method's eq. 2.3)
    * - projectedScore(): ||(P_t - P_m)_tangential|| / LNR          (mean vector test after
    *                     projecting the neighbourhood and P_t onto the fitted plane: the mean of
    *                     the projected points is the projection of P_m)
    * - planeDistance():  |(P_t - P_m) . n| in metres               (how far P_t leaves the plane)
    * so that score^2 = projectedScore^2 + (planeDistance / LNR)^2.
    */
  struct NeighbourhoodStatistics
  {
      /** \brief Number of neighbours N (P_t included when it is part of the search surface). */
      std::uint32_t neighbours = 0;
      /** \brief P_m - P_t, in metres. */
      Eigen::Vector3d mean_offset = Eigen::Vector3d::Zero ();
      /** \brief Covariance of the neighbours (population, divided by N), in square metres; only
        * filled when the statistics were computed with covariance. */
      Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero ();
      /** \brief Unit normal of the fitted plane; valid after fitPlane(). */
      Eigen::Vector3d normal = Eigen::Vector3d::Zero ();
      /** \brief Smallest eigenvalue of the covariance (the variance along the normal), after
        * fitPlane(). */
      double normal_variance = 0.0;
      /** \brief Whether fitPlane() has run. */
      bool plane_fitted = false;

      /** \brief ||P_t - P_m|| / radius. */
      inline double
      score (double radius) const
      {
        return (mean_offset.norm () / radius);
      }

      /** \brief Fit the plane (once): the normal is the eigenvector of the covariance's smallest
        * eigenvalue (pcl::eigen33). Needs the covariance. */
      inline void
      fitPlane ()
      {
        if (plane_fitted)
          return;
        plane_fitted = true;
        pcl::eigen33 (covariance, normal_variance, normal);
        const double length = normal.norm ();
        if (length > 0.0 && std::isfinite (length))
          normal /= length;
        else
          normal = Eigen::Vector3d::Zero ();
      }

      /** \brief |(P_t - P_m) . n|, in metres. Needs fitPlane(). */
      inline double
      planeDistance () const
      {
        return (std::abs (mean_offset.dot (normal)));
      }

      /** \brief The component of P_m - P_t in the fitted plane. Needs fitPlane(). */
      inline Eigen::Vector3d
      tangentialOffset () const
      {
        return (mean_offset - mean_offset.dot (normal) * normal);
      }

      /** \brief ||(P_t - P_m)_tangential|| / radius. Needs fitPlane(). */
      inline double
      projectedScore (double radius) const
      {
        return (tangentialOffset ().norm () / radius);
      }
  };

  /** \brief Set \a stats.neighbours and \a stats.mean_offset from the double sums of the
    * neighbours' coordinates: P_m = sum / N (a division per axis, as pcl::compute3DCentroid's
    * centroid /= N), then P_m - P_t. */
  template <typename PointT>
  inline void
  setNeighbourhoodMean (double sum_x, double sum_y, double sum_z, std::uint32_t count,
                        const PointT& query, NeighbourhoodStatistics& stats)
  {
    stats.neighbours = count;
    if (count == 0)
      return;
    const auto n = static_cast<double> (count);
    stats.mean_offset = Eigen::Vector3d (sum_x / n - static_cast<double> (query.x),
                                         sum_y / n - static_cast<double> (query.y),
                                         sum_z / n - static_cast<double> (query.z));
  }

  /** \brief Fill \a stats from the neighbours \a nn_indices (indices into \a surface) of the test
    * point \a query.
    * \param[in] surface the points \a nn_indices index
    * \param[in] nn_indices the neighbours of \a query
    * \param[in] query the test point P_t
    * \param[in] with_covariance also compute the covariance (needed for the plane quantities)
    * \param[out] stats the statistics of the neighbourhood
    *
    * The mean is the double sum of the float coordinates in the order of \a nn_indices, divided
    * by N (non-finite points skipped when the surface is not dense): the operations of
    * pcl::compute3DCentroid, written out so that the block path of search::CellHash can do the
    * same on its arrays (computeNeighbourhoodMean()) and give the same bits. It is the same
    * whether or not the covariance is wanted (so the plain score is the same bits in every mode);
    * the covariance is pcl::computeMeanAndCovarianceMatrix's, in double, which shifts by the
    * first neighbour and so stays accurate far from the origin.
    */
  template <typename PointT>
  inline void
  computeNeighbourhoodStatistics (const pcl::PointCloud<PointT>& surface,
                                  const pcl::Indices& nn_indices, const PointT& query,
                                  bool with_covariance, NeighbourhoodStatistics& stats)
  {
    stats = NeighbourhoodStatistics ();
    if (nn_indices.empty ())
      return;
    // The mean always comes from the same sum, with or without the covariance, so that the
    // plain score does not depend on which filters run.
    double sum_x = 0.0, sum_y = 0.0, sum_z = 0.0;
    std::uint32_t count = 0;
    if (surface.is_dense)
    {
      for (const auto index : nn_indices)
      {
        const PointT& p = surface[index];
        sum_x += p.x;
        sum_y += p.y;
        sum_z += p.z;
      }
      count = static_cast<std::uint32_t> (nn_indices.size ());
    }
    else
      for (const auto index : nn_indices)
      {
        const PointT& p = surface[index];
        if (!pcl::isFinite (p))
          continue;
        sum_x += p.x;
        sum_y += p.y;
        sum_z += p.z;
        ++count;
      }
    if (with_covariance && count > 0)
    {
      Eigen::Vector4d shifted_centroid;
      pcl::computeMeanAndCovarianceMatrix (surface, nn_indices, stats.covariance, shifted_centroid);
    }
    setNeighbourhoodMean (sum_x, sum_y, sum_z, count, query, stats);
  }

  /** \brief Fill \a stats, without the covariance, from \a count neighbours given as arrays:
    * neighbour k is at (x, y, z)[order[k]]. The coordinates are summed in double in the order
    * k = 0, 1, ... and divided by N, the operations of computeNeighbourhoodStatistics(), so the
    * result is the same bits as computeNeighbourhoodStatistics() on the same neighbours in the
    * same order (the block path of search::CellHash calls this without copying the neighbours
    * into a cloud). The coordinates must be finite. */
  template <typename PointT>
  inline void
  computeNeighbourhoodMean (const float* x, const float* y, const float* z,
                            const std::uint32_t* order, std::size_t count, const PointT& query,
                            NeighbourhoodStatistics& stats)
  {
    stats = NeighbourhoodStatistics ();
    double sum_x = 0.0, sum_y = 0.0, sum_z = 0.0;
    for (std::size_t k = 0; k < count; ++k)
    {
      const std::uint32_t j = order[k];
      sum_x += x[j];
      sum_y += y[j];
      sum_z += z[j];
    }
    setNeighbourhoodMean (sum_x, sum_y, sum_z, static_cast<std::uint32_t> (count), query, stats);
  }

  /** \brief Write a score into a FrontierScore-like point: score = ||offset|| / radius,
    * direction = -offset / ||offset|| (from P_m towards P_t), zero when offset is zero.
    * \param[out] out the point whose score and direction are set
    * \param[in] offset P_m - P_t (or its in-plane part), in metres
    * \param[in] neighbours the neighbour count N
    * \param[in] radius LNR, in metres */
  template <typename PointOutT>
  inline void
  setFrontierScore (PointOutT& out, const Eigen::Vector3d& offset, std::uint32_t neighbours,
                    double radius)
  {
    const double length = offset.norm ();
    out.score = static_cast<float> (length / radius);
    out.neighbours = neighbours;
    const Eigen::Vector3d direction =
      length > 0.0 ? Eigen::Vector3d (-offset / length) : Eigen::Vector3d::Zero ();
    out.direction_x = static_cast<float> (direction.x ());
    out.direction_y = static_cast<float> (direction.y ());
    out.direction_z = static_cast<float> (direction.z ());
  }

  /** \brief Mark a FrontierScore-like point as undefined: NaN score, no neighbours, zero
    * direction. */
  template <typename PointOutT>
  inline void
  setInvalidFrontierScore (PointOutT& out)
  {
    out.score = std::numeric_limits<float>::quiet_NaN ();
    out.neighbours = 0;
    out.direction_x = out.direction_y = out.direction_z = 0.0f;
  }
} // namespace pcl_frontier
