/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file frontier_defaults.h
 *  \brief FrontierDefaults: the one source of the method's defaults (MPD, LNR, T, the deciding
 *  score, the false-positive filters' thresholds and the default chain) that the library's
 *  classes, the CLIs, the ROS node and the Python module all take theirs from.
 */
#pragma once

#include <pcl_frontier/filters/frontier_decision.h>

namespace pcl_frontier
{
  /** \brief The defaults of the mean-vector method and of its false-positive filters.
    *
    * Every parameter struct and class of the library (FrontierParameters, FrontierFilter,
    * the filters' tests, FilterChainThresholds, ExplorerParameters, ExplorationParameters)
    * initialises its settings from these values, and every front end (tools/, ros/, python/)
    * offers them as its defaults, so that a user meets the same method everywhere. The default
    * is the plain score with no false-positive filter chained (doc/method.md).
    */
  struct FrontierDefaults
  {
      /** \brief Minimal point distance MPD of the map, in metres (default 0.1). */
      static constexpr double min_point_distance = 0.1;
      /** \brief Local neighbourhood radius LNR, in metres (default 0.35). */
      static constexpr double radius = 0.35;
      /** \brief Threshold T on the score ||P_t - P_m|| / LNR, dimensionless in (0, 1)
        * (default 0.22). */
      static constexpr double threshold = 0.22;

      /** \brief The deciding score (default FrontierDecision::PlainScore, the method's test). */
      static constexpr FrontierDecision decision = FrontierDecision::PlainScore;
      /** \brief Threshold of the confidence decision, dimensionless in [0, 1]
        * (default kDefaultConfidenceThreshold, 0.5). */
      static constexpr double confidence_threshold = kDefaultConfidenceThreshold;

      /** \brief The false-positive filter chain, as the CLIs' -filter names it: none, count,
        * plane_distance, plane_projection, hole or a comma-separated chain (default "none"). */
      static constexpr const char* filter_chain = "none";

      /** \brief T_points of the neighbour count rule, in points; 0 derives it from LNR and MPD
        * as pi LNR^2 / (2 MPD^2) (default 0). */
      static constexpr double count_threshold = 0.0;
      /** \brief T_f of the plane distance rule: the largest distance of P_t from its fitted
        * plane, in metres (default 0.05). */
      static constexpr double plane_distance_threshold = 0.05;
      /** \brief T_p of the plane projection rule: the threshold on the projected score,
        * dimensionless in (0, 1) (default 0.20). */
      static constexpr double projected_threshold = 0.20;
      /** \brief f of the density-relative count rule: the largest count as a fraction of a full
        * disc at the neighbourhood's own density, dimensionless in (0, 1] (default 0.75). */
      static constexpr double count_fraction = 0.75;

      /** \brief R of the hole rule: how far it looks across the gap, in LNR (default 2.5). */
      static constexpr double hole_reach = 2.5;
      /** \brief alpha of the hole rule: the cone's half-angle, in degrees (default 30). */
      static constexpr double hole_cone_angle = 30.0;
      /** \brief beta of the hole rule: the elevation limit about the fitted plane, in degrees
        * (default 10; 90: a plain cone). */
      static constexpr double hole_elevation = 10.0;
      /** \brief N_h of the hole rule: the points in the cone that make a hole (default 5). */
      static constexpr unsigned int hole_min_points = 5;
      /** \brief phi of the hole rule: the neighbour limit as a fraction of the half disc,
        * dimensionless (default 0: no limit). */
      static constexpr double hole_neighbour_fraction = 0.0;
  };
} // namespace pcl_frontier
