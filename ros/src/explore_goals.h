/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file explore_goals.h
 *  \brief What pcl_frontier_explore decides, free of ROS: which of the ranked goals to drive to
 *  (with a margin against dithering) and whether the robot still makes progress towards it.
 */
#pragma once

#include <Eigen/Core>

#include <vector>

namespace pcl_frontier_ros
{
  /** \brief One goal of pcl_frontier_node's ranked list, as the client sees it. */
  struct ExploreGoal
  {
      /** \brief The goal position, in the goals' frame, in metres. */
      Eigen::Vector3f position = Eigen::Vector3f::Zero ();
      /** \brief The goal orientation as a quaternion (x, y, z, w): the frontier's heading. */
      Eigen::Vector4f orientation = Eigen::Vector4f (0.0f, 0.0f, 0.0f, 1.0f);
      /** \brief The number of frontier points of the goal's cluster (its reward), or -1 when
        * unknown. */
      int size = -1;
      /** \brief The points of the goal's cluster (empty when unknown). */
      std::vector<Eigen::Vector3f> cluster;
  };

  /** \brief The robot's lidar for the view test: which points it can see from a stand
    * position. */
  struct SensorView
  {
      /** \brief Height of the sensor above the robot's base frame, in metres. */
      float sensor_height = 0.6f;
      /** \brief The beams' lowest and highest elevation, in radians. */
      float min_elevation = -0.3927f, max_elevation = 0.3927f;
      /** \brief The beams' range, in metres. */
      float max_range = 30.0f;
      /** \brief Share of a cluster's points a stand position must have in view, in [0, 1]. */
      float share = 0.5f;
      /** \brief How far from the goal the robot may stand to see the cluster, in metres. */
      float search_radius = 2.0f;
  };

  /** \brief Whether some stand position within \a view's search radius of \a goal (on the ring
    * of its radius, half that or at the goal itself, 8 directions each, the base at \a floor_z)
    * has at least \a view's share of the goal's cluster in the beams' elevation band and range.
    * True when the cluster is unknown. */
  bool
  clusterInView (const ExploreGoal& goal, float floor_z, const SensorView& view);

  /** \brief The ranking's utility of \a goal from \a robot, as pcl_frontier_node ranks: frontier
    * points minus metres of straight-line travel (one metre costs one point). */
  float
  goalUtility (const ExploreGoal& goal, const Eigen::Vector3f& robot);

  /** \brief The index of the goal of \a goals nearest to \a position within \a distance metres
    * (the same frontier, moved a little as the map grew), or -1 when there is none. */
  int
  matchGoal (const std::vector<ExploreGoal>& goals, const Eigen::Vector3f& position,
             float distance);

  /** \brief What to do with the current goal after a new ranked list. */
  struct GoalDecision
  {
      /** \brief Keep driving to the current goal. */
      bool keep = false;
      /** \brief Otherwise the index of the goal to send, or -1 when there is none to send. */
      int index = -1;
  };

  /** \brief Choose between the current goal (\a current, null when there is none) and the best
    * of \a goals (ranked, best first, blacklist applied). The best replaces the current goal
    * when the current one is no longer in the list (no goal within \a same_goal_distance
    * metres), or when its utility from \a robot exceeds the current one's by more than
    * \a margin (in the ranking's units, frontier points). When a size is unknown the utilities
    * cannot be compared and the current goal is kept while it is in the list. */
  GoalDecision
  chooseGoal (const std::vector<ExploreGoal>& goals, const ExploreGoal* current,
              const Eigen::Vector3f& robot, float margin, float same_goal_distance);

  /** \brief ProgressWatch tells when the robot has not come closer to its goal for too long:
    * progress is the distance to the goal falling at least min_progress metres below the
    * smallest distance seen since the goal was set. */
  class ProgressWatch
  {
    public:
      /** \brief A watch that times out after \a timeout seconds without a progress of at least
        * \a min_progress metres. */
      ProgressWatch (double timeout, double min_progress);

      /** \brief Start watching a new goal at \a distance metres, at time \a now (seconds). */
      void
      start (double distance, double now);

      /** \brief The robot is \a distance metres from the goal at time \a now.
        * \return true when it made no progress for longer than the timeout */
      bool
      update (double distance, double now);

      /** \brief The robot's position is unknown at time \a now: the timeout restarts, since
        * progress cannot be measured. */
      void
      pause (double now);

      /** \brief The time of the last progress (or of start()), in seconds. */
      inline double
      getLastProgress () const
      {
        return (last_progress_);
      }

    private:
      double timeout_, min_progress_;
      double best_distance_ = 0.0, last_progress_ = 0.0;
  };
} // namespace pcl_frontier_ros
