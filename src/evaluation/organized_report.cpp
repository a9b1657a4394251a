/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/evaluation/organized_report.h>

#include <pcl_frontier/filters/frontier_decision.h>
#include <pcl_frontier/evaluation/organized_ground_truth.h>
#include <pcl_frontier/sim/shape_generator.h>

#include <pcl/console/print.h>
#include <pcl/io/png_io.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

namespace pcl_frontier
{
  namespace
  {
    bool
    writeAtomically (const std::string& file, const std::string& text)
    {
      const std::string temporary = file + ".tmp";
      {
        std::ofstream out (temporary, std::ios::binary);
        out << text;
        if (!out.good ())
        {
          std::remove (temporary.c_str ());
          PCL_ERROR ("[pcl_frontier::writeOrganizedReport] Cannot write '%s'.\n", file.c_str ());
          return (false);
        }
      }
      std::error_code error;
      std::filesystem::rename (temporary, file, error);
      if (error)
      {
        std::remove (temporary.c_str ());
        PCL_ERROR ("[pcl_frontier::writeOrganizedReport] Cannot write '%s': %s.\n", file.c_str (),
                   error.message ().c_str ());
        return (false);
      }
      return (true);
    }

    bool
    writePicture (const std::string& file, const OrganizedStudyResult& result,
                  const std::vector<std::uint8_t>& classes, std::uint32_t width,
                  std::uint32_t height)
    {
      // 0 no return, 1 TN, 2 TP, 3 FP, 4 FN.
      static const unsigned char colours[5][3] = {
        {0, 0, 0}, {150, 150, 150}, {20, 190, 40}, {230, 30, 30}, {40, 90, 255}};
      std::vector<unsigned char> rgb (static_cast<std::size_t> (width) * height * 3);
      for (std::size_t p = 0; p < classes.size () && p * 3 < rgb.size (); ++p)
        for (int c = 0; c < 3; ++c)
          rgb[3 * p + c] = colours[classes[p]][c];
      (void)result;
      const std::string temporary = file + ".tmp.png";
      pcl::io::saveRgbPNGFile (temporary, rgb.data (), static_cast<int> (width),
                               static_cast<int> (height));
      std::error_code error;
      std::filesystem::rename (temporary, file, error);
      if (error)
      {
        std::remove (temporary.c_str ());
        PCL_ERROR ("[pcl_frontier::writeOrganizedReport] Cannot write '%s'.\n", file.c_str ());
        return (false);
      }
      return (true);
    }

    std::vector<std::uint8_t>
    threshold (const std::vector<ConfidenceVariantScores>& scores, const std::string& name,
               double value)
    {
      std::vector<std::uint8_t> out (scores.size (), 0);
      for (std::size_t i = 0; i < scores.size (); ++i)
      {
        const float s = name == "plain"            ? scores[i].score
                        : name == "projected"      ? scores[i].projected_score
                        : name == "confidence_rim" ? scores[i].confidence_rim
                        : name == "confidence_gap" ? scores[i].confidence_gap
                                                   : scores[i].confidence;
        out[i] = static_cast<double> (s) > value;
      }
      return (out);
    }

    std::string
    format (const char* fmt, double a)
    {
      char buffer[64];
      std::snprintf (buffer, sizeof (buffer), fmt, a);
      return (buffer);
    }

    /** The fraction of true frontiers among the voxels: the AP of a random ranking. */
    double
    positiveFraction (const OrganizedStudyResult& result)
    {
      std::size_t positives = 0;
      for (const auto t : result.truth)
        positives += t;
      return (static_cast<double> (positives) / static_cast<double> (result.truth.size ()));
    }

    /** roc_<score>.csv: the score's ROC, thinned to 400 points (the PCL sweep as it is). */
    bool
    writeRocCsv (const std::string& dir, const OrganizedStudyScore& score)
    {
      std::ostringstream roc;
      roc << "threshold,fpr,tpr\n";
      for (const auto& p :
           score.name == "pcl_boundary" ? score.roc.points : thinRoc (score.roc, 400))
        roc << format ("%.6g", p.threshold) << "," << format ("%.6f", p.fpr) << ","
            << format ("%.6f", p.tpr) << "\n";
      return (writeAtomically (dir + "/roc_" + score.name + ".csv", roc.str ()));
    }

