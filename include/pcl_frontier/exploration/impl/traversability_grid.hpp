/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_frontier/exploration/traversability_grid.h>

#include <pcl/common/point_tests.h>
#include <pcl/console/print.h>

#include <algorithm>
#include <cmath>
#include <limits>

template <typename PointT>
bool
pcl_frontier::TraversabilityGrid<PointT>::checkParameters () const
{
  const char* name = name_.c_str ();
  if (!(cell_ > 0.f) || !std::isfinite (cell_))
  {
    PCL_ERROR ("[pcl_frontier::%s] Invalid cell size %g m: it must be positive and finite.\n", name,
               cell_);
    return (false);
  }
  const float dims[] = {robot_.radius, robot_.height, robot_.max_step, robot_.max_slope_deg,
                        robot_.sensor_height};
  const char* names[] = {"radius", "height", "max_step", "max_slope_deg", "sensor_height"};
  for (int k = 0; k < 5; ++k)
    if (!(dims[k] >= 0.f) || !std::isfinite (dims[k]))
    {
      PCL_ERROR ("[pcl_frontier::%s] Invalid robot %s %g: it must be >= 0 and finite.\n", name,
                 names[k], dims[k]);
      return (false);
    }
  if (!(robot_.max_slope_deg < 90.f) || !(robot_.height > robot_.max_step))
  {
    PCL_ERROR ("[pcl_frontier::%s] Invalid robot: slope %g deg must be < 90 and height %g m above "
               "max_step %g m.\n",
               name, robot_.max_slope_deg, robot_.height, robot_.max_step);
    return (false);
  }
  if (min_floor_points_ < 1 || !(floor_band_ > 0.f) || !(floor_band_ <= robot_.max_step))
  {
    PCL_ERROR ("[pcl_frontier::%s] Invalid floor band %g m with %u points: the band must lie in "
               "(0, max_step] "
               "and hold at least 1 point.\n",
               name, floor_band_, min_floor_points_);
    return (false);
  }
  if (!input_)
  {
    PCL_ERROR ("[pcl_frontier::%s] No input cloud.\n", name);
    return (false);
  }
  return (true);
}

template <typename PointT>
bool
pcl_frontier::TraversabilityGrid<PointT>::compute ()
{
  columns_.clear ();
  footprint_.clear ();
  traversable_count_ = 0;
  valid_ = false;
  if (!checkParameters ())
    return (false);
  const int reach = static_cast<int> (std::ceil (robot_.radius / cell_));
  for (int dx = -reach; dx <= reach; ++dx)
    for (int dy = -reach; dy <= reach; ++dy)
      if (std::hypot (static_cast<float> (dx), static_cast<float> (dy)) * cell_ <= robot_.radius)
        footprint_.emplace_back (dx, dy);
  std::vector<Key> touched;
  for (std::size_t i = 0; i < input_->size (); ++i)
    addPoint (static_cast<pcl::index_t> (i), touched);
  valid_ = true;
  refresh (std::move (touched));
  return (true);
}

template <typename PointT>
bool
pcl_frontier::TraversabilityGrid<PointT>::update (const pcl::Indices& added)
{
  if (!valid_)
    return (compute ());
  for (const auto index : added)
    if (index < 0 || static_cast<std::size_t> (index) >= input_->size ())
    {
      PCL_ERROR ("[pcl_frontier::%s::update] Index %d out of range (the map has %zu points).\n",
                 name_.c_str (), static_cast<int> (index), input_->size ());
      columns_.clear ();
      traversable_count_ = 0;
      valid_ = false;
      return (false);
    }
  std::vector<Key> touched;
  for (const auto index : added)
    addPoint (index, touched);
  refresh (std::move (touched));
  return (true);
}

