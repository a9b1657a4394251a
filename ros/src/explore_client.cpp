/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "explore_client.h"
#include "ros_helpers.h"

#include <pcl_frontier/common/parse.h>

#include <boost/make_shared.hpp>
#include <geometry_msgs/PointStamped.h>
#include <ros/callback_queue.h>

#include <cmath>
#include <limits>
#include <map>

namespace pcl_frontier_ros
{
  namespace
  {

    constexpr pcl_frontier::parse::EnumName<GoalRanking> kRankingNames[] = {
      {GoalRanking::Utility, "utility"}, {GoalRanking::Nearest, "nearest"}};
  } // namespace

  /** \brief A call of plan() on the node's callback queue. */
  class ExploreClient::PlanCallback : public ros::CallbackInterface
  {
    public:
      explicit PlanCallback (ExploreClient* client) : client_ (client)
      {
      }

      CallResult
      call () override
      {
        client_->plan ();
        return (Success);
      }

    private:
      ExploreClient* client_;
  };

  ExploreClient::ExploreClient (const ros::NodeHandle& node, const ros::NodeHandle& private_node)
    : node_ (node), private_node_ (private_node)
  {
  }

  bool
  ExploreClient::readParameters ()
  {
    ExploreParameters& p = parameters_;
    const ros::NodeHandle& n = private_node_;
    if (!readNumber (n, "planner_frequency", p.planner_frequency) ||
        !readNumber (n, "progress_timeout", p.progress_timeout) ||
        !readNumber (n, "min_progress", p.min_progress) ||
        !readNumber (n, "goal_switch_margin", p.goal_switch_margin) ||
        !readNumber (n, "max_visits", p.max_visits) ||
        !readNumber (n, "same_goal_distance", p.same_goal_distance) ||
        !readNumber (n, "blacklist_radius", p.blacklist_radius) ||
        !readString (n, "robot_base_frame", p.robot_base_frame) ||
        !readString (n, "move_base_action", p.move_base_action) ||
        !readBool (n, "visualize", p.visualize) || !readNumber (n, "view_share", p.view_share) ||
        !readNumber (n, "sensor_height", p.sensor_height) ||
        !readNumber (n, "min_elevation_deg", p.min_elevation_deg) ||
        !readNumber (n, "max_elevation_deg", p.max_elevation_deg) ||
        !readNumber (n, "max_range", p.max_range) ||
        !readNumber (n, "goal_search_radius", p.goal_search_radius))
      return (false);
    using pcl_frontier::parse::enumFromName;
    std::string ranking = pcl_frontier::parse::enumName (kRankingNames, p.ranking);
    if (!readString (n, "ranking", ranking))
      return (false);
    if (!enumFromName (kRankingNames, ranking, p.ranking))
    {
      ROS_ERROR ("pcl_frontier_explore: parameter %s/ranking = %s: must be %s.",
                 n.getNamespace ().c_str (), ranking.c_str (),
                 pcl_frontier::parse::enumNames (kRankingNames).c_str ());
      return (false);
    }
    const auto check = [&n] (const char* name, double value, bool valid, const char* rule)
    {
      if (valid && std::isfinite (value))
        return (true);
      ROS_ERROR ("pcl_frontier_explore: parameter %s/%s = %g: must be %s.",
                 n.getNamespace ().c_str (), name, value, rule);
      return (false);
    };
    if (!check ("planner_frequency", p.planner_frequency, p.planner_frequency > 0.0,
                "a finite frequency > 0 Hz") ||
        !check ("progress_timeout", p.progress_timeout, p.progress_timeout > 0.0,
                "a finite time > 0 s") ||
        !check ("min_progress", p.min_progress, p.min_progress >= 0.0,
                "a finite distance >= 0 m") ||
        !check ("goal_switch_margin", p.goal_switch_margin, p.goal_switch_margin >= 0.0,
                "a finite margin >= 0 frontier points") ||
        !check ("max_visits", p.max_visits, p.max_visits >= 1, "an integer >= 1") ||
        !check ("same_goal_distance", p.same_goal_distance, p.same_goal_distance >= 0.0,
                "a finite distance >= 0 m") ||
        !check ("blacklist_radius", p.blacklist_radius, p.blacklist_radius >= 0.0,
                "a finite distance >= 0 m") ||
        !check ("view_share", p.view_share, p.view_share >= 0.0 && p.view_share <= 1.0,
                "a share in [0, 1]") ||
        !check ("max_elevation_deg", p.max_elevation_deg,
                p.max_elevation_deg > p.min_elevation_deg && std::isfinite (p.min_elevation_deg),
                "above ~min_elevation_deg") ||
        !check ("max_range", p.max_range, p.max_range > 0.0, "a finite distance > 0 m") ||
        !check ("goal_search_radius", p.goal_search_radius, p.goal_search_radius >= 0.0,
                "a finite distance >= 0 m"))
      return (false);
    if (p.robot_base_frame.empty () || p.move_base_action.empty ())
    {
      ROS_ERROR ("pcl_frontier_explore: parameter %s/%s = '': must not be empty.",
                 n.getNamespace ().c_str (),
                 p.robot_base_frame.empty () ? "robot_base_frame" : "move_base_action");
      return (false);
    }
    return (true);
  }

