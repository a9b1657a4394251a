/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/evaluation/autonomous_exploration.h>
#include <pcl_frontier/evaluation/odometry_drift.h>
#include <pcl_frontier/exploration/frontier_clustering.h>
#include <pcl_frontier/exploration/goal_pose_finder.h>
#include <pcl_frontier/exploration/grid_planner.h>
#include <pcl_frontier/common/parse.h>

#include <pcl/console/print.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <ctime>
#include <limits>
#include <memory>
#include <unordered_map>

namespace pcl_frontier
{
  namespace
  {
    /** Process CPU milliseconds since \a start (all threads). */
    double
    cpuMilliseconds (std::clock_t start)
    {
      return (1000.0 * static_cast<double> (std::clock () - start) / CLOCKS_PER_SEC);
    }

    /** A sensor pose at \a position looking along \a yaw, level (x forward, z up). */
    Eigen::Affine3f
    levelPose (const Eigen::Vector3f& position, float yaw)
    {
      Eigen::Affine3f pose = Eigen::Affine3f::Identity ();
      pose.translate (position);
      pose.rotate (Eigen::AngleAxisf (yaw, Eigen::Vector3f::UnitZ ()));
      return (pose);
    }

    /** Per frontier voxel: the unit mean of the offsets from it to the unknown voxels beside its
      * free neighbours (the way into unknown space, as a mean vector points), or zero. */
    void
    voxelDirections (const octomap::OcTree& tree, const pcl::PointCloud<pcl::PointXYZ>& voxels,
                     pcl::PointCloud<FrontierScore>& scores)
    {
      const double r = tree.getResolution ();
      const int offsets[6][3] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                 {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
      scores.resize (voxels.size ());
      for (std::size_t i = 0; i < voxels.size (); ++i)
      {
        const octomap::point3d c (voxels[i].x, voxels[i].y, voxels[i].z);
        Eigen::Vector3d sum = Eigen::Vector3d::Zero ();
        for (const auto& a : offsets)
        {
          const octomap::point3d f = c + octomap::point3d (a[0] * r, a[1] * r, a[2] * r);
          const octomap::OcTreeNode* free_node = tree.search (f);
          if (free_node == nullptr || tree.isNodeOccupied (free_node))
            continue;
          for (const auto& b : offsets)
          {
            const octomap::point3d u = f + octomap::point3d (b[0] * r, b[1] * r, b[2] * r);
            if (tree.search (u) == nullptr)
              sum += Eigen::Vector3d (a[0] + b[0], a[1] + b[1], a[2] + b[2]);
          }
        }
        const double norm = sum.norm ();
        FrontierScore& s = scores[i];
        s.score = 1.0f;
        s.neighbours = 0;
        const Eigen::Vector3d d = norm > 0.0 ? Eigen::Vector3d (sum / norm) : sum;
        s.direction_x = static_cast<float> (d.x ());
        s.direction_y = static_cast<float> (d.y ());
        s.direction_z = static_cast<float> (d.z ());
      }
    }

    /** A frontier point's (or voxel's) position, bit for bit: map points and voxel centres
      * never move, so it names the same frontier element from cycle to cycle. */
    using PositionKey = std::array<std::uint32_t, 3>;

    PositionKey
    positionKey (const pcl::PointXYZ& point)
    {
      PositionKey key;
      std::memcpy (key.data (), point.data, sizeof (key));
      return (key);
    }

    struct PositionKeyHash
    {
        std::size_t
        operator() (const PositionKey& key) const
        {
          std::uint64_t h = 1469598103934665603ull;
          for (const std::uint32_t v : key)
            h = (h ^ v) * 1099511628211ull;
          return (static_cast<std::size_t> (h));
        }
    };

    /** A place the robot has reached as a goal, and how often. */
    struct Visit
    {
        Eigen::Vector3f position;
        unsigned int count = 0;
    };
  } // namespace

