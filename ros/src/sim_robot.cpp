/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "sim_robot.h"

#include "ros_helpers.h"

#include <pcl_frontier/evaluation/autonomous_exploration.h>
#include <pcl_frontier/sim/lidar_simulator.h>
#include <pcl_frontier/sim/world_generator.h>

#include <pcl_conversions/pcl_conversions.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/Float64.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <thread>

namespace pcl_frontier_ros
{
  namespace
  {
    /** A level pose at \a position heading \a yaw (x forward, z up). */
    Eigen::Affine3f
    levelPose (const Eigen::Vector3f& position, float yaw)
    {
      return (Eigen::Translation3f (position) * Eigen::AngleAxisf (yaw, Eigen::Vector3f::UnitZ ()));
    }

    geometry_msgs::Transform
    toTransform (const Eigen::Affine3f& pose)
    {
      geometry_msgs::Transform t;
      const Eigen::Quaternionf q (pose.rotation ());
      t.translation.x = pose.translation ().x ();
      t.translation.y = pose.translation ().y ();
      t.translation.z = pose.translation ().z ();
      t.rotation.w = q.w ();
      t.rotation.x = q.x ();
      t.rotation.y = q.y ();
      t.rotation.z = q.z ();
      return (t);
    }

    geometry_msgs::TransformStamped
    stamped (const ros::Time& stamp, const std::string& parent, const std::string& child,
             const Eigen::Affine3f& pose)
    {
      geometry_msgs::TransformStamped t;
      t.header.stamp = stamp;
      t.header.frame_id = parent;
      t.child_frame_id = child;
      t.transform = toTransform (pose);
      return (t);
    }

    /** Read the list of numbers \a name into \a value (left alone when unset). */
    bool
    readList (const ros::NodeHandle& node, const std::string& name, std::vector<double>& value)
    {
      XmlRpc::XmlRpcValue v;
      if (!node.getParam (name, v))
        return (true);
      std::vector<double> out;
      if (v.getType () == XmlRpc::XmlRpcValue::TypeString)
      {
        // From the command line (_start:=1,2,3): numbers apart by commas, spaces or brackets.
        std::string text = static_cast<std::string> (v);
        std::replace_if (
          text.begin (), text.end (),
          [] (char c)
          {
            return (c == ',' || c == '[' || c == ']');
          },
          ' ');
        std::istringstream in (text);
        double number;
        while (in >> number)
          out.push_back (number);
        const bool ok = in.eof () && !out.empty ();
        if (ok)
          value = out;
        else
          ROS_ERROR ("pcl_frontier: parameter %s = %s: expected a list of numbers.",
                     node.resolveName (name).c_str (), valueText (v).c_str ());
        return (ok);
      }
      bool ok = v.getType () == XmlRpc::XmlRpcValue::TypeArray;
      for (int i = 0; ok && i < v.size (); ++i)
      {
        ok = v[i].getType () == XmlRpc::XmlRpcValue::TypeInt ||
             v[i].getType () == XmlRpc::XmlRpcValue::TypeDouble;
        if (ok)
          out.push_back (v[i].getType () == XmlRpc::XmlRpcValue::TypeInt
                           ? static_cast<double> (static_cast<int> (v[i]))
                           : static_cast<double> (v[i]));
      }
      if (!ok)
      {
        ROS_ERROR ("pcl_frontier: parameter %s = %s: expected a list of numbers.",
                   node.resolveName (name).c_str (), valueText (v).c_str ());
        return (false);
      }
      value = out;
      return (true);
    }
  } // namespace

  SimRobot::SimRobot (ros::NodeHandle& node, ros::NodeHandle& private_node)
    : node_ (node), private_node_ (private_node)
  {
    const pcl_frontier::AutonomousParameters loop;
    robot_ = loop.robot;
    blind_radius_ = loop.blind_radius;
  }

