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
    * assumption, as a pcl::FilterIndices (the rule is DensityRelativeCountTest). It estimates the
    * density from the neighbourhood itself, rho = N / A with A = 4 pi sqrt(lambda_1 lambda_2)
    * the area of the uniform ellipse that has the neighbours' in-plane covariance, predicts the
    * count of a full disc N_full = rho pi LNR^2, and keeps the candidate when N <= f N_full,
    * f = the count fraction (default 0.75: between a half disc, 0.53, and a full disc, 1).
    * N / N_full = 4 sqrt(lambda_1 lambda_2) / LNR^2 does not depend on the density at all.
    * It needs the covariance (one 3 x 3 eigen decomposition per candidate, no extra search).
    * \ingroup filters
    * \beyondmethod{the project's own variant of the method's neighbour count filter}
    */
  template <typename PointT>
  class DensityRelativeCountFilter : public FalsePositiveFilter<PointT, DensityRelativeCountTest>
  {
    public:
      using Ptr = pcl::shared_ptr<DensityRelativeCountFilter<PointT> >;
      using ConstPtr = pcl::shared_ptr<const DensityRelativeCountFilter<PointT> >;

      /** \brief Constructor.
        * \param[in] extract_removed_indices whether the removed indices are kept (default false)
        */
      explicit DensityRelativeCountFilter (bool extract_removed_indices = false)
        : FalsePositiveFilter<PointT, DensityRelativeCountTest> (extract_removed_indices,
                                                                 "DensityRelativeCountFilter")
      {
      }

      /** \brief Set the count fraction f in (0, 1]: a candidate is kept when its count is at most
        * f times the count of a full disc at its own density (dimensionless, default 0.75). */
      inline void
      setCountFraction (double fraction)
      {
        test_->setCountFraction (fraction);
      }

      /** \brief Get the count fraction f. */
      inline double
      getCountFraction () const
      {
        return (test_->getCountFraction ());
      }

      /** \brief N / N_full of a neighbourhood; see DensityRelativeCountTest::countRatio. */
      static double
      countRatio (const NeighbourhoodStatistics& stats, double radius)
      {
        return (DensityRelativeCountTest::countRatio (stats, radius));
      }

    protected:
      using FalsePositiveFilter<PointT, DensityRelativeCountTest>::test_;
  };
} // namespace pcl_frontier