template <typename PointT>
bool
pcl_frontier::TraversabilityGrid<PointT>::addPoint (pcl::index_t index, std::vector<Key>& touched)
{
  const PointT& p = (*input_)[index];
  if (!pcl::isXYZFinite (p))
    return (false);
  const CellIndex c = cellOf (p.getVector3fMap ());
  const Key key = keyOf (c.x (), c.y ());
  Column& column = columns_[key];
  if (column.z.empty ())
    column.floor = std::numeric_limits<float>::quiet_NaN ();
  column.z.push_back (p.z);
  touched.push_back (key);
  return (true);
}

template <typename PointT>
void
pcl_frontier::TraversabilityGrid<PointT>::evaluateColumn (Column& column) const
{
  std::sort (column.z.begin (), column.z.end ());
  const std::vector<float>& z = column.z;
  column.floor = std::numeric_limits<float>::quiet_NaN ();
  column.blocked = false;
  for (std::size_t i = 0; i < z.size (); ++i)
  {
    const auto end = std::upper_bound (z.begin () + i, z.end (), z[i] + floor_band_);
    const std::size_t n = static_cast<std::size_t> (end - (z.begin () + i));
    if (n >= min_floor_points_)
    {
      column.floor = z[i + n / 2];
      break;
    }
  }
  if (std::isnan (column.floor))
    return;
  const auto low = std::upper_bound (z.begin (), z.end (), column.floor + robot_.max_step);
  column.blocked = low != z.end () && *low <= column.floor + robot_.height;
}

template <typename PointT>
const typename pcl_frontier::TraversabilityGrid<PointT>::Column*
pcl_frontier::TraversabilityGrid<PointT>::find (int ix, int iy) const
{
  const auto it = columns_.find (keyOf (ix, iy));
  return (it == columns_.end () ? nullptr : &it->second);
}

template <typename PointT>
bool
pcl_frontier::TraversabilityGrid<PointT>::isRough (int ix, int iy) const
{
  const Column* self = find (ix, iy);
  const float f = self->floor;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
    {
      const Column* n = (dx || dy) ? find (ix + dx, iy + dy) : nullptr;
      if (n && !std::isnan (n->floor) && std::abs (n->floor - f) > robot_.max_step)
        return (true);
    }
  // Gradient by central (or one-sided) differences over the known 4-neighbours.
  float g[2] = {0.f, 0.f};
  for (int axis = 0; axis < 2; ++axis)
  {
    const Column* plus = find (ix + (axis == 0), iy + (axis == 1));
    const Column* minus = find (ix - (axis == 0), iy - (axis == 1));
    const bool has_plus = plus && !std::isnan (plus->floor);
    const bool has_minus = minus && !std::isnan (minus->floor);
    if (has_plus && has_minus)
      g[axis] = (plus->floor - minus->floor) / (2.f * cell_);
    else if (has_plus)
      g[axis] = (plus->floor - f) / cell_;
    else if (has_minus)
      g[axis] = (f - minus->floor) / cell_;
  }
  const float max_gradient = std::tan (robot_.max_slope_deg * static_cast<float> (M_PI) / 180.f);
  return (std::hypot (g[0], g[1]) > max_gradient);
}

template <typename PointT>
bool
pcl_frontier::TraversabilityGrid<PointT>::fitsFootprint (int ix, int iy) const
{
  for (const auto& offset : footprint_)
  {
    const Column* c = find (ix + offset.x (), iy + offset.y ());
    if (!c || std::isnan (c->floor) || c->blocked || c->rough)
      return (false);
  }
  return (true);
}