  bool
  SimRobot::readParameters ()
  {
    SimRobotParameters& p = parameters_;
    const ros::NodeHandle& n = private_node_;
    return (
      readString (n, "scenario", p.scenario) && readString (n, "world", p.world) &&
      readNumber (n, "seed", p.seed) && readList (n, "start", p.start) &&
      readString (n, "lidar", p.lidar) && readNumber (n, "noise", p.noise) &&
      readNumber (n, "speed", p.speed) && readNumber (n, "scan_period", p.scan_period) &&
      readNumber (n, "control_period", p.control_period) &&
      readNumber (n, "rate_factor", p.rate_factor) && readNumber (n, "pose_drift", p.pose_drift) &&
      readNumber (n, "goal_tolerance", p.goal_tolerance) && readNumber (n, "threads", p.threads) &&
      readBool (n, "scan_on_arrival", p.scan_on_arrival) &&
      readString (n, "map_frame", p.map_frame) && readString (n, "odom_frame", p.odom_frame) &&
      readString (n, "base_frame", p.base_frame) && readString (n, "sensor_frame", p.sensor_frame));
  }

  bool
  SimRobot::checkParameters () const
  {
    const SimRobotParameters& p = parameters_;
    const auto bad = [this] (const char* name, double value, const char* rule)
    {
      ROS_ERROR ("pcl_frontier: parameter %s = %g: it must be %s.",
                 private_node_.resolveName (name).c_str (), value, rule);
      return (false);
    };
    if (!(p.speed > 0.0) || !std::isfinite (p.speed))
      return (bad ("speed", p.speed, "positive (m/s)"));
    if (!(p.control_period > 0.0) || !(p.control_period <= 10.0))
      return (bad ("control_period", p.control_period, "in (0, 10] (s)"));
    if (!(p.scan_period >= p.control_period) || !std::isfinite (p.scan_period))
      return (bad ("scan_period", p.scan_period, "at least ~control_period (s)"));
    if (!(p.rate_factor >= 0.0) || !std::isfinite (p.rate_factor))
      return (bad ("rate_factor", p.rate_factor, ">= 0 (0: as fast as it can)"));
    if (!(p.goal_tolerance >= 0.0) || !std::isfinite (p.goal_tolerance))
      return (bad ("goal_tolerance", p.goal_tolerance, ">= 0 (m)"));
    if (!(p.pose_drift >= 0.0) || !std::isfinite (p.pose_drift))
      return (bad ("pose_drift", p.pose_drift, ">= 0"));
    if (!(p.noise >= 0.0) || !std::isfinite (p.noise))
      return (bad ("noise", p.noise, ">= 0 (m)"));
    if (p.seed < 0)
      return (bad ("seed", p.seed, ">= 0"));
    if (p.threads < 0)
      return (bad ("threads", p.threads, ">= 0"));
    if (!p.start.empty () && p.start.size () != 3)
    {
      ROS_ERROR ("pcl_frontier: parameter %s has %zu numbers: it must be [x, y, z] (m).",
                 private_node_.resolveName ("start").c_str (), p.start.size ());
      return (false);
    }
    return (true);
  }

  bool
  SimRobot::makeWorld (pcl_frontier::World& world, Eigen::Vector3f& start) const
  {
    const SimRobotParameters& p = parameters_;
    if (!p.world.empty ())
    {
      if (!pcl_frontier::loadWorld (p.world, world))
      {
        ROS_ERROR ("pcl_frontier: parameter %s = %s: cannot load it as a mesh (PLY, OBJ or STL "
                   "with triangles).",
                   private_node_.resolveName ("world").c_str (), p.world.c_str ());
        return (false);
      }
    }
    else
    {
      pcl_frontier::WorldType type;
      if (!pcl_frontier::parseWorldType (p.scenario, type))
      {
        ROS_ERROR ("pcl_frontier: parameter %s = %s: use tunnel, cave, urban, mine or labyrinth.",
                   private_node_.resolveName ("scenario").c_str (), p.scenario.c_str ());
        return (false);
      }
      pcl_frontier::WorldGenerator generator;
      generator.setSeed (static_cast<std::uint32_t> (p.seed));
      world = generator.generate (type);
    }
    if (!p.start.empty ())
      start = Eigen::Vector3d (p.start[0], p.start[1], p.start[2]).cast<float> ();
    else if (!world.centre_line.nodes.empty ())
      start = world.centre_line.nodes.front ();
    else
    {
      ROS_ERROR ("pcl_frontier: the world %s has no centre line: set %s [x, y, z].",
                 p.world.c_str (), private_node_.resolveName ("start").c_str ());
      return (false);
    }
    if (world.empty () || !start.allFinite ())
    {
      ROS_ERROR ("pcl_frontier: the world is empty or the start is not finite.");
      return (false);
    }
    return (true);
  }

