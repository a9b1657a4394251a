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
  see_through_counts_.clear ();
  last_removal_ = MapRemoval<PointT> ();
  removed_count_ = 0;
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
  removeSeenThrough (scan, pose);
  PointCloud world;
  if constexpr (pcl::traits::has_field<PointT, pcl::fields::normal_x>::value)
    pcl::transformPointCloudWithNormals (scan, world, pose, true);
  else
    pcl::transformPointCloud (scan, world, pose, true);
  return (insert (world));
}

template <typename PointT>
void
pcl_frontier::PointCloudMap<PointT>::setSeeThroughParameters (const SeeThroughParameters& p)
{
  if (!(p.angular_resolution > 0.0 && p.angular_resolution <= 0.5 * M_PI) ||
      !(p.range_noise >= 0.0 && std::isfinite (p.range_noise)) ||
      !(p.margin >= 0.0 && std::isfinite (p.margin)) || p.min_scans < 1 || p.min_scans > 255)
  {
    PCL_ERROR ("[pcl_frontier::PointCloudMap::setSeeThroughParameters] Invalid see-through "
               "parameters: angular resolution %g rad (in (0, pi/2]), range noise %g m (>= 0), "
               "margin %g m (>= 0), min scans %u (1 to 255); keeping the current ones.\n",
               p.angular_resolution, p.range_noise, p.margin, p.min_scans);
    return;
  }
  see_through_parameters_ = p;
}

template <typename PointT>
void
pcl_frontier::PointCloudMap<PointT>::removeSeenThrough (const PointCloud& scan,
                                                        const Eigen::Affine3f& sensor_pose)
{
  last_removal_.size_before = cloud_->size ();
  last_removal_.removed.clear ();
  last_removal_.points.clear ();
  if (!see_through_ || cloud_->empty () || scan.empty ())
    return;
  if (!sensor_pose.matrix ().allFinite ())
  {
    PCL_WARN ("[pcl_frontier::PointCloudMap::insert] Non-finite sensor pose (translation %g %g "
              "%g): no see-through removal for this scan.\n",
              sensor_pose.translation ().x (), sensor_pose.translation ().y (),
              sensor_pose.translation ().z ());
    return;
  }
  // The returns in the sensor frame, and the world-frame box of the rays (the sensor and the
  // returns), which holds every map point a ray can pass through.
  const Eigen::Affine3d pose = sensor_pose.cast<double> ();
  Eigen::Vector3d lo = pose.translation (), hi = lo;
  std::vector<float> xyz;
  xyz.reserve (3 * scan.size ());
  for (const PointT& p : scan)
  {
    if (!pcl::isXYZFinite (p))
      continue;
    xyz.insert (xyz.end (), {p.x, p.y, p.z});
    const Eigen::Vector3d w = pose * Eigen::Vector3d (p.x, p.y, p.z);
    lo = lo.cwiseMin (w);
    hi = hi.cwiseMax (w);
  }
  if (xyz.empty ())
    return;
  SphericalRangeImage image;
  image.build (xyz, see_through_parameters_.angular_resolution);
  see_through_counts_.resize (cloud_->size (), 0);
  pcl::Indices removed;
  countSeenThrough (image, pose.inverse (), lo, hi, removed);
  if (removed.empty ())
    return;
  std::sort (removed.begin (), removed.end ());
  last_removal_.removed = removed;
  for (const auto index : removed)
    last_removal_.points.push_back ((*cloud_)[index]);
  compactRemoved ();
  removed_count_ += removed.size ();
}

