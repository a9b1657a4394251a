/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file pcl_frontier_nodelet.cpp
 *  \brief pcl_frontier/FrontierNodelet: pcl_frontier_node as a nodelet, for chains of pcl_ros
 *  nodelets in one manager (zero-copy scans).
 */
#include "frontier_node.h"

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>

namespace pcl_frontier_ros
{
  /** \brief The nodelet: a FrontierNode on the nodelet's node handles. A bad parameter leaves it
    * idle (no topic, no service) after its ROS_ERROR: a nodelet cannot end its manager. */
  class FrontierNodelet : public nodelet::Nodelet
  {
    private:
      void
      onInit () override
      {
        node_ = std::make_unique<FrontierNode> (getMTNodeHandle (), getMTPrivateNodeHandle ());
        if (!node_->init ())
        {
          NODELET_ERROR ("pcl_frontier: not started (bad parameter, see above).");
          node_.reset ();
        }
      }

      std::unique_ptr<FrontierNode> node_;
  };
} // namespace pcl_frontier_ros

PLUGINLIB_EXPORT_CLASS (pcl_frontier_ros::FrontierNodelet, nodelet::Nodelet)
