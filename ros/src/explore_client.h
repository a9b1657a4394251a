/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file explore_client.h
 *  \brief ExploreClient: the ROS 1 layer of pcl_frontier_explore, which drives a robot through
 *  the move_base action to the goals that pcl_frontier_node ranks, as explore_lite does.
 */
#pragma once

#include "explore_goals.h"

#include <pcl_frontier/exploration/explorer_parameters.h>
#include <pcl_frontier/exploration/goal_blacklist.h>

#include <actionlib/client/simple_action_client.h>
#include <geometry_msgs/PoseArray.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/GetPlan.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace pcl_frontier_ros
{
  /** \brief How pcl_frontier_explore orders the node's goals (~ranking). */
  enum class GoalRanking
  {
    /** The node's order, by utility: frontier points minus metres of straight-line travel; a
      * better goal replaces the current one by ~goal_switch_margin ("utility"). */
    Utility,
    /** The shortest path first, by the lengths of move_base's make_plan; the current goal is
      * kept while its frontier is there ("nearest", as the in-process loop's default). */
    Nearest
  };

  /** \brief The settings of pcl_frontier_explore (private parameters; doc/ros.md). Where one
    * means what explore_lite's does, it has explore_lite's name and default. */
  struct ExploreParameters
  {
      /** \brief ~planner_frequency: how often the goal is reconsidered, in Hz (> 0; default 1). */
      double planner_frequency = 1.0;
      /** \brief ~progress_timeout: a goal towards which the robot made no progress for this long
        * is blacklisted, in seconds (> 0; default 30). */
      double progress_timeout = 30.0;
      /** \brief ~min_progress: the least decrease of the distance to the goal, below the smallest
        * distance so far, that counts as progress, in metres (>= 0; default 0.1). */
      double min_progress = 0.1;
      /** \brief ~goal_switch_margin: a new best goal replaces the current one only when its
        * utility (frontier points minus metres of travel) is higher by more than this, in
        * frontier points (>= 0; default ExplorerParameters::min_cluster_size, 10: the node's
        * smallest cluster). */
      double goal_switch_margin = pcl_frontier::ExplorerParameters ().min_cluster_size;
      /** \brief ~max_visits: a goal reached this many times that is still the best is given up:
        * its frontier stayed, a shadow the sensor cannot close from there (>= 1; default 2, as
        * the autonomous loop of pcl_frontier_explore_sim). */
      int max_visits = 2;
      /** \brief ~same_goal_distance: a goal of a new list within this of the current goal is the
        * current goal's frontier, in metres (>= 0; default 1). */
      double same_goal_distance = 1.0;
      /** \brief ~blacklist_radius: the radius of a place the client gives up, in metres (>= 0;
        * default ExplorerParameters::blacklist_radius, 1 m); set it to the node's. */
      double blacklist_radius = pcl_frontier::ExplorerParameters ().blacklist_radius;
      /** \brief ~ranking: utility (default, as explore_lite) or nearest (GoalRanking). */
      GoalRanking ranking = GoalRanking::Utility;
      /** \brief ~robot_base_frame: the robot's frame, whose tf pose in the goals' frame measures
        * progress (default base_link). */
      std::string robot_base_frame = "base_link";
      /** \brief ~move_base_action: the move_base action's namespace (default move_base). */
      std::string move_base_action = "move_base";
      /** \brief ~visualize: publish ~markers, the current goal and the blacklisted places
        * (default false). */
      bool visualize = false;
      /** \brief ~view_share: the view test, off at 0 (default). A goal is sent only when a stand
        * position within ~goal_search_radius of it has this share of its cluster in the lidar's
        * view (~sensor_height, ~min_elevation_deg, ~max_elevation_deg, ~max_range), as in the
        * in-process loop; a goal that fails it is held back (holdBack()), not given up. */
      double view_share = 0.0;
      /** \brief ~sensor_height: the lidar above ~robot_base_frame, in metres (default 0.6). */
      double sensor_height = 0.6;
      /** \brief ~min_elevation_deg, ~max_elevation_deg: the beams' band, in degrees (default
        * -22.5 and 22.5, an OS1-64). */
      double min_elevation_deg = -22.5, max_elevation_deg = 22.5;
      /** \brief ~max_range: the lidar's range, in metres (default 30). */
      double max_range = 30.0;
      /** \brief ~goal_search_radius: how far from a goal the robot may stand to see its cluster,
        * in metres (default 2); also make_plan's tolerance with ~ranking nearest. */
      double goal_search_radius = 2.0;
  };

  /** \brief ExploreClient subscribes `goals` (geometry_msgs/PoseArray, best first),
    * `goal_markers` (the clusters' sizes) and `exploration_done` of pcl_frontier_node, sends the
    * best goal to move_base, reconsiders it at ~planner_frequency, blacklists a goal that
    * move_base aborts or rejects or towards which the robot makes no progress (publishing it on
    * `blacklist_point`, so that the node drops it too, and again when the node lists nothing
    * else), stops when exploration is done and
    * offers ~start, ~stop and ~clear_blacklist. Callbacks run on one thread (ros::spin). */
  class ExploreClient
  {
    public:
      /** \brief A client on \a node (topics) and \a private_node (parameters, services); nothing
        * is advertised or subscribed before init(). */
      ExploreClient (const ros::NodeHandle& node, const ros::NodeHandle& private_node);

      /** \brief Read and check the parameters, then advertise, subscribe and start the timer.
        * \return false after a ROS_ERROR naming the first bad parameter and its value */
      bool
      init ();

    private:
      using MoveBaseClient = actionlib::SimpleActionClient<move_base_msgs::MoveBaseAction>;
      class PlanCallback;

      /** \brief The goal being driven to. */
      struct Target
      {
          ExploreGoal goal;
          /** \brief The goals' frame, in which the goal was sent. */
          std::string frame;
          /** \brief Whether move_base is still on it (false once it ended). */
          bool active = true;
      };

      /** \brief A place reached as a goal (within blacklist_radius), and how often. */
      struct Visit
      {
          Eigen::Vector3f position;
          int count = 0;
      };

      bool
      readParameters ();

      void
      goalsCallback (const geometry_msgs::PoseArrayConstPtr& msg);

      void
      markersCallback (const visualization_msgs::MarkerArrayConstPtr& msg);

      void
      doneCallback (const std_msgs::BoolConstPtr& msg);

      void
      actionDone (unsigned int sequence, const actionlib::SimpleClientGoalState& state);

      bool
      start (std_srvs::Trigger::Request& request, std_srvs::Trigger::Response& response);

      bool
      stop (std_srvs::Trigger::Request& request, std_srvs::Trigger::Response& response);

      bool
      clearBlacklist (std_srvs::Trigger::Request& request, std_srvs::Trigger::Response& response);

      /** \brief Reconsider the goal: check progress, then keep the current goal or send a better
        * one (nothing while stopped). */
      void
      plan ();

      /** \brief The latest goals, blacklist applied, each with its cluster's size when the
        * latest goal_markers belong to them. */
      std::vector<ExploreGoal>
      candidates () const;

      /** \brief A goal that cannot be sent now, and why. */
      struct HeldGoal
      {
          Eigen::Vector3f position;
          std::string reason;
      };

      /** \brief With ~view_share, drop from \a goals those whose cluster no stand position near
        * them sees, and return them. */
      std::vector<HeldGoal>
      dropUnseen (std::vector<ExploreGoal>& goals) const;

      /** \brief With ~ranking nearest: the index of the goal of \a goals (in \a frame) with the
        * shortest make_plan path from the last known robot position, -1 when none has one; the
        * goals without a path are appended to \a held. Places reached ~max_visits times on the
        * way are given up. Without make_plan the straight-line distance ranks. */
      int
      nearestGoal (const std::vector<ExploreGoal>& goals, const std::string& frame,
                   std::vector<HeldGoal>& held);

      /** \brief No goal could be sent: the goals \a held (in \a frame) wait, as the in-process
        * loop leaves out a cluster it cannot reach or see for the cycle, and are tried again at
        * every plan on the latest map. Only when the robot has had no goal for ~progress_timeout
        * while they waited are they given up, so that the node can say done. */
      void
      holdBack (const std::vector<HeldGoal>& held, const std::string& frame);

      /** \brief The length of move_base's make_plan path to \a goal in \a frame, in metres: -1
        * when there is no path, NaN when the service did not answer. */
      double
      planLength (const ExploreGoal& goal, const std::string& frame);

      /** \brief The robot's position in \a frame from tf (the latest pose); false when tf has
        * none. */
      bool
      robotPosition (const std::string& frame, Eigen::Vector3f& robot) const;

      /** \brief Blacklist the current target, cancel it when active and forget it. */
      void
      giveUp (const char* reason);

      /** \brief Blacklist the place \a position of \a frame here and in pcl_frontier_node
        * (blacklist_point), with a warning that gives \a reason. */
      void
      blacklistPlace (const Eigen::Vector3f& position, const std::string& frame,
                      const std::string& reason);

      /** \brief Every goal of the node's list is given up here, yet the node lists them: its
        * blacklist_point messages were lost (or are not processed yet), and without them it
        * would never say done. Publish the places it still lists again, once per goals message. */
      void
      announceAgain ();

      /** \brief Tell pcl_frontier_node to drop the goals near \a position of \a frame
        * (blacklist_point). */
      void
      publishBlacklistPoint (const Eigen::Vector3f& position, const std::string& frame);

      /** \brief The visit count of the place at \a position (a new place when none is near). */
      int&
      visitsAt (const Eigen::Vector3f& position);

      /** \brief How often the place at \a position was reached (0 for a new place). */
      int
      visitCount (const Eigen::Vector3f& position) const;

      void
      send (const ExploreGoal& goal, const std::string& frame, const Eigen::Vector3f* robot);

      /** \brief Cancel the active goal (if any) and forget the target. */
      void
      cancel ();

      void
      publishMarkers ();

      ros::NodeHandle node_, private_node_;
      ExploreParameters parameters_;
      std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
      std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
      std::unique_ptr<MoveBaseClient> move_base_;
      /** \brief move_base's make_plan (~ranking nearest; a persistent connection). */
      ros::ServiceClient plan_client_;
      ros::Subscriber goals_subscriber_, markers_subscriber_, done_subscriber_;
      ros::Publisher blacklist_publisher_, markers_publisher_;
      ros::ServiceServer start_service_, stop_service_, clear_service_;
      ros::Timer timer_;
      geometry_msgs::PoseArrayConstPtr goals_;
      /** \brief The goals message whose given-up places announceAgain() published last. */
      geometry_msgs::PoseArrayConstPtr announced_;
      visualization_msgs::MarkerArrayConstPtr markers_;
      pcl_frontier::GoalBlacklist blacklist_;
      std::optional<Target> target_;
      std::unique_ptr<ProgressWatch> progress_;
      std::vector<Visit> visits_;
      /** \brief The robot's last known position in the goals' frame (the origin before any). */
      Eigen::Vector3f last_robot_ = Eigen::Vector3f::Zero ();
      /** \brief Counts the goals sent, so that a result of a replaced goal is ignored. */
      unsigned int sequence_ = 0;
      /** \brief Since when (ROS time, s) no goal could be sent while the robot had none; NaN
        * while a goal is on or none is held back. */
      double held_since_ = std::numeric_limits<double>::quiet_NaN ();
      bool running_ = true;
      bool exploration_done_ = false;
  };
} // namespace pcl_frontier_ros
