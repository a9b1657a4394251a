/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file frontier_test.h
 *  \brief FrontierTest: the decision of one false-positive filter on a frontier candidate, and
 *  the four rules of the method (neighbour count, plane distance, plane projection,
 *  density-relative count).
 */
#pragma once

#include <pcl_frontier/common/neighbourhood_statistics.h>
#include <pcl_frontier/filters/frontier_defaults.h>

#include <pcl/memory.h>

namespace pcl_frontier
{
  /** \brief The parameters of the mean-vector method that every frontier filter shares
    * (defaults: FrontierDefaults). */
  struct FrontierParameters
  {
      /** \brief Minimal point distance MPD of the map, in metres
        * (default FrontierDefaults::min_point_distance). */
      double min_point_distance = FrontierDefaults::min_point_distance;
      /** \brief Local neighbourhood radius LNR, in metres (default FrontierDefaults::radius). */
      double radius = FrontierDefaults::radius;
      /** \brief Threshold T on the score ||P_t - P_m|| / LNR, in (0, 1)
        * (default FrontierDefaults::threshold). */
      double threshold = FrontierDefaults::threshold;
  };

  /** \brief FrontierTest judges a frontier candidate (a point whose score already exceeds T) on
    * the statistics of its LNR neighbourhood, and keeps it or rejects it as a false positive.
    *
    * A test holds only its own threshold (T_points, T_f, T_p, f); MPD, LNR and T come from the
    * FrontierFilter that runs it (the detector's, in FrontierDetection's chain), as do the
    * search and the threads. A test holds no point type and is safe to call concurrently.
    * \ingroup filters
    * \methodsource
    */
  class FrontierTest
  {
    public:
      using Ptr = pcl::shared_ptr<FrontierTest>;
      using ConstPtr = pcl::shared_ptr<const FrontierTest>;

      virtual ~FrontierTest () = default;

      /** \brief Whether accept() reads the covariance (the statistics must then include it). */
      virtual bool
      needsCovariance () const = 0;

      /** \brief Whether the candidate stays a frontier.
        * \param[in,out] stats the moments of the candidate's neighbourhood (with the covariance
        * when needsCovariance()); the plane may be fitted in place
        * \param[in] params MPD, LNR and T of the filter that runs the test
        * \return true to keep the candidate
        */
      virtual bool
      accept (NeighbourhoodStatistics& stats, const FrontierParameters& params) const = 0;

      /** \brief Check the test's own threshold against \a params: a PCL_ERROR naming
        * \a class_name (the filter that runs it) and false when it is invalid. */
      virtual bool
      checkParameters (const FrontierParameters& params, const char* class_name) const = 0;

      /** \brief How far from the candidate the test reads the map, in metres: LNR (the
        * default) for a test of the neighbourhood's statistics. A test that reads farther
        * (MapFrontierTest) must only reject more when points are added beyond LNR of the
        * candidate, so that IncrementalFrontiers stays exact by retesting the frontiers within
        * this reach of the added points. */
      virtual double
      reach (const FrontierParameters& params) const
      {
        return (params.radius);
      }
  };

  /** \brief The method's "number of points in LNR" rule (section 3.3.2): a frontier point has
    * about half a disc of neighbours, an object edge or crease a full disc or more, so a
    * candidate is rejected when its neighbourhood holds more than T_points points (itself
    * included). Needs no covariance. See NeighbourCountFilter.
    * \ingroup filters
    * \methodsource
    */
  class NeighbourCountTest : public FrontierTest
  {
    public:
      using Ptr = pcl::shared_ptr<NeighbourCountTest>;
      using ConstPtr = pcl::shared_ptr<const NeighbourCountTest>;

      /** \brief Set T_points, the largest neighbour count of a frontier, in points; 0 derives
        * it from LNR and MPD as pi * LNR^2 / (2 * MPD^2) (default
        * FrontierDefaults::count_threshold, 0: derived). */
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
      needsCovariance () const override;

      /** \brief Keep the candidate when its neighbour count is at most T_points. */
      bool
      accept (NeighbourhoodStatistics& stats, const FrontierParameters& params) const override;

      /** \brief T_points must be 0 (derived) or positive and finite. */
      bool
      checkParameters (const FrontierParameters& params, const char* class_name) const override;