  namespace
  {
    constexpr parse::EnumName<ExplorationMethod> kMethodNames[] = {
      {ExplorationMethod::PointCloud, "point_cloud"},
      {ExplorationMethod::Voxel, "voxel"},
      {ExplorationMethod::VoxelNearest, "voxel_nearest"}};
  } // namespace

  const char*
  methodName (ExplorationMethod method)
  {
    return (parse::enumName (kMethodNames, method, "point_cloud"));
  }

  bool
  parseExplorationMethod (const std::string& name, ExplorationMethod& method)
  {
    return (parse::enumFromName (kMethodNames, name, method));
  }

  bool
  AutonomousExploration::checkParameters () const
  {
    const AutonomousParameters& p = parameters_;
    const std::pair<const char*, double> positive[] = {{"cell size", p.cell_size},
                                                       {"scan spacing", p.scan_spacing},
                                                       {"cluster tolerance", p.cluster_tolerance},
                                                       {"goal search radius", p.goal_search_radius},
                                                       {"blind radius", p.blind_radius},
                                                       {"close radius", p.close_radius}};
    if (!(p.view_share >= 0.0 && p.view_share <= 1.0))
    {
      PCL_ERROR ("[pcl_frontier::AutonomousExploration] Invalid view share %g: it must be in "
                 "[0, 1].\n",
                 p.view_share);
      return (false);
    }
    for (const auto& value : positive)
      if (!(value.second > 0.0) || !std::isfinite (value.second))
      {
        PCL_ERROR ("[pcl_frontier::AutonomousExploration] Invalid %s %g m: it must be positive.\n",
                   value.first, value.second);
        return (false);
      }
    const std::pair<const char*, double> non_negative[] = {
      {"path budget (m)", p.max_path},
      {"blacklist radius (m)", p.blacklist_radius},
      {"stand-off (m)", p.standoff},
      {"size weight", p.size_weight},
      {"distance weight", p.distance_weight},
      {"translation drift (m per metre)", p.drift_translation},
      {"rotation drift (deg per metre)", p.drift_rotation_deg}};
    for (const auto& value : non_negative)
      if (!(value.second >= 0.0) || !std::isfinite (value.second))
      {
        PCL_ERROR ("[pcl_frontier::AutonomousExploration] Invalid %s %g: it must be >= 0.\n",
                   value.first, value.second);
        return (false);
      }
    if (p.max_visits < 1 || p.min_cluster_size < 1 || p.min_floor_points < 1)
    {
      PCL_ERROR ("[pcl_frontier::AutonomousExploration] Invalid max visits %u, minimum cluster "
                 "size %u or minimum floor points %u: each must be >= 1.\n",
                 p.max_visits, p.min_cluster_size, p.min_floor_points);
      return (false);
    }
    return (true);
  }

  /** One run's state: the robot, its planner and the bookkeeping of goals. */
  struct AutonomousExploration::Run
  {
      using Cloud = AutonomousExploration::Cloud;

      Run (AutonomousExploration& owner)
        : self (owner), p (owner.parameters_), sim (owner.simulation_),
          drift (p.seed, p.drift_translation, p.drift_rotation_deg)
      {
        grid.setCellSize (static_cast<float> (p.cell_size));
        grid.setMinFloorPoints (p.min_floor_points);
        // A doorway passes in every alignment of the grid iff 0.1 m wider than the robot.
        grid.setStandStep (0.1f);
        grid.setRobot (p.robot);
        grid.setInputCloud (sim.getMap ().getCloud ());
        planner.setGrid (grid);
        finder.setSearchRadius (static_cast<float> (p.goal_search_radius));
        finder.setWeights (static_cast<float> (p.size_weight),
                           static_cast<float> (p.distance_weight));
      }

      /** The odometry pose of the believed map-frame pose \a believed: with registration the
        * map's correction (map -> odom) taken off, otherwise \a believed itself. */
      Eigen::Affine3f
      odometry (const Eigen::Affine3f& believed) const
      {
        if (!sim.getParameters ().register_scans)
          return (believed);
        return (sim.getMap ().getRegistration ().getCorrection ().inverse () * believed);
      }

