/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file surface_ground_truth.h
 *  \brief SurfaceGroundTruth: what the scans have observed of a World's true surface, its true
 *  frontiers and openings, and the score of a method's frontiers against them (part of the
 *  pcl_frontier::sim library).
 */
#pragma once

#include <pcl_frontier/sim/world.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace pcl_frontier
{
  /** \brief How a method's frontier points compare with the ground truth. */
  struct FrontierEvaluation
  {
      /** \brief Number of frontier points reported. */
      std::size_t frontier_points = 0;
      /** \brief Reported points within the match distance of a true frontier sample, / reported
        * points (NaN when none is reported). */
      double precision = 0.0;
      /** \brief True frontier samples within the match distance of a reported point, / true
        * frontier samples (NaN when there is no true frontier). */
      double recall = 0.0;
      /** \brief Number of true frontier samples. */
      std::size_t true_frontier_samples = 0;
      /** \brief Number of openings. */
      std::size_t openings_total = 0;
      /** \brief Openings with a reported point within the opening distance. */
      std::size_t openings_found = 0;
      /** \brief Per opening (in the order of getOpenings()): 1 when found. */
      std::vector<std::uint8_t> opening_found;
  };

  /** \brief An opening: one connected patch of unobserved surface that borders observed surface
    * (a branch not yet driven into, a doorway, a hidden recess). */
  struct Opening
  {
      /** \brief Indices of its surface samples. */
      std::vector<int> samples;
      /** \brief Its area, in square metres (samples x spacing^2). */
      double area = 0.0;
      /** \brief Mean of its samples that border observed surface, in metres. */
      Eigen::Vector3f border_centroid = Eigen::Vector3f::Zero ();
  };

  /** \brief SurfaceGroundTruth samples a World's surface densely (random points, on average one
    * per spacing^2, drawn per triangle from a stream keyed by the seed and the triangle's
    * corners, so that they depend on the surface alone, not on the order or the vertex order of
    * the triangles nor on zero-area slivers) and judges both frontier methods by the same rules:
    *
    * - a sample is observed once a scan point landed within the observation radius of it
    *   (observe(), with the raw world-frame scan);
    * - unobserved samples form patches (connected within 2.5 spacings); an opening is a patch of
    *   at least the minimal opening area that borders observed surface;
    * - a true frontier sample is an observed sample within the frontier band of an opening;
    * - a reported point is correct when it lies within the match distance of a true frontier
    *   sample (precision), a true frontier sample is recalled when a reported point lies within
    *   the match distance (recall), and an opening is found when a reported point lies within
    *   the opening distance (default 1 m) of one of its samples.
    * \ingroup evaluation
    * \beyondmethod{the project's own}
    */
  class SurfaceGroundTruth
  {
    public:
      /** \brief Set the mean spacing of the surface samples, in metres (default 0.05). */
      inline void
      setSampleSpacing (double spacing)
      {
        spacing_ = spacing;
      }

      /** \brief Set the observation radius, in metres (default 0.25: a scan point observes the
        * surface around it up to about half the beam spacing of a lidar at 20 m). */
      inline void
      setObservationRadius (double radius)
      {
        observation_radius_ = radius;
      }

      /** \brief Set the frontier band: how far from an opening an observed sample is a true
        * frontier, in metres (default 0.35, one LNR). */
      inline void
      setFrontierBand (double band)
      {
        frontier_band_ = band;
      }

      /** \brief Set the match distance for precision and recall, in metres (default 0.35). */
      inline void
      setMatchDistance (double distance)
      {
        match_distance_ = distance;
      }

      /** \brief Set the distance within which a reported point finds an opening, in metres
        * (default 1.0). */
      inline void
      setOpeningDistance (double distance)
      {
        opening_distance_ = distance;
      }

      /** \brief Set the smallest unobserved patch that counts as an opening, in square metres
        * (default 1.0; smaller patches are sampling holes and lidar shadows). */
      inline void
      setMinOpeningArea (double area)
      {
        min_opening_area_ = area;
      }

      /** \brief Set the sampling seed (default 1). */
      inline void
      setSeed (std::uint32_t seed)
      {
        seed_ = seed;
      }

      /** \brief Sample \a world's surface and forget what was observed. False (PCL_ERROR) on an
        * invalid parameter or an empty world. */
      bool
      setWorld (const World& world);

      /** \brief Mark the samples within the observation radius of \a world_points observed. */
      void
      observe (const pcl::PointCloud<pcl::PointXYZ>& world_points);

      /** \brief The openings and true frontiers of what has been observed so far. */
      void
      computeOpenings (std::vector<Opening>& openings,
                       std::vector<std::uint8_t>& true_frontier) const;

      /** \brief Score \a frontiers (world frame) against the current observation. */
      FrontierEvaluation
      evaluate (const pcl::PointCloud<pcl::PointXYZ>& frontiers) const;

      /** \brief Score several methods' frontiers against one computation of the openings. */
      std::vector<FrontierEvaluation>
      evaluate (const std::vector<pcl::PointCloud<pcl::PointXYZ>::ConstPtr>& frontiers,
                std::vector<Opening>* openings = nullptr) const;

      /** \brief The surface samples, in metres. */
      inline const pcl::PointCloud<pcl::PointXYZ>&
      getSamples () const
      {
        return (samples_);
      }

      /** \brief Per sample: 1 when observed. */
      inline const std::vector<std::uint8_t>&
      getObserved () const
      {
        return (observed_);
      }

      /** \brief Fraction of the surface observed, in [0, 1]. */
      double
      observedFraction () const;

    private:
      using CellKey = std::int64_t;
      struct Grid
      {
          double cell = 1.0;
          std::unordered_map<CellKey, std::vector<int> > cells;
      };

      static CellKey
      cellKey (int x, int y, int z);

      static void
      buildGrid (const pcl::PointCloud<pcl::PointXYZ>& points, const std::vector<int>& indices,
                 double cell, Grid& grid);

      template <typename Visit>
      static void
      forNeighbours (const Grid& grid, const Eigen::Vector3f& p, Visit visit);

      /** The connected patches of unobserved samples; per patch whether it borders observed
        * surface, per sample whether it does. */
      void
      unobservedPatches (std::vector<Opening>& patches, std::vector<std::uint8_t>& patch_borders,
                         std::vector<std::uint8_t>& border) const;

      /** Mark the observed samples within the frontier band of a sample of \a openings. */
      void
      markTrueFrontiers (const std::vector<Opening>& openings,
                         std::vector<std::uint8_t>& true_frontier) const;

      /** True when a point of \a points indexed in \a grid lies within sqrt (\a r2) of \a p. */
      static bool
      anyWithin (const Grid& grid, const pcl::PointCloud<pcl::PointXYZ>& points,
                 const Eigen::Vector3f& p, float r2);

      /** True when a point of \a cloud (indexed in \a near) lies within sqrt (\a open2) of a
        * sample of an opening, given as its samples by cell. */
      bool
      reachesOpening (const std::unordered_map<CellKey, std::vector<int> >& cells, const Grid& near,
                      const pcl::PointCloud<pcl::PointXYZ>& cloud, float open2) const;

      double spacing_ = 0.05;
      double observation_radius_ = 0.25;
      double frontier_band_ = 0.35;
      double match_distance_ = 0.35;
      double opening_distance_ = 1.0;
      double min_opening_area_ = 1.0;
      std::uint32_t seed_ = 1;

      pcl::PointCloud<pcl::PointXYZ> samples_;
      std::vector<std::uint8_t> observed_;
      Grid observation_grid_; ///< all samples, cells of the observation radius
  };
} // namespace pcl_frontier
