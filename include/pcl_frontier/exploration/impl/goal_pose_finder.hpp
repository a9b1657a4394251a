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
pcl_frontier::GoalPoseFinder<PointT>::checkParameters () const
{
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
  if (view_cloud_ &&
      (!(view_.share > 0.f && view_.share <= 1.f) || !(view_.min_elevation < view_.max_elevation) ||
       !(view_.min_range >= 0.f && view_.min_range < view_.max_range) ||
       !std::isfinite (view_.sensor_height) || !std::isfinite (view_.max_range)))
  {
    PCL_ERROR ("[pcl_frontier::%s::compute] Invalid sensor view: share %g (in (0, 1]), "
               "elevations %g..%g rad, ranges %g..%g m, sensor height %g m.\n",
               name, view_.share, view_.min_elevation, view_.max_elevation, view_.min_range,
               view_.max_range, view_.sensor_height);
    return (false);
  }
  return (true);
}

template <typename PointT>
bool
pcl_frontier::GoalPoseFinder<PointT>::choosePose (const FrontierCluster& cluster,
                                                  const TraversabilityGrid<PointT>& grid,
                                                  const GridPlanner<PointT>& planner,
                                                  GoalPose& best) const
{
  const float size = grid.getCellSize ();
  const int n = static_cast<int> (std::ceil (search_radius_ / size)) + 1;
  struct Candidate
  {
      Eigen::Vector3f position;
      float distance, cost;
  };
  std::vector<Candidate> candidates;
  const auto own = grid.cellOf (cluster.goal);
  // Cells by ascending (ix, iy); the stable sort keeps the lower index on a full tie.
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
      const float d = std::hypot (centre.x () - cluster.goal.x (), centre.y () - cluster.goal.y ());
      if (d <= search_radius_)
        candidates.push_back (Candidate{centre, d, cost});
    }
  std::stable_sort (candidates.begin (), candidates.end (),
                    [] (const Candidate& a, const Candidate& b)
                    {
                      return (a.distance < b.distance ||
                              (a.distance == b.distance && a.cost < b.cost));
                    });
  const auto chosen = std::find_if (candidates.begin (), candidates.end (),
                                    [&] (const Candidate& c)
                                    {
                                      return (!view_cloud_ || sees (cluster, c.position));
                                    });
  if (chosen == candidates.end ())
    return (false);
  best.position = chosen->position;
  best.path_cost = chosen->cost;
  const Eigen::Vector2f to_cluster = cluster.centroid.head<2> () - best.position.head<2> ();
  best.yaw = to_cluster.norm () > 1e-3f * size ? std::atan2 (to_cluster.y (), to_cluster.x ())
                                               : cluster.heading;
  best.utility =
    size_weight_ * static_cast<float> (cluster.size ()) - distance_weight_ * best.path_cost;
  return (true);
}

template <typename PointT>
bool
pcl_frontier::GoalPoseFinder<PointT>::compute (const std::vector<FrontierCluster>& clusters,
                                               const TraversabilityGrid<PointT>& grid,
                                               const GridPlanner<PointT>& planner,
                                               std::vector<GoalPose>& poses) const
{
  poses.clear ();
  if (!checkParameters ())
    return (false);
  for (std::size_t i = 0; i < clusters.size (); ++i)
  {
    GoalPose pose;
    if (clusters[i].goal.allFinite () && choosePose (clusters[i], grid, planner, pose))
    {
      pose.cluster = i;
      poses.push_back (pose);
    }
  }
  std::stable_sort (poses.begin (), poses.end (),
                    [] (const GoalPose& a, const GoalPose& b)
                    {
                      return (a.utility > b.utility ||
                              (a.utility == b.utility && a.cluster < b.cluster));
                    });
  return (true);
}

template <typename PointT>
bool
pcl_frontier::GoalPoseFinder<PointT>::sees (const FrontierCluster& cluster,
                                            const Eigen::Vector3f& stand) const
{
  const Eigen::Vector3f sensor = stand + Eigen::Vector3f (0.f, 0.f, view_.sensor_height);
  const float low = std::tan (view_.min_elevation), high = std::tan (view_.max_elevation);
  std::size_t in_view = 0;
  for (const auto index : cluster.indices)
  {
    if (index < 0 || static_cast<std::size_t> (index) >= view_cloud_->size ())
      continue;
    const Eigen::Vector3f v = (*view_cloud_)[index].getVector3fMap () - sensor;
    const float horizontal = v.head<2> ().norm (), range = v.norm ();
    // Elevation within the beams' band, compared as slopes (the band lies within +-90 deg).
    if (range >= view_.min_range && range <= view_.max_range && v.z () >= low * horizontal &&
        v.z () <= high * horizontal)
      ++in_view;
  }
  return (!cluster.indices.empty () &&
          static_cast<float> (in_view) >=
            view_.share * static_cast<float> (cluster.indices.size ()));
}

#define PCL_INSTANTIATE_GoalPoseFinder(T) \
  template class PCL_EXPORTS pcl_frontier::GoalPoseFinder<T>;