  bool
  ExploreClient::init ()
  {
    if (!readParameters ())
      return (false);
    progress_ =
      std::make_unique<ProgressWatch> (parameters_.progress_timeout, parameters_.min_progress);
    tf_buffer_ = std::make_unique<tf2_ros::Buffer> ();
    tf_listener_ = std::make_unique<tf2_ros::TransformListener> (*tf_buffer_, node_);
    // The action's callbacks go to the node's queue, so that ros::spin serialises them with
    // the subscriptions, the services and the timer.
    move_base_ = std::make_unique<MoveBaseClient> (node_, parameters_.move_base_action, false);
    if (parameters_.ranking == GoalRanking::Nearest)
      plan_client_ =
        node_.serviceClient<nav_msgs::GetPlan> (parameters_.move_base_action + "/make_plan", true);
    blacklist_publisher_ = node_.advertise<geometry_msgs::PointStamped> ("blacklist_point", 100);
    if (parameters_.visualize)
      markers_publisher_ =
        private_node_.advertise<visualization_msgs::MarkerArray> ("markers", 1, true);
    goals_subscriber_ = node_.subscribe ("goals", 1, &ExploreClient::goalsCallback, this);
    markers_subscriber_ =
      node_.subscribe ("goal_markers", 1, &ExploreClient::markersCallback, this);
    done_subscriber_ = node_.subscribe ("exploration_done", 1, &ExploreClient::doneCallback, this);
    start_service_ = private_node_.advertiseService ("start", &ExploreClient::start, this);
    stop_service_ = private_node_.advertiseService ("stop", &ExploreClient::stop, this);
    clear_service_ =
      private_node_.advertiseService ("clear_blacklist", &ExploreClient::clearBlacklist, this);
    timer_ = node_.createTimer (ros::Duration (1.0 / parameters_.planner_frequency),
                                [this] (const ros::TimerEvent&)
                                {
                                  plan ();
                                });
    ROS_INFO ("pcl_frontier_explore: goals from %s to the action %s, re-planned at %g Hz "
              "(progress_timeout %g s, ranking %s, goal_switch_margin %g).",
              goals_subscriber_.getTopic ().c_str (),
              node_.resolveName (parameters_.move_base_action).c_str (),
              parameters_.planner_frequency, parameters_.progress_timeout,
              pcl_frontier::parse::enumName (kRankingNames, parameters_.ranking),
              parameters_.goal_switch_margin);
    return (true);
  }

  void
  ExploreClient::goalsCallback (const geometry_msgs::PoseArrayConstPtr& msg)
  {
    goals_ = msg;
  }

  void
  ExploreClient::markersCallback (const visualization_msgs::MarkerArrayConstPtr& msg)
  {
    markers_ = msg;
  }

