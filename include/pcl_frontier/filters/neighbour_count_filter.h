/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file neighbour_count_filter.h
 *  \brief NeighbourCountFilter: removes frontier candidates whose neighbourhood is too full.
 */
#pragma once

#include <pcl_frontier/filters/frontier_filter.h>

namespace pcl_frontier
{
  /** \brief NeighbourCountFilter, the method's "number of points in LNR" false-positive filter
    * (section 3.3.2): a frontier point has about half a disc of neighbours, an object edge or
    * crease a full disc or more, so a candidate is removed when its LNR neighbourhood holds more
    * than T_points points (the candidate included).
    *
    * Default T_points = pi * LNR^2 / (2 * MPD^2) (eq. 3.2: half the disc at the density
    * 1 / MPD^2), used unrounded: a candidate is removed when its count exceeds 19.24 at the
    * defaults LNR 0.35 m, MPD 0.1 m, i.e. from 20 neighbours on, which is the method's 19.
    *
    * It costs nothing beyond the search: the count is part of the neighbourhood statistics.
    * Known weakness: thin objects (poles, rock spikes, gazebo legs) have few neighbours
    * whatever their geometry and survive as false frontiers; so do corners (a cube's corner
    * holds about three quarter discs). The test also assumes a uniform density.
    * \ingroup filters
    */
  template <typename PointT>
  class NeighbourCountFilter : public FrontierFilter<PointT>
  {
    public:
      using Ptr = pcl::shared_ptr<NeighbourCountFilter<PointT> >;
      using ConstPtr = pcl::shared_ptr<const NeighbourCountFilter<PointT> >;

      /** \brief Constructor.
        * \param[in] extract_removed_indices whether the removed indices are kept (default false)
        */
      explicit NeighbourCountFilter (bool extract_removed_indices = false)
        : FrontierFilter<PointT> (extract_removed_indices)
      {
        filter_name_ = "NeighbourCountFilter";
      }

      /** \brief Set T_points, the largest neighbour count of a frontier, in points; 0 (the
        * default) derives it from LNR and MPD as pi * LNR^2 / (2 * MPD^2). */
      inline void
      setCountThreshold (double count_threshold)
      {
        count_threshold_ = count_threshold;
      }

      /** \brief Get the T_points that was set (0: derived from LNR and MPD). */
      inline double
      getCountThreshold () const
      {
        return (count_threshold_);
      }

      /** \brief The T_points in force for \a params: the set value, or pi LNR^2 / (2 MPD^2). */
      double
      countThreshold (const FrontierParameters& params) const;

      /** \brief False: the count needs no covariance. */
      bool
      needsCovariance () const override
      {
        return (false);
      }

      /** \brief Keep the candidate when its neighbour count is at most T_points. */
      bool
      isFrontier (NeighbourhoodStatistics& stats, const FrontierParameters& params) const override;

      /** \brief T_points must be 0 (derived) or positive and finite. */
      bool
      checkOwnParameters (const FrontierParameters& params) const override;

    protected:
      using FrontierFilter<PointT>::filter_name_;

      /** \brief T_points as set; 0 = derived. */
      double count_threshold_ = 0.0;
  };
} // namespace pcl_frontier

#ifdef PCL_NO_PRECOMPILE
#include <pcl_frontier/filters/impl/neighbour_count_filter.hpp>
#endif
