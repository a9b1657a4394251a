/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file organized_report.h
 *  \brief The organized-scan mode of pcl_frontier_eval (--organized): runs OrganizedStudy on a
 *  real or simulated organized scan and writes its tables, ROC curves and pictures (part of the
 *  pcl_frontier::sim library, so that the CLI stays one dispatch line).
 */
#pragma once

#include <pcl_frontier/evaluation/organized_study.h>

#include <string>

namespace pcl_frontier
{
  /** \brief Write the report of \a result into \a dir (created when missing): summary.md (the AUC,
    * average precision and Youden table of every score and of the peer, the labels of every
    * filter with their precision), auc.csv, roc_<score>.csv, pr_<score>.csv (recall,
    * precision), roc.png and pr.png (when gnuplot is found), truth.png and
    * classified_<score>.png (pixels coloured TP green, FP red, FN blue, TN grey, no return black,
    * at the score's Youden threshold; for the confidence also at its default 0.5). Every file is
    * written to a temporary name and renamed, so no partial file is left. False and a PCL_ERROR
    * when a file cannot be written. */
  bool
  writeOrganizedReport (const OrganizedStudyResult& result, const std::string& scan_name,
                        const std::string& dir);

  /** \brief The plain, projected, confidence, confidence_rim and confidence_gap AUC and average
    * precision on ShapeGenerator's four shapes at MPD 0.1 m, LNR = \a ratio MPD (\a ratio above
    * 1), \a seeds seeds pooled, as a markdown table (the check that the confidence loses
    * nothing on the synthetic shapes). */
  std::string
  shapeConfidenceTable (double ratio, unsigned int seeds, double noise, unsigned int threads);

  /** \brief pcl_frontier_eval --organized SCAN [--mpd M] [--r R] [--threads N] --out DIR: SCAN
    * is a PCD file, "sim:SEED" or "sim:FAMILY:SEED[:SENSOR]" for a simulated scan
    * (simulateScanSpec), or "shapes" for shapeConfidenceTable. Returns the exit status; errors are one line on
    * stderr. */
  int
  runOrganizedEvaluation (int argc, char** argv);
} // namespace pcl_frontier
