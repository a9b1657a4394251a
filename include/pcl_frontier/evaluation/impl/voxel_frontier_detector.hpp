/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_frontier/evaluation/voxel_frontier_detector.h>

#include <pcl/common/point_tests.h>
#include <pcl/console/print.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace pcl_frontier
{
  namespace voxel_detail
  {
    /** The six face neighbours. */
    static const int kFace[6][3] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                    {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};

    inline octomap::OcTreeKey
    offset (const octomap::OcTreeKey& key, int dx, int dy, int dz)
    {
      return (octomap::OcTreeKey (static_cast<octomap::key_type> (key[0] + dx),
                                  static_cast<octomap::key_type> (key[1] + dy),
                                  static_cast<octomap::key_type> (key[2] + dz)));
    }

    inline bool
    keyLess (const octomap::OcTreeKey& a, const octomap::OcTreeKey& b)
    {
      if (a[2] != b[2])
        return (a[2] < b[2]);
      if (a[1] != b[1])
        return (a[1] < b[1]);
      return (a[0] < b[0]);
    }
  } // namespace voxel_detail
} // namespace pcl_frontier

template <typename PointT>
pcl_frontier::VoxelFrontierDetector<PointT>::VoxelFrontierDetector ()
{
  setResolution (0.1);
}

template <typename PointT>
void
pcl_frontier::VoxelFrontierDetector<PointT>::setResolution (double resolution)
{
  resolution_ = resolution;
  frontiers_.clear ();
  tree_.reset (
    new octomap::OcTree (resolution > 0.0 && std::isfinite (resolution) ? resolution : 0.1));
  tree_->enableChangeDetection (true);
}

template <typename PointT>
void
pcl_frontier::VoxelFrontierDetector<PointT>::clear ()
{
  setResolution (resolution_);
}

template <typename PointT>
bool
pcl_frontier::VoxelFrontierDetector<PointT>::insert (const PointCloud& scan,
                                                     const Eigen::Affine3f& sensor_pose)
{
  PointCloud world;
  world.reserve (scan.size ());
  for (const auto& p : scan)
    if (pcl::isXYZFinite (p))
    {
      PointT q = p;
      q.getVector3fMap () = sensor_pose * p.getVector3fMap ();
      world.push_back (q);
    }
  return (insert (world, Eigen::Vector3f (sensor_pose.translation ())));
}

template <typename PointT>
bool
pcl_frontier::VoxelFrontierDetector<PointT>::insert (const PointCloud& world_points,
                                                     const Eigen::Vector3f& sensor_origin)
{
  if (!insertScan (world_points, sensor_origin))
    return (false);
  updateFrontiers ();
  return (true);
}

template <typename PointT>
bool
pcl_frontier::VoxelFrontierDetector<PointT>::insertScan (const PointCloud& world_points,
                                                         const Eigen::Vector3f& sensor_origin)
{
  if (!(resolution_ > 0.0) || !std::isfinite (resolution_))
  {
    PCL_ERROR ("[pcl_frontier::VoxelFrontierDetector::insert] Invalid resolution %g m: it must be "
               "positive.\n",
               resolution_);
    return (false);
  }
  octomap::Pointcloud cloud;
  cloud.reserve (world_points.size ());
  for (const auto& p : world_points)
    if (pcl::isXYZFinite (p))
      cloud.push_back (p.x, p.y, p.z);
  const octomap::point3d origin (sensor_origin.x (), sensor_origin.y (), sensor_origin.z ());
  tree_->insertPointCloud (cloud, origin, max_range_);
  return (true);
}

template <typename PointT>
void
pcl_frontier::VoxelFrontierDetector<PointT>::updateFrontiers ()
{
  // Re-judge the occupied voxels within 6-neighbour distance 2 of a voxel whose state changed.
  KeySet candidates;
  candidates.reserve (tree_->numChangesDetected () * 8);
  for (auto it = tree_->changedKeysBegin (); it != tree_->changedKeysEnd (); ++it)
  {
    const octomap::OcTreeKey& key = it->first;
    for (int dx = -2; dx <= 2; ++dx)
      for (int dy = -2; dy <= 2; ++dy)
        for (int dz = -2; dz <= 2; ++dz)
          if (std::abs (dx) + std::abs (dy) + std::abs (dz) <= 2)
            candidates.insert (voxel_detail::offset (key, dx, dy, dz));
  }
  tree_->resetChangeDetection ();
  for (const auto& key : candidates)
  {
    if (isFrontier (key))
      frontiers_.insert (key);
    else
      frontiers_.erase (key);
  }
}

