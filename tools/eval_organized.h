/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file eval_organized.h
 *  \brief pcl_frontier_eval's organized-scan mode (--organized, doc/real_scans.md).
 */
#pragma once

namespace pcl_frontier_cli
{
  /** pcl_frontier_eval --organized SCAN [--mpd M] [--r R] [--threads N] --out DIR: SCAN is a PCD
    * file, "sim:SEED" or "sim:FAMILY:SEED[:SENSOR]" for a simulated scan (simulateScanSpec), or
    * "shapes" for the confidence table on the synthetic shapes (writeShapeConfidenceReport).
    * Writes the report into DIR and prints its summary; returns the exit status, errors are one
    * line on stderr. */
  int
  runOrganizedEvaluation (int argc, char** argv);
} // namespace pcl_frontier_cli
