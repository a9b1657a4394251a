/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "explore_goals.h"

#include <cmath>
#include <limits>

namespace pcl_frontier_ros
{
  float
  goalUtility (const ExploreGoal& goal, const Eigen::Vector3f& robot)
  {
    return (static_cast<float> (goal.size) - (goal.position - robot).norm ());
  }

  bool
  clusterInView (const ExploreGoal& goal, float floor_z, const SensorView& view)
  {
    if (goal.cluster.empty ())
      return (true);
    const float radii[] = {0.0f, 0.5f * view.search_radius, view.search_radius};
    for (const float r : radii)
      for (int k = 0; k < (r > 0.0f ? 8 : 1); ++k)
      {
        const float a = static_cast<float> (k) * static_cast<float> (M_PI) / 4.0f;
        const Eigen::Vector3f sensor (goal.position.x () + r * std::cos (a),
                                      goal.position.y () + r * std::sin (a),
                                      floor_z + view.sensor_height);
        std::size_t seen = 0;
        for (const Eigen::Vector3f& p : goal.cluster)
        {
          const Eigen::Vector3f d = p - sensor;
          const float elevation = std::atan2 (d.z (), d.head<2> ().norm ());
          seen += elevation >= view.min_elevation && elevation <= view.max_elevation &&
                  d.norm () <= view.max_range;
        }
        if (static_cast<float> (seen) >= view.share * static_cast<float> (goal.cluster.size ()))
          return (true);
      }
    return (false);
  }

  int
  matchGoal (const std::vector<ExploreGoal>& goals, const Eigen::Vector3f& position, float distance)
  {
    int best = -1;
    float best_distance = std::numeric_limits<float>::infinity ();
    for (std::size_t i = 0; i < goals.size (); ++i)
    {
      const float d = (goals[i].position - position).norm ();
      if (d <= distance && d < best_distance)
      {
        best = static_cast<int> (i);
        best_distance = d;
      }
    }
    return (best);
  }

  GoalDecision
  chooseGoal (const std::vector<ExploreGoal>& goals, const ExploreGoal* current,
              const Eigen::Vector3f& robot, float margin, float same_goal_distance)
  {
    GoalDecision decision;
    if (goals.empty ())
    {
      decision.keep = current != nullptr;
      return (decision);
    }
    const int same = current ? matchGoal (goals, current->position, same_goal_distance) : -1;
    if (same < 0)
    {
      decision.index = 0;
      return (decision);
    }
    const ExploreGoal& now = goals[static_cast<std::size_t> (same)];
    const bool sizes_known = now.size >= 0 && goals.front ().size >= 0;
    // The current goal keeps its position; its reward is that of its cluster in the new list.
    ExploreGoal kept = *current;
    kept.size = now.size;
    if (same == 0 || !sizes_known ||
        goalUtility (goals.front (), robot) - goalUtility (kept, robot) <= margin)
    {
      decision.keep = true;
      return (decision);
    }
    decision.index = 0;
    return (decision);
  }

  ProgressWatch::ProgressWatch (double timeout, double min_progress)
    : timeout_ (timeout), min_progress_ (min_progress)
  {
  }

  void
  ProgressWatch::start (double distance, double now)
  {
    best_distance_ = distance;
    last_progress_ = now;
  }

  bool
  ProgressWatch::update (double distance, double now)
  {
    if (distance <= best_distance_ - min_progress_)
    {
      best_distance_ = distance;
      last_progress_ = now;
    }
    return (now - last_progress_ > timeout_);
  }

  void
  ProgressWatch::pause (double now)
  {
    last_progress_ = now;
  }
} // namespace pcl_frontier_ros