template <typename PointT>
bool
pcl_frontier::VoxelFrontierDetector<PointT>::isFrontier (const octomap::OcTreeKey& key) const
{
  const octomap::OcTreeNode* node = tree_->search (key);
  if (!node || !tree_->isNodeOccupied (node))
    return (false);
  for (const auto& f : voxel_detail::kFace)
  {
    const octomap::OcTreeKey free_key = voxel_detail::offset (key, f[0], f[1], f[2]);
    const octomap::OcTreeNode* free_node = tree_->search (free_key);
    if (!free_node || tree_->isNodeOccupied (free_node))
      continue;
    for (const auto& g : voxel_detail::kFace)
      if (!tree_->search (voxel_detail::offset (free_key, g[0], g[1], g[2])))
        return (true);
  }
  return (false);
}

template <typename PointT>
void
pcl_frontier::VoxelFrontierDetector<PointT>::allOccupiedKeys (KeySet& keys) const
{
  keys.clear ();
  const unsigned int max_depth = tree_->getTreeDepth ();
  for (auto it = tree_->begin_leafs (), end = tree_->end_leafs (); it != end; ++it)
  {
    if (!tree_->isNodeOccupied (*it))
      continue;
    // A pruned leaf above the finest depth covers 2^(max_depth - depth) voxels a side.
    const int side = 1 << (max_depth - it.getDepth ());
    const octomap::OcTreeKey base = it.getIndexKey ();
    for (int dx = 0; dx < side; ++dx)
      for (int dy = 0; dy < side; ++dy)
        for (int dz = 0; dz < side; ++dz)
          keys.insert (voxel_detail::offset (base, dx, dy, dz));
  }
}

template <typename PointT>
std::size_t
pcl_frontier::VoxelFrontierDetector<PointT>::occupiedCount () const
{
  std::size_t count = 0;
  const unsigned int max_depth = tree_->getTreeDepth ();
  for (auto it = tree_->begin_leafs (), end = tree_->end_leafs (); it != end; ++it)
    if (tree_->isNodeOccupied (*it))
    {
      const std::size_t side = std::size_t (1) << (max_depth - it.getDepth ());
      count += side * side * side;
    }
  return (count);
}

template <typename PointT>
void
pcl_frontier::VoxelFrontierDetector<PointT>::recomputeFrontiers ()
{
  KeySet occupied;
  allOccupiedKeys (occupied);
  frontiers_.clear ();
  for (const auto& key : occupied)
    if (isFrontier (key))
      frontiers_.insert (key);
}

template <typename PointT>
void
pcl_frontier::VoxelFrontierDetector<PointT>::computeAllFrontiers (PointCloud& cloud) const
{
  KeySet occupied, frontiers;
  allOccupiedKeys (occupied);
  for (const auto& key : occupied)
    if (isFrontier (key))
      frontiers.insert (key);
  toCloud (frontiers, cloud);
}

template <typename PointT>
void
pcl_frontier::VoxelFrontierDetector<PointT>::getFrontierCloud (PointCloud& cloud) const
{
  toCloud (frontiers_, cloud);
}

template <typename PointT>
void
pcl_frontier::VoxelFrontierDetector<PointT>::toCloud (const KeySet& keys, PointCloud& cloud) const
{
  std::vector<octomap::OcTreeKey> sorted (keys.begin (), keys.end ());
  std::sort (sorted.begin (), sorted.end (), voxel_detail::keyLess);
  cloud.clear ();
  cloud.reserve (sorted.size ());
  for (const auto& key : sorted)
  {
    const octomap::point3d c = tree_->keyToCoord (key);
    PointT p;
    p.x = c.x ();
    p.y = c.y ();
    p.z = c.z ();
    cloud.push_back (p);
  }
  cloud.width = static_cast<std::uint32_t> (cloud.size ());
  cloud.height = 1;
  cloud.is_dense = true;
}

#define PCL_INSTANTIATE_VoxelFrontierDetector(T) \
  template class PCL_EXPORTS pcl_frontier::VoxelFrontierDetector<T>;