  void
  ExploreClient::doneCallback (const std_msgs::BoolConstPtr& msg)
  {
    exploration_done_ = msg->data;
    if (exploration_done_)
      plan ();
  }

  std::vector<ExploreGoal>
  ExploreClient::candidates () const
  {
    std::vector<ExploreGoal> goals;
    if (!goals_)
      return (goals);
    // The node publishes per goal of rank k an arrow (ns goals, id k) at the goal's pose and
    // its cluster's points (ns clusters, id k): the cluster size is the goal's reward.
    std::map<int, const visualization_msgs::Marker*> arrows, clusters;
    for (std::size_t i = 0; markers_ && i < markers_->markers.size (); ++i)
    {
      const visualization_msgs::Marker& m = markers_->markers[i];
      if (m.action == visualization_msgs::Marker::ADD && m.ns == "goals")
        arrows[m.id] = &m;
      else if (m.action == visualization_msgs::Marker::ADD && m.ns == "clusters")
        clusters[m.id] = &m;
    }
    for (std::size_t k = 0; k < goals_->poses.size (); ++k)
    {
      const geometry_msgs::Pose& pose = goals_->poses[k];
      ExploreGoal g;
      g.position =
        Eigen::Vector3d (pose.position.x, pose.position.y, pose.position.z).cast<float> ();
      const auto& q = pose.orientation;
      g.orientation = Eigen::Vector4d (q.x, q.y, q.z, q.w).cast<float> ();
      const auto arrow = arrows.find (static_cast<int> (k));
      const auto cluster = clusters.find (static_cast<int> (k));
      if (arrow != arrows.end () && cluster != clusters.end () &&
          arrow->second->pose.position == pose.position)
      {
        g.size = static_cast<int> (cluster->second->points.size ());
        for (const auto& q : cluster->second->points)
          g.cluster.emplace_back (Eigen::Vector3d (q.x, q.y, q.z).cast<float> ());
      }
      if (!blacklist_.contains (g.position))
        goals.push_back (g);
    }
    return (goals);
  }

  bool
  ExploreClient::robotPosition (const std::string& frame, Eigen::Vector3f& robot) const
  {
    Eigen::Affine3f pose;
    if (!lookUpPose (*tf_buffer_, frame, parameters_.robot_base_frame, ros::Time (0), 0.0, pose,
                     "robot position (progress)"))
      return (false);
    robot = pose.translation ();
    return (true);
  }

  void
  ExploreClient::plan ()
  {
    if (!running_)
      return;
    if (exploration_done_)
    {
      cancel ();
      running_ = false;
      ROS_INFO ("pcl_frontier_explore: exploration done (pcl_frontier_node has no goal left); "
                "stopped until ~start.");
      publishMarkers ();
      return;
    }
    if (!goals_)
      return;
    if (!move_base_->isServerConnected ())
    {
      ROS_WARN_THROTTLE (5.0, "pcl_frontier_explore: waiting for the move_base action server %s.",
                         node_.resolveName (parameters_.move_base_action).c_str ());
      return;
    }
    const std::string& frame = goals_->header.frame_id;
    Eigen::Vector3f robot;
    const bool have_robot = robotPosition (frame, robot);
    const double now = ros::Time::now ().toSec ();
    if (target_)
    {
      if (!have_robot)
        progress_->pause (now);
      else if (progress_->update ((target_->goal.position - robot).norm (), now))
        giveUp ("no progress");
    }
    std::vector<ExploreGoal> goals = candidates ();
    if (goals.empty ())
      announceAgain ();
    // The utilities are measured from the last known robot position when tf has none now.
    if (have_robot)
      last_robot_ = robot;
    std::vector<HeldGoal> held = dropUnseen (goals);
    if (parameters_.ranking == GoalRanking::Nearest)
    {
      // As the in-process loop: the goal is kept until reached or given up, while its frontier
      // is there.
      if (target_ && matchGoal (goals, target_->goal.position,
                                static_cast<float> (parameters_.same_goal_distance)) >= 0)
        return;
      const int index = nearestGoal (goals, frame, held);
      if (index >= 0)
        send (goals[static_cast<std::size_t> (index)], frame, have_robot ? &robot : nullptr);
      else
        holdBack (held, frame);
      return;
    }
    if (goals.empty ())
      holdBack (held, frame);
    const GoalDecision decision =
      chooseGoal (goals, target_ ? &target_->goal : nullptr, last_robot_,
                  static_cast<float> (parameters_.goal_switch_margin),
                  static_cast<float> (parameters_.same_goal_distance));
    if (decision.keep || decision.index < 0)
      return;
    // A place reached max_visits times that is still the best is a frontier the robot cannot
    // close from there: give it up and take the next.
    auto next = goals.begin () + decision.index;
    for (; next != goals.end (); ++next)
    {
      if (blacklist_.contains (next->position))
        continue;
      const int visits = visitCount (next->position);
      if (visits < parameters_.max_visits)
        break;
      blacklistPlace (next->position, frame,
                      "reached " + std::to_string (visits) +
                        " times, and its frontier is still there");
    }
    if (next != goals.end ())
      send (*next, frame, have_robot ? &robot : nullptr);
  }

