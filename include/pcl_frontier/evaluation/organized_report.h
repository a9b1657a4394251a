/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file organized_report.h
 *  \brief The report of OrganizedStudy on a real or simulated organized scan (its tables, ROC
 *  and precision-recall curves and pictures) and the confidence table on the synthetic shapes,
 *  as pcl_frontier_eval --organized writes them.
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

  /** \brief Write shapes.md into \a dir (created when missing): shapeConfidenceTable at LNR =
    * \a ratio MPD, 5 seeds pooled, without noise and with noise sigma 0.01 m, under a title; the
    * same text in \a text. False when \a dir cannot be created or the file cannot be written
    * (then after a PCL_ERROR). */
  bool
  writeShapeConfidenceReport (double ratio, unsigned int threads, const std::string& dir,
                              std::string& text);
} // namespace pcl_frontier