      /** The robot's true sensor position: the believed one as the odometry has it, moved by
        * the drift. */
      Eigen::Vector3f
      truePosition () const
      {
        if (!sim.getParameters ().register_scans)
          return (drift.error () * position);
        return (drift.error () * (odometry (Eigen::Affine3f::Identity ()) * position));
      }

      /** Scan at the believed pose \a believed (map frame): the odometry pose moved by the
        * drift is the truth. With registration the believed pose then follows the alignment. */
      bool
      scan (const Eigen::Affine3f& believed)
      {
        const Eigen::Affine3f odometry_pose = odometry (believed);
        const Eigen::Affine3f truth = drift.error () * odometry_pose;
        ScanRecord record;
        if (!sim.step (truth, odometry_pose, record))
          return (false);
        self.true_poses_.push_back (truth);
        self.mapper_poses_.push_back (sim.getLastMapperPose ());
        if (sim.getParameters ().register_scans)
        {
          const Eigen::Affine3f& aligned = sim.getLastMapperPose ();
          position = aligned.translation ();
          yaw = std::atan2 (aligned.linear () (1, 0), aligned.linear () (0, 0));
        }
        const pcl::Indices& added = sim.getLastAdded ();
        pending.insert (pending.end (), added.begin (), added.end ());
        // Points went: the grid is built again from the map that remains.
        if (!sim.getMap ().getLastRemoval ().empty ())
          grid.setInputCloud (sim.getMap ().getCloud ());
        if (p.method == ExplorationMethod::PointCloud)
          cycle_cpu_ms += record.mapper_cpu_ms + (sim.getParameters ().plane_projection
                                                    ? record.plane_projection_cpu_ms
                                                    : record.frontier_cpu_ms);
        else
          cycle_cpu_ms += record.voxel_cpu_ms;
        ++cycle_scans;
        const std::size_t index = self.true_poses_.size () - 1;
        if (self.auditing_)
          self.trail_audit_.addScan (index, sim.getLastScanTime (), *sim.getMap ().getCloud (),
                                     added);
        return (!self.scan_callback_ || self.scan_callback_ (index, *sim.getLastScan (), truth));
      }

      /** The method's frontier points and their scores, into \a cloud and \a scores (one per
        * point), for FrontierClustering. */
      void
      frontiers (Cloud::Ptr& cloud, pcl::IndicesPtr& indices,
                 pcl::PointCloud<FrontierScore>::Ptr& scores) const
      {
        scores.reset (new pcl::PointCloud<FrontierScore>);
        if (p.method == ExplorationMethod::PointCloud)
        {
          const bool projected = sim.getParameters ().plane_projection;
          const auto& chain = projected ? sim.getPlaneProjectionIncrementalFrontiers ()
                                        : sim.getIncrementalFrontiers ();
          cloud.reset (new Cloud (*sim.getMap ().getCloud ()));
          indices.reset (new pcl::Indices (projected ? sim.getPlaneProjectionFrontierIndices ()
                                                     : sim.getFrontierIndices ()));
          const auto& all = chain.getScores ();
          scores->assign (all.begin (), all.end (), static_cast<pcl::index_t> (all.size ()));
          return;
        }
        cloud.reset (new Cloud);
        sim.getVoxelDetector ().getFrontierCloud (*cloud);
        indices.reset (new pcl::Indices (cloud->size ()));
        for (std::size_t i = 0; i < cloud->size (); ++i)
          (*indices)[i] = static_cast<pcl::index_t> (i);
        voxelDirections (sim.getVoxelDetector ().getOctree (), *cloud, *scores);
      }

      /** Dijkstra from the floor under \a robot (sensor position) or, when that floor lies in
        * the lidar's blind zone (the start), from every traversable cell within blind_radius;
        * false when there is none. */
      bool
      computeCosts (const Eigen::Vector3f& robot, bool blind)
      {
        const Eigen::Vector3f floor = robot - Eigen::Vector3f (0.f, 0.f, p.robot.sensor_height);
        return ((!blind && planner.computeCosts (floor)) ||
                planner.computeCostsWithin (floor, static_cast<float> (p.blind_radius)));
      }