template <typename PointT>
void
pcl_frontier::TraversabilityGrid<PointT>::refresh (std::vector<Key> touched)
{
  std::sort (touched.begin (), touched.end ());
  touched.erase (std::unique (touched.begin (), touched.end ()), touched.end ());
  for (const Key key : touched)
    evaluateColumn (columns_[key]);
  // Rough depends on the 8-neighbours' floors; traversable on the footprint's flags.
  std::vector<Key> rough_cells;
  for (const Key key : touched)
  {
    const int ix = static_cast<int> (key >> 32),
              iy = static_cast<int> (static_cast<std::uint32_t> (key));
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        if (find (ix + dx, iy + dy))
          rough_cells.push_back (keyOf (ix + dx, iy + dy));
  }
  std::sort (rough_cells.begin (), rough_cells.end ());
  rough_cells.erase (std::unique (rough_cells.begin (), rough_cells.end ()), rough_cells.end ());
  std::vector<Key> centres;
  for (const Key key : rough_cells)
  {
    Column& column = columns_[key];
    const int ix = static_cast<int> (key >> 32),
              iy = static_cast<int> (static_cast<std::uint32_t> (key));
    column.rough = !std::isnan (column.floor) && isRough (ix, iy);
    for (const auto& offset : footprint_)
      if (find (ix - offset.x (), iy - offset.y ()))
        centres.push_back (keyOf (ix - offset.x (), iy - offset.y ()));
  }
  std::sort (centres.begin (), centres.end ());
  centres.erase (std::unique (centres.begin (), centres.end ()), centres.end ());
  for (const Key key : centres)
  {
    Column& column = columns_[key];
    const int ix = static_cast<int> (key >> 32),
              iy = static_cast<int> (static_cast<std::uint32_t> (key));
    const bool traversable = fitsFootprint (ix, iy);
    if (traversable != column.traversable)
    {
      if (traversable)
        ++traversable_count_;
      else
        --traversable_count_;
    }
    column.traversable = traversable;
  }
}

template <typename PointT>
bool
pcl_frontier::TraversabilityGrid<PointT>::isKnown (const CellIndex& cell) const
{
  const Column* c = find (cell.x (), cell.y ());
  return (c && !std::isnan (c->floor));
}

template <typename PointT>
bool
pcl_frontier::TraversabilityGrid<PointT>::isTraversable (const CellIndex& cell) const
{
  const Column* c = find (cell.x (), cell.y ());
  return (c && c->traversable);
}

template <typename PointT>
float
pcl_frontier::TraversabilityGrid<PointT>::floorHeight (const CellIndex& cell) const
{
  const Column* c = find (cell.x (), cell.y ());
  return (c ? c->floor : std::numeric_limits<float>::quiet_NaN ());
}

template <typename PointT>
typename pcl_frontier::TraversabilityGrid<PointT>::CellIndex
pcl_frontier::TraversabilityGrid<PointT>::cellOf (const Eigen::Vector3f& p) const
{
  return (CellIndex (static_cast<int> (std::floor (p.x () / cell_)),
                     static_cast<int> (std::floor (p.y () / cell_))));
}

template <typename PointT>
Eigen::Vector3f
pcl_frontier::TraversabilityGrid<PointT>::cellCentre (const CellIndex& cell) const
{
  return (Eigen::Vector3f ((static_cast<float> (cell.x ()) + 0.5f) * cell_,
                           (static_cast<float> (cell.y ()) + 0.5f) * cell_, floorHeight (cell)));
}

template <typename PointT>
std::size_t
pcl_frontier::TraversabilityGrid<PointT>::knownCount () const
{
  std::size_t n = 0;
  for (const auto& entry : columns_)
    n += std::isnan (entry.second.floor) ? 0 : 1;
  return (n);
}

template <typename PointT>
std::vector<typename pcl_frontier::TraversabilityGrid<PointT>::CellIndex>
pcl_frontier::TraversabilityGrid<PointT>::getTraversableCells () const
{
  std::vector<CellIndex> cells;
  for (const auto& entry : columns_)
    if (entry.second.traversable)
      cells.emplace_back (static_cast<int> (entry.first >> 32),
                          static_cast<int> (static_cast<std::uint32_t> (entry.first)));
  std::sort (cells.begin (), cells.end (),
             [] (const CellIndex& a, const CellIndex& b)
             {
               return (a.x () < b.x () || (a.x () == b.x () && a.y () < b.y ()));
             });
  return (cells);
}

#define PCL_INSTANTIATE_TraversabilityGrid(T) \
  template class PCL_EXPORTS pcl_frontier::TraversabilityGrid<T>;