    /** pr_<score>.csv: precision-recall for plotting. The sweep's points as they are; a score's
      * points thinned to those where recall or precision moved by 0.0025 since the last written
      * one (and the last), since most of its thresholds lie in the flat low-precision tail. */
    bool
    writePrCsv (const std::string& dir, const OrganizedStudyScore& score)
    {
      std::ostringstream pr;
      pr << "threshold,recall,precision\n";
      const auto pr_points =
        precisionRecall (score.roc.points, score.roc.positives, score.roc.negatives);
      for (std::size_t k = 0, last = 0; k < pr_points.size (); ++k)
      {
        const PrPoint& p = pr_points[k];
        if (score.name != "pcl_boundary" && k > 0 && k + 1 < pr_points.size () &&
            std::abs (p.recall - pr_points[last].recall) < 0.0025 &&
            std::abs (p.precision - pr_points[last].precision) < 0.0025)
          continue;
        last = k;
        pr << format ("%.6g", p.threshold) << "," << format ("%.6f", p.recall) << ","
           << format ("%.6f", p.precision) << "\n";
      }
      return (writeAtomically (dir + "/pr_" + score.name + ".csv", pr.str ()));
    }

    /** The text of summary.md: the scan's spacing, the score table and the label table. */
    std::string
    summaryMarkdown (const OrganizedStudyResult& result, const std::string& scan_name)
    {
      std::size_t positives = 0;
      for (const auto t : result.truth)
        positives += t;
      std::ostringstream md;
      md << "# " << scan_name << "\n\n"
         << "Median pixel spacing " << format ("%.4f", result.pixel_spacing) << " m, MPD "
         << format ("%.4f", result.min_point_distance) << " m, LNR "
         << format ("%.4f", result.radius) << " m; " << result.voxels->size () << " voxels, "
         << positives << " true frontiers (positive fraction "
         << format ("%.4f", positiveFraction (result)) << ": the AP of a random ranking).\n\n"
         << "| score | AUC | AP | Youden threshold | TPR | FPR | J |\n"
            "|---|---|---|---|---|---|---|\n";
      for (const auto& score : result.rocs)
      {
        const RocPoint& best = score.roc.best;
        md << "| " << score.name << " | " << format ("%.3f", score.roc.auc) << " | "
           << format ("%.3f", score.roc.average_precision) << " | "
           << format ("%.3f", best.threshold) << " | " << format ("%.3f", best.tpr) << " | "
           << format ("%.3f", best.fpr) << " | " << format ("%.3f", best.tpr - best.fpr) << " |\n";
      }
      md << "\n(pcl_boundary: NormalEstimationOMP + BoundaryEstimation at radius LNR, its "
            "threshold the angle in radians; its AP is the step sum over the sweep's points, "
            "ordered by rising recall, closed by labelling everything positive.)\n\n"
            "| final labels | TPR | FPR | J | single-point AUC | precision |\n"
            "|---|---|---|---|---|---|\n";
      for (const auto& labels : result.labels)
        md << "| " << labels.name << " | " << format ("%.3f", labels.tpr) << " | "
           << format ("%.3f", labels.fpr) << " | " << format ("%.3f", labels.tpr - labels.fpr)
           << " | " << format ("%.3f", labels.auc) << " | " << format ("%.3f", labels.precision)
           << " |\n";
      md << "\nTimes: project scores " << format ("%.0f", result.project_ms)
         << " ms, PCL normals + boundary sweep " << format ("%.0f", result.pcl_ms) << " ms.\n";
      return (md.str ());
    }

    /** The text of auc.csv: a row per score (AUC, Youden point, AP) and per final labels. */
    std::string
    aucCsv (const OrganizedStudyResult& result)
    {
      std::ostringstream csv;
      csv << "score,auc,threshold,tpr,fpr,ap,precision\n";
      for (const auto& score : result.rocs)
      {
        const RocPoint& best = score.roc.best;
        csv << score.name << "," << format ("%.5f", score.roc.auc) << ","
            << format ("%.5f", best.threshold) << "," << format ("%.5f", best.tpr) << ","
            << format ("%.5f", best.fpr) << "," << format ("%.5f", score.roc.average_precision)
            << ",\n";
      }
      for (const auto& labels : result.labels)
        csv << labels.name << "," << format ("%.5f", labels.auc) << ",,"
            << format ("%.5f", labels.tpr) << "," << format ("%.5f", labels.fpr) << ",,"
            << format ("%.5f", labels.precision) << "\n";
      return (csv.str ());
    }

