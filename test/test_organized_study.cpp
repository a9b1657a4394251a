/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
// OrganizedStudy and its report on a small simulated organized scan: the average precision of
// every score is the one computeRoc gives for the study's own scores and truth, the sweep's
// average precision is the step sum over the precision-recall points the report writes, and the
// tables carry it.
#include <pcl_frontier/evaluation/organized_report.h>
#include <pcl_frontier/sim/organized_scan_simulator.h>
#include <pcl_frontier/evaluation/organized_study.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace
{
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;

  std::vector<std::vector<std::string>>
  readCsv (const std::string& file)
  {
    std::vector<std::vector<std::string>> rows;
    std::ifstream in (file);
    std::string line;
    while (std::getline (in, line))
    {
      std::vector<std::string> row;
      std::stringstream fields (line);
      std::string field;
      while (std::getline (fields, field, ','))
        row.push_back (field);
      if (!line.empty () && line.back () == ',')
        row.emplace_back ();
      rows.push_back (row);
    }
    return (rows);
  }

  class OrganizedStudyTest : public ::testing::Test
  {
    protected:
      static void
      SetUpTestSuite ()
      {
        pcl_frontier::OrganizedScanSimulator simulator;
        simulator.setImageSize (160, 120);
        simulator.setFocalLength (131.25); // a Kinect's 525 at a quarter size
        simulator.setSeed (4);
        simulator.setScene (pcl_frontier::OrganizedScanSimulator::tableScene (4));
        Cloud::Ptr scan (new Cloud);
        simulator.scan (*scan);
        pcl_frontier::OrganizedStudy study;
        ok_ = study.compute (scan, result_);
      }

      static pcl_frontier::OrganizedStudyResult result_;
      static bool ok_;
  };

  pcl_frontier::OrganizedStudyResult OrganizedStudyTest::result_;
  bool OrganizedStudyTest::ok_ = false;
} // namespace

TEST_F (OrganizedStudyTest, AveragePrecisionOfEveryScoreIsComputeRocsOnTheStudysScores)
{
  ASSERT_TRUE (ok_);
  std::size_t positives = 0;
  for (const auto t : result_.truth)
    positives += t;
  const double fraction = static_cast<double> (positives) / result_.truth.size ();
  std::map<std::string, std::vector<float>> scores;
  for (const auto& s : result_.scores)
  {
    scores["plain"].push_back (s.score);
    scores["projected"].push_back (s.projected_score);
    scores["confidence"].push_back (s.confidence);
    scores["confidence_rim"].push_back (s.confidence_rim);
    scores["confidence_gap"].push_back (s.confidence_gap);
    scores["angular_gap"].push_back (static_cast<float> (s.angular_gap));
    scores["missing_area"].push_back (static_cast<float> (s.parts.missing_area));
    scores["anisotropy"].push_back (static_cast<float> (s.parts.anisotropy));
  }
  ASSERT_EQ (result_.rocs.size (), 9u);
  for (const auto& score : result_.rocs)
  {
    const double ap = score.roc.average_precision;
    EXPECT_TRUE (std::isfinite (ap)) << score.name;
    // Every score ranks frontiers better than chance (whose AP is the positive fraction).
    EXPECT_GT (ap, fraction) << score.name;
    EXPECT_LE (ap, 1.0) << score.name;
    if (score.name == "pcl_boundary")
      continue;
    ASSERT_TRUE (scores.count (score.name)) << score.name;
    EXPECT_DOUBLE_EQ (
      ap, pcl_frontier::computeRoc (scores[score.name], result_.truth).average_precision)
      << score.name;
  }
  // The sweep's AP is the step sum over its own operating points, closed by (1, 1).
  const auto& sweep = result_.rocs.back ();
  ASSERT_EQ (sweep.name, "pcl_boundary");
  EXPECT_EQ (sweep.roc.points.back ().tpr, 1.0);
  EXPECT_DOUBLE_EQ (
    sweep.roc.average_precision,
    pcl_frontier::averagePrecision (sweep.roc.points, sweep.roc.positives, sweep.roc.negatives));
  // Each label set's precision is TP / (TP + FP) of its labels.
  for (const auto& labels : result_.labels)
  {
    std::size_t tp = 0, said = 0;
    for (std::size_t i = 0; i < labels.labels.size (); ++i)
    {
      said += labels.labels[i];
      tp += labels.labels[i] && result_.truth[i];
    }
    if (said > 0)
      EXPECT_DOUBLE_EQ (labels.precision, static_cast<double> (tp) / said) << labels.name;
  }
}

TEST_F (OrganizedStudyTest, ReportTablesCarryTheAveragePrecision)
{
  ASSERT_TRUE (ok_);
  const std::filesystem::path dir =
    std::filesystem::temp_directory_path () /
    ("pcl_frontier_organized_study_" + std::to_string (::getpid ()));
  ASSERT_TRUE (pcl_frontier::writeOrganizedReport (result_, "sim", dir.string ()));
  const auto auc = readCsv ((dir / "auc.csv").string ());
  ASSERT_GE (auc.size (), 1u + result_.rocs.size ());
  ASSERT_GE (auc[0].size (), 6u);
  EXPECT_EQ (auc[0][5], "ap");
  for (std::size_t k = 0; k < result_.rocs.size (); ++k)
  {
    const auto& score = result_.rocs[k];
    ASSERT_EQ (auc[k + 1][0], score.name);
    EXPECT_NEAR (std::stod (auc[k + 1][1]), score.roc.auc, 1e-5) << score.name;
    EXPECT_NEAR (std::stod (auc[k + 1][5]), score.roc.average_precision, 1e-5) << score.name;
    // The step sum over the written precision-recall points: the sweep's are all there, so it
    // gives the AP up to the rounding of the written values (6 decimals: under 3e-6 per step);
    // a score's points are thinned for plotting, so only their shape is checked.
    const auto pr = readCsv ((dir / ("pr_" + score.name + ".csv")).string ());
    ASSERT_GE (pr.size (), 2u) << score.name;
    EXPECT_EQ (pr[0][1], "recall");
    double sum = 0.0, recall = 0.0;
    for (std::size_t r = 1; r < pr.size (); ++r)
    {
      const double next = std::stod (pr[r][1]), precision = std::stod (pr[r][2]);
      EXPECT_GE (next, recall) << score.name;
      EXPECT_GE (precision, 0.0);
      EXPECT_LE (precision, 1.0);
      sum += (next - recall) * precision;
      recall = next;
    }
    EXPECT_DOUBLE_EQ (recall, 1.0) << score.name;
    if (score.name == "pcl_boundary")
      EXPECT_NEAR (sum, score.roc.average_precision, 3e-6 * static_cast<double> (pr.size ()));
  }
  std::ifstream summary (dir / "summary.md");
  const std::string text ((std::istreambuf_iterator<char> (summary)),
                          std::istreambuf_iterator<char> ());
  EXPECT_NE (text.find ("| score | AUC | AP |"), std::string::npos);
  std::filesystem::remove_all (dir);
}
