/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file frontier_explorer.h
 *  \brief FrontierExplorer: one exploration session of the method (chapter 4), from scans or a
 *  SLAM map to frontiers and ranked goals, with blacklisting and the done decision; the logic
 *  the ROS node (and any other front end) runs, free of ROS.
 */
#pragma once

#include <pcl_frontier/exploration/explorer_parameters.h>
#include <pcl_frontier/exploration/frontier_cluster.h>
#include <pcl_frontier/exploration/goal_blacklist.h>
#include <pcl_frontier/mapping/incremental_frontiers.h>
#include <pcl_frontier/mapping/point_cloud_map.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>

#include <memory>
#include <string>
#include <vector>

namespace pcl_frontier
{
  /** \brief FrontierExplorer runs one exploration session on pcl::PointXYZ: it keeps the map at
    * MPD (PointCloudMap), its frontiers up to date (IncrementalFrontiers), turns them into ranked
    * goals (FrontierClustering), drops blacklisted goals (GoalBlacklist) and decides when
    * exploration is done (no goal left).
    *
    * Input, one of:
    * - insertScan (scan, sensor_pose): a scan in the sensor frame with the sensor's pose in the
    *   map frame; pcl::VoxelGrid at MPD, then PointCloudMap::insert (with
    *   ExplorerParameters::register_scans aligned to the map first: \a sensor_pose is then the
    *   odometry's);
    * - insertMap (map, MapUpdate::Whole): a SLAM map in the map frame, the whole map each time
    *   (the session's map is rebuilt from it, so a loop closure that moved points is followed);
    * - insertMap (points, MapUpdate::NewPoints): only the points a SLAM map added (appended to
    *   the session's map at MPD).
    *
    * \code
    * pcl_frontier::FrontierExplorer explorer;
    * explorer.setParameters (parameters);                  // false on a bad value
    * explorer.insertScan (*scan, sensor_pose);
    * explorer.setRobotPosition (robot);
    * const auto& goals = explorer.computeGoals ();         // best first, blacklist applied
    * if (explorer.isDone ()) ...                           // a map, and no goal left
    * \endcode
    * \ingroup exploration
    * \beyondmethod{the project's own session around the method's chain}
    */
  class FrontierExplorer
  {
    public:
      using Point = pcl::PointXYZ;
      using PointCloud = pcl::PointCloud<Point>;
      using ScoreCloud = pcl::PointCloud<FrontierScore>;

      /** \brief How insertMap() treats its cloud. */
      enum class MapUpdate
      {
        /** \brief The cloud is the whole map: the session's map is rebuilt from it. */
        Whole,
        /** \brief The cloud holds only new map points: they are appended at MPD. */
        NewPoints
      };

      /** \brief A session with the default ExplorerParameters and an empty map. */
      FrontierExplorer ();

      /** \brief Check \a parameters.
        * \return an empty string when they are valid, otherwise one sentence naming the first
        * invalid field and its value (e.g. "mpd = -1: must be a finite distance > 0 m") */
      static std::string
      checkParameters (const ExplorerParameters& parameters);

      /** \brief Set the parameters; the map is kept and its frontiers are rescored with the new
        * detector. \return false (a PCL_ERROR with checkParameters' sentence, nothing changed)
        * on an invalid value */
      bool
      setParameters (const ExplorerParameters& parameters);

      /** \brief The parameters in use. */
      inline const ExplorerParameters&
      getParameters () const
      {
        return (parameters_);
      }

      /** \brief Insert a scan given in the sensor frame; \a sensor_pose maps sensor coordinates
        * to the map frame. The scan is voxel-filtered at MPD first.
        * \return the number of points added to the map */
      std::size_t
      insertScan (const PointCloud& scan, const Eigen::Affine3f& sensor_pose);

      /** \brief Insert a map-frame cloud from a SLAM system (see MapUpdate).
        * \return the number of map points after the insert that were not in the map before
        * (for MapUpdate::Whole: the size of the rebuilt map) */
      std::size_t
      insertMap (const PointCloud& cloud, MapUpdate update);

      /** \brief Set the robot position in the map frame, in metres (default the origin), from
        * which the goals' ranking distance is measured. */
      inline void
      setRobotPosition (const Eigen::Vector3f& robot)
      {
        robot_ = robot;
      }

      /** \brief The robot position, in metres. */
      inline const Eigen::Vector3f&
      getRobotPosition () const
      {
        return (robot_);
      }

      /** \brief Cluster the current frontier points into goals, rank them from the robot
        * position, remove the blacklisted ones and remember the result for isDone() and
        * getGoals().
        * \return the goals, best first */
      const std::vector<FrontierCluster>&
      computeGoals ();

      /** \brief The goals of the last computeGoals(), best first. */
      inline const std::vector<FrontierCluster>&
      getGoals () const
      {
        return (goals_);
      }

      /** \brief Whether exploration is done: the map is not empty and the last computeGoals()
        * left no goal (blacklisted goals do not count). False before any computeGoals(). */
      bool
      isDone () const;

      /** \brief Blacklist the goals within blacklist_radius of \a point (map frame, metres); takes
        * effect at the next computeGoals(). \return false on a non-finite point */
      bool
      blacklist (const Eigen::Vector3f& point);

      /** \brief Remove every blacklisted place; takes effect at the next computeGoals(). */
      void
      clearBlacklist ();

      /** \brief The blacklist. */
      inline const GoalBlacklist&
      getBlacklist () const
      {
        return (blacklist_);
      }

      /** \brief The map, in the map frame (at MPD). */
      inline PointCloud::ConstPtr
      getMap () const
      {
        return (map_->getCloud ());
      }

      /** \brief What the last insertScan()'s alignment to the map did (with
        * ExplorerParameters::register_scans; attempted false otherwise). */
      inline const RegistrationResult&
      getLastRegistration () const
      {
        return (map_->getLastRegistration ());
      }

      /** \brief The frontier points, ascending indices into getMap(). */
      pcl::Indices
      getFrontiers () const;

      /** \brief One FrontierScore per map point (score, direction from P_m towards P_t). */
      inline const GrowingArray<FrontierScore>&
      getScores () const
      {
        return (frontiers_->getScores ());
      }

      /** \brief Remove the map, its frontiers and the goals (the blacklist stays). */
      void
      reset ();

    private:
      /** \brief A detector configured from parameters_; null after a PCL_ERROR. */
      IncrementalFrontiers<Point>::DetectorPtr
      makeDetector () const;

      ExplorerParameters parameters_;
      std::unique_ptr<PointCloudMap<Point> > map_;
      std::unique_ptr<IncrementalFrontiers<Point> > frontiers_;
      GoalBlacklist blacklist_;
      Eigen::Vector3f robot_ = Eigen::Vector3f::Zero ();
      std::vector<FrontierCluster> goals_;
      /** \brief Whether computeGoals() ran since the map last changed from empty. */
      bool goals_computed_ = false;
  };
} // namespace pcl_frontier
