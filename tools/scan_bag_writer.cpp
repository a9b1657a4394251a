/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "scan_bag_writer.h"

#include "cli_common.h"

#include <pcl_conversions/pcl_conversions.h>
#include <rosbag/bag.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_msgs/TFMessage.h>

#include <cstdio>
#include <filesystem>

namespace pcl_frontier_cli
{
  struct ScanBagWriter::Bag
  {
      rosbag::Bag bag;
  };

  namespace
  {
    geometry_msgs::TransformStamped
    transform (const ros::Time& stamp, const char* parent, const char* child,
               const Eigen::Affine3f& pose)
    {
      geometry_msgs::TransformStamped t;
      t.header.stamp = stamp;
      t.header.frame_id = parent;
      t.child_frame_id = child;
      const Eigen::Quaternionf q (pose.rotation ());
      t.transform.translation.x = pose.translation ().x ();
      t.transform.translation.y = pose.translation ().y ();
      t.transform.translation.z = pose.translation ().z ();
      t.transform.rotation.w = q.w ();
      t.transform.rotation.x = q.x ();
      t.transform.rotation.y = q.y ();
      t.transform.rotation.z = q.z ();
      return (t);
    }
  } // namespace

  ScanBagWriter::ScanBagWriter () = default;

  ScanBagWriter::~ScanBagWriter ()
  {
    if (bag_)
    {
      bag_->bag.close ();
      std::error_code error;
      std::filesystem::remove (file_ + ".partial", error);
    }
  }

  bool
  ScanBagWriter::open (const std::string& file, double period)
  {
    file_ = file;
    period_ = period;
    bag_ = std::make_unique<Bag> ();
    try
    {
      bag_->bag.open (file_ + ".partial", rosbag::bagmode::Write);
    }
    catch (const rosbag::BagException& e)
    {
      bag_.reset ();
      fail ("--bag: cannot write the bag '%s' (%s).", file.c_str (), e.what ());
      return (false);
    }
    return (true);
  }

  bool
  ScanBagWriter::write (std::size_t index, const pcl::PointCloud<pcl::PointXYZ>& scan,
                        const Eigen::Affine3f& sensor_pose)
  {
    const ros::Time stamp (1.0 + static_cast<double> (index) * period_);
    sensor_msgs::PointCloud2 cloud;
    pcl::toROSMsg (scan, cloud);
    cloud.header.stamp = stamp;
    cloud.header.frame_id = "os_sensor";
    tf2_msgs::TFMessage tf;
    tf.transforms.push_back (transform (stamp, "map", "base_link", sensor_pose));
    tf.transforms.push_back (
      transform (stamp, "base_link", "os_sensor", Eigen::Affine3f::Identity ()));
    try
    {
      // The pose first, so that a player delivers it before the scan that needs it.
      bag_->bag.write ("/tf", stamp, tf);
      bag_->bag.write ("/scan", stamp, cloud);
    }
    catch (const rosbag::BagException& e)
    {
      fail ("--bag: writing scan %zu into '%s' failed (%s).", index, file_.c_str (), e.what ());
      return (false);
    }
    return (true);
  }

  bool
  ScanBagWriter::close ()
  {
    try
    {
      bag_->bag.close ();
    }
    catch (const rosbag::BagException& e)
    {
      fail ("--bag: closing '%s' failed (%s).", file_.c_str (), e.what ());
      return (false);
    }
    bag_.reset ();
    std::error_code error;
    std::filesystem::rename (file_ + ".partial", file_, error);
    if (error)
    {
      std::filesystem::remove (file_ + ".partial", error);
      fail ("--bag: cannot move the bag to '%s'.", file_.c_str ());
      return (false);
    }
    return (true);
  }
} // namespace pcl_frontier_cli
