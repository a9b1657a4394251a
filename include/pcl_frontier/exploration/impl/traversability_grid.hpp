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
  if (!(stand_step_ >= 0.f) || !std::isfinite (stand_step_))
  {
    PCL_ERROR ("[pcl_frontier::%s] Invalid stand step %g m: it must be >= 0 and finite.\n", name,
               stand_step_);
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
  stands_.clear ();
  footprints_.clear ();
  traversable_count_ = 0;
  valid_ = false;
  if (!checkParameters ())
    return (false);
  // n odd, so the centre is a stand position; the lattice pitch cell / n is the same in every cell.
  int n = stand_step_ > 0.f ? static_cast<int> (std::ceil (cell_ / stand_step_ - 1e-4f)) : 1;
  n = std::min (std::max (n, 1), 15) | 1;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      stands_.emplace_back ((static_cast<float> (i) + 0.5f) / static_cast<float> (n) - 0.5f,
                            (static_cast<float> (j) + 0.5f) / static_cast<float> (n) - 0.5f);
  std::stable_sort (stands_.begin (), stands_.end (),
                    [] (const Eigen::Vector2f& a, const Eigen::Vector2f& b)
                    {
                      return (a.squaredNorm () < b.squaredNorm ());
                    });
  const int reach = static_cast<int> (std::ceil (robot_.radius / cell_)) + 1;
  for (auto& stand : stands_)
  {
    stand *= cell_;
    std::vector<Eigen::Vector2i> footprint{Eigen::Vector2i::Zero ()};
    for (int dx = -reach; dx <= reach; ++dx)
      for (int dy = -reach; dy <= reach; ++dy)
        if ((dx || dy) &&
            (Eigen::Vector2f (static_cast<float> (dx) * cell_, static_cast<float> (dy) * cell_) -
             stand)
                .norm () <= robot_.radius)
          footprint.emplace_back (dx, dy);
    footprints_.push_back (std::move (footprint));
  }
  // A blocking point within radius + one cell of a stand position lies at most that far plus
  // half a cell from the centre along each axis.
  obstacle_reach_ = static_cast<int> (std::ceil ((robot_.radius + cell_) / cell_ - 1e-4f));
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
  column.z.push_back (p.z);
  column.points.push_back (p.getVector3fMap ());
  touched.push_back (key);
  return (true);
}

template <typename PointT>
float
pcl_frontier::TraversabilityGrid<PointT>::ownFloor (int ix, int iy) const
{
  const Column* self = find (ix, iy);
  if (!self || self->z.empty ())
    return (std::numeric_limits<float>::quiet_NaN ());
  std::vector<float> around;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      if (const Column* c = find (ix + dx, iy + dy))
        around.insert (around.end (), c->z.begin (), c->z.end ());
  std::sort (around.begin (), around.end ());
  const float half = 0.5f * floor_band_;
  const auto supported = [&] (float z)
  {
    return (static_cast<std::size_t> (
              std::upper_bound (around.begin (), around.end (), z + half) -
              std::lower_bound (around.begin (), around.end (), z - half)) >= min_floor_points_);
  };
  // The lowest supported surface around the cell: a column whose own points all lie higher up
  // (only a tunnel's ceiling, or a ledge) has no floor of its own.
  const auto lowest = std::find_if (around.begin (), around.end (), supported);
  if (lowest == around.end ())
    return (std::numeric_limits<float>::quiet_NaN ());
  for (const float z : self->z)
  {
    if (z > *lowest + robot_.max_step)
      break;
    const auto lo = std::lower_bound (around.begin (), around.end (), z - half);
    const auto hi = std::upper_bound (around.begin (), around.end (), z + half);
    const auto n = static_cast<std::size_t> (hi - lo);
    if (n >= min_floor_points_)
      return (*(lo + n / 2));
  }
  return (std::numeric_limits<float>::quiet_NaN ());
}

