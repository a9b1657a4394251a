/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file floor_worlds.h
 *  \brief Synthetic maps for the ground-robot tests: floors, walls, beams and ceilings sampled on
 *  regular grids, so that every cell's content is known exactly.
 */
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <functional>

namespace pcl_frontier_test
{
  /** Spacing of the samples (4 per 0.2 m cell along each axis, none on a cell border). */
  constexpr float kSpacing = 0.05f;

  /** Samples of the floor z = height (x, y) over [x0, x1) x [y0, y1), at kSpacing, cell-centred. */
  inline void
  addFloor (pcl::PointCloud<pcl::PointXYZ>& cloud, float x0, float x1, float y0, float y1,
            const std::function<float (float, float)>& height)
  {
    const int nx = static_cast<int> (std::lround ((x1 - x0) / kSpacing));
    const int ny = static_cast<int> (std::lround ((y1 - y0) / kSpacing));
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j)
      {
        const float x = x0 + (static_cast<float> (i) + 0.5f) * kSpacing;
        const float y = y0 + (static_cast<float> (j) + 0.5f) * kSpacing;
        cloud.push_back (pcl::PointXYZ (x, y, height (x, y)));
      }
  }

  /** A flat floor z = \a z over [x0, x1) x [y0, y1). */
  inline void
  addFlat (pcl::PointCloud<pcl::PointXYZ>& cloud, float x0, float x1, float y0, float y1, float z)
  {
    addFloor (cloud, x0, x1, y0, y1,
              [z] (float, float)
              {
                return (z);
              });
  }

  /** A box of samples over [x0, x1) x [y0, y1) x [z0, z1) (a wall, a beam, a pillar). */
  inline void
  addBox (pcl::PointCloud<pcl::PointXYZ>& cloud, float x0, float x1, float y0, float y1, float z0,
          float z1)
  {
    const int nz = static_cast<int> (std::lround ((z1 - z0) / kSpacing));
    for (int k = 0; k < nz; ++k)
    {
      const float z = z0 + (static_cast<float> (k) + 0.5f) * kSpacing;
      addFlat (cloud, x0, x1, y0, y1, z);
    }
  }

  // A floor of 6 x 6 m and, in column ix = 9 of 0.3 m cells (x in [2.7, 3.0)), a wall 2 m high
  // with a doorway of width w centred on y = c: the jambs' faces sampled exactly at c -+ w / 2.
  inline pcl::PointCloud<pcl::PointXYZ>::Ptr
  doorwayWorld (float w, float c)
  {
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud (new pcl::PointCloud<pcl::PointXYZ>);
    addFlat (*cloud, 0.f, 6.f, -3.f, 3.f, 0.f);
    for (int k = 0; static_cast<float> (k) * kSpacing < 3.f; ++k)
      for (const float sign : {-1.f, 1.f})
      {
        const float y = c + sign * (0.5f * w + static_cast<float> (k) * kSpacing);
        for (float x = 2.725f; x < 3.f && std::abs (y) < 3.f; x += kSpacing)
          for (float z = 0.025f; z < 2.f; z += kSpacing)
            cloud->push_back (pcl::PointXYZ (x, y, z));
      }
    return (cloud);
  }
} // namespace pcl_frontier_test