      /** The reachable, not blacklisted goal poses from \a robot, best first; with \a blind,
        * planned from every traversable cell within blind_radius. */
      bool
      goals (const Eigen::Vector3f& robot, std::vector<GoalPose>& poses,
             std::size_t& frontier_count, bool blind = false)
      {
        poses.clear ();
        Cloud::Ptr cloud;
        pcl::IndicesPtr indices;
        pcl::PointCloud<FrontierScore>::Ptr scores;
        frontiers (cloud, indices, scores);
        frontier_count = indices->size ();
        // Only the close-scans rule reads when a frontier element appeared.
        const std::size_t scans_now = self.mapper_poses_.size ();
        if (p.close_scans > 0)
          for (const pcl::index_t i : *indices)
            first_seen.emplace (positionKey ((*cloud)[i]), scans_now);
        if (!computeCosts (robot, blind))
          return (false);
        if (indices->empty ())
          return (true);
        FrontierClustering<pcl::PointXYZ> clustering;
        clustering.setInputCloud (cloud);
        clustering.setIndices (indices);
        clustering.setScores (scores);
        clustering.setRobotPosition (robot);
        clustering.setMinClusterSize (p.min_cluster_size);
        clustering.setClusterTolerance (p.cluster_tolerance);
        clustering.setStandOff (p.standoff);
        clustering.setSizeWeight (p.size_weight);
        clustering.setDistanceWeight (p.distance_weight);
        std::vector<FrontierCluster> clusters;
        clustering.extract (clusters);
        if (self.auditing_)
          self.trail_audit_.addClusters (scans_now, sim.getLastScanTime (), *cloud, clusters);
        if (p.view_share > 0.0)
        {
          const auto& beams = sim.getLidar ().getBeamPattern ();
          const auto rad = [] (double deg)
          {
            return (static_cast<float> (deg * M_PI / 180.0));
          };
          finder.setSensorView (cloud, p.robot.sensor_height, rad (beams.min_elevation_deg),
                                rad (beams.max_elevation_deg), static_cast<float> (beams.min_range),
                                static_cast<float> (beams.max_range),
                                static_cast<float> (p.view_share));
        }
        finder.compute (clusters, grid, planner, poses);
        finder.clearSensorView (); // the finder keeps no map copy between cycles
        poses.erase (std::remove_if (poses.begin (), poses.end (),
                                     [&] (const GoalPose& g)
                                     {
                                       return (self.blacklist_.contains (g.position) ||
                                               isShadow (g, clusters[g.cluster], *cloud));
                                     }),
                     poses.end ());
        if (p.nearest_first || p.method == ExplorationMethod::VoxelNearest)
          std::stable_sort (poses.begin (), poses.end (),
                            [] (const GoalPose& a, const GoalPose& b)
                            {
                              return (a.path_cost < b.path_cost);
                            });
        return (true);
      }

      /** True when close_scans scans were taken within close_radius of \a goal (and at its
        * floor's level) since \a cluster last grew by a tenth: scans from there did not move its
        * rim (a real passage's rim moves on as a whole when scanned from close; a shadow's
        * only gains the odd point of range noise). */
      bool
      isShadow (const GoalPose& goal, const FrontierCluster& cluster, const Cloud& cloud) const
      {
        if (p.close_scans == 0 || cluster.indices.empty ())
          return (false);
        std::vector<std::size_t> seen;
        seen.reserve (cluster.indices.size ());
        for (const pcl::index_t i : cluster.indices)
          seen.push_back (first_seen.at (positionKey (cloud[i])));
        // The oldest of the newest tenth (the newest point in clusters of fewer than ten).
        const std::size_t tenth = (seen.size () + 9) / 10;
        const auto at = seen.end () - static_cast<std::ptrdiff_t> (tenth);
        std::nth_element (seen.begin (), at, seen.end ());
        const std::size_t since = *at;
        const auto radius = static_cast<float> (p.close_radius);
        unsigned int close = 0;
        for (std::size_t k = since; k < self.mapper_poses_.size (); ++k)
        {
          const Eigen::Vector3f scan = self.mapper_poses_[k].translation ();
          if ((scan - goal.position).head<2> ().norm () <= radius &&
              std::abs (scan.z () - p.robot.sensor_height - goal.position.z ()) <= p.robot.height)
            ++close;
        }
        return (close >= p.close_scans);
      }

