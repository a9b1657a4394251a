/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_frontier/mapping/point_cloud_map.h>
#include <pcl_frontier/common/thread_count.h>

#include <pcl/common/point_tests.h>
#include <pcl/common/transforms.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

template <typename PointT>
pcl_frontier::PointCloudMap<PointT>::PointCloudMap () : cloud_ (new PointCloud)
{
  inverse_cell_size_ = 1.0 / (4.0 * min_point_distance_ * (1.0 + 1e-5));
}

template <typename PointT>
void
pcl_frontier::PointCloudMap<PointT>::setMinPointDistance (double mpd)
{
  if (!(mpd > 0.0) || !std::isfinite (mpd))
  {
    PCL_ERROR ("[pcl_frontier::PointCloudMap::setMinPointDistance] Invalid minimal point distance "
               "MPD = %g m: it must be positive and finite; keeping %g m.\n",
               mpd, min_point_distance_);
    return;
  }
  if (mpd == min_point_distance_)
    return;
  min_point_distance_ = mpd;
  inverse_cell_size_ = 1.0 / (4.0 * min_point_distance_ * (1.0 + 1e-5));
  rebuildCells ();
}

template <typename PointT>
void
pcl_frontier::PointCloudMap<PointT>::clear ()
{
  cloud_->clear ();
  cells_.clear ();
  next_.clear ();
  registration_.reset ();
  last_registration_ = RegistrationResult ();
}

template <typename PointT>
std::size_t
pcl_frontier::PointCloudMap<PointT>::overheadBytes () const
{
  return (cells_.memoryBytes () + next_.memoryBytes ());
}

template <typename PointT>
void
pcl_frontier::PointCloudMap<PointT>::rebuildCells ()
{
  cells_ = CellTable ();
  next_.clear ();
  next_.resize (cloud_->size ());
  std::fill (next_.begin (), next_.end (), CellTable::kEmpty);
  cells_.reserve (cloud_->size ());
  for (std::size_t i = 0; i < cloud_->size (); ++i)
  {
    const PointT& p = (*cloud_)[i];
    CellCoordinates cell;
    if (!CellTable::cellOf (p.x, p.y, p.z, inverse_cell_size_, cell))
      continue; // cannot happen for points that were inserted with a smaller cell
    std::uint32_t& head = cells_.insert (cell);
    next_[i] = head;
    head = static_cast<std::uint32_t> (i);
  }
}

template <typename PointT>
bool
pcl_frontier::PointCloudMap<PointT>::occupied (const CellCoordinates& cell, double x, double y,
                                               double z, std::uint32_t lowest) const
{
  const double sqr_mpd = min_point_distance_ * min_point_distance_;
  // The MPD ball is a quarter cell: along each axis it reaches the cell below only when the
  // point lies in the lowest quarter of its cell, the cell above only in the highest quarter
  // (1e-4 cell to spare, far beyond the rounding of the product, which is the one
  // CellTable::cellOf floors). So 1 to 8 cells, 3.4 on average, are looked at; the point's own
  // cell, which holds most of the ball, first.
  const auto side = [this] (double v, std::int32_t c)
  {
    const double f = v * inverse_cell_size_ - static_cast<double> (c);
    return (f < 0.2501 ? -1 : (f > 0.7499 ? 1 : 0));
  };
  const int sx = side (x, cell.x), sy = side (y, cell.y), sz = side (z, cell.z);
  const int reach = (sx != 0 ? 1 : 0) | (sy != 0 ? 2 : 0) | (sz != 0 ? 4 : 0);
  CellCoordinates c;
  for (int k = 0; k < 8; ++k)
  {
    if ((k & reach) != k)
      continue;
    // Cells at the int32 limits wrap around: they are then only looked at needlessly.
    c.x = static_cast<std::int32_t> (static_cast<std::uint32_t> (cell.x) + ((k & 1) ? sx : 0));
    c.y = static_cast<std::int32_t> (static_cast<std::uint32_t> (cell.y) + ((k & 2) ? sy : 0));
    c.z = static_cast<std::int32_t> (static_cast<std::uint32_t> (cell.z) + ((k & 4) ? sz : 0));
    // A chain runs from the newest point down (kEmpty, its end, is above every index).
    for (std::uint32_t j = cells_.find (c); j != CellTable::kEmpty && j >= lowest; j = next_[j])
    {
      const PointT& q = (*cloud_)[j];
      const double ex = static_cast<double> (q.x) - x;
      const double ey = static_cast<double> (q.y) - y;
      const double ez = static_cast<double> (q.z) - z;
      if (ex * ex + ey * ey + ez * ez < sqr_mpd)
        return (true);
    }
  }
  return (false);
}