  bool
  SimRobot::setUpSimulation (const pcl_frontier::World& world)
  {
    const SimRobotParameters& p = parameters_;
    const pcl_frontier::AutonomousParameters loop;
    // The in-process loop's chain, keeping only the map the planner needs.
    pcl_frontier::ExplorationParameters chain;
    chain.point_cloud_frontiers = false;
    chain.voxel_baseline = false;
    chain.threads = static_cast<unsigned int> (p.threads);
    simulation_.setParameters (chain);
    pcl_frontier::BeamPattern pattern;
    if (!pcl_frontier::BeamPattern::fromName (p.lidar, pattern))
    {
      ROS_ERROR ("pcl_frontier: parameter %s = %s: use os1-64 or vlp-16.",
                 private_node_.resolveName ("lidar").c_str (), p.lidar.c_str ());
      return (false);
    }
    if (p.lidar == "os1-64")
      pattern.columns = 512;
    const auto seed = static_cast<std::uint32_t> (p.seed);
    simulation_.getLidar ().setBeamPattern (pattern);
    simulation_.getLidar ().setRangeNoiseStdDev (p.noise);
    simulation_.getLidar ().setSeed (seed);
    simulation_.getGroundTruth ().setSeed (seed);
    if (!simulation_.setWorld (world))
    {
      ROS_ERROR ("pcl_frontier: the world cannot be simulated.");
      return (false);
    }
    grid_.setCellSize (static_cast<float> (loop.cell_size));
    grid_.setMinFloorPoints (loop.min_floor_points);
    grid_.setStandStep (0.1f); // as AutonomousExploration: doorways 0.1 m wider than the robot
    grid_.setRobot (robot_);
    grid_.setInputCloud (simulation_.getMap ().getCloud ());
    planner_.setGrid (grid_);
    drift_.reset (new pcl_frontier::OdometryDrift (seed, p.pose_drift, p.pose_drift));
    return (true);
  }

  void
  SimRobot::advertise ()
  {
    clock_publisher_ = node_.advertise<rosgraph_msgs::Clock> ("/clock", 10);
    scan_publisher_ = node_.advertise<sensor_msgs::PointCloud2> ("scan", 4);
    observed_publisher_ = private_node_.advertise<std_msgs::Float64> ("observed_fraction", 1, true);
    path_publisher_ = private_node_.advertise<std_msgs::Float64> ("path_length", 1, true);
    stall_service_ = private_node_.advertiseService ("stall", &SimRobot::stall, this);
    plan_service_ = node_.advertiseService ("move_base/make_plan", &SimRobot::makePlan, this);
    server_.reset (new Server (node_, "move_base", false));
    server_->registerGoalCallback (
      [this] ()
      {
        goalCallback ();
      });
    server_->registerPreemptCallback (
      [this] ()
      {
        preemptCallback ();
      });
    server_->start ();
    // The sensor sits sensor_height above base_link, level.
    Eigen::Affine3f mount (Eigen::Translation3f (0.f, 0.f, robot_.sensor_height));
    static_broadcaster_.sendTransform (
      stamped (ros::Time (0), parameters_.base_frame, parameters_.sensor_frame, mount));
  }

