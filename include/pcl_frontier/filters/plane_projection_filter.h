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
    * (section 3.3.2): the mean-vector method works best on planes, so the candidate's LNR
    * neighbourhood and the candidate itself are projected onto the plane fitted to the
    * neighbourhood (through P_m, normal n of the smallest covariance eigenvalue) and the
    * mean-vector test is applied again to the projected points. The mean of the projected points
    * is the projection of P_m, so the projected score is
    *   s_p = ||(P_t - P_m) - ((P_t - P_m) . n) n|| / LNR,
    * the in-plane part of the plain score (score^2 = s_p^2 + (d / LNR)^2, d the plane distance).
    * The candidate is kept when s_p > T_p.
    *
    * Default T_p = 0.20: the method's table 3.3 gives 0.19 to 0.20 at r = LNR / MPD = 3.38 for
    * the cube and the tunnel. MeanVectorEstimation::setPlaneProjection (true) computes the same
    * score for every point, to evaluate it over thresholds like the plain one.
    * Removes object edges and corners without losing flat frontiers; it needs the covariance,
    * which the plain score does not.
    * \ingroup filters
    */
  template <typename PointT>
  class PlaneProjectionFilter : public FrontierFilter<PointT>
  {
    public:
      using Ptr = pcl::shared_ptr<PlaneProjectionFilter<PointT> >;
      using ConstPtr = pcl::shared_ptr<const PlaneProjectionFilter<PointT> >;

      /** \brief Constructor.
        * \param[in] extract_removed_indices whether the removed indices are kept (default false)
        */
      explicit PlaneProjectionFilter (bool extract_removed_indices = false)
        : FrontierFilter<PointT> (extract_removed_indices)
      {
        filter_name_ = "PlaneProjectionFilter";
      }

      /** \brief Set T_p, the threshold on the projected score, dimensionless in (0, 1)
        * (default 0.20). */
      inline void
      setProjectedThreshold (double projected_threshold)
      {
        projected_threshold_ = projected_threshold;
      }

      /** \brief Get T_p. */
      inline double
      getProjectedThreshold () const
      {
        return (projected_threshold_);
      }

      /** \brief True: the plane is fitted to the covariance. */
      bool
      needsCovariance () const override
      {
        return (true);
      }

      /** \brief Keep the candidate when its projected score exceeds T_p. */
      bool
      isFrontier (NeighbourhoodStatistics& stats, const FrontierParameters& params) const override;

      /** \brief T_p must lie in (0, 1). */
      bool
      checkOwnParameters (const FrontierParameters& params) const override;

    protected:
      using FrontierFilter<PointT>::filter_name_;

      /** \brief T_p. */
      double projected_threshold_ = 0.20;
  };
} // namespace pcl_frontier

#ifdef PCL_NO_PRECOMPILE
#include <pcl_frontier/filters/impl/plane_projection_filter.hpp>
#endif
