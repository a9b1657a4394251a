/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_frontier/exploration/grid_planner.h>

#include <pcl/console/print.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <unordered_set>
#include <utility>

template <typename PointT>
void
pcl_frontier::GridPlanner<PointT>::setGrid (const Grid& grid)
{
  grid_ = &grid;
  nodes_.clear ();
}

template <typename PointT>
bool
pcl_frontier::GridPlanner<PointT>::snap (const Eigen::Vector3f& p, CellIndex& cell) const
{
  if (!grid_ || !p.allFinite ())
    return (false);
  const CellIndex own = grid_->cellOf (p);
  if (grid_->isTraversable (own))
  {
    cell = own;
    return (true);
  }
  float best = std::numeric_limits<float>::infinity ();
  for (const auto& [c, d] :
       traversableWithin (p, grid_->getRobot ().radius + grid_->getCellSize ()))
    if (d < best) // by ascending (ix, iy): ties keep the lower
    {
      best = d;
      cell = c;
    }
  return (std::isfinite (best));
}

template <typename PointT>
std::vector<std::pair<typename pcl_frontier::GridPlanner<PointT>::CellIndex, float>>
pcl_frontier::GridPlanner<PointT>::traversableWithin (const Eigen::Vector3f& p, float radius) const
{
  const float size = grid_->getCellSize ();
  const CellIndex own = grid_->cellOf (p);
  // p lies within half a cell of its own cell's centre, so no cell beyond this ring is in reach.
  const int n = static_cast<int> (std::ceil (radius / size)) + 1;
  std::vector<std::pair<CellIndex, float>> cells;
  for (int dx = -n; dx <= n; ++dx)
    for (int dy = -n; dy <= n; ++dy)
    {
      const CellIndex c (own.x () + dx, own.y () + dy);
      if (!grid_->isTraversable (c))
        continue;
      const Eigen::Vector3f centre = grid_->standPosition (c);
      const float d = std::hypot (centre.x () - p.x (), centre.y () - p.y ());
      if (d <= radius)
        cells.emplace_back (c, d);
    }
  return (cells);
}

template <typename PointT>
float
pcl_frontier::GridPlanner<PointT>::search (const std::vector<std::pair<CellIndex, float>>& starts,
                                           const CellIndex* goal,
                                           std::unordered_map<Key, Node>& nodes) const
{
  using Entry = std::pair<float, Key>; // (priority, cell): equal priorities by lower key
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  const float size = grid_->getCellSize ();
  const GroundRobot& robot = grid_->getRobot ();
  const Eigen::Vector3f goal_centre =
    goal ? grid_->standPosition (*goal) : Eigen::Vector3f::Zero ();
  const auto heuristic = [&] (const Eigen::Vector3f& centre)
  {
    return (goal ? (centre - goal_centre).norm () : 0.f);
  };
  std::unordered_set<Key> closed;
  nodes.clear ();
  for (const auto& start : starts)
  {
    const Key key = keyOf (start.first);
    const auto it = nodes.find (key);
    if (it != nodes.end () && !(start.second < it->second.cost))
      continue;
    nodes[key] = Node{start.second, key};
    open.emplace (start.second + heuristic (grid_->standPosition (start.first)), key);
  }
  while (!open.empty ())
  {
    const Key key = open.top ().second;
    open.pop ();
    const CellIndex cell = cellOfKey (key);
    const float cost = nodes[key].cost;
    if (goal && cell == *goal)
      return (cost);
    // A cell can be queued more than once; only its first (cheapest) entry is expanded.
    if (!closed.insert (key).second)
      continue;
    const Eigen::Vector3f centre = grid_->standPosition (cell);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
      {
        const CellIndex next (cell.x () + dx, cell.y () + dy);
        if ((!dx && !dy) || !grid_->isTraversable (next))
          continue;
        if (dx && dy &&
            (!grid_->isTraversable (CellIndex (cell.x () + dx, cell.y ())) ||
             !grid_->isTraversable (CellIndex (cell.x (), cell.y () + dy))))
          continue;
        if (!grid_->isClearBetween (cell, next))
          continue;
        const Eigen::Vector3f next_centre = grid_->standPosition (next);
        const float dz = next_centre.z () - centre.z ();
        // The floors are the cells' own, so the climb is judged over the cells' distance; the
        // cost is the distance driven between the stand positions.
        const float apart = std::sqrt (static_cast<float> (dx * dx + dy * dy)) * size;
        if (std::abs (dz) > robot.climbable (apart))
          continue;
        const float step = (next_centre - centre).norm ();
        const float next_cost = cost + step;
        const Key next_key = keyOf (next);
        const auto it = nodes.find (next_key);
        if (closed.count (next_key) || (it != nodes.end () && !(next_cost < it->second.cost)))
          continue;
        nodes[next_key] = Node{next_cost, key};
        open.emplace (next_cost + heuristic (next_centre), next_key);
      }
  }
  return (goal ? std::numeric_limits<float>::infinity () : 0.f);
}

