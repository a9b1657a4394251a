/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file trail_audit.h
 *  \brief TrailAudit: what moving people and doors leave in a point-cloud map (trail points,
 *  static points removed, frontier clusters on trails, the door's frontier), scan by scan (part
 *  of the pcl_frontier::sim library).
 */
#pragma once

#include <pcl_frontier/exploration/frontier_cluster.h>
#include <pcl_frontier/sim/moving_objects.h>

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <array>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace pcl_frontier
{
  /** \brief TrailAudit's figures over a run. */
  struct TrailAuditResult
  {
      std::size_t static_inserted = 0;      ///< static points ever inserted into the map
      std::size_t static_removed = 0;       ///< of them, not in the final map
      std::size_t trail_inserted = 0;       ///< trail points ever inserted
      std::size_t trail_present = 0;        ///< trail points in the final map
      std::size_t door_inserted = 0;        ///< of trail_inserted, those a closed door covered
      std::size_t door_present = 0;         ///< of them, in the final map
      std::size_t trail_checked = 0;        ///< trail points whose check scan came within the run
      std::size_t trail_left = 0;           ///< of them, still in the map at their check scan
      std::size_t clusters = 0;             ///< goal clusters over all cycles
      std::size_t trail_clusters = 0;       ///< of them, on a trail
      std::size_t trail_cluster_cycles = 0; ///< cycles with at least one cluster on a trail
      /** \brief First scan whose time is at or after the first door's opening (-1: none). */
      long door_open_scan = -1;
      /** \brief The scan count of the first cycle after the opening with a goal cluster in the
        * doorway (-1: never). */
      long door_frontier_scan = -1;

      /** \brief trail_left / trail_checked (NaN when none was checked). */
      double
      trailLeftShare () const;

      /** \brief static_removed / static_inserted (NaN when none was inserted). */
      double
      staticRemovedShare () const;
  };

  /** \brief TrailAudit labels each point inserted into a map by geometry, once, at its insertion:
    * static when it lies within 2 MPD of the static surface (of the nearest of its samples, e.g.
    * SurfaceGroundTruth's), a trail point otherwise (a return of a person or a door, which are
    * not part of the static mesh). Points are named by their coordinates, bit for bit, so the
    * audit does not depend on how the mapper indexes or compacts its cloud.
    *
    * - A trail point inserted at scan k is moved on from at the first scan m > k at which no
    *   moving object covers it (MovingObjects::covers with a 2 MPD margin), and checked at the
    *   first scan j >= m + scan_delay at which none covers it: it is left when still in the map
    *   at j.
    * - A static point is removed when it is not in the final map.
    * - A goal cluster sits on a trail when its centroid or a member lies within the cluster
    *   distance of a trail point in the map.
    * - The doorway of a door is the space it closed: its panel's rectangle swept from 2 MPD
    *   before it to doorway_depth metres behind it (along its normal, which points into the
    *   passage it closes); the door's frontier appears at the first cycle after the opening
    *   with a goal cluster member in it. \code
    * pcl_frontier::TrailAudit audit;
    * audit.setStaticSurface (samples);          // the static mesh's surface samples
    * audit.setMovingObjects (world.moving);
    * audit.addScan (k, time, *map.getCloud (), added);   // after each scan's insert
    * audit.addClusters (scans, time, frontier_cloud, clusters);   // each cycle's goal clusters
    * const pcl_frontier::TrailAuditResult r = audit.getResult (*map.getCloud ());
    * \endcode
    * \ingroup evaluation
    * \beyondmethod{the project's own}
    */
  class TrailAudit
  {
    public:
      using Cloud = pcl::PointCloud<pcl::PointXYZ>;

      /** \brief Set the static surface's samples (world frame) and clear the audit. */
      void
      setStaticSurface (const Cloud::ConstPtr& samples);

      /** \brief Set the moving objects (people, doors) and clear the audit. */
      void
      setMovingObjects (const MovingObjects& moving);

      /** \brief Set the map's minimal point distance MPD, in metres (default 0.1): static within
        * 2 MPD of the surface, covered within 2 MPD of a moving object. */
      inline void
      setMinPointDistance (double mpd)
      {
        mpd_ = mpd;
      }

      /** \brief Set the scans after the move-on scan at which a trail point is checked
        * (default 5). */
      inline void
      setScanDelay (unsigned int scans)
      {
        delay_ = scans;
      }

      /** \brief Set the distance within which a cluster sits on a trail, in metres (default
        * 0.3). */
      inline void
      setClusterDistance (float distance)
      {
        cluster_distance_ = distance;
      }

      /** \brief Set how far the doorway reaches behind the panel, along its normal, in metres
        * (default 5). */
      inline void
      setDoorwayDepth (float depth)
      {
        doorway_depth_ = depth;
      }

      /** \brief Forget every scan and cluster seen. */
      void
      reset ();

      /** \brief True when \a point lies within 2 MPD of the static surface. */
      bool
      isStatic (const pcl::PointXYZ& point) const;

      /** \brief Scan \a scan (index, ascending) at \a time seconds: label the points of \a map at
        * \a added (those the scan inserted), then check the trail points that are due. */
      void
      addScan (std::size_t scan, double time, const Cloud& map, const pcl::Indices& added);

      /** \brief A cycle's goal \a clusters (indices into \a cloud), chosen after \a scans scans at
        * \a time seconds: count those on a trail and look for the door's frontier. */
      void
      addClusters (std::size_t scans, double time, const Cloud& cloud,
                   const std::vector<FrontierCluster>& clusters);

      /** \brief The figures, with \a map the final map. */
      TrailAuditResult
      getResult (const Cloud& map) const;

    private:
      using Key = std::array<std::uint32_t, 3>;
      struct KeyHash
      {
          std::size_t
          operator() (const Key& key) const;
      };
      static Key
      keyOf (const pcl::PointXYZ& point);

      /** A trail point and its check's state. */
      struct TrailPoint
      {
          pcl::PointXYZ point;
          std::size_t inserted = 0;
          long moved_on = -1;
          bool present = true;
          bool done = false;
          bool door = false;
      };

      /** Whether a cluster member or centroid lies within the cluster distance of a trail point
        * in the map (\a tree over them). */
      bool
      onTrail (const Cloud& cloud, const FrontierCluster& cluster,
               const pcl::KdTreeFLANN<pcl::PointXYZ>& tree) const;

      Cloud::ConstPtr samples_;
      pcl::KdTreeFLANN<pcl::PointXYZ> surface_;
      MovingObjects moving_;
      double mpd_ = 0.1;
      unsigned int delay_ = 5;
      float cluster_distance_ = 0.3f;
      float doorway_depth_ = 5.0f;
      std::unordered_set<Key, KeyHash> static_points_;
      std::vector<TrailPoint> trail_;
      std::unordered_map<Key, std::size_t, KeyHash> trail_index_;
      TrailAuditResult result_;
  };
} // namespace pcl_frontier
