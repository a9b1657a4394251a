/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/evaluation/two_view_report.h>

#include <pcl/common/eigen.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/png_io.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

namespace pcl_frontier
{
  namespace
  {
    std::string
    format (const char* fmt, double value)
    {
      if (std::isnan (value))
        return ("—");
      char buffer[64];
      std::snprintf (buffer, sizeof (buffer), fmt, value);
      return (buffer);
    }

    /** Rename \a temporary to \a file; false with a PCL_ERROR (and \a temporary removed). */
    bool
    renameInto (const std::string& temporary, const std::string& file, bool written)
    {
      std::error_code error;
      if (written)
        std::filesystem::rename (temporary, file, error);
      if (!written || error)
      {
        std::remove (temporary.c_str ());
        PCL_ERROR ("[pcl_frontier::writeTwoViewReport] Cannot write '%s'.\n", file.c_str ());
        return (false);
      }
      return (true);
    }

    bool
    writeText (const std::string& file, const std::string& text)
    {
      const std::string temporary = file + ".tmp";
      std::ofstream out (temporary, std::ios::binary);
      out << text;
      out.close ();
      return (renameInto (temporary, file, out.good ()));
    }

    /** Per point of the map: 0 unknown, 1 TN covered, 2 TN physical edge, 3 TP, 4 FN, 5 FP on a
      * covered point, 6 FP on a physical edge, from the default detector's labels. */
    std::vector<std::uint8_t>
    outcomes (const TwoViewStudyResult& result)
    {
      const std::vector<std::uint8_t>& said = result.labels.front ().labels;
      std::vector<std::uint8_t> out (result.classes.size (), 0);
      for (std::size_t i = 0; i < out.size (); ++i)
        switch (result.classes[i])
        {
          case TwoViewClass::Frontier:
            out[i] = said[i] ? 3 : 4;
            break;
          case TwoViewClass::Covered:
            out[i] = said[i] ? 5 : 1;
            break;
          case TwoViewClass::PhysicalEdge:
            out[i] = said[i] ? 6 : 2;
            break;
          default:
            out[i] = 0;
        }
      return (out);
    }

    const unsigned char kColours[7][3] = {{0, 0, 0},     {160, 160, 160}, {150, 90, 200},
                                          {20, 190, 40}, {40, 90, 255},   {230, 30, 30},
                                          {255, 150, 0}};
    /** Which outcome shows in a pixel: TP, FN, FP, TN, unknown, from high to low. */
    const int kRank[7] = {0, 1, 1, 4, 3, 2, 2};

    bool
    writeLabelledCloud (const std::string& file, const TwoViewStudyResult& result,
                        const std::vector<std::uint8_t>& outcome)
    {
      pcl::PointCloud<pcl::PointXYZRGB> cloud;
      cloud.resize (result.map->size ());
      for (std::size_t i = 0; i < cloud.size (); ++i)
      {
        pcl::PointXYZRGB& p = cloud[i];
        p.getVector3fMap () = (*result.map)[i].getVector3fMap ();
        p.r = kColours[outcome[i]][0];
        p.g = kColours[outcome[i]][1];
        p.b = kColours[outcome[i]][2];
      }
      const std::string temporary = file + ".tmp.pcd";
      return (renameInto (temporary, file, pcl::io::savePCDFileBinary (temporary, cloud) == 0));
    }

    bool
    writeTopView (const std::string& file, const TwoViewStudyResult& result,
                  const std::vector<std::uint8_t>& outcome)
    {
      Eigen::Vector2f lo (INFINITY, INFINITY), hi (-INFINITY, -INFINITY);
      for (const auto& p : *result.map)
      {
        lo = lo.cwiseMin (p.getVector3fMap ().head<2> ());
        hi = hi.cwiseMax (p.getVector3fMap ().head<2> ());
      }
      const double extent = std::max (hi.x () - lo.x (), hi.y () - lo.y ());
      const double pixel = std::max (result.min_point_distance, extent / 1999.0);
      const int width = static_cast<int> ((hi.x () - lo.x ()) / pixel) + 1;
      const int height = static_cast<int> ((hi.y () - lo.y ()) / pixel) + 1;
      std::vector<int> shown (static_cast<std::size_t> (width) * height, -1);
      for (std::size_t i = 0; i < outcome.size (); ++i)
      {
        const auto& p = (*result.map)[i];
        const int col = std::min (width - 1, static_cast<int> ((p.x - lo.x ()) / pixel));
        const int row =
          height - 1 - std::min (height - 1, static_cast<int> ((p.y - lo.y ()) / pixel));
        int& cell = shown[static_cast<std::size_t> (row) * width + col];
        if (cell < 0 || kRank[outcome[i]] > kRank[cell])
          cell = outcome[i];
      }
      std::vector<unsigned char> rgb (shown.size () * 3, 255);
      for (std::size_t k = 0; k < shown.size (); ++k)
        if (shown[k] >= 0)
          for (int c = 0; c < 3; ++c)
            rgb[3 * k + c] = kColours[shown[k]][c];
      const std::string temporary = file + ".tmp.png";
      pcl::io::saveRgbPNGFile (temporary, rgb.data (), width, height);
      return (renameInto (temporary, file, std::filesystem::is_regular_file (temporary)));
    }

    /** One row of the table: name, kind, auc, ap, best J, its threshold, default threshold,
      * precision, recall. */
    struct Row
    {
        std::string name, kind;
        double values[7];
    };