template <typename PointT>
bool
pcl_frontier::GridPlanner<PointT>::computeCosts (const Eigen::Vector3f& start)
{
  nodes_.clear ();
  if (!grid_)
  {
    PCL_ERROR ("[pcl_frontier::%s::computeCosts] No grid (setGrid).\n", name_.c_str ());
    return (false);
  }
  if (!snap (start, start_cell_))
    return (false);
  search ({{start_cell_, 0.f}}, nullptr, nodes_);
  return (true);
}

template <typename PointT>
bool
pcl_frontier::GridPlanner<PointT>::computeCostsWithin (const Eigen::Vector3f& centre, float radius)
{
  nodes_.clear ();
  if (!grid_)
  {
    PCL_ERROR ("[pcl_frontier::%s::computeCostsWithin] No grid (setGrid).\n", name_.c_str ());
    return (false);
  }
  if (!centre.allFinite () || !(radius >= 0.f) || !std::isfinite (radius))
  {
    PCL_ERROR ("[pcl_frontier::%s::computeCostsWithin] Invalid centre or radius %g m.\n",
               name_.c_str (), radius);
    return (false);
  }
  const std::vector<std::pair<CellIndex, float>> starts = traversableWithin (centre, radius);
  float nearest = std::numeric_limits<float>::infinity ();
  // By ascending (ix, iy): the start cell reported is the nearest, ties by the lower index.
  for (const auto& [c, d] : starts)
    if (d < nearest)
    {
      nearest = d;
      start_cell_ = c;
    }
  if (starts.empty ())
    return (false);
  search (starts, nullptr, nodes_);
  return (true);
}

template <typename PointT>
float
pcl_frontier::GridPlanner<PointT>::costTo (const CellIndex& cell) const
{
  const auto it = nodes_.find (keyOf (cell));
  return (it == nodes_.end () ? std::numeric_limits<float>::infinity () : it->second.cost);
}

template <typename PointT>
float
pcl_frontier::GridPlanner<PointT>::costTo (const Eigen::Vector3f& p) const
{
  if (!grid_ || !p.allFinite ())
    return (std::numeric_limits<float>::infinity ());
  return (costTo (grid_->cellOf (p)));
}

template <typename PointT>
void
pcl_frontier::GridPlanner<PointT>::trace (const std::unordered_map<Key, Node>& nodes,
                                          const CellIndex& goal,
                                          std::vector<Eigen::Vector3f>& waypoints) const
{
  waypoints.clear ();
  Key key = keyOf (goal);
  while (true)
  {
    waypoints.push_back (grid_->standPosition (cellOfKey (key)));
    const Key parent = nodes.at (key).parent;
    if (parent == key)
      break;
    key = parent;
  }
  std::reverse (waypoints.begin (), waypoints.end ());
}

template <typename PointT>
bool
pcl_frontier::GridPlanner<PointT>::getPath (const Eigen::Vector3f& goal,
                                            std::vector<Eigen::Vector3f>& waypoints) const
{
  waypoints.clear ();
  if (!grid_ || !std::isfinite (costTo (goal)))
    return (false);
  trace (nodes_, grid_->cellOf (goal), waypoints);
  return (true);
}

template <typename PointT>
bool
pcl_frontier::GridPlanner<PointT>::planPath (const Eigen::Vector3f& start,
                                             const Eigen::Vector3f& goal,
                                             std::vector<Eigen::Vector3f>& waypoints)
{
  waypoints.clear ();
  planned_cost_ = std::numeric_limits<float>::infinity ();
  if (!grid_)
  {
    PCL_ERROR ("[pcl_frontier::%s::planPath] No grid (setGrid).\n", name_.c_str ());
    return (false);
  }
  CellIndex from, to;
  if (!snap (start, from) || !snap (goal, to))
    return (false);
  std::unordered_map<Key, Node> nodes;
  planned_cost_ = search ({{from, 0.f}}, &to, nodes);
  if (!std::isfinite (planned_cost_))
    return (false);
  trace (nodes, to, waypoints);
  return (true);
}

#define PCL_INSTANTIATE_GridPlanner(T) template class PCL_EXPORTS pcl_frontier::GridPlanner<T>;