      /** The visit record of the place at \a position (a new one when none is near). */
      Visit&
      visitAt (const Eigen::Vector3f& position)
      {
        for (auto& v : visits)
          if ((v.position - position).norm () <= static_cast<float> (p.blacklist_radius))
            return (v);
        visits.push_back (Visit{position, 0});
        return (visits.back ());
      }

      /** The best goal of \a poses that is neither retired nor unplannable, with its path;
        * retires and blacklists on the way. Null when none is left. */
      const GoalPose*
      choose (const std::vector<GoalPose>& poses, std::vector<Eigen::Vector3f>& path)
      {
        const auto radius = static_cast<float> (p.blacklist_radius);
        for (const auto& goal : poses)
        {
          if (self.blacklist_.contains (goal.position))
            continue;
          if (visitAt (goal.position).count >= p.max_visits ||
              !planner.getPath (goal.position, path) || path.empty ())
          {
            self.blacklist_.add (goal.position, radius);
            continue;
          }
          return (&goal);
        }
        path.clear ();
        return (nullptr);
      }

      /** Drive along \a path (floor points) from the believed sensor position, scanning every
        * scan_spacing metres and at the end; stops at the path budget. */
      bool
      drive (const std::vector<Eigen::Vector3f>& path, float goal_yaw)
      {
        const Eigen::Vector3f lift (0.f, 0.f, p.robot.sensor_height);
        double since_scan = 0.0;
        bool moved = false;
        for (std::size_t k = 0; k <= path.size (); ++k)
        {
          const Eigen::Vector3f target = k < path.size () ? path[k] + lift : path.back () + lift;
          if (k == path.size () && (target - position).norm () < 1e-6f)
            break;
          Eigen::Vector3f direction = target - position;
          const float length = direction.norm ();
          if (!(length > 0.f))
            continue;
          direction /= length;
          yaw = std::atan2 (direction.y (), direction.x ());
          float travelled = 0.f;
          while (travelled < length)
          {
            const double to_scan = p.scan_spacing - since_scan;
            const double to_budget = p.max_path > 0.0 ? p.max_path - path_length : 1e30;
            const float step = static_cast<float> (
              std::min ({static_cast<double> (length - travelled), to_scan, to_budget}));
            const Eigen::Vector3f before = truePosition ();
            position += step * direction;
            travelled += step;
            path_length += step;
            since_scan += step;
            moved = true;
            drift.advance (step, before);
            const bool budget = p.max_path > 0.0 && path_length >= p.max_path - 1e-9;
            if (since_scan >= p.scan_spacing - 1e-6 || budget)
            {
              if (!scan (levelPose (position, yaw)))
                return (false);
              since_scan = 0.0;
              moved = false;
            }
            if (budget)
              return (true);
            if (!(step > 0.f))
              break;
          }
        }
        if (moved || cycle_scans == 0)
          return (scan (levelPose (position, moved ? yaw : goal_yaw)));
        return (true);
      }

      /** Check \a owner's parameters and the start, set the simulation's chain to the method's
        * frontiers (the point-cloud map is always kept for planning) and load \a world. */
      static bool
      prepare (AutonomousExploration& owner, const World& world, const Eigen::Vector3f& start)
      {
        if (!owner.checkParameters ())
          return (false);
        if (!start.allFinite ())
        {
          PCL_ERROR (
            "[pcl_frontier::AutonomousExploration::run] The start position is not finite.\n");
          return (false);
        }
        ExplorationParameters chain = owner.simulation_.getParameters ();
        chain.search = ExplorationSearch::CellHash;
        chain.point_cloud_frontiers = owner.parameters_.method == ExplorationMethod::PointCloud;
        chain.voxel_baseline = !chain.point_cloud_frontiers;
        owner.simulation_.setParameters (chain);
        return (owner.simulation_.setWorld (world));
      }

