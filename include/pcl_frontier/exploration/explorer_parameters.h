/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file explorer_parameters.h
 *  \brief ExplorerParameters: the settings of a FrontierExplorer, named as the ROS node's
 *  parameters.
 */
#pragma once

#include <pcl_frontier/filters/frontier_defaults.h>

#include <string>

namespace pcl_frontier
{
  /** \brief The settings of a FrontierExplorer. Field names are those of the ROS node's private
    * parameters (~radius, ~threshold, ...; ~mpd sets min_point_distance), so one check serves
    * every front end. The method's defaults are FrontierDefaults'. */
  struct ExplorerParameters
  {
      /** \brief Minimal point distance MPD of the map, in metres (> 0; default
        * FrontierDefaults::min_point_distance); also the pcl::VoxelGrid leaf size of the scans. */
      double min_point_distance = FrontierDefaults::min_point_distance;
      /** \brief Local neighbourhood radius LNR, in metres (> MPD; default
        * FrontierDefaults::radius). */
      double radius = FrontierDefaults::radius;
      /** \brief Threshold T on ||P_t - P_m|| / LNR (in (0, 1); default
        * FrontierDefaults::threshold). */
      double threshold = FrontierDefaults::threshold;
      /** \brief The false-positive filters: none, count, plane_distance, plane_projection, hole,
        * or a comma-separated chain of them, each with its default threshold (default
        * FrontierDefaults::filter_chain, none). */
      std::string filter = FrontierDefaults::filter_chain;
      /** \brief Minimum number of frontier points of a goal's cluster (default 10; >= 1). */
      int min_cluster_size = 10;
      /** \brief Cluster tolerance, in metres (default 0.4; > 0): frontier points closer than this
        * join one cluster. */
      double cluster_tolerance = 0.4;
      /** \brief Stand-off of a goal beyond its cluster's centroid, in metres (default 1; >= 0). */
      double standoff = 1.0;
      /** \brief Radius of a blacklisted place, in metres (default 1; >= 0). */
      double blacklist_radius = 1.0;
      /** \brief OpenMP threads (default 0: all cores; >= 0). Results do not depend on it. */
      int threads = 0;
      /** \brief Align each scan of insertScan() to the map before inserting it (PointCloudMap's
        * ScanRegistration, its defaults; default false). */
      bool register_scans = false;
      /** \brief Remove the map points that later scans of insertScan() see through
        * (PointCloudMap's see-through removal, its defaults; default false). */
      bool see_through = false;
  };
} // namespace pcl_frontier
