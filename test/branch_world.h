/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file branch_world.h
 *  \brief The small branch tunnel of the simulation tests: a world with one junction whose
 *  branch the main route never drives.
 */
#pragma once

#include <pcl_frontier/sim/world_generator.h>

namespace pcl_frontier_test
{
  /** A 3 m tunnel along x to 18 m with a 3 m branch from x = 10 towards +y, 9 m long. */
  inline pcl_frontier::World
  branchWorld ()
  {
    pcl_frontier::CentreLine line;
    line.nodes = {Eigen::Vector3f (0, 0, 1), Eigen::Vector3f (10, 0, 1), Eigen::Vector3f (18, 0, 1),
                  Eigen::Vector3f (10, 9, 1)};
    line.edges = {{0, 1, {line.nodes[0], line.nodes[1]}},
                  {1, 2, {line.nodes[1], line.nodes[2]}},
                  {1, 3, {line.nodes[1], line.nodes[3]}}};
    line.main_route = {0, 1, 2};
    pcl_frontier::WorldGenerator generator;
    generator.setSeed (2);
    return (generator.generateTunnels (line, {3.0f, 3.0f, 3.0f}));
  }
} // namespace pcl_frontier_test