      /** The cycle's goal among \a poses and the path to it (nullptr: none); when there is none
        * and the robot is not lost, plan again from the floor in reach, as at the start. Counts
        * the goals not blacklisted into \a record. */
      const GoalPose*
      chooseGoal (bool lost, std::vector<GoalPose>& poses, std::vector<Eigen::Vector3f>& path,
                  CycleRecord& record)
      {
        const GoalPose* goal = choose (poses, path);
        // The floor around the robot lies in the lidar's blind zone at every pose: before giving
        // up, plan as at the start, from the traversable floor in reach of it.
        if (goal == nullptr && !lost && goals (position, poses, record.frontiers, true))
          goal = choose (poses, path);
        record.goals_left = static_cast<std::size_t> (
          std::count_if (poses.begin (), poses.end (),
                         [this] (const GoalPose& g)
                         {
                           return (!self.blacklist_.contains (g.position));
                         }));
        return (goal);
      }

      /** Hand the cycle's state to the cycle callback, if one is set. */
      void
      showCycle (std::size_t cycle, const std::vector<GoalPose>& poses, const GoalPose* goal,
                 const std::vector<Eigen::Vector3f>& path)
      {
        if (!self.cycle_callback_)
          return;
        CycleState state;
        state.cycle = cycle;
        state.grid = &grid;
        state.goals = &poses;
        state.blacklist = &self.blacklist_;
        state.goal = goal;
        state.path = &path;
        state.simulation = &self.simulation_;
        self.cycle_callback_ (state);
      }

      /** Complete \a record with the cycle's totals, keep it, report it, and start the next
        * cycle's counts. */
      void
      closeCycle (CycleRecord& record, std::vector<CycleRecord>& cycles)
      {
        record.path_length = path_length;
        record.observed_fraction = self.simulation_.getGroundTruth ().observedFraction ();
        record.cpu_ms = cycle_cpu_ms;
        record.scans = cycle_scans;
        record.blacklisted = self.blacklist_.size ();
        cycles.push_back (record);
        if (self.record_callback_)
          self.record_callback_ (record);
        cycle_cpu_ms = 0.0;
        cycle_scans = 0;
      }

      /** The run's totals and the precision of its final frontiers. */
      void
      summarize (const std::vector<CycleRecord>& cycles, bool finished,
                 ExplorationSummary& summary) const
      {
        summary.cycles = cycles.size ();
        summary.scans = self.true_poses_.size ();
        summary.path_length = path_length;
        summary.observed_fraction = self.simulation_.getGroundTruth ().observedFraction ();
        summary.finished = finished;
        for (const auto& c : cycles)
          summary.cpu_s += c.cpu_ms / 1000.0;
        Cloud::Ptr frontier (new Cloud);
        self.getFrontierCloud (*frontier);
        const FrontierEvaluation evaluation =
          self.simulation_.getGroundTruth ().evaluate (*frontier);
        summary.frontier_points = evaluation.frontier_points;
        summary.precision = evaluation.precision;
        const PoseVector& truth = self.true_poses_;
        const PoseVector& mapped = self.mapper_poses_;
        for (std::size_t k = 0; k < truth.size (); ++k)
        {
          const double error =
            static_cast<double> ((truth[k].translation () - mapped[k].translation ()).norm ());
          summary.trajectory_error_mean += error / static_cast<double> (truth.size ());
          summary.trajectory_error_max = std::max (summary.trajectory_error_max, error);
        }
        summary.rejected_alignments = sim.getMap ().getRegistration ().getRejectedCount ();
        summary.removed_points = sim.getMap ().getRemovedCount ();
        summary.removed_near_surface = sim.getRemovedNearSurface ();
        summary.audited = self.auditing_;
        if (self.auditing_)
          summary.moving = self.trail_audit_.getResult (*sim.getMap ().getCloud ());
      }