  bool
  SimRobot::init ()
  {
    if (!readParameters ())
      return (false);
    const pcl_frontier::AutonomousParameters loop;
    if (parameters_.scan_period == 0.0)
      parameters_.scan_period = loop.scan_spacing / parameters_.speed;
    if (!checkParameters ())
      return (false);
    pcl_frontier::World world;
    if (!makeWorld (world, position_) || !setUpSimulation (world))
      return (false);
    control_ns_ = std::max<std::int64_t> (1, std::llround (parameters_.control_period * 1e9));
    scan_ticks_ = std::max<std::int64_t> (
      1, std::llround (parameters_.scan_period / parameters_.control_period));
    advertise ();
    ROS_INFO (
      "pcl_frontier_sim_robot: %s, %zu triangles, sensor at (%g, %g, %g); %g m/s, a scan "
      "every %g s, rate factor %g%s, pose drift %g",
      parameters_.world.empty () ? parameters_.scenario.c_str () : parameters_.world.c_str (),
      world.triangles.size (), position_.x (), position_.y (), position_.z (), parameters_.speed,
      static_cast<double> (scan_ticks_ * control_ns_) * 1e-9, parameters_.rate_factor,
      parameters_.rate_factor == 0.0 ? " (as fast as it can)" : "", parameters_.pose_drift);
    return (true);
  }

  void
  SimRobot::run ()
  {
    anchor_wall_ = report_wall_ = std::chrono::steady_clock::now ();
    while (ros::ok ())
    {
      ros::spinOnce ();
      tick ();
      pace ();
    }
  }

  ros::Time
  SimRobot::simTime () const
  {
    ros::Time t;
    t.fromNSec (static_cast<std::uint64_t> (now_ns_));
    return (t);
  }

  Eigen::Affine3f
  SimRobot::believedBase () const
  {
    return (levelPose (position_ - Eigen::Vector3f (0.f, 0.f, robot_.sensor_height), yaw_));
  }

  void
  SimRobot::tick ()
  {
    now_ns_ += control_ns_;
    bool arrived = false;
    if (active_ && !stalled_)
      arrived = drive (parameters_.speed * static_cast<double> (control_ns_) * 1e-9);
    rosgraph_msgs::Clock clock;
    clock.clock = simTime ();
    clock_publisher_.publish (clock);
    publishTf ();
    const bool periodic = ticks_++ % scan_ticks_ == 0;
    if ((periodic || (arrived && parameters_.scan_on_arrival)) && !scan ())
      ros::shutdown ();
    if (active_)
      publishFeedback ();
    if (arrived)
    {
      active_ = false;
      server_->setSucceeded (move_base_msgs::MoveBaseResult (), "arrived");
    }
    reportSpeed ();
  }

  bool
  SimRobot::drive (double metres)
  {
    const Eigen::Vector3f lift (0.f, 0.f, robot_.sensor_height);
    while (metres > 0.0 && waypoint_ < path_.size ())
    {
      const Eigen::Vector3f target = path_[waypoint_] + lift;
      const Eigen::Vector3f offset = target - position_;
      const double length = offset.norm ();
      if (length < 1e-6)
      {
        ++waypoint_;
        continue;
      }
      if (offset.head<2> ().norm () > 1e-6f)
        yaw_ = std::atan2 (offset.y (), offset.x ());
      const double step = std::min (length, metres);
      const Eigen::Vector3f before = drift_->error () * position_;
      if (step >= length)
      {
        position_ = target;
        ++waypoint_;
      }
      else
        position_ += static_cast<float> (step / length) * offset;
      drift_->advance (step, before);
      path_length_ += step;
      metres -= step;
    }
    if (waypoint_ < path_.size ())
      return (false);
    yaw_ = goal_yaw_;
    return (true);
  }

