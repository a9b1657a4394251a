/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file autonomous_exploration.h
 *  \brief AutonomousExploration: the exploration loop in a simulated world (scan, map,
 *  frontiers, goals, plan, drive, repeat), with point-cloud or voxel frontiers (part of the
 *  pcl_frontier::sim library).
 */
#pragma once

#include <pcl_frontier/evaluation/exploration_simulation.h>
#include <pcl_frontier/evaluation/trail_audit.h>
#include <pcl_frontier/exploration/goal_blacklist.h>
#include <pcl_frontier/exploration/goal_pose.h>
#include <pcl_frontier/exploration/ground_robot.h>
#include <pcl_frontier/exploration/traversability_grid.h>
#include <pcl_frontier/sim/trajectory.h>
#include <pcl_frontier/sim/world.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace pcl_frontier
{
  /** \brief Where AutonomousExploration's goals come from; everything else is shared. */
  enum class ExplorationMethod
  {
    /** \brief Mean-vector frontiers of the point-cloud map, FrontierClustering goals (ranked as
      * AutonomousParameters::nearest_first says). */
    PointCloud,
    /** \brief OctoMap frontier voxels, clustered and ranked the same way as PointCloud. */
    Voxel,
    /** \brief OctoMap frontier voxels, the goal of least path cost (Yamauchi's nearest
      * frontier). */
    VoxelNearest
  };

  /** \brief The method's name: point_cloud, voxel or voxel_nearest. */
  const char*
  methodName (ExplorationMethod method);

  /** \brief Parse point_cloud, voxel or voxel_nearest; false on anything else. */
  bool
  parseExplorationMethod (const std::string& name, ExplorationMethod& method);

  /** \brief The parameters of the loop (the mapping and frontier parameters are
    * ExplorationParameters, set through getSimulation()). */
  struct AutonomousParameters
  {
      /** \brief The goal source (default ExplorationMethod::PointCloud). */
      ExplorationMethod method = ExplorationMethod::PointCloud;
      /** \brief The ground robot: footprint, clearance, sensor height (default GroundRobot). */
      GroundRobot robot;
      /** \brief Traversability grid cell, in metres (default 0.3: a lidar's floor rings lie
        * up to a few decimetres apart a few metres out, and a robot needs mapped floor under its
        * whole footprint). */
      double cell_size = 0.3;
      /** \brief Floor points a grid cell needs to be known (default 1; >= 1). */
      unsigned int min_floor_points = 1;
      /** \brief Distance driven between two scans, in metres (default 2; > 0). */
      double scan_spacing = 2.0;
      /** \brief Path budget, in metres driven (default 0: no limit). */
      double max_path = 0.0;
      /** \brief Cycle budget (default 0: no limit). */
      std::size_t max_cycles = 0;
      /** \brief A goal reached this many times that is still chosen is retired (blacklisted)
        * (default 2; >= 1). */
      unsigned int max_visits = 2;
      /** \brief A goal whose cluster did not grow by a tenth of its points while the robot
        * scanned this many times from within close_radius of the goal is set aside as a shadow:
        * scanning from near where the goal would take the robot did not move its rim (default 0:
        * never; it fails where an occluder, e.g. a doorway, lies between goal and scans). */
      unsigned int close_scans = 0;
      /** \brief Horizontal distance from a goal within which a scan counts for close_scans, in
        * metres (default 2; > 0). */
      double close_radius = 2.0;
      /** \brief Share of a cluster's points that its goal pose must have in the lidar's view
        * (elevation band and range of the simulation's beam pattern, from the sensor above the
        * stand position), in [0, 1]; a cluster that no pose within goal_search_radius sees is
        * no goal. A ceiling rim straight above a stand position, or a floor gap in its blind
        * zone, is then looked at from where the beams reach it (default 0.5; 0: no view test,
        * the pose nearest to the cluster's goal). */
      double view_share = 0.5;
      /** \brief Radius of a blacklisted or retired goal's surroundings, in metres (default 1). */
      double blacklist_radius = 1.0;
      /** \brief How far from a cluster's goal the robot may stand, in metres (default 2). */
      double goal_search_radius = 2.0;
      /** \brief When the floor under the robot is unmapped (the lidar's blind zone around the
        * start: an OS1-64 at 1 m sees the floor from 2.4 m on), and once more before a run
        * ends for want of goals, the robot plans from every traversable cell within this
        * horizontal distance, in metres (default 4). */
      double blind_radius = 4.0;
      /** \brief FrontierClustering's minimum cluster size, in points or voxels (default 10). */
      unsigned int min_cluster_size = 10;
      /** \brief FrontierClustering's cluster tolerance, in metres (default 0.4). */
      double cluster_tolerance = 0.4;
      /** \brief FrontierClustering's stand-off, in metres (default 1). */
      double standoff = 1.0;
      /** \brief Rank every method's goals by the planner's path cost alone, nearest first (true),
        * or by utility, size_weight * cluster size - distance_weight * path cost (false).
        * Nearest first finishes a branch before leaving it, and the shadows it visits on the way
        * are near (default true; ExplorationMethod::VoxelNearest always). */
      bool nearest_first = true;
      /** \brief Utility weight per frontier point (default 1). */
      double size_weight = 1.0;
      /** \brief Utility weight per metre of path (default 1). */
      double distance_weight = 1.0;
      /** \brief Odometry drift of the mapper's poses: every metre driven adds an independent
        * error of this standard deviation to x, y and z, in metres (default 0). */
      double drift_translation = 0.0;
      /** \brief The same for the yaw, in degrees per metre driven (default 0). */
      double drift_rotation_deg = 0.0;
      /** \brief Seed of the drift (default 1). */
      std::uint32_t seed = 1;
  };

  /** \brief What one cycle (goal choice, path, drive) did; cpu_ms is the method's own compute. */
  struct CycleRecord
  {
      std::size_t cycle = 0;          ///< index, from 0
      double path_length = 0.0;       ///< metres driven since the start, after this cycle
      double observed_fraction = 0.0; ///< SurfaceGroundTruth::observedFraction after it
      std::size_t goals_left = 0;     ///< reachable goals when the goal was chosen
      double cpu_ms = 0.0;   ///< CPU time: map + frontiers (or OctoMap) of its scans, goals, plan
      std::size_t scans = 0; ///< scans taken in this cycle
      std::size_t frontiers = 0;   ///< frontier points (or voxels) when the goal was chosen
      std::size_t blacklisted = 0; ///< blacklist entries after the cycle
      /** \brief The chosen goal (floor point, map frame); NaN when none was left. */
      Eigen::Vector3f goal = Eigen::Vector3f::Constant (std::numeric_limits<float>::quiet_NaN ());
  };

  /** \brief The outcome of a run. */
  struct ExplorationSummary
  {
      std::size_t cycles = 0;         ///< cycles run
      std::size_t scans = 0;          ///< scans taken
      double path_length = 0.0;       ///< metres driven
      double observed_fraction = 0.0; ///< share of the surface samples observed
      bool finished = false; ///< true: no reachable goal left; false: a budget stopped it (or lost)
      double cpu_s = 0.0;    ///< the cycles' cpu_ms summed, in seconds
      std::size_t frontier_points = 0; ///< the method's frontiers at the end
      double precision = 0.0; ///< their SurfaceGroundTruth precision (NaN when none are left)
      double trajectory_error_mean = 0.0;  ///< mean distance, mapper pose to true pose, in m
      double trajectory_error_max = 0.0;   ///< the largest of those distances, in m
      std::size_t rejected_alignments = 0; ///< scans whose alignment to the map was rejected

      /** \brief Map points see-through removal took out. */
      std::size_t removed_points = 0;
      /** \brief Of those, the ones within 2 MPD of the true surface. */
      std::size_t removed_near_surface = 0;
      /** \brief True when the world had moving objects and \a moving holds their audit. */
      bool audited = false;
      /** \brief What the world's people and doors left in the map (TrailAudit; the clusters are
        * those of each goal choice). */
      TrailAuditResult moving;
  };

  /** \brief What a cycle planned, for observers (tests): valid during the callback only. */
  struct CycleState
  {
      std::size_t cycle = 0;
      /** \brief The grid the path was planned on. */
      const TraversabilityGrid<pcl::PointXYZ>* grid = nullptr;
      /** \brief The reachable goals, best first, and the blacklist they passed. */
      const std::vector<GoalPose>* goals = nullptr;
      const GoalBlacklist* blacklist = nullptr;
      /** \brief The chosen goal (null when none is left) and its path (floor points). */
      const GoalPose* goal = nullptr;
      const std::vector<Eigen::Vector3f>* path = nullptr;
      /** \brief The simulation (maps, frontiers) at the time of the choice. */
      const ExplorationSimulation* simulation = nullptr;
  };

  /** \brief AutonomousExploration explores a World with a simulated ground robot:
    *
    *   scan -> map (ExplorationSimulation: PointCloudMap, and IncrementalFrontiers or the OctoMap
    *   VoxelFrontierDetector) -> FrontierClustering -> GoalPoseFinder (a pose on mapped,
    *   traversable floor, ranked by path cost) -> GridPlanner path -> drive, scanning every
    *   scan_spacing metres -> repeat,
    *
    * until no reachable goal is left (finished) or the path or cycle budget runs out.
    *
    * The planner's TraversabilityGrid is built from the point-cloud map, never from the world:
    * every method keeps that map for planning, so only the frontiers (and hence the goals)
    * differ between methods. A goal that cannot be planned to is blacklisted with its
    * surroundings (blacklist_radius); a goal reached max_visits times and chosen again (a
    * shadow that scanning cannot close) is retired the same way; a blacklisted place is never
    * chosen again. With close_scans > 0, a goal is also left out, for as long as its cluster
    * does not grow, once close_scans scans were taken within close_radius of it since the
    * cluster last grew by a tenth of its points: the lidar already looked from there and the
    * frontier stayed.
    *
    * With drift, the robot believes it follows its path in the map frame; its true pose is the
    * believed one moved by a random walk of drift_translation metres and drift_rotation_deg
    * degrees (yaw) per metre driven. The lidar and the ground truth use the true pose, the
    * maps the believed one. With ExplorationParameters::register_scans each scan is aligned to
    * the map: the robot's believed pose follows the alignment, and the odometry pose the drift
    * acts on is the believed one without the map's correction (map -> odom). A run is
    * deterministic for the seeds, whatever the thread count.
    *
    * In a world with moving objects (World::moving) the scans' clock is the simulation's
    * (ExplorationParameters::sensor_speed), and a TrailAudit follows the run: each scan's
    * inserted points and each goal choice's clusters; its figures are the summary's \a moving.
    * \code
    * pcl_frontier::AutonomousExploration exploration;
    * exploration.getSimulation ().getLidar ().setBeamPattern (pattern);
    * exploration.setParameters (parameters);
    * std::vector<pcl_frontier::CycleRecord> cycles;
    * pcl_frontier::ExplorationSummary summary;
    * exploration.run (world, Eigen::Vector3f (0, 0, 1), cycles, summary);
    * \endcode
    * \ingroup evaluation
    * \beyondmethod{the project's own loop around the method's chain}
    */
  class AutonomousExploration
  {
    public:
      using Cloud = pcl::PointCloud<pcl::PointXYZ>;
      /** \brief Called after each scan with its index, the raw scan (sensor frame) and the true
        * sensor pose; returning false stops the run (run() then fails). */
      using ScanCallback =
        std::function<bool (std::size_t, const Cloud&, const Eigen::Affine3f& true_pose)>;
      /** \brief Called in each cycle after the goal choice, before driving. */
      using CycleCallback = std::function<void (const CycleState&)>;
      /** \brief Called with each cycle's record when the cycle is done. */
      using RecordCallback = std::function<void (const CycleRecord&)>;

      /** \brief Set the loop's parameters (default AutonomousParameters). */
      inline void
      setParameters (const AutonomousParameters& parameters)
      {
        parameters_ = parameters;
      }

      /** \brief The loop's parameters. */
      inline const AutonomousParameters&
      getParameters () const
      {
        return (parameters_);
      }

      /** \brief The simulation: configure its ExplorationParameters, lidar and ground truth
        * before run(); after run() it holds the run's maps and ground truth. */
      inline ExplorationSimulation&
      getSimulation ()
      {
        return (simulation_);
      }

      /** \brief The simulation (see getSimulation ()). */
      inline const ExplorationSimulation&
      getSimulation () const
      {
        return (simulation_);
      }

      /** \brief Set the per-scan observer (default none). */
      inline void
      setScanCallback (const ScanCallback& callback)
      {
        scan_callback_ = callback;
      }

      /** \brief Set the per-cycle observer (default none). */
      inline void
      setCycleCallback (const CycleCallback& callback)
      {
        cycle_callback_ = callback;
      }

      /** \brief Set the per-cycle record observer, e.g. a progress line (default none). */
      inline void
      setRecordCallback (const RecordCallback& callback)
      {
        record_callback_ = callback;
      }

      /** \brief Check the loop's parameters: a PCL_ERROR naming the first invalid value and
        * false. */
      bool
      checkParameters () const;

      /** \brief Explore \a world from the sensor position \a start (true frame, metres).
        * \param[in] world the world to explore
        * \param[in] start the sensor's start position, in metres
        * \param[out] cycles one record per cycle
        * \param[out] summary the outcome
        * \return false (PCL_ERROR) on invalid parameters, an empty world, a start without
        * mapped traversable floor under it after the first scan, or a callback's stop */
      bool
      run (const World& world, const Eigen::Vector3f& start, std::vector<CycleRecord>& cycles,
           ExplorationSummary& summary);

      /** \brief The true sensor poses of the run's scans, in order. */
      inline const PoseVector&
      getTruePoses () const
      {
        return (true_poses_);
      }

      /** \brief The poses the mapper used (the true ones without drift; with registration the
        * aligned ones). */
      inline const PoseVector&
      getMapperPoses () const
      {
        return (mapper_poses_);
      }

      /** \brief The blacklist at the end of the run. */
      inline const GoalBlacklist&
      getBlacklist () const
      {
        return (blacklist_);
      }

      /** \brief The method's frontier points at the end of the run (map frame). */
      void
      getFrontierCloud (Cloud& cloud) const;

    private:
      struct Run;

      AutonomousParameters parameters_;
      ExplorationSimulation simulation_;
      ScanCallback scan_callback_;
      CycleCallback cycle_callback_;
      RecordCallback record_callback_;
      PoseVector true_poses_;
      PoseVector mapper_poses_;
      GoalBlacklist blacklist_;
      TrailAudit trail_audit_;
      bool auditing_ = false;
  };
} // namespace pcl_frontier
