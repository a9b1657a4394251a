/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file voxel_frontier_detector.h
 *  \brief VoxelFrontierDetector: the voxel-map baseline of the method's chapter 4, frontier
 *  voxels on an OctoMap (part of the pcl_frontier::sim library, which depends on OctoMap).
 */
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <octomap/OcTree.h>

#include <Eigen/Geometry>

#include <memory>
#include <unordered_set>

namespace pcl_frontier
{
  /** \brief VoxelFrontierDetector keeps an octomap::OcTree of the scans and reports its frontier
    * voxels, the method's definition in 4.1.1: an occupied voxel that is 6-adjacent to a free
    * voxel that is itself 6-adjacent to an unknown voxel.
    *
    * insert() transforms a sensor-frame scan to the world and inserts it with OctoMap's ray
    * casting from the sensor origin (every voxel a ray crosses becomes more free, the end voxel
    * more occupied; OctoMap's default sensor model). The frontier set is updated incrementally:
    * OctoMap's change detection gives the voxels whose state (unknown, free, occupied) changed,
    * and only the occupied voxels within 6-neighbour distance 2 of them are judged again, which
    * gives the same set as judging every voxel (recomputeFrontiers()).
    * \code
    * pcl_frontier::VoxelFrontierDetector<pcl::PointXYZ> voxels;
    * voxels.setResolution (0.1);
    * voxels.insert (*scan, sensor_pose);
    * pcl::PointCloud<pcl::PointXYZ> frontiers;
    * voxels.getFrontierCloud (frontiers);     // voxel centres
    * \endcode
    * \ingroup evaluation
    * \methodsource
    */
  template <typename PointT>
  class VoxelFrontierDetector
  {
    public:
      using PointCloud = pcl::PointCloud<PointT>;
      using Ptr = pcl::shared_ptr<VoxelFrontierDetector<PointT> >;
      using ConstPtr = pcl::shared_ptr<const VoxelFrontierDetector<PointT> >;

      VoxelFrontierDetector ();

      /** \brief Set the voxel edge length, in metres (default 0.1); clears the map. */
      void
      setResolution (double resolution);

      /** \brief Get the voxel edge length, in metres. */
      inline double
      getResolution () const
      {
        return (resolution_);
      }

      /** \brief Set the longest ray inserted, in metres; longer rays are truncated and their end
        * is not marked occupied; a value <= 0 (the default -1) inserts every ray in full. */
      inline void
      setMaxRange (double max_range)
      {
        max_range_ = max_range;
      }

      /** \brief Get the longest ray inserted, in metres (<= 0: no limit). */
      inline double
      getMaxRange () const
      {
        return (max_range_);
      }

      /** \brief Insert a scan in the sensor frame taken from \a sensor_pose (sensor to world)
        * and update the frontiers: insertScan() then updateFrontiers(). Non-finite points are
        * skipped. Returns false (PCL_ERROR) on an invalid resolution. */
      bool
      insert (const PointCloud& scan, const Eigen::Affine3f& sensor_pose);

      /** \brief Insert world-frame points seen from \a sensor_origin (world frame) and update
        * the frontiers. */
      bool
      insert (const PointCloud& world_points, const Eigen::Vector3f& sensor_origin);

      /** \brief Only the OctoMap part of insert(): ray-cast the scan into the map; the voxels
        * whose state changed wait for updateFrontiers(). */
      bool
      insertScan (const PointCloud& world_points, const Eigen::Vector3f& sensor_origin);

      /** \brief Re-judge the voxels near every state change since the last update. */
      void
      updateFrontiers ();

      /** \brief Number of frontier voxels. */
      inline std::size_t
      size () const
      {
        return (frontiers_.size ());
      }

      /** \brief Number of occupied voxels at the finest resolution (pruned nodes expanded). */
      std::size_t
      occupiedCount () const;

      /** \brief The frontier voxel centres, sorted by voxel key (deterministic). Only x y z of
        * the points are set. */
      void
      getFrontierCloud (PointCloud& cloud) const;

      /** \brief Judge every occupied voxel of the map from scratch and replace the frontier set
        * (what the incremental update must agree with). */
      void
      recomputeFrontiers ();

      /** \brief The frontier set computed from scratch, without touching the kept set. */
      void
      computeAllFrontiers (PointCloud& cloud) const;

      /** \brief Forget the map and the frontiers. */
      void
      clear ();

      /** \brief The OctoMap. */
      inline const octomap::OcTree&
      getOctree () const
      {
        return (*tree_);
      }

    private:
      using KeySet = std::unordered_set<octomap::OcTreeKey, octomap::OcTreeKey::KeyHash>;

      /** \brief The definition of 4.1.1 for the voxel at \a key. */
      bool
      isFrontier (const octomap::OcTreeKey& key) const;

      void
      allOccupiedKeys (KeySet& keys) const;

      void
      toCloud (const KeySet& keys, PointCloud& cloud) const;

      double resolution_ = 0.1;
      double max_range_ = -1.0;
      std::unique_ptr<octomap::OcTree> tree_;
      KeySet frontiers_;
  };
} // namespace pcl_frontier

#ifdef PCL_NO_PRECOMPILE
#include <pcl_frontier/evaluation/impl/voxel_frontier_detector.hpp>
#endif
