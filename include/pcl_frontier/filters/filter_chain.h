/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file
 * The false-positive filters named in a chain such as "count,plane_distance", and the names of
 * the deciding scores: the one reading of these names that the CLIs, the ROS node and the Python
 * module share.
 */
#pragma once

#include <pcl_frontier/common/parse.h>
#include <pcl_frontier/filters/frontier_defaults.h>
#include <pcl_frontier/filters/frontier_filter.h>
#include <pcl_frontier/filters/hole_filter.h>
#include <pcl_frontier/filters/neighbour_count_filter.h>
#include <pcl_frontier/filters/plane_distance_filter.h>
#include <pcl_frontier/filters/plane_projection_filter.h>

#include <sstream>
#include <string>
#include <vector>

namespace pcl_frontier
{
  /** \brief The thresholds the filters of a chain are built with; each defaults to its filter's
    * own default, the value of the same name in FrontierDefaults. */
  struct FilterChainThresholds
  {
      /** \brief NeighbourCountFilter's neighbour count T_points, in points (0: derived from
        * LNR and MPD). */
      double count_threshold = FrontierDefaults::count_threshold;
      /** \brief PlaneDistanceFilter's plane distance T_f, in metres. */
      double plane_distance_threshold = FrontierDefaults::plane_distance_threshold;
      /** \brief PlaneProjectionFilter's projected-score threshold T_p, dimensionless. */
      double projected_threshold = FrontierDefaults::projected_threshold;
      /** \brief HoleFilter's reach R, in LNR. */
      double hole_reach = FrontierDefaults::hole_reach;
      /** \brief HoleFilter's cone half-angle alpha, in degrees. */
      double hole_cone_angle = FrontierDefaults::hole_cone_angle;
      /** \brief HoleFilter's elevation limit beta, in degrees. */
      double hole_elevation = FrontierDefaults::hole_elevation;
      /** \brief HoleFilter's number of points N_h in the cone that makes a hole. */
      unsigned int hole_min_points = FrontierDefaults::hole_min_points;
      /** \brief HoleFilter's neighbour fraction phi (0: no limit). */
      double hole_neighbour_fraction = FrontierDefaults::hole_neighbour_fraction;
  };

  /** \brief The false-positive filters a chain may name. */
  enum class FalsePositiveFilterKind
  {
    /** No filter ("none"). */
    None,
    /** NeighbourCountFilter ("count"). */
    Count,
    /** PlaneDistanceFilter ("plane_distance"). */
    PlaneDistance,
    /** PlaneProjectionFilter ("plane_projection"). */
    PlaneProjection,
    /** HoleFilter ("hole"). */
    Hole
  };

  /** \brief The names of the filters in a chain, as the CLIs' -filter, the ROS node's ~filter and
    * the Python module's filters= take them. */
  constexpr parse::EnumName<FalsePositiveFilterKind> kFalsePositiveFilterNames[] = {
    {FalsePositiveFilterKind::None, "none"},
    {FalsePositiveFilterKind::Count, "count"},
    {FalsePositiveFilterKind::PlaneDistance, "plane_distance"},
    {FalsePositiveFilterKind::PlaneProjection, "plane_projection"},
    {FalsePositiveFilterKind::Hole, "hole"}};

  /** \brief The names of the deciding scores (FrontierDecision), as the CLIs' -score takes
    * them. */
  constexpr parse::EnumName<FrontierDecision> kFrontierDecisionNames[] = {
    {FrontierDecision::PlainScore, "plain"}, {FrontierDecision::Confidence, "confidence"}};

  /** \brief The names of a comma-separated chain, in order ("count,plane_distance" gives two;
    * an empty chain none). Names are not checked here; "none" is kept. */
  inline std::vector<std::string>
  splitFilterChain (const std::string& chain)
  {
    std::vector<std::string> names;
    std::stringstream stream (chain);
    std::string name;
    while (std::getline (stream, name, ','))
      names.push_back (name);
    return (names);
  }

  /** \brief The false-positive filters named by \a names, in order, each with its threshold
    * from \a thresholds; "none" adds nothing.
    * \param[in] names count, plane_distance, plane_projection, hole or none
    * \param[out] filters the filters; empty when a name is unknown
    * \param[in] thresholds the filters' thresholds (default: each filter's default)
    * \return "" or, for an unknown name, "unknown filter 'NAME' (none, count, ...)" */
  template <typename PointT>
  std::string
  makeFalsePositiveFilters (const std::vector<std::string>& names,
                            std::vector<typename FrontierFilter<PointT>::Ptr>& filters,
                            const FilterChainThresholds& thresholds = FilterChainThresholds ())
  {
    filters.clear ();
    for (const std::string& name : names)
    {
      FalsePositiveFilterKind kind = FalsePositiveFilterKind::None;
      if (!parse::enumFromName (kFalsePositiveFilterNames, name, kind))
      {
        filters.clear ();
        return ("unknown filter '" + name + "' (" +
                parse::enumNames (kFalsePositiveFilterNames, ", ") + ")");
      }
      switch (kind)
      {
        case FalsePositiveFilterKind::None:
          break;
        case FalsePositiveFilterKind::Count:
        {
          auto filter = pcl::make_shared<NeighbourCountFilter<PointT> > ();
          filter->setCountThreshold (thresholds.count_threshold);
          filters.push_back (filter);
          break;
        }
        case FalsePositiveFilterKind::PlaneDistance:
        {
          auto filter = pcl::make_shared<PlaneDistanceFilter<PointT> > ();
          filter->setPlaneDistanceThreshold (thresholds.plane_distance_threshold);
          filters.push_back (filter);
          break;
        }
        case FalsePositiveFilterKind::PlaneProjection:
        {
          auto filter = pcl::make_shared<PlaneProjectionFilter<PointT> > ();
          filter->setProjectedThreshold (thresholds.projected_threshold);
          filters.push_back (filter);
          break;
        }
        case FalsePositiveFilterKind::Hole:
        {
          auto filter = pcl::make_shared<HoleFilter<PointT> > ();
          filter->setReach (thresholds.hole_reach);
          filter->setConeAngle (thresholds.hole_cone_angle);
          filter->setElevationLimit (thresholds.hole_elevation);
          filter->setMinHolePoints (thresholds.hole_min_points);
          filter->setNeighbourFraction (thresholds.hole_neighbour_fraction);
          filters.push_back (filter);
          break;
        }
      }
    }
    return ("");
  }
} // namespace pcl_frontier
