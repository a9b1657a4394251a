/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file ros_helpers.h
 *  \brief What the ROS nodes share: typed reading of private parameters with a ROS_ERROR naming
 *  the parameter and its value, and a tf lookup as an Eigen pose.
 */
#pragma once

#include <geometry_msgs/Point.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>

#include <Eigen/Geometry>

#include <sstream>
#include <string>
#include <type_traits>

namespace pcl_frontier_ros
{
  /** \brief The XML-RPC value as text, for messages. */
  inline std::string
  valueText (XmlRpc::XmlRpcValue& value)
  {
    std::ostringstream out;
    value.write (out);
    return (out.str ());
  }

  /** \brief Read the number \a name of \a node into \a value (left alone when unset); an integer
    * is accepted for a floating-point value. \return false after a ROS_ERROR naming the
    * parameter and its value when it is set to something else */
  template <typename Number>
  bool
  readNumber (const ros::NodeHandle& node, const std::string& name, Number& value)
  {
    XmlRpc::XmlRpcValue v;
    if (!node.getParam (name, v))
      return (true);
    if (v.getType () == XmlRpc::XmlRpcValue::TypeInt)
      value = static_cast<Number> (static_cast<int> (v));
    else if (v.getType () == XmlRpc::XmlRpcValue::TypeDouble && std::is_floating_point_v<Number>)
      value = static_cast<Number> (static_cast<double> (v));
    else
    {
      ROS_ERROR ("pcl_frontier: parameter %s = %s: expected %s.", node.resolveName (name).c_str (),
                 valueText (v).c_str (),
                 std::is_floating_point_v<Number> ? "a number" : "an integer");
      return (false);
    }
    return (true);
  }

  /** \brief Read the boolean \a name of \a node into \a value (left alone when unset).
    * \return false after a ROS_ERROR naming the parameter and its value when it is not true or
    * false */
  inline bool
  readBool (const ros::NodeHandle& node, const std::string& name, bool& value)
  {
    XmlRpc::XmlRpcValue v;
    if (!node.getParam (name, v))
      return (true);
    if (v.getType () != XmlRpc::XmlRpcValue::TypeBoolean)
    {
      ROS_ERROR ("pcl_frontier: parameter %s = %s: expected true or false.",
                 node.resolveName (name).c_str (), valueText (v).c_str ());
      return (false);
    }
    value = static_cast<bool> (v);
    return (true);
  }

  /** \brief Read the string \a name of \a node into \a value (left alone when unset).
    * \return false after a ROS_ERROR naming the parameter and its value when it is not a
    * string */
  inline bool
  readString (const ros::NodeHandle& node, const std::string& name, std::string& value)
  {
    XmlRpc::XmlRpcValue v;
    if (!node.getParam (name, v))
      return (true);
    if (v.getType () != XmlRpc::XmlRpcValue::TypeString)
    {
      ROS_ERROR ("pcl_frontier: parameter %s = %s: expected a string.",
                 node.resolveName (name).c_str (), valueText (v).c_str ());
      return (false);
    }
    value = static_cast<std::string> (v);
    return (true);
  }

  /** \brief The pose of \a frame in \a target_frame at \a stamp (waiting up to \a timeout
    * seconds), as the transform from \a frame's coordinates to \a target_frame's. \return false
    * after a warning (at most every 5 s) when tf has none; \a what says what needed it */
  inline bool
  lookUpPose (const tf2_ros::Buffer& buffer, const std::string& target_frame,
              const std::string& frame, const ros::Time& stamp, double timeout,
              Eigen::Affine3f& pose, const char* what)
  {
    if (frame == target_frame)
    {
      pose = Eigen::Affine3f::Identity ();
      return (true);
    }
    try
    {
      const geometry_msgs::TransformStamped t =
        buffer.lookupTransform (target_frame, frame, stamp, ros::Duration (timeout));
      const auto& r = t.transform.rotation;
      const auto& p = t.transform.translation;
      pose = Eigen::Translation3f (static_cast<float> (p.x), static_cast<float> (p.y),
                                   static_cast<float> (p.z)) *
             Eigen::Quaternionf (static_cast<float> (r.w), static_cast<float> (r.x),
                                 static_cast<float> (r.y), static_cast<float> (r.z))
               .normalized ();
      return (true);
    }
    catch (const tf2::TransformException& e)
    {
      ROS_WARN_THROTTLE (5.0, "pcl_frontier: no transform %s -> %s for the %s at %.3f: %s",
                         target_frame.c_str (), frame.c_str (), what, stamp.toSec (), e.what ());
      return (false);
    }
  }

  /** \brief \a v (metres) as a geometry_msgs::Point. */
  inline geometry_msgs::Point
  toPoint (const Eigen::Vector3f& v)
  {
    geometry_msgs::Point p;
    p.x = v.x ();
    p.y = v.y ();
    p.z = v.z ();
    return (p);
  }
} // namespace pcl_frontier_ros
