/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file two_view_ground_truth.h
 *  \brief TwoViewGroundTruth: the frontier truth that a second view B of a scene gives for each
 *  point of a map A (frontier, covered, physical edge or unknown; part of the pcl_frontier::sim
 *  library).
 */
#pragma once

#include <pcl_frontier/filters/frontier_defaults.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace pcl_frontier
{
  /** \brief The class of a point of map A in the two-view truth. */
  enum class TwoViewClass : std::uint8_t
  {
    /** B does not observe the point's neighbourhood: left out of every score. */
    Unknown = 0,
    /** B observes the neighbourhood and A covers it all: a true non-frontier. */
    Covered = 1,
    /** B's surface continues beyond A's coverage near the point: a true frontier. */
    Frontier = 2,
    /** A's neighbourhood is one-sided and B does not continue it: both views end there, a true
      * non-frontier (the edge of a thing). */
    PhysicalEdge = 3
  };

  /** \brief The name of a class: unknown, covered, frontier, physical_edge. */
  std::string
  twoViewClassName (TwoViewClass value);

  /** \brief How many points of A fall into each class. */
  struct TwoViewClassCounts
  {
      /** \brief Points per class, indexed by the TwoViewClass value. */
      std::size_t count[4] = {0, 0, 0, 0};
      /** \brief All points. */
      std::size_t total = 0;
      /** \brief The share of class \a value among all points, in [0, 1] (0 for no point). */
      double
      share (TwoViewClass value) const
      {
        return (total > 0 ? static_cast<double> (count[static_cast<int> (value)]) /
                              static_cast<double> (total)
                          : 0.0);
      }
  };

  /** \brief TwoViewGroundTruth labels every point of a map A from a second view B of the same
    * scene, registered into A's frame, both thinned at MPD; LNR = r MPD.
    *
    * The rule, with every constant derived from MPD and LNR:
    * - the coverage distance d_c = 1.5 MPD: a point of B is covered by A when some point of A lies
    *   within d_c of it. Thinned at MPD, a surface A sees has a sample within about sqrt(2)/2 MPD
    *   of any of its points; the registration accepts an RMSE up to MPD / 2; d_c rounds the sum,
    *   1.21 MPD, up to 1.5 MPD to leave room for B's own thinning.
    * - the evidence count N = max(1, floor(S / (2 MPD^2))), S = LNR^2 acos(d_c / LNR) -
    *   d_c sqrt(LNR^2 - d_c^2) the area of the disc of radius LNR beyond a line at distance d_c
    *   from its centre: half the samples at MPD spacing that a surface continued past a straight
    *   edge of A puts there, uncovered by A (N = 4 at r = 3.5). It needs LNR > d_c (r > 1.5).
    * - one-sided: the largest angle between the directions of A's neighbours within LNR of the
    *   point, projected into the plane fitted to them (least eigenvector of their covariance),
    *   exceeds pi / 2, half that of a straight edge (pi); fewer than two neighbours with a
    *   direction count as one-sided.
    *
    * A point a of A is then, in this order:
    * 1. unknown when fewer than N points of B lie within LNR of a (B does not observe the
    *    neighbourhood);
    * 2. a frontier when at least N of those points of B are not covered by A (B's surface
    *    continues beyond A's coverage near a);
    * 3. a physical edge when A's neighbourhood of a is one-sided (both views end there);
    * 4. covered otherwise.
    *
    * Non-finite points of A are unknown; non-finite points of B are ignored. OpenMP over the
    * points of A, one slot per point: the same labels for every thread count.
    * \ingroup evaluation
    * \beyondmethod{the project's own}
    */
  class TwoViewGroundTruth
  {
    public:
      /** \brief Set MPD, in metres (default FrontierDefaults::min_point_distance, 0.1). */
      inline void
      setMinPointDistance (double mpd)
      {
        mpd_ = mpd;
      }

      /** \brief Set r = LNR / MPD, above 1.5 (default FrontierDefaults::radius /
        * FrontierDefaults::min_point_distance, 3.5). */
      inline void
      setRatio (double ratio)
      {
        ratio_ = ratio;
      }

      /** \brief Set the number of OpenMP threads (default 0: all cores). */
      inline void
      setNumberOfThreads (unsigned int threads)
      {
        threads_ = threads;
      }

      /** \brief The coverage distance d_c = 1.5 MPD, in metres. */
      double
      coverageDistance () const;

      /** \brief The evidence count N of the rule, in points (0 when r <= 1.5). */
      std::size_t
      evidenceCount () const;

      /** \brief Label every point of \a map (A, thinned at MPD) from \a second (B, registered into
        * A's frame and thinned at MPD) into \a classes, one per point of \a map; false with a
        * PCL_ERROR when MPD or r is invalid or a cloud is missing. */
      bool
      compute (const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& map,
               const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& second,
               std::vector<TwoViewClass>& classes) const;

      /** \brief The number of points of each class in \a classes. */
      static TwoViewClassCounts
      countClasses (const std::vector<TwoViewClass>& classes);

    private:
      double mpd_ = FrontierDefaults::min_point_distance;
      double ratio_ = FrontierDefaults::radius / FrontierDefaults::min_point_distance;
      unsigned int threads_ = 0;
  };
} // namespace pcl_frontier
