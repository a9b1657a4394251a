/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file plane_projection_filter.h
 *  \brief PlaneProjectionFilter: re-scores frontier candidates after projection onto their
 *  fitted plane.
 */
#pragma once

#include <pcl_frontier/filters/frontier_filter.h>

namespace pcl_frontier
{
  /** \brief PlaneProjectionFilter, the method's "projection on plane" false-positive filter
    * (section 3.3.2), as a pcl::FilterIndices (the rule is PlaneProjectionTest): the
    * candidate's LNR neighbourhood and the candidate are projected onto the plane fitted to the
    * neighbourhood (through P_m, normal n of the smallest covariance eigenvalue) and the
    * mean-vector test is applied again. The projected score is
    *   s_p = ||(P_t - P_m) - ((P_t - P_m) . n) n|| / LNR,
    * the in-plane part of the plain score (score^2 = s_p^2 + (d / LNR)^2, d the plane distance);
    * the candidate is kept when s_p > T_p.
    *
    * Default T_p = 0.20 (the method's table 3.3 at r = LNR / MPD = 3.38).
    * MeanVectorEstimation::setPlaneProjection (true) computes the same score for every point.
    * It removes object edges and corners without losing flat frontiers; it needs the covariance.
    * \ingroup filters
    * \methodsource
    */
  template <typename PointT>
  class PlaneProjectionFilter : public FalsePositiveFilter<PointT, PlaneProjectionTest>
  {
    public:
      using Ptr = pcl::shared_ptr<PlaneProjectionFilter<PointT> >;
      using ConstPtr = pcl::shared_ptr<const PlaneProjectionFilter<PointT> >;

      /** \brief Constructor.
        * \param[in] extract_removed_indices whether the removed indices are kept (default false)
        */
      explicit PlaneProjectionFilter (bool extract_removed_indices = false)
        : FalsePositiveFilter<PointT, PlaneProjectionTest> (extract_removed_indices,
                                                            "PlaneProjectionFilter")
      {
      }

      /** \brief Set T_p, the threshold on the projected score, dimensionless in (0, 1)
        * (default 0.20). */
      inline void
      setProjectedThreshold (double projected_threshold)
      {
        test_->setProjectedThreshold (projected_threshold);
      }

      /** \brief Get T_p. */
      inline double
      getProjectedThreshold () const
      {
        return (test_->getProjectedThreshold ());
      }

    protected:
      using FalsePositiveFilter<PointT, PlaneProjectionTest>::test_;
  };
} // namespace pcl_frontier
