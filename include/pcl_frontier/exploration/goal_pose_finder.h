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

#include <pcl/point_cloud.h>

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
    * With a sensor view (setSensorView), a cell counts only when, from the sensor above its
    * stand position, at least the view's share of the cluster's points lie within the
    * sensor's elevation band and range; the nearest such cell is the pose, and a cluster that
    * no cell within the search radius sees is left out. Without one (the default) every
    * reachable cell counts.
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
    * \ingroup exploration
    * \beyondmethod{the project's own}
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

      /** \brief Require that a pose see its cluster (see the class comment; default: no view
        * test).
        * \param[in] cloud the points the clusters' indices refer to
        * \param[in] sensor_height height of the sensor above the stand position, in metres
        * \param[in] min_elevation elevation of the lowest beam, in radians (> -pi / 2)
        * \param[in] max_elevation elevation of the highest beam, in radians (< pi / 2)
        * \param[in] min_range shortest range the sensor measures, in metres (>= 0)
        * \param[in] max_range longest range the sensor measures, in metres
        * \param[in] share share of the cluster's points that must be in view, in (0, 1] */
      inline void
      setSensorView (const typename pcl::PointCloud<PointT>::ConstPtr& cloud, float sensor_height,
                     float min_elevation, float max_elevation, float min_range, float max_range,
                     float share)
      {
        view_cloud_ = cloud;
        view_ = {sensor_height, min_elevation, max_elevation, min_range, max_range, share};
      }

      /** \brief Drop the sensor view: poses need not see their clusters (the default). */
      inline void
      clearSensorView ()
      {
        view_cloud_.reset ();
      }

      /** \brief One pose per cluster with a reachable standing cell, best first.
        * \param[in] clusters the frontier clusters, one pose sought for each
        * \param[in] grid the traversability grid the robot stands on
        * \param[in] planner a planner whose computeCosts ran from the robot on \a grid
        * \param[out] poses the goal poses, best first
        * \return false (empty \a poses) on bad parameters */
      bool
      compute (const std::vector<FrontierCluster>& clusters, const TraversabilityGrid<PointT>& grid,
               const GridPlanner<PointT>& planner, std::vector<GoalPose>& poses) const;

    protected:
      /** \brief The lidar as seen from a stand position (setSensorView). */
      struct SensorView
      {
          float sensor_height, min_elevation, max_elevation, min_range, max_range, share;
      };

      /** \brief True when the parameters are valid; otherwise false, with a message. */
      bool
      checkParameters () const;

      /** \brief The pose for \a cluster: the reachable traversable cell nearest its goal (within
        * the search radius, the cheaper on a tie) that passes the view test, facing the cluster;
        * false when there is none. Leaves \a best's cluster index to the caller. */
      bool
      choosePose (const FrontierCluster& cluster, const TraversabilityGrid<PointT>& grid,
                  const GridPlanner<PointT>& planner, GoalPose& best) const;

      /** \brief True when the pose at \a stand sees at least the view's share of \a cluster. */
      bool
      sees (const FrontierCluster& cluster, const Eigen::Vector3f& stand) const;

      /** \brief The cloud of the view test (null: no test). */
      typename pcl::PointCloud<PointT>::ConstPtr view_cloud_;
      /** \brief The view test's sensor. */
      SensorView view_{0.f, 0.f, 0.f, 0.f, 0.f, 1.f};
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
