/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "frontier_node.h"
#include "ros_helpers.h"

#include <geometry_msgs/PoseArray.h>
#include <geometry_msgs/PoseStamped.h>
#include <pcl_conversions/pcl_conversions.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <std_msgs/Bool.h>
#include <visualization_msgs/MarkerArray.h>

#include <pcl/common/transforms.h>

#include <cmath>
#include <cstring>

namespace pcl_frontier_ros
{
  namespace
  {
    geometry_msgs::Quaternion
    yawQuaternion (float yaw)
    {
      geometry_msgs::Quaternion q;
      q.w = std::cos (0.5 * yaw);
      q.z = std::sin (0.5 * yaw);
      return (q);
    }

    /** A colour for rank \a rank: hues spaced by the golden angle, full saturation. */
    std_msgs::ColorRGBA
    rankColour (std::size_t rank)
    {
      const double h = std::fmod (rank * 137.508, 360.0) / 60.0;
      const double x = 1.0 - std::fabs (std::fmod (h, 2.0) - 1.0);
      const double rgb[6][3] = {{1, x, 0}, {x, 1, 0}, {0, 1, x}, {0, x, 1}, {x, 0, 1}, {1, 0, x}};
      const int sector = static_cast<int> (h) % 6;
      std_msgs::ColorRGBA c;
      c.r = static_cast<float> (rgb[sector][0]);
      c.g = static_cast<float> (rgb[sector][1]);
      c.b = static_cast<float> (rgb[sector][2]);
      c.a = 1.0f;
      return (c);
    }
  } // namespace

  FrontierNode::FrontierNode (const ros::NodeHandle& node, const ros::NodeHandle& private_node)
    : node_ (node), private_node_ (private_node)
  {
  }

  bool
  FrontierNode::readParameters ()
  {
    pcl_frontier::ExplorerParameters p;
    const ros::NodeHandle& n = private_node_;
    if (!readNumber (n, "mpd", p.min_point_distance) || !readNumber (n, "radius", p.radius) ||
        !readNumber (n, "threshold", p.threshold) || !readString (n, "filter", p.filter) ||
        !readNumber (n, "min_cluster_size", p.min_cluster_size) ||
        !readNumber (n, "cluster_tolerance", p.cluster_tolerance) ||
        !readNumber (n, "standoff", p.standoff) ||
        !readNumber (n, "blacklist_radius", p.blacklist_radius) ||
        !readNumber (n, "threads", p.threads) || !readBool (n, "register", p.register_scans) ||
        !readBool (n, "see_through", p.see_through))
      return (false);
    const std::string error = pcl_frontier::FrontierExplorer::checkParameters (p);
    if (!error.empty ())
    {
      ROS_ERROR ("pcl_frontier: parameter %s/%s.", n.getNamespace ().c_str (), error.c_str ());
      return (false);
    }
    NodeParameters& q = parameters_;
    using pcl_frontier::parse::enumName;
    std::string input = enumName (kInputNames, q.input);
    std::string map_cloud_mode = enumName (kMapCloudModeNames, q.map_cloud_mode);
    if (!readString (n, "input", input) || !readString (n, "map_cloud_mode", map_cloud_mode) ||
        !readString (n, "map_frame", q.map_frame) ||
        !readString (n, "robot_frame", q.robot_frame) ||
        !readNumber (n, "map_publish_period", q.map_publish_period) ||
        !readNumber (n, "tf_timeout", q.tf_timeout))
      return (false);
    const auto bad = [&n] (const char* name, const std::string& value, const char* rule)
    {
      ROS_ERROR ("pcl_frontier: parameter %s/%s = %s: %s.", n.getNamespace ().c_str (), name,
                 value.c_str (), rule);
      return (false);
    };
    using pcl_frontier::parse::enumFromName;
    using pcl_frontier::parse::enumNames;
    if (!enumFromName (kInputNames, input, q.input))
      return (bad ("input", input, ("must be " + enumNames (kInputNames)).c_str ()));
    if (!enumFromName (kMapCloudModeNames, map_cloud_mode, q.map_cloud_mode))
      return (bad ("map_cloud_mode", map_cloud_mode,
                   ("must be " + enumNames (kMapCloudModeNames)).c_str ()));
    if (q.map_frame.empty ())
      return (bad ("map_frame", "''", "must name a frame"));
    if (!(q.map_publish_period >= 0.0) || !std::isfinite (q.map_publish_period))
      return (bad ("map_publish_period", std::to_string (q.map_publish_period),
                   "must be a finite time >= 0 s"));
    if (!(q.tf_timeout >= 0.0) || !std::isfinite (q.tf_timeout))
      return (bad ("tf_timeout", std::to_string (q.tf_timeout), "must be a finite time >= 0 s"));
    if (p.see_through && q.input != NodeInput::Scan)
      ROS_WARN ("pcl_frontier: ~see_through works on scan input only; with ~input:=%s the map "
                "is the SLAM map's and nothing is removed.",
                input.c_str ());
    return (explorer_.setParameters (p));
  }