template <typename PointT>
std::vector<std::uint32_t>
pcl_frontier::PointCloudMap<PointT>::cellsInReach (const Eigen::Vector3d& sensor, double reach,
                                                   const CellCoordinates& c_lo,
                                                   const CellCoordinates& c_hi) const
{
  // The cells of the box (one by one, or the whole table when it holds fewer cells than the
  // box) that reach into the sphere of the scan's farthest return plus the clearance.
  const double cell_size = 1.0 / inverse_cell_size_;
  std::vector<std::uint32_t> heads;
  const auto take = [&] (const CellCoordinates& cell, std::uint32_t head)
  {
    const Eigen::Vector3d centre ((cell.x + 0.5) * cell_size, (cell.y + 0.5) * cell_size,
                                  (cell.z + 0.5) * cell_size);
    if ((centre - sensor).squaredNorm () <= reach * reach)
      heads.push_back (head);
  };
  const double box_cells = (static_cast<double> (c_hi.x) - c_lo.x + 1.0) *
                           (static_cast<double> (c_hi.y) - c_lo.y + 1.0) *
                           (static_cast<double> (c_hi.z) - c_lo.z + 1.0);
  if (box_cells > static_cast<double> (cells_.size ()))
    cells_.forEach (
      [&] (const CellCoordinates& cell, std::uint32_t head)
      {
        if (cell.x >= c_lo.x && cell.x <= c_hi.x && cell.y >= c_lo.y && cell.y <= c_hi.y &&
            cell.z >= c_lo.z && cell.z <= c_hi.z)
          take (cell, head);
      });
  else
  {
    CellCoordinates cell;
    for (cell.z = c_lo.z; cell.z <= c_hi.z; ++cell.z)
      for (cell.y = c_lo.y; cell.y <= c_hi.y; ++cell.y)
        for (cell.x = c_lo.x; cell.x <= c_hi.x; ++cell.x)
        {
          const std::uint32_t head = cells_.find (cell);
          if (head != CellTable::kEmpty)
            take (cell, head);
        }
  }
  return (heads);
}

template <typename PointT>
void
pcl_frontier::PointCloudMap<PointT>::countSeenThrough (const SphericalRangeImage& image,
                                                       const Eigen::Affine3d& to_sensor,
                                                       const Eigen::Vector3d& lo,
                                                       const Eigen::Vector3d& hi,
                                                       pcl::Indices& removed)
{
  const SeeThroughParameters& p = see_through_parameters_;
  const double clearance = min_point_distance_ + 3.0 * p.range_noise + p.margin;
  CellCoordinates c_lo, c_hi;
  if (!CellTable::cellOf (lo.x (), lo.y (), lo.z (), inverse_cell_size_, c_lo) ||
      !CellTable::cellOf (hi.x (), hi.y (), hi.z (), inverse_cell_size_, c_hi))
    return;
  const std::vector<std::uint32_t> heads =
    cellsInReach (to_sensor.inverse ().translation (),
                  image.maxRange () + clearance + 0.87 / inverse_cell_size_, c_lo, c_hi);
  for (const std::uint32_t head : heads)
    for (std::uint32_t j = head; j != CellTable::kEmpty; j = next_[j])
    {
      const PointT& q = (*cloud_)[j];
      const Eigen::Vector3d s = to_sensor * Eigen::Vector3d (q.x, q.y, q.z);
      std::uint8_t& count = see_through_counts_[j];
      switch (image.classify (s.x (), s.y (), s.z (), clearance))
      {
        case SphericalRangeImage::Evidence::SeenThrough:
          count = static_cast<std::uint8_t> (std::min (255, count + 1));
          if (count >= p.min_scans)
            removed.push_back (static_cast<pcl::index_t> (j));
          break;
        case SphericalRangeImage::Evidence::Seen:
          count = 0;
          break;
        case SphericalRangeImage::Evidence::Unknown:
          break;
      }
    }
}

template <typename PointT>
void
pcl_frontier::PointCloudMap<PointT>::compactRemoved ()
{
  last_removal_.compact (*cloud_);
  last_removal_.compact (see_through_counts_);
  cloud_->width = static_cast<std::uint32_t> (cloud_->size ());
  cloud_->height = 1;
  rebuildCells ();
}

#define PCL_INSTANTIATE_PointCloudMap(T) template class PCL_EXPORTS pcl_frontier::PointCloudMap<T>;
