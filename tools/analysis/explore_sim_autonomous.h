/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file explore_sim_autonomous.h
 *  \brief pcl_frontier_explore_sim --autonomous: the exploration loop for each method and pose
 *  drift, its CSV files and plots.
 */
#pragma once

#include <pcl_frontier/evaluation/exploration_simulation.h>
#include <pcl_frontier/sim/lidar_simulator.h>
#include <pcl_frontier/sim/world.h>

#include <cstdint>
#include <map>
#include <string>

namespace pcl_frontier_cli
{
  /** \brief What the common options of pcl_frontier_explore_sim set for --autonomous. */
  struct AutonomousInputs
  {
      pcl_frontier::ExplorationParameters parameters;
      pcl_frontier::BeamPattern pattern;
      double noise = 0.02;
      std::uint32_t seed = 1;
      std::string world_name;
  };

  /** \brief The option names --autonomous adds to the tool's. */
  const char* const kAutonomousOptions[] = {"--start",        "--max-path",    "--max-cycles",
                                            "--methods",      "--pose-drift",  "--max-visits",
                                            "--scan-spacing", "--close-scans", "--close-radius",
                                            "--ranking",      "--view-share"};

  /** \brief Print the --autonomous part of --help. */
  void
  printAutonomousHelp ();

  /** \brief Run --autonomous on \a world with \a options (name -> value) and write its files
    * into options["--out"]. \return the exit code (1 after one error line) */
  int
  runAutonomous (const std::map<std::string, std::string>& options,
                 const pcl_frontier::World& world, const AutonomousInputs& inputs);
} // namespace pcl_frontier_cli