  bool
  FrontierNode::init ()
  {
    if (!readParameters ())
      return (false);
    tf_buffer_ = std::make_unique<tf2_ros::Buffer> ();
    tf_listener_ = std::make_unique<tf2_ros::TransformListener> (*tf_buffer_, node_);
    map_publisher_ = node_.advertise<sensor_msgs::PointCloud2> ("map_cloud", 1, true);
    // Latched, so that a planner or RViz started after the last input still gets the latest.
    frontiers_publisher_ = node_.advertise<sensor_msgs::PointCloud2> ("frontiers", 1, true);
    goals_publisher_ = node_.advertise<geometry_msgs::PoseArray> ("goals", 1, true);
    goal_publisher_ = node_.advertise<geometry_msgs::PoseStamped> ("goal", 1, true);
    markers_publisher_ = node_.advertise<visualization_msgs::MarkerArray> ("goal_markers", 1, true);
    done_publisher_ = node_.advertise<std_msgs::Bool> ("exploration_done", 1, true);
    start_service_ = private_node_.advertiseService ("start", &FrontierNode::start, this);
    stop_service_ = private_node_.advertiseService ("stop", &FrontierNode::stop, this);
    clear_service_ =
      private_node_.advertiseService ("clear_blacklist", &FrontierNode::clearBlacklist, this);
    // A client may give up many places at once (goals out of the lidar's view): keep them all.
    blacklist_subscriber_ =
      node_.subscribe ("blacklist_point", 100, &FrontierNode::blacklistCallback, this);
    if (parameters_.input == NodeInput::Scan)
      input_subscriber_ = node_.subscribe ("scan", 10, &FrontierNode::scanCallback, this);
    else
      input_subscriber_ = node_.subscribe ("map_cloud_in", 2, &FrontierNode::mapCallback, this);
    ROS_INFO ("pcl_frontier: %s from %s in frame %s (MPD %g m, LNR %g m, T %g, filter %s).",
              parameters_.input == NodeInput::Scan ? "mapping scans" : "taking the SLAM map",
              input_subscriber_.getTopic ().c_str (), parameters_.map_frame.c_str (),
              explorer_.getParameters ().min_point_distance, explorer_.getParameters ().radius,
              explorer_.getParameters ().threshold, explorer_.getParameters ().filter.c_str ());
    return (true);
  }

  bool
  FrontierNode::lookUp (const std::string& frame, const ros::Time& stamp, Eigen::Affine3f& pose,
                        const char* what)
  {
    return (lookUpPose (*tf_buffer_, parameters_.map_frame, frame, stamp, parameters_.tf_timeout,
                        pose, what));
  }

  void
  FrontierNode::updateRobotPosition (const ros::Time& stamp)
  {
    Eigen::Affine3f robot;
    if (lookUp (parameters_.robot_frame, stamp, robot, "robot position (ranking)"))
      explorer_.setRobotPosition (robot.translation ());
  }

