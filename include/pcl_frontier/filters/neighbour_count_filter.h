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
    * (section 3.3.2), as a pcl::FilterIndices (the rule is NeighbourCountTest): a frontier point
    * has about half a disc of neighbours, an object edge or crease a full disc or more, so a
    * candidate is removed when its LNR neighbourhood holds more than T_points points (the
    * candidate included).
    *
    * Default T_points = pi * LNR^2 / (2 * MPD^2) (eq. 3.2: half the disc at the density
    * 1 / MPD^2), used unrounded: at LNR 0.35 m and MPD 0.1 m a candidate is removed from 20
    * neighbours on. It costs nothing beyond the search. Thin objects (poles) and corners keep
    * few neighbours and survive as false frontiers; the rule assumes a uniform density.
    * \ingroup filters
    * \methodsource
    */
  template <typename PointT>
  class NeighbourCountFilter : public FalsePositiveFilter<PointT, NeighbourCountTest>
  {
    public:
      using Ptr = pcl::shared_ptr<NeighbourCountFilter<PointT> >;
      using ConstPtr = pcl::shared_ptr<const NeighbourCountFilter<PointT> >;

      /** \brief Constructor.
        * \param[in] extract_removed_indices whether the removed indices are kept (default false)
        */
      explicit NeighbourCountFilter (bool extract_removed_indices = false)
        : FalsePositiveFilter<PointT, NeighbourCountTest> (extract_removed_indices,
                                                           "NeighbourCountFilter")
      {
      }

      /** \brief Set T_points, the largest neighbour count of a frontier, in points; 0 (the
        * default) derives it from LNR and MPD as pi * LNR^2 / (2 * MPD^2). */
      inline void
      setCountThreshold (double count_threshold)
      {
        test_->setCountThreshold (count_threshold);
      }

      /** \brief Get the T_points that was set (0: derived from LNR and MPD). */
      inline double
      getCountThreshold () const
      {
        return (test_->getCountThreshold ());
      }

      /** \brief The T_points in force for \a params: the set value, or pi LNR^2 / (2 MPD^2). */
      inline double
      countThreshold (const FrontierParameters& params) const
      {
        return (test_->countThreshold (params));
      }

    protected:
      using FalsePositiveFilter<PointT, NeighbourCountTest>::test_;
  };
} // namespace pcl_frontier
