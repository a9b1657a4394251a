/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file frontier_cluster.h
 *  \brief FrontierCluster: one exploration goal, a connected group of frontier points with its
 *  shape, its outward direction, a goal pose and its rank (the output of FrontierClustering).
 */
#pragma once

#include <pcl/types.h>

#include <Eigen/Core>

#include <cstddef>

namespace pcl_frontier
{
  /** \brief One cluster of frontier points as an exploration goal (see FrontierClustering).
    *
    * All positions are in the frame of the map, in metres. Eigen members are 3-vectors and 3x3
    * matrices, which need no alignment, so a std::vector<FrontierCluster> is safe.
    */
  struct FrontierCluster
  {
      /** \brief The map indices of the cluster's frontier points, ascending. */
      pcl::Indices indices;

      /** \brief The centroid (mean) of the cluster's points. */
      Eigen::Vector3f centroid = Eigen::Vector3f::Zero ();

      /** \brief The principal axes as columns, by decreasing variance of the points along them;
        * a right-handed rotation (column 0 and 1 signed so that their largest component is
        * positive, column 2 = column 0 x column 1). */
      Eigen::Matrix3f axes = Eigen::Matrix3f::Identity ();

      /** \brief The cluster's extent along each principal axis: the side lengths of its oriented
        * bounding box, in metres (0 along an axis the points do not spread along). */
      Eigen::Vector3f extent = Eigen::Vector3f::Zero ();

      /** \brief The centre of the oriented bounding box (axes, extent). */
      Eigen::Vector3f box_center = Eigen::Vector3f::Zero ();

      /** \brief The outward direction: the normalised mean of the points' FrontierScore
        * directions (from P_m towards P_t), which points into unexplored space. The zero vector
        * when the directions cancel out (coherence below the minimum; see FrontierClustering). */
      Eigen::Vector3f direction = Eigen::Vector3f::Zero ();

      /** \brief The length of the mean of the points' unit directions, in [0, 1]: 1 when all
        * point the same way, about 0 when they cancel out (a closed ring of frontier points in a
        * plane). Points with no direction (zero vector) are not counted. */
      float coherence = 0.0f;

      /** \brief The goal position: the centroid moved by the stand-off along the direction, into
        * free space (the centroid itself when the direction is zero). */
      Eigen::Vector3f goal = Eigen::Vector3f::Zero ();

      /** \brief The heading at the goal: the yaw of the direction, atan2 (dir_y, dir_x), in
        * radians in [-pi, pi] (0 when the direction is zero or vertical). */
      float heading = 0.0f;

      /** \brief The map index of the cluster's frontier point nearest to the centroid: a goal
        * on the map itself. */
      pcl::index_t nearest_index = -1;

      /** \brief The Euclidean distance from the robot position to the goal, in metres. */
      float distance = 0.0f;

      /** \brief The utility that ranks the clusters: size_weight * size - distance_weight *
        * distance (see FrontierClustering). */
      float utility = 0.0f;

      /** \brief The number of frontier points of the cluster: the expected reward. */
      inline std::size_t
      size () const
      {
        return (indices.size ());
      }
  };
} // namespace pcl_frontier
