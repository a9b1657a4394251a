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
    * (section 3.3.2), as a pcl::FilterIndices (the rule is PlaneDistanceTest).
    *
    * A plane is fitted to the candidate's LNR neighbourhood: through the mean P_m, with the
    * normal n the eigenvector of the smallest eigenvalue of the neighbourhood covariance. The
    * quantity d = |(P_t - P_m) . n|, in metres, is how far the test point leaves the plane of
    * its neighbourhood: about 0 on a flat frontier, 0.3 LNR on a 90 degree crease. A candidate
    * is removed as an object edge when d > T_f.
    *
    * Default T_f = 0.05 m, for MPD 0.1 m and LNR 0.35 m; T_f is in metres, so scale it with LNR.
    * A frontier point on a crease or on rough terrain is removed too; small values also remove
    * frontier points on curved surfaces.
    * \ingroup filters
    * \methodsource
    */
  template <typename PointT>
  class PlaneDistanceFilter : public FalsePositiveFilter<PointT, PlaneDistanceTest>
  {
    public:
      using Ptr = pcl::shared_ptr<PlaneDistanceFilter<PointT> >;
      using ConstPtr = pcl::shared_ptr<const PlaneDistanceFilter<PointT> >;

      /** \brief Constructor.
        * \param[in] extract_removed_indices whether the removed indices are kept (default false)
        */
      explicit PlaneDistanceFilter (bool extract_removed_indices = false)
        : FalsePositiveFilter<PointT, PlaneDistanceTest> (extract_removed_indices,
                                                          "PlaneDistanceFilter")
      {
      }

      /** \brief Set T_f, the largest distance of P_t from its fitted plane for a frontier, in
        * metres (default 0.05). */
      inline void
      setPlaneDistanceThreshold (double plane_distance_threshold)
      {
        test_->setPlaneDistanceThreshold (plane_distance_threshold);
      }

      /** \brief Get T_f, in metres. */
      inline double
      getPlaneDistanceThreshold () const
      {
        return (test_->getPlaneDistanceThreshold ());
      }

    protected:
      using FalsePositiveFilter<PointT, PlaneDistanceTest>::test_;
  };
} // namespace pcl_frontier
