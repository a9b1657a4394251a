/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file
 * The false-positive filters named in a chain such as "count,plane_distance": the one reading
 * of filter names that the CLIs, the ROS node and the Python module share.
 */
#pragma once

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
    * own default. */
  struct FilterChainThresholds
  {
      /** \brief NeighbourCountFilter's neighbour count (default 0: derived from LNR and MPD). */
      double count_threshold = 0.0;
      /** \brief PlaneDistanceFilter's plane distance in metres (default 0.05). */
      double plane_distance_threshold = 0.05;
      /** \brief PlaneProjectionFilter's projected-score threshold (default 0.20). */
      double projected_threshold = 0.20;
      /** \brief HoleFilter's reach, in LNR (default 2.5). */
      double hole_reach = 2.5;
      /** \brief HoleFilter's cone half-angle, in degrees (default 30). */
      double hole_cone_angle = 30.0;
      /** \brief HoleFilter's elevation limit, in degrees (default 10). */
      double hole_elevation = 10.0;
      /** \brief HoleFilter's number of points in the cone that makes a hole (default 5). */
      unsigned int hole_min_points = 5;
      /** \brief HoleFilter's neighbour fraction phi (default 0: no limit). */
      double hole_neighbour_fraction = 0.0;
  };

  /** \brief The names a filter chain may hold, as listed in error messages. */
  constexpr const char* kFilterChainNames = "none, count, plane_distance, plane_projection, hole";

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
      if (name == "none")
        continue;
      if (name == "count")
      {
        auto filter = pcl::make_shared<NeighbourCountFilter<PointT> > ();
        filter->setCountThreshold (thresholds.count_threshold);
        filters.push_back (filter);
      }
      else if (name == "plane_distance")
      {
        auto filter = pcl::make_shared<PlaneDistanceFilter<PointT> > ();
        filter->setPlaneDistanceThreshold (thresholds.plane_distance_threshold);
        filters.push_back (filter);
      }
      else if (name == "plane_projection")
      {
        auto filter = pcl::make_shared<PlaneProjectionFilter<PointT> > ();
        filter->setProjectedThreshold (thresholds.projected_threshold);
        filters.push_back (filter);
      }
      else if (name == "hole")
      {
        auto filter = pcl::make_shared<HoleFilter<PointT> > ();
        filter->setReach (thresholds.hole_reach);
        filter->setConeAngle (thresholds.hole_cone_angle);
        filter->setElevationLimit (thresholds.hole_elevation);
        filter->setMinHolePoints (thresholds.hole_min_points);
        filter->setNeighbourFraction (thresholds.hole_neighbour_fraction);
        filters.push_back (filter);
      }
      else
      {
        filters.clear ();
        return ("unknown filter '" + name + "' (" + kFilterChainNames + ")");
      }
    }
    return ("");
  }
} // namespace pcl_frontier