  void
  FrontierNode::scanCallback (const sensor_msgs::PointCloud2ConstPtr& msg)
  {
    std::lock_guard<std::mutex> lock (mutex_);
    Eigen::Affine3f sensor_pose;
    if (!lookUp (msg->header.frame_id, msg->header.stamp, sensor_pose, "scan (skipped)"))
      return;
    pcl::PointCloud<pcl::PointXYZ> scan;
    pcl::fromROSMsg (*msg, scan);
    explorer_.insertScan (scan, sensor_pose);
    const pcl_frontier::RegistrationResult& alignment = explorer_.getLastRegistration ();
    if (alignment.attempted && !alignment.accepted)
      ROS_WARN ("pcl_frontier: the scan of %.3f s was not aligned to the map (%s, %.2f m, %.1f "
                "deg): inserted at the odometry pose.",
                msg->header.stamp.toSec (),
                alignment.converged ? "beyond the bound" : "no convergence", alignment.translation,
                alignment.rotation_deg);
    updateRobotPosition (msg->header.stamp);
    publishResults (msg->header.stamp);
  }

  void
  FrontierNode::mapCallback (const sensor_msgs::PointCloud2ConstPtr& msg)
  {
    std::lock_guard<std::mutex> lock (mutex_);
    Eigen::Affine3f pose;
    if (!lookUp (msg->header.frame_id, msg->header.stamp, pose, "map cloud (skipped)"))
      return;
    pcl::PointCloud<pcl::PointXYZ> cloud;
    pcl::fromROSMsg (*msg, cloud);
    if (msg->header.frame_id != parameters_.map_frame)
      pcl::transformPointCloud (cloud, cloud, pose);
    explorer_.insertMap (cloud, parameters_.map_cloud_mode);
    updateRobotPosition (msg->header.stamp);
    publishResults (msg->header.stamp);
  }

  void
  FrontierNode::blacklistCallback (const geometry_msgs::PointStampedConstPtr& msg)
  {
    std::lock_guard<std::mutex> lock (mutex_);
    const std::string frame =
      msg->header.frame_id.empty () ? parameters_.map_frame : msg->header.frame_id;
    Eigen::Affine3f pose;
    if (!lookUp (frame, ros::Time (0), pose, "blacklist point (ignored)"))
      return;
    const Eigen::Vector3f point =
      pose * Eigen::Vector3f (static_cast<float> (msg->point.x), static_cast<float> (msg->point.y),
                              static_cast<float> (msg->point.z));
    if (!explorer_.blacklist (point))
    {
      ROS_WARN ("pcl_frontier: blacklist point (%g, %g, %g) is not finite; ignored.", point.x (),
                point.y (), point.z ());
      return;
    }
    ROS_INFO ("pcl_frontier: goals within %g m of (%.2f, %.2f, %.2f) blacklisted.",
              explorer_.getParameters ().blacklist_radius, point.x (), point.y (), point.z ());
    publishResults (last_stamp_);
  }

  bool
  FrontierNode::start (std_srvs::Trigger::Request&, std_srvs::Trigger::Response& response)
  {
    std::lock_guard<std::mutex> lock (mutex_);
    running_ = true;
    map_published_ = false;
    publishResults (last_stamp_);
    response.success = true;
    response.message = "publishing frontiers and goals";
    return (true);
  }

  bool
  FrontierNode::stop (std_srvs::Trigger::Request&, std_srvs::Trigger::Response& response)
  {
    std::lock_guard<std::mutex> lock (mutex_);
    running_ = false;
    response.success = true;
    response.message = "stopped: the map is still built, nothing is published until ~start";
    return (true);
  }

  bool
  FrontierNode::clearBlacklist (std_srvs::Trigger::Request&, std_srvs::Trigger::Response& response)
  {
    std::lock_guard<std::mutex> lock (mutex_);
    const std::size_t cleared = explorer_.getBlacklist ().size ();
    explorer_.clearBlacklist ();
    publishResults (last_stamp_);
    response.success = true;
    response.message = "cleared " + std::to_string (cleared) + " blacklisted places";
    return (true);
  }

  void
  FrontierNode::publishResults (const ros::Time& stamp)
  {
    last_stamp_ = stamp;
    if (!running_ || explorer_.getMap ()->empty ())
      return;
    explorer_.computeGoals ();
    std_msgs::Header header;
    header.frame_id = parameters_.map_frame;
    header.stamp = stamp;
    const ros::WallTime now = ros::WallTime::now ();
    if (!map_published_ || (now - last_map_publish_).toSec () >= parameters_.map_publish_period)
    {
      sensor_msgs::PointCloud2 map;
      pcl::toROSMsg (*explorer_.getMap (), map);
      map.header = header;
      map_publisher_.publish (map);
      last_map_publish_ = now;
      map_published_ = true;
    }
    publishFrontiers (header);
    publishGoals (header);
    std_msgs::Bool done;
    done.data = explorer_.isDone ();
    done_publisher_.publish (done);
  }