  int
  ExploreClient::nearestGoal (const std::vector<ExploreGoal>& goals, const std::string& frame,
                              std::vector<HeldGoal>& held)
  {
    // A path is at least as long as the horizontal distance less make_plan's tolerance and the
    // snap to the start cell: taken by that bound, the goals left once it exceeds the shortest
    // path found need no plan.
    const double slack = parameters_.goal_search_radius + 0.5;
    std::vector<std::pair<double, std::size_t>> order;
    for (std::size_t i = 0; i < goals.size (); ++i)
      order.emplace_back ((goals[i].position - last_robot_).head<2> ().norm (), i);
    std::stable_sort (order.begin (), order.end (),
                      [] (const auto& a, const auto& b)
                      {
                        return (a.first < b.first);
                      });
    int best = -1;
    double best_length = std::numeric_limits<double>::infinity ();
    for (const auto& [distance, i] : order)
    {
      if (distance - slack >= best_length)
        break;
      const ExploreGoal& goal = goals[i];
      if (blacklist_.contains (goal.position))
        continue;
      const int visits = visitCount (goal.position);
      if (visits >= parameters_.max_visits)
      {
        blacklistPlace (goal.position, frame,
                        "reached " + std::to_string (visits) +
                          " times, and its frontier is still there");
        continue;
      }
      double length = planLength (goal, frame);
      if (std::isnan (length))
        length = distance; // no make_plan: the straight line ranks
      else if (length < 0.0)
      {
        held.push_back ({goal.position, "move_base's make_plan has no path to it"});
        continue;
      }
      if (length < best_length)
      {
        best = static_cast<int> (i);
        best_length = length;
      }
    }
    return (best);
  }

  double
  ExploreClient::planLength (const ExploreGoal& goal, const std::string& frame)
  {
    nav_msgs::GetPlan plan;
    plan.request.start.header.frame_id = frame;
    plan.request.start.header.stamp = ros::Time::now ();
    plan.request.start.pose.position = toPoint (last_robot_);
    plan.request.start.pose.orientation.w = 1.0;
    plan.request.goal.header = plan.request.start.header;
    plan.request.goal.pose.position = toPoint (goal.position);
    plan.request.goal.pose.orientation.w = 1.0;
    plan.request.tolerance = static_cast<float> (parameters_.goal_search_radius);
    if (!plan_client_.isValid ())
      plan_client_ =
        node_.serviceClient<nav_msgs::GetPlan> (parameters_.move_base_action + "/make_plan", true);
    if (!plan_client_.call (plan))
    {
      ROS_WARN_THROTTLE (10.0,
                         "pcl_frontier_explore: %s did not answer: the goals are ranked by "
                         "straight-line distance.",
                         node_.resolveName (parameters_.move_base_action + "/make_plan").c_str ());
      plan_client_.shutdown (); // reconnect at the next call
      return (std::numeric_limits<double>::quiet_NaN ());
    }
    const auto& poses = plan.response.plan.poses;
    if (poses.empty ())
      return (-1.0);
    double length = 0.0;
    for (std::size_t k = 1; k < poses.size (); ++k)
    {
      const auto& a = poses[k - 1].pose.position;
      const auto& b = poses[k].pose.position;
      length += std::sqrt ((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y) +
                           (b.z - a.z) * (b.z - a.z));
    }
    return (length);
  }

