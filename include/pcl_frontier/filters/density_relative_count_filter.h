/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file density_relative_count_filter.h
 *  \brief DensityRelativeCountFilter: the neighbour count test measured against the density the
 *  neighbourhood itself shows, for maps whose density varies (depth sensors thin out with range).
 */
#pragma once

#include <pcl_frontier/filters/frontier_filter.h>

namespace pcl_frontier
{
  /** \brief DensityRelativeCountFilter is NeighbourCountFilter without its uniform-density
    * assumption. NeighbourCountFilter compares the count N with half the disc at the density
    * 1 / MPD^2; a depth sensor's points thin out with range, so far away every point looks like
    * a frontier and near a camera none does. This filter estimates the density from the
    * neighbourhood itself, rho = N / A with A = 4 pi sqrt(lambda_1 lambda_2) the area of the
    * uniform ellipse that has the neighbours' in-plane covariance, predicts the count of a full
    * disc N_full = rho pi LNR^2, and keeps the candidate when N <= f N_full, f = the count
    * fraction (default 0.75: midway between a half disc, 0.53, and a full disc, 1).
    * N / N_full = 4 sqrt(lambda_1 lambda_2) / LNR^2 does not depend on the density at all.
    *
    * It needs the covariance (one 3 x 3 eigen decomposition per candidate, no extra search).
    * \ingroup filters
    */
  template <typename PointT>
  class DensityRelativeCountFilter : public FrontierFilter<PointT>
  {
    public:
      using Ptr = pcl::shared_ptr<DensityRelativeCountFilter<PointT> >;
      using ConstPtr = pcl::shared_ptr<const DensityRelativeCountFilter<PointT> >;

      /** \brief Constructor.
        * \param[in] extract_removed_indices whether the removed indices are kept (default false)
        */
      explicit DensityRelativeCountFilter (bool extract_removed_indices = false)
        : FrontierFilter<PointT> (extract_removed_indices)
      {
        filter_name_ = "DensityRelativeCountFilter";
      }

      /** \brief Set the count fraction f in (0, 1]: a candidate is kept when its count is at most
        * f times the count of a full disc at its own density (dimensionless, default 0.75). */
      inline void
      setCountFraction (double fraction)
      {
        count_fraction_ = fraction;
      }

      /** \brief Get the count fraction f. */
      inline double
      getCountFraction () const
      {
        return (count_fraction_);
      }

      /** \brief N / N_full = 4 sqrt(lambda_1 lambda_2) / LNR^2 of a neighbourhood (clamped to
        * [0, 1]); needs the covariance. */
      static double
      countRatio (const NeighbourhoodStatistics& stats, double radius);

      /** \brief True: the density estimate needs the covariance. */
      bool
      needsCovariance () const override
      {
        return (true);
      }

      /** \brief Keep the candidate when N / N_full <= f. */
      bool
      isFrontier (NeighbourhoodStatistics& stats, const FrontierParameters& params) const override;

      /** \brief f must lie in (0, 1]. */
      bool
      checkOwnParameters (const FrontierParameters& params) const override;

    protected:
      using FrontierFilter<PointT>::filter_name_;

      /** \brief Count fraction f (default 0.75). */
      double count_fraction_ = 0.75;
  };
} // namespace pcl_frontier

#ifdef PCL_NO_PRECOMPILE
#include <pcl_frontier/filters/impl/density_relative_count_filter.hpp>
#endif
