/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/evaluation/organized_report.h>

#include <pcl_frontier/common/parse.h>
#include <pcl_frontier/filters/frontier_decision.h>
#include <pcl_frontier/evaluation/organized_ground_truth.h>
#include <pcl_frontier/sim/scene_generator.h>
#include <pcl_frontier/sim/shape_generator.h>

#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>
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
    threshold (const std::vector<NeighbourhoodScores>& scores, const std::string& name,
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
    std::size_t positives = 0;
    for (const auto t : result.truth)
      positives += t;
    std::ostringstream md, csv;
    md << "# " << scan_name << "\n\n"
       << "Median pixel spacing " << format ("%.4f", result.pixel_spacing) << " m, MPD "
       << format ("%.4f", result.min_point_distance) << " m, LNR " << format ("%.4f", result.radius)
       << " m; " << result.voxels->size () << " voxels, " << positives
       << " true frontiers (positive fraction "
       << format ("%.4f",
                  static_cast<double> (positives) / static_cast<double> (result.truth.size ()))
       << ": the AP of a random ranking).\n\n"
       << "| score | AUC | AP | Youden threshold | TPR | FPR | J |\n"
          "|---|---|---|---|---|---|---|\n";
    csv << "score,auc,threshold,tpr,fpr,ap,precision\n";
    for (const auto& score : result.rocs)
    {
      const RocPoint& best = score.roc.best;
      md << "| " << score.name << " | " << format ("%.3f", score.roc.auc) << " | "
         << format ("%.3f", score.roc.average_precision) << " | " << format ("%.3f", best.threshold)
         << " | " << format ("%.3f", best.tpr) << " | " << format ("%.3f", best.fpr) << " | "
         << format ("%.3f", best.tpr - best.fpr) << " |\n";
      csv << score.name << "," << format ("%.5f", score.roc.auc) << ","
          << format ("%.5f", best.threshold) << "," << format ("%.5f", best.tpr) << ","
          << format ("%.5f", best.fpr) << "," << format ("%.5f", score.roc.average_precision)
          << ",\n";
      std::ostringstream roc;
      roc << "threshold,fpr,tpr\n";
      for (const auto& p :
           score.name == "pcl_boundary" ? score.roc.points : thinRoc (score.roc, 400))
        roc << format ("%.6g", p.threshold) << "," << format ("%.6f", p.fpr) << ","
            << format ("%.6f", p.tpr) << "\n";
      if (!writeAtomically (dir + "/roc_" + score.name + ".csv", roc.str ()))
        return (false);
      // Precision-recall for plotting: the sweep's points as they are; a score's points
      // thinned to those where recall or precision moved by 0.0025 since the last written one
      // (and the last), since most of its thresholds lie in the flat low-precision tail.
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
      if (!writeAtomically (dir + "/pr_" + score.name + ".csv", pr.str ()))
        return (false);
    }
    md << "\n(pcl_boundary: NormalEstimationOMP + BoundaryEstimation at radius LNR, its threshold "
          "the angle in radians; its AP is the step sum over the sweep's points, ordered by rising "
          "recall, closed by labelling everything positive.)\n\n"
          "| final labels | TPR | FPR | J | single-point AUC | precision |\n"
          "|---|---|---|---|---|---|\n";
    for (const auto& labels : result.labels)
    {
      md << "| " << labels.name << " | " << format ("%.3f", labels.tpr) << " | "
         << format ("%.3f", labels.fpr) << " | " << format ("%.3f", labels.tpr - labels.fpr)
         << " | " << format ("%.3f", labels.auc) << " | " << format ("%.3f", labels.precision)
         << " |\n";
      csv << labels.name << "," << format ("%.5f", labels.auc) << ",,"
          << format ("%.5f", labels.tpr) << "," << format ("%.5f", labels.fpr) << ",,"
          << format ("%.5f", labels.precision) << "\n";
    }
    md << "\nTimes: project scores " << format ("%.0f", result.project_ms)
       << " ms, PCL normals + boundary sweep " << format ("%.0f", result.pcl_ms) << " ms.\n";
    if (!writeAtomically (dir + "/summary.md", md.str ()) ||
        !writeAtomically (dir + "/auc.csv", csv.str ()))
      return (false);

    // Pictures of the scan.
    const std::size_t pixels = result.voxel_of_pixel.size ();
    std::uint32_t width = 0, height = 0;
    if (result.voxels && pixels > 0)
    {
      width = result.image_width;
      height = static_cast<std::uint32_t> (pixels / std::max<std::uint32_t> (1, width));
    }
    if (width > 0 && height > 0)
    {
      std::vector<std::uint8_t> all_true (result.truth.size (), 1);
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
      if (!writePicture (dir + "/classified_confidence_default.png", result,
                         OrganizedStudy::classifyPixels (result, by_default), width, height))
        return (false);
    }

    // ROC plot with gnuplot, when there.
    if (std::system ("gnuplot --version > /dev/null 2>&1") == 0)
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
        if (score.name == "missing_area" || score.name == "anisotropy" ||
            score.name == "angular_gap")
          continue;
        gp << (first ? "" : ", ") << "'" << dir << "/roc_" << score.name
           << ".csv' skip 1 using 2:3 with lines lw 2 title '" << score.name << " ("
           << format ("%.3f", score.roc.auc) << ")'";
        first = false;
      }
      gp << ", x with lines dt 2 lc 'grey' notitle\n";
      const std::string script = dir + "/roc.gp";
      if (!writeAtomically (script, gp.str ()))
        return (false);
      if (std::system (("gnuplot '" + script + "' > /dev/null 2>&1").c_str ()) == 0)
      {
        std::filesystem::rename (dir + "/roc.png.tmp", dir + "/roc.png", error);
      }
      else
        std::filesystem::remove (dir + "/roc.png.tmp", error);

      // Precision-recall plot: steps at the precision of each threshold, as the AP sums them.
      std::ostringstream pr;
      pr << "set terminal pngcairo size 760,640 noenhanced\nset output '" << dir << "/pr.png.tmp'\n"
         << "set title '" << scan_name << ": precision-recall'\nset xlabel 'recall'\n"
         << "set ylabel 'precision'\nset key bottom left\nset datafile separator ','\n"
         << "set xrange [0:1]\nset yrange [0:1]\nset grid\nplot ";
      first = true;
      for (const auto& score : result.rocs)
      {
        if (score.name == "missing_area" || score.name == "anisotropy" ||
            score.name == "angular_gap")
          continue;
        pr << (first ? "" : ", ") << "'" << dir << "/pr_" << score.name
           << ".csv' skip 1 using 2:3 with fsteps lw 2 title '" << score.name << " (AP "
           << format ("%.3f", score.roc.average_precision) << ")'";
        first = false;
      }
      pr << ", "
         << format ("%.6f",
                    static_cast<double> (positives) / static_cast<double> (result.truth.size ()))
         << " with lines dt 2 lc 'grey' title 'random'\n";
      const std::string pr_script = dir + "/pr.gp";
      if (!writeAtomically (pr_script, pr.str ()))
        return (false);
      if (std::system (("gnuplot '" + pr_script + "' > /dev/null 2>&1").c_str ()) == 0)
        std::filesystem::rename (dir + "/pr.png.tmp", dir + "/pr.png", error);
      else
        std::filesystem::remove (dir + "/pr.png.tmp", error);
    }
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
        std::vector<NeighbourhoodScores> scores;
        computeNeighbourhoodScores<pcl::PointXYZ> (labelled.cloud, ratio * mpd, mpd, threads,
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

  int
  runOrganizedEvaluation (int argc, char** argv)
  {
    std::string scan, out;
    double mpd = 0.0, ratio = 3.5;
    unsigned int threads = 0;
    for (int i = 1; i < argc; ++i)
    {
      const std::string arg = argv[i];
      if (i + 1 >= argc)
      {
        std::fprintf (stderr, "pcl_frontier_eval: error: %s needs a value.\n", arg.c_str ());
        return (1);
      }
      const std::string value = argv[++i];
      if (arg == "--organized")
        scan = value;
      else if (arg == "--out")
        out = value;
      else if (arg == "--mpd" || arg == "--r" || arg == "--threads")
      {
        double number = 0.0;
        if (!parse::parseNumber (value, number) || number < 0.0 ||
            (arg == "--r" && !(number > 1.0)))
        {
          std::fprintf (stderr, "pcl_frontier_eval: error: invalid %s value '%s'.\n", arg.c_str (),
                        value.c_str ());
          return (1);
        }
        if (arg == "--mpd")
          mpd = number;
        else if (arg == "--r")
          ratio = number;
        else
          threads = static_cast<unsigned int> (number);
      }
      else
      {
        std::fprintf (stderr,
                      "pcl_frontier_eval: error: unknown option '%s' with --organized "
                      "(use --organized SCAN --out DIR [--mpd M] [--r R] [--threads N]).\n",
                      arg.c_str ());
        return (1);
      }
    }
    if (scan.empty () || out.empty ())
    {
      std::fprintf (stderr, "pcl_frontier_eval: error: --organized needs SCAN and --out DIR.\n");
      return (1);
    }
    if (scan == "shapes")
    {
      std::error_code error;
      std::filesystem::create_directories (out, error);
      std::ostringstream md;
      md << "# Synthetic shapes, r = " << ratio << ", MPD 0.1 m, 5 seeds pooled\n\nNo noise:\n\n"
         << shapeConfidenceTable (ratio, 5, 0.0, threads) << "\nNoise sigma 0.01 m:\n\n"
         << shapeConfidenceTable (ratio, 5, 0.01, threads);
      if (error || !writeAtomically (out + "/shapes.md", md.str ()))
      {
        std::fprintf (stderr, "pcl_frontier_eval: error: cannot write '%s/shapes.md'.\n",
                      out.c_str ());
        return (1);
      }
      std::printf ("%s", md.str ().c_str ());
      return (0);
    }
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud (new pcl::PointCloud<pcl::PointXYZ>);
    if (scan.rfind ("sim:", 0) == 0)
    {
      pcl::console::VERBOSITY_LEVEL level = pcl::console::getVerbosityLevel ();
      pcl::console::setVerbosityLevel (pcl::console::L_ALWAYS);
      const bool simulated = simulateScanSpec (scan, *cloud);
      pcl::console::setVerbosityLevel (level);
      if (!simulated)
      {
        std::fprintf (stderr,
                      "pcl_frontier_eval: error: invalid simulated scan '%s' (use sim:SEED or "
                      "sim:FAMILY:SEED[:SENSOR]).\n",
                      scan.c_str ());
        return (1);
      }
    }
    else
    {
      pcl::console::VERBOSITY_LEVEL level = pcl::console::getVerbosityLevel ();
      pcl::console::setVerbosityLevel (pcl::console::L_ALWAYS);
      const int status = pcl::io::loadPCDFile (scan, *cloud);
      pcl::console::setVerbosityLevel (level);
      if (status < 0)
      {
        std::fprintf (stderr, "pcl_frontier_eval: error: cannot read the PCD file '%s'.\n",
                      scan.c_str ());
        return (1);
      }
    }
    if (cloud->height <= 1)
    {
      std::fprintf (stderr,
                    "pcl_frontier_eval: error: '%s' is not an organized scan (height "
                    "%u).\n",
                    scan.c_str (), cloud->height);
      return (1);
    }
    OrganizedStudy study;
    study.setMinPointDistance (mpd);
    study.setRatio (ratio);
    study.setNumberOfThreads (threads);
    OrganizedStudyResult result;
    if (!study.compute (cloud, result))
    {
      std::fprintf (stderr, "pcl_frontier_eval: error: the study of '%s' failed.\n", scan.c_str ());
      return (1);
    }
    const std::string name = std::filesystem::path (scan).filename ().string ();
    if (!writeOrganizedReport (result, name, out))
    {
      std::fprintf (stderr, "pcl_frontier_eval: error: cannot write the report into '%s'.\n",
                    out.c_str ());
      return (1);
    }
    std::ifstream summary (out + "/summary.md");
    std::printf ("%s", std::string ((std::istreambuf_iterator<char> (summary)),
                                    std::istreambuf_iterator<char> ())
                         .c_str ());
    return (0);
  }
} // namespace pcl_frontier