    /** truth.png and classified_<score>.png of the scores at their Youden threshold, then
      * classified_confidence_default.png; nothing when the scan has no image. */
    bool
    writePictures (const OrganizedStudyResult& result, const std::string& dir)
    {
      const std::size_t pixels = result.voxel_of_pixel.size ();
      std::uint32_t width = 0, height = 0;
      if (result.voxels && pixels > 0)
      {
        width = result.image_width;
        height = static_cast<std::uint32_t> (pixels / std::max<std::uint32_t> (1, width));
      }
      if (width == 0 || height == 0)
        return (true);
      // truth.png: TP = frontier voxels, TN grey.
      if (!writePicture (dir + "/truth.png", result,
                         OrganizedStudy::classifyPixels (result, result.truth), width, height))
        return (false);
      for (const auto& score : result.rocs)
      {
        if (score.name != "plain" && score.name != "projected" && score.name != "confidence" &&
            score.name != "confidence_rim" && score.name != "confidence_gap")
          continue;
        const auto predicted = threshold (result.scores, score.name, score.roc.best.threshold);
        if (!writePicture (dir + "/classified_" + score.name + ".png", result,
                           OrganizedStudy::classifyPixels (result, predicted), width, height))
          return (false);
      }
      const auto by_default = threshold (result.scores, "confidence", kDefaultConfidenceThreshold);
      return (writePicture (dir + "/classified_confidence_default.png", result,
                            OrganizedStudy::classifyPixels (result, by_default), width, height));
    }

    /** The scores the plots leave out (too close to others to tell apart). */
    bool
    unplotted (const std::string& name)
    {
      return (name == "missing_area" || name == "anisotropy" || name == "angular_gap");
    }

    /** Write the gnuplot script \a plot into \a dir/\a stem.gp and run it: \a stem.png when
      * gnuplot succeeds, else no picture. False when the script cannot be written. */
    bool
    runGnuplot (const std::string& dir, const std::string& stem, const std::string& plot)
    {
      const std::string script = dir + "/" + stem + ".gp";
      if (!writeAtomically (script, plot))
        return (false);
      std::error_code error;
      if (std::system (("gnuplot '" + script + "' > /dev/null 2>&1").c_str ()) == 0)
        std::filesystem::rename (dir + "/" + stem + ".png.tmp", dir + "/" + stem + ".png", error);
      else
        std::filesystem::remove (dir + "/" + stem + ".png.tmp", error);
      return (true);
    }

    /** roc.gp and roc.png: the ROC of every plotted score, its AUC in the key. */
    bool
    writeRocPlot (const OrganizedStudyResult& result, const std::string& scan_name,
                  const std::string& dir)
    {
      std::ostringstream gp;
      gp << "set terminal pngcairo size 760,640 noenhanced\nset output '" << dir
         << "/roc.png.tmp'\n"
         << "set title '" << scan_name << ": ROC'\nset xlabel 'false positive rate'\n"
         << "set ylabel 'true positive rate'\nset key bottom right\nset datafile separator ','\n"
         << "set xrange [0:1]\nset yrange [0:1]\nset grid\nplot ";
      bool first = true;
      for (const auto& score : result.rocs)
      {
        if (unplotted (score.name))
          continue;
        gp << (first ? "" : ", ") << "'" << dir << "/roc_" << score.name
           << ".csv' skip 1 using 2:3 with lines lw 2 title '" << score.name << " ("
           << format ("%.3f", score.roc.auc) << ")'";
        first = false;
      }
      gp << ", x with lines dt 2 lc 'grey' notitle\n";
      return (runGnuplot (dir, "roc", gp.str ()));
    }