  std::vector<ExploreClient::HeldGoal>
  ExploreClient::dropUnseen (std::vector<ExploreGoal>& goals) const
  {
    std::vector<HeldGoal> unseen;
    if (parameters_.view_share <= 0.0 || goals.empty ())
      return (unseen);
    SensorView view;
    view.sensor_height = static_cast<float> (parameters_.sensor_height);
    view.min_elevation = static_cast<float> (parameters_.min_elevation_deg * M_PI / 180.0);
    view.max_elevation = static_cast<float> (parameters_.max_elevation_deg * M_PI / 180.0);
    view.max_range = static_cast<float> (parameters_.max_range);
    view.share = static_cast<float> (parameters_.view_share);
    view.search_radius = static_cast<float> (parameters_.goal_search_radius);
    std::vector<ExploreGoal> seen;
    for (ExploreGoal& g : goals)
    {
      // The floor under a stand position is unknown: the robot's, or the cluster's lowest point
      // when that is lower (a passage down a slope).
      float floor_z = last_robot_.z ();
      for (const Eigen::Vector3f& p : g.cluster)
        floor_z = std::min (floor_z, p.z ());
      if (clusterInView (g, floor_z, view))
        seen.push_back (std::move (g));
      else
        unseen.push_back ({g.position, "its cluster is out of the lidar's view"});
    }
    goals = std::move (seen);
    return (unseen);
  }

  void
  ExploreClient::holdBack (const std::vector<HeldGoal>& held, const std::string& frame)
  {
    // While the robot drives, its scans change the map: the held goals are tried afresh.
    if (held.empty () || target_)
    {
      held_since_ = std::numeric_limits<double>::quiet_NaN ();
      return;
    }
    const double now = ros::Time::now ().toSec ();
    if (!std::isfinite (held_since_))
    {
      held_since_ = now;
      ROS_INFO ("pcl_frontier_explore: no goal to send: %zu held back (first: %s), tried again "
                "at every plan, given up after ~progress_timeout (%g s) without a goal.",
                held.size (), held.front ().reason.c_str (), parameters_.progress_timeout);
      return;
    }
    if (now - held_since_ < parameters_.progress_timeout)
      return;
    // No goal for progress_timeout, the map unchanged by a standing robot: nothing left can
    // become reachable, so the node may say done.
    held_since_ = std::numeric_limits<double>::quiet_NaN ();
    for (const HeldGoal& h : held)
      blacklistPlace (h.position, frame, h.reason + ", for ~progress_timeout without a goal");
  }

  void
  ExploreClient::send (const ExploreGoal& goal, const std::string& frame,
                       const Eigen::Vector3f* robot)
  {
    move_base_msgs::MoveBaseGoal action;
    action.target_pose.header.frame_id = frame;
    action.target_pose.header.stamp = ros::Time::now ();
    action.target_pose.pose.position = toPoint (goal.position);
    action.target_pose.pose.orientation.x = goal.orientation[0];
    action.target_pose.pose.orientation.y = goal.orientation[1];
    action.target_pose.pose.orientation.z = goal.orientation[2];
    action.target_pose.pose.orientation.w = goal.orientation[3];
    held_since_ = std::numeric_limits<double>::quiet_NaN ();
    const unsigned int sequence = ++sequence_;
    // A new goal preempts the one move_base is on, as for any goal sent to move_base.
    move_base_->sendGoal (action,
                          [this, sequence] (const actionlib::SimpleClientGoalState& state,
                                            const move_base_msgs::MoveBaseResultConstPtr&)
                          {
                            actionDone (sequence, state);
                          });
    target_ = Target{goal, frame, true};
    progress_->start (robot ? (goal.position - *robot).norm ()
                            : std::numeric_limits<double>::infinity (),
                      ros::Time::now ().toSec ());
    ROS_INFO ("pcl_frontier_explore: goal (%.2f, %.2f, %.2f) in %s sent (%d frontier points).",
              goal.position.x (), goal.position.y (), goal.position.z (), frame.c_str (),
              goal.size);
    publishMarkers ();
  }