    std::vector<Row>
    tableRows (const TwoViewStudyResult& result)
    {
      std::vector<Row> rows;
      for (const TwoViewScore& s : result.rocs)
        rows.push_back ({s.name,
                         "score",
                         {s.roc.auc, s.roc.average_precision, s.roc.best.tpr - s.roc.best.fpr,
                          s.roc.best.threshold, s.threshold, s.precision, s.recall}});
      const double nan = std::nan ("");
      for (const TwoViewLabels& l : result.labels)
        rows.push_back ({"detector, filter " + l.name,
                         "labels",
                         {l.auc, nan, l.recall - l.fpr, nan, nan, l.precision, l.recall}});
      return (rows);
    }

    std::string
    registrationText (const TwoViewStudyResult& result, const std::string& map_name,
                      const std::string& second_name)
    {
      const TwoViewRegistration& reg = result.registration;
      float x, y, z, roll, pitch, yaw;
      pcl::getTranslationAndEulerAngles (Eigen::Affine3f (reg.transform), x, y, z, roll, pitch,
                                         yaw);
      const double deg = 180.0 / M_PI;
      std::ostringstream md;
      md << "Registration of " << second_name << " into " << map_name
         << " (pcl::GeneralizedIterativeClosestPoint, both thinned at MPD "
         << format ("%g", result.min_point_distance)
         << " m): " << (reg.converged ? "converged" : "not converged") << ", fitness "
         << format ("%.3f", reg.fitness) << " (" << reg.inliers << " of " << reg.points
         << " points within " << format ("%g", result.coverage_distance) << " m of A), RMSE "
         << format ("%.4f", reg.rmse)
         << " m (point-to-plane; limit MPD / 2 = " << format ("%g", 0.5 * result.min_point_distance)
         << " m).\n\n"
         << "Transform B -> A: x " << format ("%.4f", x) << " y " << format ("%.4f", y) << " z "
         << format ("%.4f", z) << " m, roll " << format ("%.3f", roll * deg) << " pitch "
         << format ("%.3f", pitch * deg) << " yaw " << format ("%.3f", yaw * deg) << " deg\n\n";
      for (int r = 0; r < 4; ++r)
      {
        md << "    ";
        for (int c = 0; c < 4; ++c)
          md << format ("% .6f", reg.transform (r, c)) << (c < 3 ? " " : "\n");
      }
      return (md.str ());
    }
  } // namespace

  std::string
  twoViewSummary (const TwoViewStudyResult& result, const std::string& map_name,
                  const std::string& second_name)
  {
    std::ostringstream md;
    md << registrationText (result, map_name, second_name) << "\nTwo-view truth of "
       << result.counts.total << " points of " << map_name << " (thinned at MPD "
       << format ("%g", result.min_point_distance) << " m, LNR " << format ("%g", result.radius)
       << " m, coverage distance " << format ("%g", result.coverage_distance) << " m, evidence "
       << result.evidence_count << " points):";
    for (const TwoViewClass c : {TwoViewClass::Frontier, TwoViewClass::Covered,
                                 TwoViewClass::PhysicalEdge, TwoViewClass::Unknown})
      md << ' ' << twoViewClassName (c) << ' ' << result.counts.count[static_cast<int> (c)] << " ("
         << format ("%.1f", 100.0 * result.counts.share (c)) << " %)"
         << (c == TwoViewClass::Unknown ? ".\n" : ",");
    md << "\nScores and labels on the points that are not unknown (default threshold: T = "
       << format ("%g", FrontierDefaults::threshold)
       << ", T_p = " << format ("%g", FrontierDefaults::projected_threshold) << ", confidence "
       << format ("%g", FrontierDefaults::confidence_threshold)
       << ", BoundaryEstimation's angle pi / 2; a chain's AUC is that of its one operating "
          "point).\n\n";
    std::size_t said = 0;
    for (const auto label : result.labels.front ().labels)
      said += label;
    md << "The default detector (filter none) labels " << said << " of the " << result.map->size ()
       << " points of thinned A as frontiers.\n\n";
    md << "| name | kind | AUC | AP | best J | at threshold | default threshold | precision | "
          "recall |\n|---|---|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const Row& row : tableRows (result))
    {
      md << "| " << row.name << " | " << row.kind;
      for (int k = 0; k < 7; ++k)
        md << " | " << format ("%.3f", row.values[k]);
      md << " |\n";
    }
    return (md.str ());
  }

  std::string
  twoViewCsv (const TwoViewStudyResult& result)
  {
    std::ostringstream csv;
    csv << "name,kind,auc,ap,best_j,best_threshold,threshold,precision,recall\n";
    for (const Row& row : tableRows (result))
    {
      csv << '"' << row.name << "\"," << row.kind;
      for (int k = 0; k < 7; ++k)
        csv << ',' << (std::isnan (row.values[k]) ? "nan" : format ("%.6g", row.values[k]));
      csv << '\n';
    }
    return (csv.str ());
  }

  bool
  writeTwoViewReport (const TwoViewStudyResult& result, const std::string& summary,
                      const std::string& dir)
  {
    std::error_code error;
    std::filesystem::create_directories (dir, error);
    if (error || !result.map || result.labels.empty ())
    {
      PCL_ERROR ("[pcl_frontier::writeTwoViewReport] Cannot create '%s'.\n", dir.c_str ());
      return (false);
    }
    const std::vector<std::uint8_t> outcome = outcomes (result);
    return (writeText (dir + "/summary.md", summary) &&
            writeText (dir + "/table.csv", twoViewCsv (result)) &&
            writeLabelledCloud (dir + "/labelled.pcd", result, outcome) &&
            writeTopView (dir + "/classified.png", result, outcome));
  }
} // namespace pcl_frontier
