/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file eval_pair.h
 *  \brief pcl_frontier_eval's two-view mode (--pair, doc/real_scans.md "Two-view ground truth").
 */
#pragma once

namespace pcl_frontier_cli
{
  /** pcl_frontier_eval --pair A.pcd B.pcd [--guess x,y,z,yaw | 16 numbers] [--mpd M]
    * [--ratio r] [--range-min M] [--range-max M] [--threads N] [--out DIR]: registers B into
    * A's frame, labels thinned A from B (TwoViewStudy) and prints the registration, the class
    * shares and the table of every score and filter; with --out also writes the report
    * (writeTwoViewReport). Returns the exit status; errors are one line on stderr, and no file
    * is written before every step has succeeded. */
  int
  runPairEvaluation (int argc, char** argv);
} // namespace pcl_frontier_cli