      AutonomousExploration& self;
      const AutonomousParameters& p;
      ExplorationSimulation& sim;
      OdometryDrift drift;
      TraversabilityGrid<pcl::PointXYZ> grid;
      GridPlanner<pcl::PointXYZ> planner;
      GoalPoseFinder<pcl::PointXYZ> finder;
      std::vector<Visit> visits;
      /** The scan count when each frontier element was first a frontier. */
      std::unordered_map<PositionKey, std::size_t, PositionKeyHash> first_seen;
      pcl::Indices pending;
      Eigen::Vector3f position = Eigen::Vector3f::Zero (); ///< believed sensor position
      float yaw = 0.f;
      double path_length = 0.0;
      double cycle_cpu_ms = 0.0;
      std::size_t cycle_scans = 0;
  };

  bool
  AutonomousExploration::run (const World& world, const Eigen::Vector3f& start,
                              std::vector<CycleRecord>& cycles, ExplorationSummary& summary)
  {
    cycles.clear ();
    summary = ExplorationSummary ();
    true_poses_.clear ();
    mapper_poses_.clear ();
    blacklist_.clear ();
    if (!Run::prepare (*this, world, start))
      return (false);
    auditing_ = !world.moving.empty ();
    if (auditing_)
    {
      trail_audit_.setMinPointDistance (simulation_.getParameters ().min_point_distance);
      trail_audit_.setStaticSurface (
        pcl::make_shared<Cloud> (simulation_.getGroundTruth ().getSamples ()));
      trail_audit_.setMovingObjects (world.moving);
    }

    Run run (*this);
    run.position = start;
    if (!run.scan (levelPose (start, 0.f)))
      return (false);
    bool finished = false;
    for (std::size_t cycle = 0;; ++cycle)
    {
      if ((parameters_.max_cycles > 0 && cycle >= parameters_.max_cycles) ||
          (parameters_.max_path > 0.0 && run.path_length >= parameters_.max_path - 1e-9))
        break;
      const std::clock_t cpu = std::clock ();
      if (!run.grid.update (run.pending))
        return (false);
      run.pending.clear ();
      CycleRecord record;
      record.cycle = cycle;
      std::vector<GoalPose> poses;
      // Lost: the believed position has no traversable floor under it (drift can do that).
      const bool lost = !run.goals (run.position, poses, record.frontiers);
      if (lost && cycle == 0)
      {
        PCL_ERROR ("[pcl_frontier::AutonomousExploration::run] No mapped traversable floor "
                   "under the start (%g, %g, %g).\n",
                   start.x (), start.y (), start.z ());
        return (false);
      }
      if (lost)
        poses.clear ();
      std::vector<Eigen::Vector3f> path;
      const GoalPose* goal = run.chooseGoal (lost, poses, path, record);
      run.cycle_cpu_ms += cpuMilliseconds (cpu);
      run.showCycle (cycle, poses, goal, path);
      if (goal != nullptr)
      {
        record.goal = goal->position;
        const GoalPose chosen_goal = *goal;
        if (!run.drive (path, chosen_goal.yaw))
          return (false);
        ++run.visitAt (chosen_goal.position).count;
      }
      run.closeCycle (record, cycles);
      if (goal == nullptr)
      {
        finished = !lost;
        break;
      }
    }
    run.summarize (cycles, finished, summary);
    return (true);
  }

  void
  AutonomousExploration::getFrontierCloud (Cloud& cloud) const
  {
    cloud.clear ();
    if (parameters_.method == ExplorationMethod::PointCloud)
      simulation_.getMapPoints (simulation_.getParameters ().plane_projection
                                  ? simulation_.getPlaneProjectionFrontierIndices ()
                                  : simulation_.getFrontierIndices (),
                                cloud);
    else
      simulation_.getVoxelDetector ().getFrontierCloud (cloud);
  }
} // namespace pcl_frontier