template <typename PointT>
void
pcl_frontier::PointCloudMap<PointT>::setNumberOfThreads (unsigned int nr_threads)
{
  threads_ = threadCount (nr_threads);
}

template <typename PointT>
pcl::Indices
pcl_frontier::PointCloudMap<PointT>::insert (const PointCloud& world_points)
{
  pcl::Indices added;
  if (cloud_->size () + world_points.size () >= static_cast<std::size_t> (CellTable::kEmpty) ||
      cloud_->size () + world_points.size () >
        static_cast<std::size_t> (std::numeric_limits<pcl::index_t>::max ()))
  {
    PCL_ERROR ("[pcl_frontier::PointCloudMap::insert] The map would exceed %zu points; %zu points "
               "not inserted.\n",
               static_cast<std::size_t> (std::numeric_limits<pcl::index_t>::max ()),
               world_points.size ());
    return (added);
  }
  // With several threads, two passes that give the result of one in scan order: first, in
  // parallel and read-only, which points are free of the map as it was; then, in order, which of
  // those are free of the points this insert adds before them (the newest links of their cells'
  // chains, so this pass is short where the scan overlaps the map). One thread makes one pass.
  const auto n = static_cast<std::ptrdiff_t> (world_points.size ());
  const unsigned int threads = threadCountForWork (threads_, world_points.size ());
  std::vector<std::uint8_t> free_of_map (world_points.size (), 1);
  if (threads > 1)
  {
#pragma omp parallel for num_threads(threads) schedule(static, 1024) default(none) \
  shared(world_points, free_of_map, n)
    for (std::ptrdiff_t k = 0; k < n; ++k)
    {
      const PointT& p = world_points[k];
      CellCoordinates cell;
      free_of_map[k] = pcl::isXYZFinite (p) &&
                       CellTable::cellOf (p.x, p.y, p.z, inverse_cell_size_, cell) &&
                       !occupied (cell, p.x, p.y, p.z, 0);
    }
  }
  // Room for every scan point before the first is appended: when the map's vector must grow,
  // its copy goes to fresh pages faulted in at once (a copy by push_back traps per 4 KiB page).
  const std::size_t needed = cloud_->size () + world_points.size ();
  if (needed > cloud_->points.capacity ())
    growInFreshPages (cloud_->points, std::max (needed, 2 * cloud_->points.capacity ()), needed,
                      threads_);
  const auto lowest = static_cast<std::uint32_t> (threads > 1 ? cloud_->size () : 0);
  for (std::ptrdiff_t k = 0; k < n; ++k)
  {
    const PointT& p = world_points[k];
    CellCoordinates cell;
    if (!free_of_map[k] || !pcl::isXYZFinite (p) ||
        !CellTable::cellOf (p.x, p.y, p.z, inverse_cell_size_, cell) ||
        occupied (cell, p.x, p.y, p.z, lowest))
      continue;
    const auto index = static_cast<std::uint32_t> (cloud_->size ());
    cloud_->push_back (p);
    std::uint32_t& head = cells_.insert (cell);
    next_.push_back (head);
    head = index;
    added.push_back (static_cast<pcl::index_t> (index));
  }
  cloud_->width = static_cast<std::uint32_t> (cloud_->size ());
  cloud_->height = 1;
  cloud_->is_dense = true;
  return (added);
}

template <typename PointT>
pcl::Indices
pcl_frontier::PointCloudMap<PointT>::insert (const PointCloud& scan,
                                             const Eigen::Affine3f& sensor_pose)
{
  Eigen::Affine3f pose = sensor_pose;
  if (register_scans_)
  {
    last_registration_ = registration_.align (scan, sensor_pose, *cloud_);
    pose = last_registration_.pose;
  }
  PointCloud world;
  if constexpr (pcl::traits::has_field<PointT, pcl::fields::normal_x>::value)
    pcl::transformPointCloudWithNormals (scan, world, pose, true);
  else
    pcl::transformPointCloud (scan, world, pose, true);
  return (insert (world));
}

#define PCL_INSTANTIATE_PointCloudMap(T) template class PCL_EXPORTS pcl_frontier::PointCloudMap<T>;
