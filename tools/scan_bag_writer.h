/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file scan_bag_writer.h
 *  \brief ScanBagWriter: simulated lidar scans and their poses written into a ROS 1 bag
 *  (pcl_frontier_explore_sim --bag), to replay into pcl_frontier_node or any ROS stack.
 */
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>

#include <memory>
#include <string>

namespace pcl_frontier_cli
{
  /** \brief ScanBagWriter writes, per scan, a sensor_msgs/PointCloud2 on /scan in frame
    * os_sensor and a tf2_msgs/TFMessage on /tf holding map -> base_link (the sensor pose) and
    * base_link -> os_sensor (identity: the sensor is the robot's origin), stamped
    * 1 s + index * period. The bag is written to FILE.partial and renamed to FILE by close(),
    * so a failed run leaves no partial bag. */
  class ScanBagWriter
  {
    public:
      /** \brief A closed writer. */
      ScanBagWriter ();

      /** \brief Removes FILE.partial when close() was not reached. */
      ~ScanBagWriter ();

      /** \brief Open \a file; \a period is the time between scans, in seconds (default 0.1, a
        * 10 Hz lidar). \return false after one error line */
      bool
      open (const std::string& file, double period = 0.1);

      /** \brief Write scan \a index: \a scan in the sensor frame, \a sensor_pose sensor to map.
        * \return false after one error line */
      bool
      write (std::size_t index, const pcl::PointCloud<pcl::PointXYZ>& scan,
             const Eigen::Affine3f& sensor_pose);

      /** \brief Close the bag and move it to its name. \return false after one error line */
      bool
      close ();

    private:
      struct Bag;
      std::unique_ptr<Bag> bag_;
      std::string file_;
      double period_ = 0.1;
  };
} // namespace pcl_frontier_cli
