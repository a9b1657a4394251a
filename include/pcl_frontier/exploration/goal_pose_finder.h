/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file goal_pose_finder.h
 *  \brief GoalPoseFinder: FrontierClustering's goals turned into poses a ground robot can stand
 *  at, ranked by the planner's path cost.
 */
#pragma once

#include <pcl_frontier/exploration/frontier_cluster.h>
#include <pcl_frontier/exploration/goal_pose.h>
#include <pcl_frontier/exploration/grid_planner.h>
#include <pcl_frontier/exploration/traversability_grid.h>

#include <string>
#include <vector>

namespace pcl_frontier
{
  /** \brief GoalPoseFinder turns each frontier cluster's goal (FrontierCluster::goal, a
    * stand-off point in free space that may lie in the air or below the floor) into a pose on
    * mapped, traversable floor: the traversable cell reached by the planner whose stand position lies
    * horizontally nearest to the goal, within the search radius (ties by the lower path cost,
    * then the lower cell index), facing the cluster's centroid. Clusters without such a cell
    * (unreachable, or no mapped floor near them) are left out.
    *
    * The poses are ranked by utility = size_weight * cluster size - distance_weight * path
    * cost, the planner's metres instead of FrontierClustering's straight-line distance; highest
    * first, ties by the lower cluster index.
    * \code
    * grid.compute ();
    * planner.setGrid (grid);
    * planner.computeCosts (robot_floor_point);
    * pcl_frontier::GoalPoseFinder<pcl::PointXYZ> finder;
    * std::vector<pcl_frontier::GoalPose> poses;
    * finder.compute (clusters, grid, planner, poses);   // poses[0]: the best reachable goal
    * \endcode
    */
  template <typename PointT>
  class GoalPoseFinder
  {
    public:
      /** \brief Search radius 2 m, weights 1 and 1 (FrontierClustering's). */
      GoalPoseFinder () = default;

      /** \brief Set how far from a cluster's goal a standing cell may be, horizontally, in
        * metres (default 2; > 0). */
      inline void
      setSearchRadius (float metres)
      {
        search_radius_ = metres;
      }

      /** \brief Get the search radius, in metres. */
      inline float
      getSearchRadius () const
      {
        return (search_radius_);
      }

      /** \brief Set the utility weights: per frontier point and per metre of path (defaults 1
        * and 1, as FrontierClustering; >= 0). */
      inline void
      setWeights (float size_weight, float distance_weight)
      {
        size_weight_ = size_weight;
        distance_weight_ = distance_weight;
      }

      /** \brief Get the size weight, per frontier point. */
      inline float
      getSizeWeight () const
      {
        return (size_weight_);
      }

      /** \brief Get the distance weight, per metre. */
      inline float
      getDistanceWeight () const
      {
        return (distance_weight_);
      }

      /** \brief One pose per cluster with a reachable standing cell, best first.
        * \param[in] planner a planner whose computeCosts ran from the robot on \a grid
        * \return false (empty \a poses) on bad parameters */
      bool
      compute (const std::vector<FrontierCluster>& clusters, const TraversabilityGrid<PointT>& grid,
               const GridPlanner<PointT>& planner, std::vector<GoalPose>& poses) const;

    protected:
      /** \brief The class name, for messages. */
      std::string name_ = "GoalPoseFinder";
      /** \brief Search radius, metres. */
      float search_radius_ = 2.f;
      /** \brief Utility per frontier point. */
      float size_weight_ = 1.f;
      /** \brief Utility per metre of path. */
      float distance_weight_ = 1.f;
  };
} // namespace pcl_frontier

#ifdef PCL_NO_PRECOMPILE
#include <pcl_frontier/exploration/impl/goal_pose_finder.hpp>
#endif