  bool
  SimRobot::scan ()
  {
    const Eigen::Affine3f believed = levelPose (position_, yaw_);
    const Eigen::Affine3f truth = drift_->error () * believed;
    pcl_frontier::ScanRecord record;
    if (!simulation_.step (truth, believed, record) || !grid_.update (simulation_.getLastAdded ()))
    {
      ROS_ERROR ("pcl_frontier_sim_robot: scan %zu failed.", scans_);
      return (false);
    }
    ++scans_;
    sensor_msgs::PointCloud2 cloud;
    pcl::toROSMsg (*simulation_.getLastScan (), cloud);
    cloud.header.stamp = simTime ();
    cloud.header.frame_id = parameters_.sensor_frame;
    scan_publisher_.publish (cloud);
    std_msgs::Float64 value;
    value.data = simulation_.getGroundTruth ().observedFraction ();
    observed_publisher_.publish (value);
    value.data = path_length_;
    path_publisher_.publish (value);
    return (true);
  }

  void
  SimRobot::publishTf ()
  {
    const ros::Time stamp = simTime ();
    std::vector<geometry_msgs::TransformStamped> transforms{
      stamped (stamp, parameters_.map_frame, parameters_.odom_frame, drift_->error ()),
      stamped (stamp, parameters_.odom_frame, parameters_.base_frame, believedBase ())};
    tf_broadcaster_.sendTransform (transforms);
  }

  void
  SimRobot::publishFeedback ()
  {
    move_base_msgs::MoveBaseFeedback feedback;
    feedback.base_position.header.stamp = simTime ();
    feedback.base_position.header.frame_id = feedback_frame_;
    const Eigen::Affine3f base = feedback_frame_ == parameters_.map_frame
                                   ? Eigen::Affine3f (drift_->error () * believedBase ())
                                   : believedBase ();
    const geometry_msgs::Transform t = toTransform (base);
    feedback.base_position.pose.position.x = t.translation.x;
    feedback.base_position.pose.position.y = t.translation.y;
    feedback.base_position.pose.position.z = t.translation.z;
    feedback.base_position.pose.orientation = t.rotation;
    server_->publishFeedback (feedback);
  }

  void
  SimRobot::pace ()
  {
    using Clock = std::chrono::steady_clock;
    if (parameters_.rate_factor <= 0.0)
      return;
    const auto wall_ns = static_cast<std::int64_t> (static_cast<double> (now_ns_ - anchor_ns_) /
                                                    parameters_.rate_factor);
    const Clock::time_point target = anchor_wall_ + std::chrono::nanoseconds (wall_ns);
    const Clock::time_point now = Clock::now ();
    // Behind by more than half a second (a slow scan): start afresh rather than race to catch up.
    if (now > target + std::chrono::milliseconds (500))
    {
      anchor_wall_ = now;
      anchor_ns_ = now_ns_;
    }
    else if (target > now)
      std::this_thread::sleep_until (target);
  }

  void
  SimRobot::reportSpeed ()
  {
    constexpr std::int64_t kPeriod = 60'000'000'000; // a report every simulated minute
    if (now_ns_ - report_ns_ < kPeriod)
      return;
    const auto wall = std::chrono::steady_clock::now ();
    const double wall_s = std::chrono::duration<double> (wall - report_wall_).count ();
    const double sim_s = static_cast<double> (now_ns_ - report_ns_) * 1e-9;
    ROS_INFO ("pcl_frontier_sim_robot: simulated %.0f s in %.2f s of wall time (%.1fx real "
              "time); %zu scans, %.1f m driven, %.1f %% of the surface observed",
              sim_s, wall_s, sim_s / std::max (wall_s, 1e-9), scans_, path_length_,
              100.0 * simulation_.getGroundTruth ().observedFraction ());
    report_wall_ = wall;
    report_ns_ = now_ns_;
  }

