/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file hole_test.h
 *  \brief HoleTest: rejects a frontier candidate whose outward direction meets the map again
 *  within a few LNR (the rim of a hole, not of an opening).
 */
#pragma once

#include <pcl_frontier/filters/frontier_defaults.h>
#include <pcl_frontier/filters/map_frontier_test.h>

namespace pcl_frontier
{
  /** \brief The hole rule: a candidate on the rim of a hole in the map (a gap between a far
    * lidar's rings, a sparsely sampled wall patch) has map on the far side of the gap, a
    * candidate on the rim of an opening (a tunnel mouth, the open end of a surface) has none.
    *
    * The outward direction of a candidate P_t is u = (P_t - P_m) / ||P_t - P_m||, away from the
    * mean P_m of its LNR neighbourhood, towards the unseen side. The test counts the map points
    * q with LNR <= ||q - P_t|| < R (R = reach in LNR times LNR) inside the cone of half-angle
    * alpha around u, and rejects the candidate as a hole rim when at least N_h of them are
    * there. Adding map points beyond LNR only adds to the count, so the rule only rejects more
    * as the map grows (the condition of FrontierTest::reach).
    *
    * With an elevation limit beta below 90 degrees the cone becomes a wedge about the plane
    * fitted to the neighbourhood (it then needs the covariance).
    *
    * With a neighbour fraction phi > 0 it also rejects a candidate with more than
    * phi pi LNR^2 / (2 MPD^2) neighbours (phi times the half disc the method expects of a
    * frontier): a rim inside densely sampled surface. More points only reject more here too.
    *
    * Defaults: R = 2.5 LNR, alpha = 30 degrees, beta = 10 degrees, N_h = 5, phi = 0 (off), chosen
    * on two simulated worlds by the rules in doc/underground.md. A hole wider than R stays a frontier;
    * an opening narrower than R across the outward direction (a doorway seen from its jamb)
    * loses that rim. See HoleFilter.
    * \ingroup filters
    * \beyondmethod{the project's own}
    */
  template <typename PointT>
  class HoleTest : public MapFrontierTest<PointT>
  {
    public:
      using Ptr = pcl::shared_ptr<HoleTest<PointT> >;
      using ConstPtr = pcl::shared_ptr<const HoleTest<PointT> >;
      using typename MapFrontierTest<PointT>::PointCloud;
      using typename MapFrontierTest<PointT>::Search;

      /** \brief Set the reach R of the look across the gap, in LNR (dimensionless, > 1;
        * default 2.5). */
      inline void
      setReach (double reach_in_radii)
      {
        reach_in_radii_ = reach_in_radii;
      }

      /** \brief Get the reach R, in LNR. */
      inline double
      getReach () const
      {
        return (reach_in_radii_);
      }

      /** \brief Set the cone's half-angle alpha around the outward direction, in degrees, in
        * (0, 90) (default 30). */
      inline void
      setConeAngle (double degrees)
      {
        cone_angle_ = degrees;
      }

      /** \brief Get the cone's half-angle alpha, in degrees. */
      inline double
      getConeAngle () const
      {
        return (cone_angle_);
      }

      /** \brief Set the elevation limit beta, in degrees, in (0, 90] (default 10): below
        * 90 the cone becomes a wedge about the plane fitted to the neighbourhood, its axis the
        * outward direction within the plane, and a point counts only within beta of the plane
        * (so that a floor or a wall across a crease does not close the gap). */
      inline void
      setElevationLimit (double degrees)
      {
        elevation_ = degrees;
      }

      /** \brief Get the elevation limit beta, in degrees. */
      inline double
      getElevationLimit () const
      {
        return (elevation_);
      }

      /** \brief Set N_h, the number of map points in the cone that makes a hole, at least 1
        * (default 5). */
      inline void
      setMinHolePoints (unsigned int points)
      {
        min_points_ = points;
      }

      /** \brief Get N_h. */
      inline unsigned int
      getMinHolePoints () const
      {
        return (min_points_);
      }

      /** \brief Set phi, the neighbour count above which a candidate is a hole rim, as a
        * fraction of the half disc pi LNR^2 / (2 MPD^2) (dimensionless, >= 0; default 0: no
        * limit). */
      inline void
      setNeighbourFraction (double fraction)
      {
        neighbour_fraction_ = fraction;
      }

      /** \brief Get phi. */
      inline double
      getNeighbourFraction () const
      {
        return (neighbour_fraction_);
      }

      /** \brief Whether the wedge's plane is needed (an elevation limit below 90 degrees). */
      bool
      needsCovariance () const override;

      /** \brief R times LNR, in metres. */
      double
      reach (const FrontierParameters& params) const override;

      /** \brief Keep the candidate when it has at most phi pi LNR^2 / (2 MPD^2) neighbours (or
        * phi = 0) and
        * fewer than N_h map points lie in its outward cone between LNR and R (a candidate with
        * P_t = P_m passes the cone). */
      bool
      acceptOnMap (const PointCloud& cloud, const Search& search, pcl::index_t index,
                   const NeighbourhoodStatistics& stats,
                   const FrontierParameters& params) const override;

      /** \brief R must exceed 1 and be finite, alpha lie in (0, 90) degrees, beta in (0, 90],
        * N_h be at least 1, phi be finite and >= 0. */
      bool
      checkParameters (const FrontierParameters& params, const char* class_name) const override;

    private:
      /** \brief R, in LNR. */
      double reach_in_radii_ = FrontierDefaults::hole_reach;
      /** \brief alpha, in degrees. */
      double cone_angle_ = FrontierDefaults::hole_cone_angle;
      /** \brief beta, in degrees (90: a plain cone). */
      double elevation_ = FrontierDefaults::hole_elevation;
      /** \brief N_h. */
      unsigned int min_points_ = FrontierDefaults::hole_min_points;
      /** \brief phi (0: no neighbour limit). */
      double neighbour_fraction_ = FrontierDefaults::hole_neighbour_fraction;
  };
} // namespace pcl_frontier

#ifdef PCL_NO_PRECOMPILE
#include <pcl_frontier/filters/impl/hole_test.hpp>
#endif
