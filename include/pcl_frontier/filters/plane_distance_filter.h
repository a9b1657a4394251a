/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file plane_distance_filter.h
 *  \brief PlaneDistanceFilter: removes frontier candidates that leave their fitted plane.
 */
#pragma once

#include <pcl_frontier/filters/frontier_filter.h>

namespace pcl_frontier
{
  /** \brief PlaneDistanceFilter, the method's "distance from fitted plane" false-positive filter
    * (section 3.3.2).
    *
    * A plane is fitted to the candidate's LNR neighbourhood: through the mean P_m, with the
    * normal n the eigenvector of the smallest eigenvalue of the neighbourhood covariance
    * (pcl::computeMeanAndCovarianceMatrix, pcl::eigen33). The quantity is
    *   d = |(P_t - P_m) . n|, in metres,
    * the component of the mean vector along the plane normal: how far the test point leaves the
    * plane of its neighbourhood. On a flat frontier the mean vector lies in the plane and d is
    * about 0; on an object edge or crease the neighbourhood bends and the mean vector points
    * into the bend (d = 0.3 LNR on a 90 degree crease). A candidate is removed as an object edge
    * when d > T_f.
    *
    * Default T_f = 0.05 m (the method found 0.02 to 0.08 m usable at MPD 0.1 m, LNR 0.35 m);
    * T_f is in metres, so scale it with LNR for other radii.
    * Known weakness: a frontier point that lies on a crease (where the open edge of a surface
    * meets an object edge, or on rough terrain) is removed too; small values also remove frontier
    * points on curved surfaces.
    * \ingroup filters
    */
  template <typename PointT>
  class PlaneDistanceFilter : public FrontierFilter<PointT>
  {
    public:
      using Ptr = pcl::shared_ptr<PlaneDistanceFilter<PointT> >;
      using ConstPtr = pcl::shared_ptr<const PlaneDistanceFilter<PointT> >;

      /** \brief Constructor.
        * \param[in] extract_removed_indices whether the removed indices are kept (default false)
        */
      explicit PlaneDistanceFilter (bool extract_removed_indices = false)
        : FrontierFilter<PointT> (extract_removed_indices)
      {
        filter_name_ = "PlaneDistanceFilter";
      }

      /** \brief Set T_f, the largest distance of P_t from its fitted plane for a frontier, in
        * metres (default 0.05). */
      inline void
      setPlaneDistanceThreshold (double plane_distance_threshold)
      {
        plane_distance_threshold_ = plane_distance_threshold;
      }

      /** \brief Get T_f, in metres. */
      inline double
      getPlaneDistanceThreshold () const
      {
        return (plane_distance_threshold_);
      }

      /** \brief True: the plane is fitted to the covariance. */
      bool
      needsCovariance () const override
      {
        return (true);
      }

      /** \brief Keep the candidate when |(P_t - P_m) . n| <= T_f. */
      bool
      isFrontier (NeighbourhoodStatistics& stats, const FrontierParameters& params) const override;

      /** \brief T_f must be positive and finite. */
      bool
      checkOwnParameters (const FrontierParameters& params) const override;

    protected:
      using FrontierFilter<PointT>::filter_name_;

      /** \brief T_f, in metres. */
      double plane_distance_threshold_ = 0.05;
  };
} // namespace pcl_frontier

#ifdef PCL_NO_PRECOMPILE
#include <pcl_frontier/filters/impl/plane_distance_filter.hpp>
#endif
