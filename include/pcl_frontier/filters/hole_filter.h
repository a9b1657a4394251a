/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file hole_filter.h
 *  \brief HoleFilter: removes frontier candidates on the rims of holes in the map.
 */
#pragma once

#include <pcl_frontier/filters/frontier_filter.h>
#include <pcl_frontier/filters/hole_test.h>

namespace pcl_frontier
{
  /** \brief HoleFilter removes the frontier candidates that sit on the rim of a hole in the map
    * (a gap between a far lidar's rings, a sparsely sampled wall patch: map on the far side,
    * which the next scans close) and keeps those on the rim of an opening (nothing on the far
    * side within reach), as a pcl::FilterIndices (the rule is HoleTest).
    *
    * A candidate P_t is removed when at least N_h map points lie between LNR and R = reach LNR
    * from it, within alpha of its outward direction P_t - P_m, or (phi > 0) when it has more
    * than phi times the half disc's pi LNR^2 / (2 MPD^2) neighbours. Defaults R = 2.5 LNR,
    * alpha = 30 degrees, a wedge of beta = 10 degrees about the fitted plane, N_h = 5, phi = 0. It
    * searches the map within R (the filter's search, a search::CellHash by default), so it costs one radius search of R per candidate that the other tests kept; in
    * IncrementalFrontiers the frontiers within R of the added points are retested as well.
    * \ingroup filters
    * \beyondmethod{the project's own}
    */
  template <typename PointT>
  class HoleFilter : public FalsePositiveFilter<PointT, HoleTest<PointT> >
  {
    public:
      using Ptr = pcl::shared_ptr<HoleFilter<PointT> >;
      using ConstPtr = pcl::shared_ptr<const HoleFilter<PointT> >;

      /** \brief Constructor.
        * \param[in] extract_removed_indices whether the removed indices are kept (default false)
        */
      explicit HoleFilter (bool extract_removed_indices = false)
        : FalsePositiveFilter<PointT, HoleTest<PointT> > (extract_removed_indices, "HoleFilter")
      {
      }

      /** \brief Set the reach R, in LNR (dimensionless, > 1; default 2.5). */
      inline void
      setReach (double reach_in_radii)
      {
        test_->setReach (reach_in_radii);
      }

      /** \brief Get the reach R, in LNR. */
      inline double
      getReach () const
      {
        return (test_->getReach ());
      }

      /** \brief Set the cone's half-angle alpha, in degrees, in (0, 90) (default 30). */
      inline void
      setConeAngle (double degrees)
      {
        test_->setConeAngle (degrees);
      }

      /** \brief Get the cone's half-angle alpha, in degrees. */
      inline double
      getConeAngle () const
      {
        return (test_->getConeAngle ());
      }

      /** \brief Set the elevation limit beta, in degrees, in (0, 90] (default 10; 90: a
        * plain cone; below, a wedge about the fitted plane, see HoleTest). */
      inline void
      setElevationLimit (double degrees)
      {
        test_->setElevationLimit (degrees);
      }

      /** \brief Get the elevation limit beta, in degrees. */
      inline double
      getElevationLimit () const
      {
        return (test_->getElevationLimit ());
      }

      /** \brief Set N_h, the map points in the cone that make a hole, at least 1 (default 5). */
      inline void
      setMinHolePoints (unsigned int points)
      {
        test_->setMinHolePoints (points);
      }

      /** \brief Get N_h. */
      inline unsigned int
      getMinHolePoints () const
      {
        return (test_->getMinHolePoints ());
      }

      /** \brief Set phi, the neighbour count above which a candidate is a hole rim, as a
        * fraction of pi LNR^2 / (2 MPD^2) (dimensionless, >= 0; default 0: no limit). */
      inline void
      setNeighbourFraction (double fraction)
      {
        test_->setNeighbourFraction (fraction);
      }

      /** \brief Get phi. */
      inline double
      getNeighbourFraction () const
      {
        return (test_->getNeighbourFraction ());
      }

    protected:
      using FalsePositiveFilter<PointT, HoleTest<PointT> >::test_;
  };
} // namespace pcl_frontier