  bool
  SimRobot::goalInOdom (const geometry_msgs::PoseStamped& pose, Eigen::Vector3f& position,
                        float& yaw) const
  {
    const auto& p = pose.pose.position;
    const auto& q = pose.pose.orientation;
    const Eigen::Quaterniond rotation (q.w, q.x, q.y, q.z);
    Eigen::Affine3f goal = Eigen::Affine3f::Identity ();
    goal.translate (Eigen::Vector3d (p.x, p.y, p.z).cast<float> ());
    const bool oriented = rotation.norm () > 1e-9; // a zero quaternion keeps the heading
    if (oriented)
      goal.rotate (rotation.normalized ().cast<float> ());
    const std::string& frame = pose.header.frame_id;
    if (frame.empty () || frame == parameters_.map_frame)
      goal = drift_->error ().inverse () * goal;
    else if (frame == parameters_.base_frame)
      goal = believedBase () * goal;
    else if (frame != parameters_.odom_frame)
      return (false);
    position = goal.translation ();
    const Eigen::Vector3f forward = goal.rotation () * Eigen::Vector3f::UnitX ();
    yaw = oriented && forward.head<2> ().norm () > 1e-6f ? std::atan2 (forward.y (), forward.x ())
                                                         : yaw_;
    return (true);
  }

  bool
  SimRobot::planTo (const Eigen::Vector3f& target, float tolerance,
                    std::vector<Eigen::Vector3f>& path) const
  {
    if (planner_.getPath (target, path) && !path.empty ())
      return (true);
    if (!(tolerance > 0.f))
      return (false);
    // The reachable cell nearest to the target (ties: the cheaper path, then the lower cell).
    bool found = false;
    float best_distance = 0.f, best_cost = 0.f;
    Eigen::Vector3f best = Eigen::Vector3f::Zero ();
    for (const auto& cell : grid_.getTraversableCells ())
    {
      const float cost = planner_.costTo (cell);
      const Eigen::Vector3f stand = grid_.standPosition (cell);
      const float distance = (stand - target).head<2> ().norm ();
      if (!std::isfinite (cost) || distance > tolerance)
        continue;
      if (!found || distance < best_distance || (distance == best_distance && cost < best_cost))
      {
        found = true;
        best_distance = distance;
        best_cost = cost;
        best = stand;
      }
    }
    return (found && planner_.getPath (best, path) && !path.empty ());
  }

  bool
  SimRobot::computeCosts (const Eigen::Vector3f& floor, bool blind)
  {
    const auto cell = grid_.cellOf (floor);
    if (costs_valid_ && costs_scans_ == scans_ && costs_cell_ == cell && costs_blind_ == blind)
      return (true);
    const auto radius = static_cast<float> (blind_radius_);
    costs_valid_ = blind
                     ? planner_.computeCostsWithin (floor, radius)
                     : planner_.computeCosts (floor) || planner_.computeCostsWithin (floor, radius);
    costs_scans_ = scans_;
    costs_cell_ = cell;
    costs_blind_ = blind;
    return (costs_valid_);
  }

  bool
  SimRobot::planFrom (const Eigen::Vector3f& floor, const Eigen::Vector3f& target, float tolerance,
                      std::vector<Eigen::Vector3f>& path)
  {
    for (const bool blind : {false, true})
      if (computeCosts (floor, blind) && planTo (target, tolerance, path))
        return (true);
    return (false);
  }

