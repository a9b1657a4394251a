/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file two_view_scene.h
 *  \brief Two views of a room corner whose two-view truth is known analytically: a floor and two
 *  walls sampled on a grid, view A seeing x < 0, view B x < 1 and less of one wall, B given in a
 *  frame moved by a known rigid transform.
 */
#pragma once

#include <pcl/common/transforms.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>

#include <cmath>

namespace pcl_frontier_test
{
  /** The scene's sizes, in metres, for MPD 0.1: the planes lie at voxel centres of a
    * pcl::VoxelGrid at MPD, sampled at MPD / 2. */
  struct RoomCorner
  {
      static constexpr double mpd = 0.1;
      static constexpr double step = 0.05;
      /** The floor z = floor_z over x in [-2, x_end), y in [-2, 2). */
      static constexpr double floor_z = 0.025;
      /** Wall 1: y = wall_y over x in [-2, x_end), z in [0.05, height). */
      static constexpr double wall_y = -2.025;
      /** Wall 2: x = wall_x over y in [-2, 2), z in [0.05, wall_2_top). */
      static constexpr double wall_x = -2.025;
      static constexpr double height = 1.5;
      /** A's end of the floor and of wall 1 along x, and of wall 2 along z. */
      static constexpr double a_x_end = 0.0, a_wall_2_top = 1.5;
      /** B's. */
      static constexpr double b_x_end = 1.0, b_wall_2_top = 0.8;
  };

  /** The room corner as seen up to \a x_end along x and \a wall_2_top on wall 2. */
  inline pcl::PointCloud<pcl::PointXYZ>::Ptr
  roomCorner (double x_end, double wall_2_top)
  {
    using R = RoomCorner;
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud (new pcl::PointCloud<pcl::PointXYZ>);
    const auto cells = [] (double from, double to)
    {
      return (static_cast<int> (std::lround ((to - from) / R::step)));
    };
    const auto at = [] (double from, int i)
    {
      return (static_cast<float> (from + (i + 0.5) * R::step));
    };
    for (int i = 0; i < cells (-2.0, x_end); ++i)
      for (int j = 0; j < cells (-2.0, 2.0); ++j)
        cloud->push_back (pcl::PointXYZ (at (-2.0, i), at (-2.0, j), R::floor_z));
    for (int i = 0; i < cells (-2.0, x_end); ++i)
      for (int k = 0; k < cells (0.05, R::height); ++k)
        cloud->push_back (pcl::PointXYZ (at (-2.0, i), R::wall_y, at (0.05, k)));
    for (int j = 0; j < cells (-2.0, 2.0); ++j)
      for (int k = 0; k < cells (0.05, wall_2_top); ++k)
        cloud->push_back (pcl::PointXYZ (R::wall_x, at (-2.0, j), at (0.05, k)));
    return (cloud);
  }

  /** The rigid transform from B's frame into A's: a small move and turn. */
  inline Eigen::Matrix4f
  bToA ()
  {
    Eigen::Affine3f pose = Eigen::Affine3f::Identity ();
    pose.translation () = Eigen::Vector3f (0.12f, -0.07f, 0.03f);
    pose.rotate (
      Eigen::AngleAxisf (static_cast<float> (4.0 * M_PI / 180.0), Eigen::Vector3f::UnitZ ()));
    pose.rotate (
      Eigen::AngleAxisf (static_cast<float> (1.0 * M_PI / 180.0), Eigen::Vector3f::UnitX ()));
    return (pose.matrix ());
  }

  /** View A, in the scene's frame. */
  inline pcl::PointCloud<pcl::PointXYZ>::Ptr
  viewA ()
  {
    return (roomCorner (RoomCorner::a_x_end, RoomCorner::a_wall_2_top));
  }

  /** View B, in its own frame (bToA() maps it into A's). */
  inline pcl::PointCloud<pcl::PointXYZ>::Ptr
  viewB ()
  {
    const auto scene = roomCorner (RoomCorner::b_x_end, RoomCorner::b_wall_2_top);
    pcl::PointCloud<pcl::PointXYZ>::Ptr moved (new pcl::PointCloud<pcl::PointXYZ>);
    pcl::transformPointCloud (*scene, *moved, Eigen::Matrix4f (bToA ().inverse ()));
    return (moved);
  }
} // namespace pcl_frontier_test