    /** pr.gp and pr.png: steps at the precision of each threshold, as the AP sums them, and the
      * random ranking's level. */
    bool
    writePrPlot (const OrganizedStudyResult& result, const std::string& scan_name,
                 const std::string& dir)
    {
      std::ostringstream pr;
      pr << "set terminal pngcairo size 760,640 noenhanced\nset output '" << dir << "/pr.png.tmp'\n"
         << "set title '" << scan_name << ": precision-recall'\nset xlabel 'recall'\n"
         << "set ylabel 'precision'\nset key bottom left\nset datafile separator ','\n"
         << "set xrange [0:1]\nset yrange [0:1]\nset grid\nplot ";
      bool first = true;
      for (const auto& score : result.rocs)
      {
        if (unplotted (score.name))
          continue;
        pr << (first ? "" : ", ") << "'" << dir << "/pr_" << score.name
           << ".csv' skip 1 using 2:3 with fsteps lw 2 title '" << score.name << " (AP "
           << format ("%.3f", score.roc.average_precision) << ")'";
        first = false;
      }
      pr << ", " << format ("%.6f", positiveFraction (result))
         << " with lines dt 2 lc 'grey' title 'random'\n";
      return (runGnuplot (dir, "pr", pr.str ()));
    }
  } // namespace

  bool
  writeOrganizedReport (const OrganizedStudyResult& result, const std::string& scan_name,
                        const std::string& dir)
  {
    std::error_code error;
    std::filesystem::create_directories (dir, error);
    if (error)
    {
      PCL_ERROR ("[pcl_frontier::writeOrganizedReport] Cannot create '%s': %s.\n", dir.c_str (),
                 error.message ().c_str ());
      return (false);
    }
    for (const auto& score : result.rocs)
      if (!writeRocCsv (dir, score) || !writePrCsv (dir, score))
        return (false);
    if (!writeAtomically (dir + "/summary.md", summaryMarkdown (result, scan_name)) ||
        !writeAtomically (dir + "/auc.csv", aucCsv (result)) || !writePictures (result, dir))
      return (false);
    // The plots, when gnuplot is there.
    if (std::system ("gnuplot --version > /dev/null 2>&1") == 0)
      return (writeRocPlot (result, scan_name, dir) && writePrPlot (result, scan_name, dir));
    return (true);
  }

  std::string
  shapeConfidenceTable (double ratio, unsigned int seeds, double noise, unsigned int threads)
  {
    std::ostringstream md;
    md << "| shape | plain AUC | plain AP | projected AUC | projected AP | confidence AUC | "
          "confidence AP | confidence_rim AUC | confidence_rim AP | confidence_gap AUC | "
          "confidence_gap AP |\n"
          "|---|---|---|---|---|---|---|---|---|---|---|\n";
    const double mpd = 0.1;
    for (const Shape shape : allShapes ())
    {
      std::vector<float> plain, projected, confidence, confidence_rim, confidence_gap;
      std::vector<std::uint8_t> truth;
      for (unsigned int seed = 1; seed <= seeds; ++seed)
      {
        ShapeGenerator generator;
        generator.setMinPointDistance (mpd);
        generator.setNoiseStdDev (noise);
        generator.setSeed (seed);
        const LabelledCloud labelled = generator.generate (shape);
        std::vector<ConfidenceVariantScores> scores;
        computeConfidenceVariantScores<pcl::PointXYZ> (labelled.cloud, ratio * mpd, mpd, threads,
                                                       scores);
        for (std::size_t i = 0; i < scores.size (); ++i)
        {
          plain.push_back (scores[i].score);
          projected.push_back (scores[i].projected_score);
          confidence.push_back (scores[i].confidence);
          confidence_rim.push_back (scores[i].confidence_rim);
          confidence_gap.push_back (scores[i].confidence_gap);
          truth.push_back (labelled.frontier[i]);
        }
      }
      md << "| " << shapeName (shape);
      for (const auto* score : {&plain, &projected, &confidence, &confidence_rim, &confidence_gap})
      {
        const RocCurve roc = computeRoc (*score, truth);
        md << " | " << format ("%.3f", roc.auc) << " | " << format ("%.3f", roc.average_precision);
      }
      md << " |\n";
    }
    return (md.str ());
  }

  bool
  writeShapeConfidenceReport (double ratio, unsigned int threads, const std::string& dir,
                              std::string& text)
  {
    std::error_code error;
    std::filesystem::create_directories (dir, error);
    std::ostringstream md;
    md << "# Synthetic shapes, r = " << ratio << ", MPD 0.1 m, 5 seeds pooled\n\nNo noise:\n\n"
       << shapeConfidenceTable (ratio, 5, 0.0, threads) << "\nNoise sigma 0.01 m:\n\n"
       << shapeConfidenceTable (ratio, 5, 0.01, threads);
    text = md.str ();
    return (!error && writeAtomically (dir + "/shapes.md", text));
  }
} // namespace pcl_frontier