  void
  FrontierNode::publishFrontiers (const std_msgs::Header& header)
  {
    const pcl::Indices frontiers = explorer_.getFrontiers ();
    const auto& map = *explorer_.getMap ();
    const auto& scores = explorer_.getScores ();
    sensor_msgs::PointCloud2 msg;
    msg.header = header;
    sensor_msgs::PointCloud2Modifier modifier (msg);
    using Field = sensor_msgs::PointField;
    modifier.setPointCloud2Fields (7, "x", 1, Field::FLOAT32, "y", 1, Field::FLOAT32, "z", 1,
                                   Field::FLOAT32, "score", 1, Field::FLOAT32, "direction_x", 1,
                                   Field::FLOAT32, "direction_y", 1, Field::FLOAT32, "direction_z",
                                   1, Field::FLOAT32);
    modifier.resize (frontiers.size ());
    msg.height = 1;
    msg.width = static_cast<std::uint32_t> (frontiers.size ());
    msg.is_dense = true;
    float* out = reinterpret_cast<float*> (msg.data.data ());
    for (const pcl::index_t i : frontiers)
    {
      const auto& p = map[i];
      const auto& s = scores[static_cast<std::size_t> (i)];
      const float row[7] = {p.x, p.y, p.z, s.score, s.direction_x, s.direction_y, s.direction_z};
      std::memcpy (out, row, sizeof (row));
      out += 7;
    }
    frontiers_publisher_.publish (msg);
  }

  void
  FrontierNode::publishGoals (const std_msgs::Header& header)
  {
    const auto& goals = explorer_.getGoals ();
    const auto& map = *explorer_.getMap ();
    geometry_msgs::PoseArray poses;
    poses.header = header;
    visualization_msgs::MarkerArray markers;
    visualization_msgs::Marker clear;
    clear.header = header;
    clear.action = visualization_msgs::Marker::DELETEALL;
    markers.markers.push_back (clear);
    for (std::size_t rank = 0; rank < goals.size (); ++rank)
    {
      const auto& g = goals[rank];
      geometry_msgs::Pose pose;
      pose.position = toPoint (g.goal);
      pose.orientation = yawQuaternion (g.heading);
      poses.poses.push_back (pose);

      visualization_msgs::Marker points, arrow, label;
      points.header = arrow.header = label.header = header;
      points.id = arrow.id = label.id = static_cast<int> (rank);
      points.ns = "clusters";
      points.type = visualization_msgs::Marker::POINTS;
      points.scale.x = points.scale.y = 0.5 * explorer_.getParameters ().min_point_distance;
      points.color = rankColour (rank);
      points.pose.orientation.w = 1.0;
      for (const pcl::index_t i : g.indices)
        points.points.push_back (toPoint (map[i].getVector3fMap ()));
      arrow.ns = "goals";
      arrow.type = visualization_msgs::Marker::ARROW;
      arrow.pose = pose;
      arrow.scale.x = 0.8;
      arrow.scale.y = arrow.scale.z = 0.12;
      arrow.color = points.color;
      label.ns = "sizes";
      label.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
      label.pose.position = toPoint (g.goal + Eigen::Vector3f (0.0f, 0.0f, 0.4f));
      label.pose.orientation.w = 1.0;
      label.scale.z = 0.3;
      label.color = points.color;
      label.text = "#" + std::to_string (rank + 1) + ": " + std::to_string (g.size ()) + " pts";
      markers.markers.push_back (points);
      markers.markers.push_back (arrow);
      markers.markers.push_back (label);
    }
    goals_publisher_.publish (poses);
    markers_publisher_.publish (markers);
    if (!goals.empty ())
    {
      geometry_msgs::PoseStamped best;
      best.header = header;
      best.pose = poses.poses.front ();
      goal_publisher_.publish (best);
    }
  }
} // namespace pcl_frontier_ros
