/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file sim_robot.h
 *  \brief SimRobot: the simulator as a ROS robot (pcl_frontier_sim_robot): a ground robot in a
 *  simulated world that publishes /clock, lidar scans and tf, and serves move_base.
 */
#pragma once

#include <pcl_frontier/evaluation/exploration_simulation.h>
#include <pcl_frontier/evaluation/odometry_drift.h>
#include <pcl_frontier/exploration/grid_planner.h>
#include <pcl_frontier/exploration/ground_robot.h>
#include <pcl_frontier/exploration/traversability_grid.h>
#include <pcl_frontier/sim/world.h>

#include <actionlib/server/simple_action_server.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/GetPlan.h>
#include <ros/ros.h>
#include <std_srvs/SetBool.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <Eigen/Geometry>

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace pcl_frontier_ros
{
  /** \brief The parameters of pcl_frontier_sim_robot (private, ~name); defaults are the
    * in-process loop's (pcl_frontier_explore_sim --autonomous). */
  struct SimRobotParameters
  {
      /** \brief ~scenario: a procedural world, tunnel, cave, urban, mine or labyrinth (default
        * tunnel; ignored when ~world is set). */
      std::string scenario = "tunnel";
      /** \brief ~world: a triangle mesh file (PLY, OBJ or STL) instead of a scenario (default
        * none); it needs ~start. */
      std::string world;
      /** \brief ~seed: the world's, the lidar noise's and the drift's seed (default 1). */
      int seed = 1;
      /** \brief ~start: the sensor's start [x, y, z], metres, in the world (default the
        * scenario's centre-line node 0). */
      std::vector<double> start;
      /** \brief ~lidar: os1-64 (in its 512-column mode, as the in-process loop) or vlp-16
        * (default os1-64). */
      std::string lidar = "os1-64";
      /** \brief ~noise: range noise standard deviation, metres (default 0.02). */
      double noise = 0.02;
      /** \brief ~speed: driving speed, metres per simulated second (default 1). */
      double speed = 1.0;
      /** \brief ~scan_period: simulated seconds between scans, rounded to whole control periods
        * (default the in-process loop's scan spacing / speed: 2 s at 1 m/s). */
      double scan_period = 0.0;
      /** \brief ~control_period: simulated seconds per step of motion, /clock and tf (default
        * 0.05). */
      double control_period = 0.05;
      /** \brief ~rate_factor: simulated seconds per wall second; 0 runs as fast as it can
        * (default 10). */
      double rate_factor = 10.0;
      /** \brief ~goal_tolerance: when the goal's cell cannot be reached, drive to the reachable
        * cell nearest to it within this horizontal distance, metres, as navfn's
        * default_tolerance (default 0: only the planner's snap, GroundRobot::radius + a cell). */
      double goal_tolerance = 0.0;
      /** \brief ~scan_on_arrival: also scan when a goal is reached, before its result, as the
        * in-process loop and a lidar that scans all the time do; false scans at ~scan_period
        * only (default false). */
      bool scan_on_arrival = false;
      /** \brief ~pose_drift: odometry drift, metres and degrees per square root of a metre driven,
        * as --pose-drift (default 0). */
      double pose_drift = 0.0;
      /** \brief ~threads: OpenMP threads of the ray casting; 0 all cores (default 0). */
      int threads = 0;
      /** \brief ~map_frame, ~odom_frame, ~base_frame, ~sensor_frame: the tf frames (defaults map,
        * odom, base_link, os_sensor). */
      std::string map_frame = "map", odom_frame = "odom", base_frame = "base_link",
                  sensor_frame = "os_sensor";
  };

  /** \brief SimRobot runs a simulated ground robot on its own simulated clock:
    *
    * every control period it drives the active goal's path a step at ~speed, publishes /clock
    * and tf (map -> odom -> base_link; base_link -> sensor on /tf_static) and move_base
    * feedback; every scan period it casts a lidar scan from the true sensor pose (published on
    * `scan`, PointCloud2 in the sensor frame) and maps it at the believed pose into its own
    * point-cloud map, TraversabilityGrid and GridPlanner, as AutonomousExploration does.
    *
    * Frames: map is the world (truth); odom -> base_link the odometry (believed pose, drifting
    * with ~pose_drift); map -> odom the error that puts base_link at its true pose. base_link
    * lies on the floor under the sensor, the sensor GroundRobot::sensor_height above it. Goals
    * are planned and driven in odom, as the in-process loop drives the mapper's believed pose.
    */
  class SimRobot
  {
    public:
      /** \brief A robot on \a node (topics, the move_base action) and \a private_node
        * (parameters, services). */
      SimRobot (ros::NodeHandle& node, ros::NodeHandle& private_node);

      /** \brief Read the parameters, build the world and start the servers; false after a
        * ROS_ERROR naming what is wrong. */
      bool
      init ();

      /** \brief Step the simulation until ROS shuts down. */
      void
      run ();

    private:
      using Server = actionlib::SimpleActionServer<move_base_msgs::MoveBaseAction>;
      using Cloud = pcl::PointCloud<pcl::PointXYZ>;

      bool
      readParameters ();
      bool
      checkParameters () const;
      bool
      makeWorld (pcl_frontier::World& world, Eigen::Vector3f& start) const;
      bool
      setUpSimulation (const pcl_frontier::World& world);
      void
      advertise ();

      /** \brief One control period: motion, /clock, tf, the scan when due, feedback. */
      void
      tick ();
      /** \brief Drive up to \a metres along the path; true on arriving at its end. */
      bool
      drive (double metres);
      /** \brief Scan from the true pose, map at the believed one, publish. */
      bool
      scan ();
      /** \brief Sleep so that simulated time runs ~rate_factor times the wall clock. */
      void
      pace ();
      void
      publishTf ();
      void
      publishFeedback ();
      void
      reportSpeed ();

      void
      goalCallback ();
      void
      preemptCallback ();
      /** \brief move_base's make_plan: the path from the request's start (the robot when its
        * frame is empty) to its goal, as the robot would drive it; an empty plan when there is
        * none. */
      bool
      makePlan (nav_msgs::GetPlan::Request& request, nav_msgs::GetPlan::Response& response);
      /** \brief Path costs in the planner from the floor point \a floor (odom) or, when it lies
        * in the lidar's blind zone or with \a blind, from all the traversable floor within the
        * blind radius; reused while the map, the start cell and \a blind stay the same. False
        * when there is no floor to plan from. */
      bool
      computeCosts (const Eigen::Vector3f& floor, bool blind);
      /** \brief The path from \a floor to \a target (planTo): planned from the floor under the
        * robot and, when that finds none, from the floor in reach, as the in-process loop plans
        * once more before it gives up (the floor round the robot lies in the lidar's blind
        * zone, so the robot's own cell can be an island). */
      bool
      planFrom (const Eigen::Vector3f& floor, const Eigen::Vector3f& target, float tolerance,
                std::vector<Eigen::Vector3f>& path);
      /** \brief Plan to \a goal; false after aborting it. */
      bool
      startGoal (const move_base_msgs::MoveBaseGoal& goal);
      /** \brief The path to \a target, or to the reachable cell nearest to it within
        * ~goal_tolerance; false when there is none. */
      bool
      planTo (const Eigen::Vector3f& target, float tolerance,
              std::vector<Eigen::Vector3f>& path) const;
      /** \brief The goal's position and yaw in odom; false when its frame is unknown. */
      bool
      goalInOdom (const geometry_msgs::PoseStamped& pose, Eigen::Vector3f& position,
                  float& yaw) const;
      bool
      stall (std_srvs::SetBool::Request& request, std_srvs::SetBool::Response& response);

      /** \brief The believed base_link pose (odom frame). */
      Eigen::Affine3f
      believedBase () const;
      ros::Time
      simTime () const;

      ros::NodeHandle node_, private_node_;
      SimRobotParameters parameters_;
      pcl_frontier::GroundRobot robot_;
      double blind_radius_ = 4.0;

      pcl_frontier::ExplorationSimulation simulation_;
      pcl_frontier::TraversabilityGrid<pcl::PointXYZ> grid_;
      pcl_frontier::GridPlanner<pcl::PointXYZ> planner_;
      std::unique_ptr<pcl_frontier::OdometryDrift> drift_;
      /** \brief What the planner's costs were computed from: the scan count and the start cell
        * (valid while costs_valid_). */
      bool costs_valid_ = false, costs_blind_ = false;
      std::size_t costs_scans_ = 0;
      pcl_frontier::TraversabilityGrid<pcl::PointXYZ>::CellIndex costs_cell_;

      /** \brief The believed sensor position (odom) and heading. */
      Eigen::Vector3f position_ = Eigen::Vector3f::Zero ();
      float yaw_ = 0.f;
      double path_length_ = 0.0;

      /** \brief The active goal: its path (floor points, odom), next waypoint, final yaw and the
        * frame its feedback is given in. */
      bool active_ = false;
      bool stalled_ = false;
      std::vector<Eigen::Vector3f> path_;
      std::size_t waypoint_ = 0;
      float goal_yaw_ = 0.f;
      std::string feedback_frame_;

      /** \brief Simulated time in nanoseconds, whole control periods, and the scan schedule. */
      std::int64_t now_ns_ = 0, control_ns_ = 0;
      std::int64_t ticks_ = 0, scan_ticks_ = 1;
      std::size_t scans_ = 0;
      /** \brief The wall clock's anchor of the pacing and of the speed report. */
      std::chrono::steady_clock::time_point anchor_wall_, report_wall_;
      std::int64_t anchor_ns_ = 0, report_ns_ = 0;

      std::unique_ptr<Server> server_;
      ros::Publisher clock_publisher_, scan_publisher_, observed_publisher_, path_publisher_;
      ros::ServiceServer stall_service_, plan_service_;
      tf2_ros::TransformBroadcaster tf_broadcaster_;
      tf2_ros::StaticTransformBroadcaster static_broadcaster_;
  };
} // namespace pcl_frontier_ros