  void
  ExploreClient::actionDone (unsigned int sequence, const actionlib::SimpleClientGoalState& state)
  {
    if (sequence != sequence_ || !target_)
      return;
    using State = actionlib::SimpleClientGoalState;
    if (state == State::SUCCEEDED)
    {
      // The next plan chooses afresh from the goals the robot's new scans give.
      const int visits = ++visitsAt (target_->goal.position);
      ROS_INFO ("pcl_frontier_explore: goal (%.2f, %.2f, %.2f) reached (%d of %d visits).",
                target_->goal.position.x (), target_->goal.position.y (),
                target_->goal.position.z (), visits, parameters_.max_visits);
      target_.reset ();
      publishMarkers ();
      return;
    }
    if (state == State::ABORTED || state == State::REJECTED)
    {
      target_->active = false;
      giveUp (state == State::ABORTED ? "move_base aborted it" : "move_base rejected it");
      // The next goal goes out as soon as this callback returns: actionlib's SimpleActionClient
      // marks its goal done only after the callback, so a goal sent from it would be lost.
      node_.getCallbackQueue ()->addCallback (boost::make_shared<PlanCallback> (this));
      return;
    }
    // Preempted or recalled by someone else, or lost: send the best goal at the next plan.
    ROS_WARN ("pcl_frontier_explore: move_base ended the goal %s.", state.toString ().c_str ());
    target_.reset ();
    publishMarkers ();
  }

  void
  ExploreClient::giveUp (const char* reason)
  {
    const Target target = *target_;
    cancel ();
    blacklistPlace (target.goal.position, target.frame, reason);
  }

  void
  ExploreClient::blacklistPlace (const Eigen::Vector3f& position, const std::string& frame,
                                 const std::string& reason)
  {
    blacklist_.add (position, static_cast<float> (parameters_.blacklist_radius));
    publishBlacklistPoint (position, frame);
    ROS_WARN ("pcl_frontier_explore: goal (%.2f, %.2f, %.2f) blacklisted: %s.", position.x (),
              position.y (), position.z (), reason.c_str ());
    publishMarkers ();
  }

  void
  ExploreClient::announceAgain ()
  {
    if (!goals_ || goals_ == announced_)
      return;
    announced_ = goals_;
    const auto& entries = blacklist_.getEntries ();
    std::vector<bool> listed (entries.size (), false);
    for (const geometry_msgs::Pose& pose : goals_->poses)
    {
      const Eigen::Vector3f p =
        Eigen::Vector3d (pose.position.x, pose.position.y, pose.position.z).cast<float> ();
      for (std::size_t i = 0; i < entries.size (); ++i)
        listed[i] = listed[i] ||
                    (p - entries[i].centre).squaredNorm () <= entries[i].radius * entries[i].radius;
    }
    for (std::size_t i = 0; i < entries.size (); ++i)
      if (listed[i])
        publishBlacklistPoint (entries[i].centre, goals_->header.frame_id);
  }

  void
  ExploreClient::publishBlacklistPoint (const Eigen::Vector3f& position, const std::string& frame)
  {
    geometry_msgs::PointStamped point;
    point.header.frame_id = frame;
    point.header.stamp = ros::Time::now ();
    point.point = toPoint (position);
    blacklist_publisher_.publish (point);
  }

