/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file two_view_report.h
 *  \brief The report of TwoViewStudy on a pair of views (the registration, the shares of the
 *  truth's classes, the table of every score and filter, the labelled map and its picture), as
 *  pcl_frontier_eval --pair prints and writes it.
 */
#pragma once

#include <pcl_frontier/evaluation/two_view_study.h>

#include <string>

namespace pcl_frontier
{
  /** \brief The summary of \a result as markdown: the registration of \a second_name into
    * \a map_name (converged, fitness, RMSE, the transform as x y z in metres, roll pitch yaw in
    * degrees and its 4 x 4 matrix), the count and share of each class of the truth, and a table
    * with a row per score (AUC, average precision, best Youden's J and its threshold, precision
    * and recall at the default threshold) and per detector chain (the AUC of its one operating
    * point, J, precision and recall). */
  std::string
  twoViewSummary (const TwoViewStudyResult& result, const std::string& map_name,
                  const std::string& second_name);

  /** \brief The table of twoViewSummary() as CSV: name, kind (score or labels), auc, ap, best_j,
    * best_threshold, threshold, precision, recall. */
  std::string
  twoViewCsv (const TwoViewStudyResult& result);

  /** \brief Write into \a dir (created when missing): summary.md (\a summary), table.csv
    * (twoViewCsv()), labelled.pcd (thinned A as x y z rgb, binary; colour by class and by the
    * default detector's label: TP green, FN blue, FP on a covered point red, FP on a physical
    * edge orange, TN covered grey, TN physical edge purple, unknown black) and classified.png
    * (its top view, x to the right and y up, one pixel per MPD or coarser to stay within 2000
    * pixels, white where A has no point; of the points in a pixel the one of highest rank
    * shows: TP, FN, FP, TN, unknown). Every file goes to a temporary name and is renamed, so
    * none is left partial. False and a PCL_ERROR when a file cannot be written. */
  bool
  writeTwoViewReport (const TwoViewStudyResult& result, const std::string& summary,
                      const std::string& dir);
} // namespace pcl_frontier
