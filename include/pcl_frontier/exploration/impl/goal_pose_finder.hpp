/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_frontier/exploration/goal_pose_finder.h>

#include <pcl/console/print.h>

#include <algorithm>
#include <cmath>
#include <limits>

template <typename PointT>
bool
pcl_frontier::GoalPoseFinder<PointT>::compute (const std::vector<FrontierCluster>& clusters,
                                               const TraversabilityGrid<PointT>& grid,
                                               const GridPlanner<PointT>& planner,
                                               std::vector<GoalPose>& poses) const
{
  poses.clear ();
  const char* name = name_.c_str ();
  if (!(search_radius_ > 0.f) || !std::isfinite (search_radius_))
  {
    PCL_ERROR (
      "[pcl_frontier::%s::compute] Invalid search radius %g m: it must be positive and finite.\n",
      name, search_radius_);
    return (false);
  }
  if (!(size_weight_ >= 0.f) || !std::isfinite (size_weight_) || !(distance_weight_ >= 0.f) ||
      !std::isfinite (distance_weight_))
  {
    PCL_ERROR (
      "[pcl_frontier::%s::compute] Invalid weights %g (size), %g (distance): they must be >= 0 and "
      "finite.\n",
      name, size_weight_, distance_weight_);
    return (false);
  }
  const float size = grid.getCellSize ();
  const int n = static_cast<int> (std::ceil (search_radius_ / size)) + 1;
  for (std::size_t i = 0; i < clusters.size (); ++i)
  {
    const FrontierCluster& cluster = clusters[i];
    if (!cluster.goal.allFinite ())
      continue;
    const auto own = grid.cellOf (cluster.goal);
    GoalPose best;
    float best_distance = std::numeric_limits<float>::infinity ();
    // Cells by ascending (ix, iy): strict comparisons keep the lower index on a full tie.
    for (int dx = -n; dx <= n; ++dx)
      for (int dy = -n; dy <= n; ++dy)
      {
        const typename TraversabilityGrid<PointT>::CellIndex cell (own.x () + dx, own.y () + dy);
        if (!grid.isTraversable (cell))
          continue;
        const float cost = planner.costTo (cell);
        if (!std::isfinite (cost))
          continue;
        const Eigen::Vector3f centre = grid.standPosition (cell);
        const float d =
          std::hypot (centre.x () - cluster.goal.x (), centre.y () - cluster.goal.y ());
        if (d > search_radius_)
          continue;
        if (d < best_distance || (d == best_distance && cost < best.path_cost))
        {
          best_distance = d;
          best.position = centre;
          best.path_cost = cost;
        }
      }
    if (!std::isfinite (best_distance))
      continue;
    const Eigen::Vector2f to_cluster = cluster.centroid.head<2> () - best.position.head<2> ();
    best.yaw = to_cluster.norm () > 1e-3f * size ? std::atan2 (to_cluster.y (), to_cluster.x ())
                                                 : cluster.heading;
    best.utility =
      size_weight_ * static_cast<float> (cluster.size ()) - distance_weight_ * best.path_cost;
    best.cluster = i;
    poses.push_back (best);
  }
  std::stable_sort (poses.begin (), poses.end (),
                    [] (const GoalPose& a, const GoalPose& b)
                    {
                      return (a.utility > b.utility ||
                              (a.utility == b.utility && a.cluster < b.cluster));
                    });
  return (true);
}

#define PCL_INSTANTIATE_GoalPoseFinder(T) \
  template class PCL_EXPORTS pcl_frontier::GoalPoseFinder<T>;