  int
  ExploreClient::visitCount (const Eigen::Vector3f& position) const
  {
    for (const auto& v : visits_)
      if ((v.position - position).norm () <= static_cast<float> (parameters_.blacklist_radius))
        return (v.count);
    return (0);
  }

  int&
  ExploreClient::visitsAt (const Eigen::Vector3f& position)
  {
    for (auto& v : visits_)
      if ((v.position - position).norm () <= static_cast<float> (parameters_.blacklist_radius))
        return (v.count);
    visits_.push_back (Visit{position, 0});
    return (visits_.back ().count);
  }

  void
  ExploreClient::cancel ()
  {
    if (target_ && target_->active)
      move_base_->cancelGoal ();
    target_.reset ();
    ++sequence_;
  }

  bool
  ExploreClient::start (std_srvs::Trigger::Request&, std_srvs::Trigger::Response& response)
  {
    running_ = true;
    ROS_INFO ("pcl_frontier_explore: started.");
    plan ();
    response.success = true;
    response.message = running_ ? "exploring" : "exploration done: no goal left";
    return (true);
  }

  bool
  ExploreClient::stop (std_srvs::Trigger::Request&, std_srvs::Trigger::Response& response)
  {
    const bool had_goal = target_ && target_->active;
    cancel ();
    running_ = false;
    ROS_INFO ("pcl_frontier_explore: stopped%s.", had_goal ? " (goal cancelled)" : "");
    publishMarkers ();
    response.success = true;
    response.message = had_goal ? "stopped: the goal is cancelled" : "stopped";
    return (true);
  }

  bool
  ExploreClient::clearBlacklist (std_srvs::Trigger::Request&, std_srvs::Trigger::Response& response)
  {
    const std::size_t cleared = blacklist_.size ();
    blacklist_.clear ();
    visits_.clear ();
    publishMarkers ();
    response.success = true;
    response.message =
      "cleared " + std::to_string (cleared) +
      " places given up here (pcl_frontier_node's ~clear_blacklist clears its own)";
    return (true);
  }

  void
  ExploreClient::publishMarkers ()
  {
    if (!parameters_.visualize)
      return;
    visualization_msgs::MarkerArray markers;
    visualization_msgs::Marker clear;
    clear.action = visualization_msgs::Marker::DELETEALL;
    markers.markers.push_back (clear);
    const std::string frame = target_ ? target_->frame : (goals_ ? goals_->header.frame_id : "");
    const ros::Time now = ros::Time::now ();
    const auto& entries = blacklist_.getEntries ();
    for (std::size_t i = 0; i < entries.size (); ++i)
    {
      visualization_msgs::Marker m;
      m.header.frame_id = frame;
      m.header.stamp = now;
      m.ns = "blacklist";
      m.id = static_cast<int> (i);
      m.type = visualization_msgs::Marker::SPHERE;
      m.pose.position = toPoint (entries[i].centre);
      m.pose.orientation.w = 1.0;
      m.scale.x = m.scale.y = m.scale.z = 2.0 * entries[i].radius;
      m.color.r = 1.0f;
      m.color.a = 0.4f;
      markers.markers.push_back (m);
    }
    if (target_)
    {
      visualization_msgs::Marker m;
      m.header.frame_id = frame;
      m.header.stamp = now;
      m.ns = "current_goal";
      m.type = visualization_msgs::Marker::ARROW;
      m.pose.position = toPoint (target_->goal.position);
      const Eigen::Vector4f& q = target_->goal.orientation;
      m.pose.orientation.x = q[0];
      m.pose.orientation.y = q[1];
      m.pose.orientation.z = q[2];
      m.pose.orientation.w = q[3];
      m.scale.x = 1.0;
      m.scale.y = m.scale.z = 0.2;
      m.color.g = 1.0f;
      m.color.a = 1.0f;
      markers.markers.push_back (m);
    }
    markers_publisher_.publish (markers);
  }
} // namespace pcl_frontier_ros