    private:
      /** \brief T_points as set; 0 = derived. */
      double count_threshold_ = FrontierDefaults::count_threshold;
  };

  /** \brief The method's "distance from fitted plane" rule (section 3.3.2): a plane is fitted to
    * the neighbourhood (through P_m, normal n of the smallest covariance eigenvalue) and the
    * candidate is rejected as an object edge when d = |(P_t - P_m) . n| > T_f. Needs the
    * covariance. See PlaneDistanceFilter.
    * \ingroup filters
    * \methodsource
    */
  class PlaneDistanceTest : public FrontierTest
  {
    public:
      using Ptr = pcl::shared_ptr<PlaneDistanceTest>;
      using ConstPtr = pcl::shared_ptr<const PlaneDistanceTest>;

      /** \brief Set T_f, the largest distance of P_t from its fitted plane for a frontier, in
        * metres (default FrontierDefaults::plane_distance_threshold). */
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
      needsCovariance () const override;

      /** \brief Keep the candidate when |(P_t - P_m) . n| <= T_f. */
      bool
      accept (NeighbourhoodStatistics& stats, const FrontierParameters& params) const override;

      /** \brief T_f must be positive and finite. */
      bool
      checkParameters (const FrontierParameters& params, const char* class_name) const override;

    private:
      /** \brief T_f, in metres. */
      double plane_distance_threshold_ = FrontierDefaults::plane_distance_threshold;
  };

  /** \brief The method's "projection on plane" rule (section 3.3.2): the neighbourhood and the
    * candidate are projected onto their fitted plane and the mean-vector test is applied again,
    * s_p = ||(P_t - P_m) - ((P_t - P_m) . n) n|| / LNR; the candidate is kept when s_p > T_p.
    * Needs the covariance. See PlaneProjectionFilter.
    * \ingroup filters
    * \methodsource
    */
  class PlaneProjectionTest : public FrontierTest
  {
    public:
      using Ptr = pcl::shared_ptr<PlaneProjectionTest>;
      using ConstPtr = pcl::shared_ptr<const PlaneProjectionTest>;

      /** \brief Set T_p, the threshold on the projected score, dimensionless in (0, 1)
        * (default FrontierDefaults::projected_threshold). */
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
      needsCovariance () const override;

      /** \brief Keep the candidate when its projected score exceeds T_p. */
      bool
      accept (NeighbourhoodStatistics& stats, const FrontierParameters& params) const override;

      /** \brief T_p must lie in (0, 1). */
      bool
      checkParameters (const FrontierParameters& params, const char* class_name) const override;

    private:
      /** \brief T_p. */
      double projected_threshold_ = FrontierDefaults::projected_threshold;
  };

  /** \brief The neighbour count rule measured against the neighbourhood's own density: with
    * lambda_1, lambda_2 the in-plane eigenvalues of the covariance, N / N_full =
    * 4 sqrt(lambda_1 lambda_2) / LNR^2 compares the count with a full disc at that density, and
    * the candidate is kept when it is at most f. Needs the covariance. See
    * DensityRelativeCountFilter.
    * \ingroup filters
    * \beyondmethod{the project's own variant of the method's neighbour count rule}
    */
  class DensityRelativeCountTest : public FrontierTest
  {
    public:
      using Ptr = pcl::shared_ptr<DensityRelativeCountTest>;
      using ConstPtr = pcl::shared_ptr<const DensityRelativeCountTest>;

      /** \brief Set the count fraction f in (0, 1]: a candidate is kept when its count is at most
        * f times the count of a full disc at its own density (dimensionless, default
        * FrontierDefaults::count_fraction). */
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
        * [0, 1]); needs the covariance. \a radius is LNR, in metres. */
      static double
      countRatio (const NeighbourhoodStatistics& stats, double radius);

      /** \brief True: the density estimate needs the covariance. */
      bool
      needsCovariance () const override;

      /** \brief Keep the candidate when N / N_full <= f. */
      bool
      accept (NeighbourhoodStatistics& stats, const FrontierParameters& params) const override;

      /** \brief f must lie in (0, 1]. */
      bool
      checkParameters (const FrontierParameters& params, const char* class_name) const override;

    private:
      /** \brief Count fraction f. */
      double count_fraction_ = FrontierDefaults::count_fraction;
  };
} // namespace pcl_frontier