template <typename PointT>
float
pcl_frontier::TraversabilityGrid<PointT>::filledFloor (int ix, int iy) const
{
  const int pairs[4][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
  for (const auto& d : pairs)
  {
    const Column* a = find (ix + d[0], iy + d[1]);
    const Column* b = find (ix - d[0], iy - d[1]);
    if (a && b && !std::isnan (a->own_floor) && !std::isnan (b->own_floor) &&
        std::abs (a->own_floor - b->own_floor) <= robot_.max_step)
      return (0.5f * (a->own_floor + b->own_floor));
  }
  return (std::numeric_limits<float>::quiet_NaN ());
}

template <typename PointT>
std::vector<typename pcl_frontier::TraversabilityGrid<PointT>::Key>
pcl_frontier::TraversabilityGrid<PointT>::dilate (const std::vector<Key>& keys, int reach,
                                                  bool create) const
{
  std::vector<Key> out;
  out.reserve (keys.size () * static_cast<std::size_t> ((2 * reach + 1) * (2 * reach + 1)));
  for (const Key key : keys)
  {
    const int ix = static_cast<int> (key >> 32),
              iy = static_cast<int> (static_cast<std::uint32_t> (key));
    for (int dx = -reach; dx <= reach; ++dx)
      for (int dy = -reach; dy <= reach; ++dy)
        if (create || find (ix + dx, iy + dy))
          out.push_back (keyOf (ix + dx, iy + dy));
  }
  std::sort (out.begin (), out.end ());
  out.erase (std::unique (out.begin (), out.end ()), out.end ());
  return (out);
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
      const float apart = std::hypot (static_cast<float> (dx), static_cast<float> (dy)) * cell_;
      if (n && !std::isnan (n->floor) && std::abs (n->floor - f) > robot_.climbable (apart))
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
void
pcl_frontier::TraversabilityGrid<PointT>::gatherObstacles (int ix, int iy,
                                                           std::vector<Eigen::Vector2f>& out) const
{
  out.clear ();
  for (int dx = -obstacle_reach_; dx <= obstacle_reach_; ++dx)
    for (int dy = -obstacle_reach_; dy <= obstacle_reach_; ++dy)
    {
      const Column* c = find (ix + dx, iy + dy);
      if (c && c->blocked)
        out.insert (out.end (), c->obstacles.begin (), c->obstacles.end ());
    }
}

template <typename PointT>
bool
pcl_frontier::TraversabilityGrid<PointT>::fitsFootprint (int ix, int iy, Eigen::Vector2f& stand,
                                                         float& clearance) const
{
  const Eigen::Vector2f centre ((static_cast<float> (ix) + 0.5f) * cell_,
                                (static_cast<float> (iy) + 0.5f) * cell_);
  bool fits = false, gathered = false;
  std::vector<Eigen::Vector2f> obstacles;
  clearance = 0.f;
  stand = centre;
  for (std::size_t k = 0; k < stands_.size (); ++k)
  {
    bool known = true;
    for (const auto& offset : footprints_[k])
    {
      const Column* c = find (ix + offset.x (), iy + offset.y ());
      if (!c || std::isnan (c->floor) || c->rough)
      {
        known = false;
        break;
      }
    }
    if (!known)
      continue;
    if (!gathered)
      gatherObstacles (ix, iy, obstacles);
    gathered = true;
    const Eigen::Vector2f p = centre + stands_[k];
    float squared = (robot_.radius + cell_) * (robot_.radius + cell_);
    for (const auto& obstacle : obstacles)
      squared = std::min (squared, (obstacle - p).squaredNorm ());
    const float d = std::sqrt (squared);
    // Strictly farther: on a tie the position nearer the centre (earlier) is kept.
    if (d > robot_.radius && d > clearance)
    {
      fits = true;
      clearance = d;
      stand = p;
    }
  }
  return (fits);
}

template <typename PointT>
bool
pcl_frontier::TraversabilityGrid<PointT>::isClearBetween (const CellIndex& a,
                                                          const CellIndex& b) const
{
  const Column* ca = find (a.x (), a.y ());
  const Column* cb = find (b.x (), b.y ());
  if (!ca || !cb || !ca->traversable || !cb->traversable)
    return (false);
  const Eigen::Vector2f pa = ca->stand, pb = cb->stand;
  const Eigen::Vector2f along = pb - pa;
  const float length = along.norm ();
  // Every point of the segment lies within half its length of an end.
  if (std::min (ca->clearance, cb->clearance) > robot_.radius + 0.5f * length)
    return (true);
  const float r = robot_.radius;
  const CellIndex lo = cellOf (
    Eigen::Vector3f (std::min (pa.x (), pb.x ()) - r, std::min (pa.y (), pb.y ()) - r, 0.f));
  const CellIndex hi = cellOf (
    Eigen::Vector3f (std::max (pa.x (), pb.x ()) + r, std::max (pa.y (), pb.y ()) + r, 0.f));
  const float squared_length = length * length;
  for (int ix = lo.x (); ix <= hi.x (); ++ix)
    for (int iy = lo.y (); iy <= hi.y (); ++iy)
    {
      const Column* c = find (ix, iy);
      if (!c || !c->blocked)
        continue;
      for (const auto& q : c->obstacles)
      {
        const float t = squared_length > 0.f
                          ? std::max (0.f, std::min (1.f, (q - pa).dot (along) / squared_length))
                          : 0.f;
        if ((q - (pa + t * along)).squaredNorm () <= r * r)
          return (false);
      }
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
  {
    std::vector<float>& z = columns_[key].z;
    std::sort (z.begin (), z.end ());
  }
  // Each stage looks one cell further than the one before: own floors (support), floors and
  // blocked (filling), rough, then the footprint.
  const std::vector<Key> supported = dilate (touched, 1, false);
  for (const Key key : supported)
    columns_[key].own_floor =
      ownFloor (static_cast<int> (key >> 32), static_cast<int> (static_cast<std::uint32_t> (key)));
  const std::vector<Key> floors = dilate (supported, 1, true);
  for (const Key key : floors)
  {
    const int ix = static_cast<int> (key >> 32),
              iy = static_cast<int> (static_cast<std::uint32_t> (key));
    const float filled = filledFloor (ix, iy);
    Column& column = columns_[key];
    column.floor = std::isnan (column.own_floor) ? filled : column.own_floor;
    column.blocked = false;
    column.obstacles.clear ();
    if (std::isnan (column.floor))
      continue;
    // Sorted by position, so the list does not depend on the order the points arrived in.
    for (const auto& q : column.points)
      if (q.z () > column.floor + robot_.max_step && q.z () <= column.floor + robot_.height)
        column.obstacles.push_back (Eigen::Vector2f (q.x (), q.y ()));
    std::sort (column.obstacles.begin (), column.obstacles.end (),
               [] (const Eigen::Vector2f& a, const Eigen::Vector2f& b)
               {
                 return (a.x () < b.x () || (a.x () == b.x () && a.y () < b.y ()));
               });
    column.blocked = !column.obstacles.empty ();
  }
  const std::vector<Key> rough = dilate (floors, 1, false);
  for (const Key key : rough)
  {
    Column& column = columns_[key];
    column.rough =
      !std::isnan (column.floor) &&
      isRough (static_cast<int> (key >> 32), static_cast<int> (static_cast<std::uint32_t> (key)));
  }
  for (const Key key : dilate (rough, std::max (obstacle_reach_, 1), false))
  {
    Column& column = columns_[key];
    const bool traversable = fitsFootprint (static_cast<int> (key >> 32),
                                            static_cast<int> (static_cast<std::uint32_t> (key)),
                                            column.stand, column.clearance);
    if (traversable != column.traversable)
      traversable_count_ = traversable ? traversable_count_ + 1 : traversable_count_ - 1;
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
  // Clamped so that a far or non-finite point cannot overflow the integer cell index.
  const auto index = [this] (float v)
  {
    const float i = std::floor (v / cell_);
    return (static_cast<int> (
      std::isnan (i) ? 0.f : std::max (-1073741824.f, std::min (1073741824.f, i))));
  };
  return (CellIndex (index (p.x ()), index (p.y ())));
}

template <typename PointT>
Eigen::Vector3f
pcl_frontier::TraversabilityGrid<PointT>::cellCentre (const CellIndex& cell) const
{
  return (Eigen::Vector3f ((static_cast<float> (cell.x ()) + 0.5f) * cell_,
                           (static_cast<float> (cell.y ()) + 0.5f) * cell_, floorHeight (cell)));
}

template <typename PointT>
Eigen::Vector3f
pcl_frontier::TraversabilityGrid<PointT>::standPosition (const CellIndex& cell) const
{
  const Column* c = find (cell.x (), cell.y ());
  if (!c || !c->traversable)
    return (cellCentre (cell));
  return (Eigen::Vector3f (c->stand.x (), c->stand.y (), c->floor));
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