  bool
  SimRobot::makePlan (nav_msgs::GetPlan::Request& request, nav_msgs::GetPlan::Response& response)
  {
    Eigen::Vector3f target, start;
    float yaw = 0.f;
    if (!goalInOdom (request.goal, target, yaw) || !target.allFinite ())
    {
      ROS_WARN_THROTTLE (5.0,
                         "pcl_frontier_sim_robot: make_plan: the goal is not finite or its "
                         "frame '%s' is unknown.",
                         request.goal.header.frame_id.c_str ());
      return (false);
    }
    // An empty start frame plans from the robot, as move_base does for an unset start.
    if (request.start.header.frame_id.empty ())
      start = position_ - Eigen::Vector3f (0.f, 0.f, robot_.sensor_height);
    else if (!goalInOdom (request.start, start, yaw) || !start.allFinite ())
    {
      ROS_WARN_THROTTLE (5.0,
                         "pcl_frontier_sim_robot: make_plan: the start's frame '%s' is "
                         "unknown.",
                         request.start.header.frame_id.c_str ());
      return (false);
    }
    const std::string& frame = request.goal.header.frame_id;
    response.plan.header.stamp = simTime ();
    response.plan.header.frame_id = frame.empty () ? parameters_.map_frame : frame;
    const float tolerance =
      static_cast<float> (request.tolerance > 0.f ? static_cast<double> (request.tolerance)
                                                  : parameters_.goal_tolerance);
    std::vector<Eigen::Vector3f> path;
    if (!planFrom (start, target, tolerance, path))
      return (true);
    // From the start, as the robot drives: in the blind zone the path begins at a cell in reach.
    if ((path.front () - start).norm () > 1e-3f)
      path.insert (path.begin (), start);
    // The path's floor points from odom into the goal's frame.
    Eigen::Affine3f to_frame = Eigen::Affine3f::Identity ();
    if (frame.empty () || frame == parameters_.map_frame)
      to_frame = drift_->error ();
    else if (frame == parameters_.base_frame)
      to_frame = believedBase ().inverse ();
    for (const Eigen::Vector3f& p : path)
    {
      geometry_msgs::PoseStamped pose;
      pose.header = response.plan.header;
      const Eigen::Vector3f q = to_frame * p;
      pose.pose.position.x = q.x ();
      pose.pose.position.y = q.y ();
      pose.pose.position.z = q.z ();
      pose.pose.orientation.w = 1.0;
      response.plan.poses.push_back (pose);
    }
    return (true);
  }

  bool
  SimRobot::startGoal (const move_base_msgs::MoveBaseGoal& goal)
  {
    Eigen::Vector3f target;
    float yaw = 0.f;
    const std::string& frame = goal.target_pose.header.frame_id;
    if (!goalInOdom (goal.target_pose, target, yaw) || !target.allFinite ())
    {
      server_->setAborted (move_base_msgs::MoveBaseResult (),
                           "the goal is not finite or its frame '" + frame + "' is none of " +
                             parameters_.map_frame + ", " + parameters_.odom_frame + ", " +
                             parameters_.base_frame);
      return (false);
    }
    const Eigen::Vector3f floor = position_ - Eigen::Vector3f (0.f, 0.f, robot_.sensor_height);
    std::vector<Eigen::Vector3f> path;
    if (!planFrom (floor, target, static_cast<float> (parameters_.goal_tolerance), path))
    {
      char text[160];
      std::snprintf (text, sizeof (text), "no path from (%.2f, %.2f) to (%.2f, %.2f) in %s",
                     floor.x (), floor.y (), target.x (), target.y (),
                     parameters_.odom_frame.c_str ());
      ROS_INFO ("pcl_frontier_sim_robot: goal aborted: %s", text);
      server_->setAborted (move_base_msgs::MoveBaseResult (), text);
      return (false);
    }
    path_ = path;
    waypoint_ = 0;
    goal_yaw_ = yaw;
    feedback_frame_ = frame == parameters_.map_frame || frame.empty () ? parameters_.map_frame
                                                                       : parameters_.odom_frame;
    active_ = true;
    return (true);
  }

  void
  SimRobot::goalCallback ()
  {
    const auto goal = server_->acceptNewGoal (); // cancels the goal it replaces
    active_ = false;
    if (!goal)
      return;
    if (server_->isPreemptRequested ())
    {
      server_->setPreempted ();
      return;
    }
    startGoal (*goal);
  }

  void
  SimRobot::preemptCallback ()
  {
    // A new goal replaces the active one in goalCallback; a cancel stops the robot here.
    if (server_->isNewGoalAvailable () || !server_->isActive ())
      return;
    active_ = false;
    server_->setPreempted (move_base_msgs::MoveBaseResult (), "cancelled");
  }

  bool
  SimRobot::stall (std_srvs::SetBool::Request& request, std_srvs::SetBool::Response& response)
  {
    stalled_ = request.data;
    response.success = true;
    response.message =
      stalled_ ? "stalled: the robot stands still, its goal stays active" : "moving again";
    ROS_INFO ("pcl_frontier_sim_robot: %s", response.message.c_str ());
    return (true);
  }
} // namespace pcl_frontier_ros
