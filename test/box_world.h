/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file box_world.h
 *  \brief An axis-aligned box as a world, for the simulator's tests: ranges to its walls are
 *  known in closed form.
 */
#pragma once

#include <pcl_frontier/sim/world.h>

#include <Eigen/Core>

#include <cstdint>

namespace pcl_frontier_test
{
  /** The inside of the box [lo, hi] as 12 triangles. */
  inline pcl_frontier::World
  boxWorld (const Eigen::Vector3f& lo, const Eigen::Vector3f& hi)
  {
    pcl_frontier::World world;
    for (int i = 0; i < 8; ++i)
      world.vertices.emplace_back ((i & 1) ? hi.x () : lo.x (), (i & 2) ? hi.y () : lo.y (),
                                   (i & 4) ? hi.z () : lo.z ());
    const int faces[6][4] = {{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 3, 7, 5}};
    for (const auto& f : faces)
    {
      world.triangles.push_back (
        {std::uint32_t (f[0]), std::uint32_t (f[1]), std::uint32_t (f[2])});
      world.triangles.push_back (
        {std::uint32_t (f[0]), std::uint32_t (f[2]), std::uint32_t (f[3])});
    }
    return (world);
  }
} // namespace pcl_frontier_test
