/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file pcl_frontier_eval.cpp
 *  \brief The method's chapter 3 study, regenerated: ROC, AUC and the best threshold by
 *  Youden's J of the plain and the plane-projected score on the four synthetic incomplete shapes
 *  for r = LNR / MPD in {1.5, 2.12, 2.75, 3.38, 4.0}, pooled over several seeds; tables in the
 *  form of the method's tables 3.2 and 3.3 beside the published values; the plots when
 *  python3 with matplotlib is there.
 *
 *  Usage: pcl_frontier_eval --out DIR [--seeds N] [--first-seed S] [--quick] [--mpd MPD]
 *                           [--darts D] [--threads N] [--no-plots] [--plot-script FILE]
 */
#include "cli_common.h"
#include "eval_organized.h"
#include "eval_pair.h"

#include <pcl_frontier/evaluation/shape_study.h>

#include <pcl/console/print.h>
#include <pcl/console/time.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <unistd.h>

#ifndef PCL_FRONTIER_PLOT_EVAL_SCRIPT
#define PCL_FRONTIER_PLOT_EVAL_SCRIPT "tools/plot_eval.py"
#endif

namespace
{
  /** The plotting script: share/pcl_frontier/plot_eval.py beside the installed program (its
    * folder's parent, as `cmake --install` lays them out), else the source tree's, whose path
    * the build compiled in. */
  std::string
  defaultPlotScript ()
  {
    std::error_code error;
    const std::filesystem::path program = std::filesystem::read_symlink ("/proc/self/exe", error);
    if (!error)
    {
      const std::filesystem::path installed =
        program.parent_path ().parent_path () / "share" / "pcl_frontier" / "plot_eval.py";
      if (std::filesystem::is_regular_file (installed, error))
        return (installed.string ());
    }
    return (PCL_FRONTIER_PLOT_EVAL_SCRIPT);
  }

  using pcl_frontier::ScoreMethod;
  using pcl_frontier::Shape;
  using pcl_frontier::ShapeStudyCell;
  using pcl_frontier_cli::fail;

  /** r and threshold of the pictures of classified shapes (the method's figure 3.2). */
  constexpr double kPictureRatio = 3.5;
  constexpr double kPictureThreshold = pcl_frontier::FrontierDefaults::threshold;
  /** Points per written ROC curve (thinRoc keeps the ends and the best point). */
  constexpr std::size_t kRocPoints = 400;
  /** A cell differing from the published value by more than this is marked in tables.md. */
  constexpr double kMarkDifference = 0.03;

  struct Options
  {
      std::string out;
      unsigned int seeds = 20;
      unsigned int first_seed = 1;
      bool quick = false;
      double mpd = pcl_frontier::FrontierDefaults::min_point_distance;
      double darts = 30.0;
      unsigned int threads = 0;
      bool plots = true;
      std::string plot_script = defaultPlotScript ();
  };

  void
  printHelp (const char* program)
  {
    std::printf (
      "Usage: %s --out DIR [options]\n"
      "Rebuilds the method's chapter 3 study on synthetic incomplete shapes (plane, open box,\n"
      "sphere cap, tunnel): ROC, AUC and the best threshold (Youden's J) of the plain and the\n"
      "plane-projected score for r = LNR / MPD in {1.5, 2.12, 2.75, 3.38, 4.0}, the points of\n"
      "all seeds pooled into one ROC per shape, r and score.\n"
      "Writes into DIR: thresholds.csv, roc/<shape>_r<r>_<method>.csv, tables.md,\n"
      "classified/*.csv and, when python3 with matplotlib is found, PNG plots.\n"
      "Options:\n"
      "  --out DIR           output folder, created when missing (required)\n"
      "  --seeds N           seeds pooled per cell (default 20)\n"
      "  --first-seed S      seeds are S, S + 1, ... (default 1)\n"
      "  --quick             coarse run: one seed\n"
      "  --mpd MPD           minimal point distance of the shapes, metres (default %g);\n"
      "                      LNR = r * MPD\n"
      "  --darts D           darts thrown per MPD^2 of surface (default 30: near\n"
      "                      saturation, about 0.66 points per MPD^2; fewer: sparser)\n"
      "  --threads N         OpenMP threads, 0 = all cores (default 0)\n"
      "  --no-plots          write the numbers only\n"
      "  --plot-script FILE  the plotting script (default %s)\n"
      "  -h, --help          this text\n",
      program, Options ().mpd, defaultPlotScript ().c_str ());
  }

  bool
  parseCount (const std::string& name, const std::string& text, unsigned int low, unsigned int high,
              unsigned int& value)
  {
    long parsed = 0;
    if (!pcl_frontier::parse::parseInteger (text, parsed) || parsed < static_cast<long> (low) ||
        parsed > static_cast<long> (high))
    {
      fail ("option %s: '%s' is not a whole number in [%u, %u].", name.c_str (), text.c_str (), low,
            high);
      return (false);
    }
    value = static_cast<unsigned int> (parsed);
    return (true);
  }

  /** 0: run, 1: error, 2: help printed. */
  int
  parseOptions (int argc, char** argv, Options& options)
  {
    for (int i = 1; i < argc; ++i)
    {
      const std::string arg = argv[i];
      if (arg == "-h" || arg == "--help")
      {
        printHelp (argv[0]);
        return (2);
      }
      if (arg == "--quick")
      {
        options.quick = true;
        continue;
      }
      if (arg == "--no-plots")
      {
        options.plots = false;
        continue;
      }
      const bool takes_value = arg == "--out" || arg == "--seeds" || arg == "--mpd" ||
                               arg == "--darts" || arg == "--first-seed" || arg == "--threads" ||
                               arg == "--plot-script";
      if (!takes_value)
      {
        fail ("unknown argument '%s' (see --help).", arg.c_str ());
        return (1);
      }
      if (i + 1 >= argc)
      {
        fail ("option %s needs a value.", arg.c_str ());
        return (1);
      }
      const std::string value = argv[++i];
      if (arg == "--out")
        options.out = value;
      else if (arg == "--plot-script")
        options.plot_script = value;
      else if (arg == "--seeds")
      {
        if (!parseCount (arg, value, 1, 1000, options.seeds))
          return (1);
      }
      else if (arg == "--first-seed")
      {
        if (!parseCount (arg, value, 0, 1000000000u, options.first_seed))
          return (1);
      }
      else if (arg == "--threads")
      {
        if (!parseCount (arg, value, 0, 1024, options.threads))
          return (1);
      }
      else if (arg == "--mpd" || arg == "--darts")
      {
        double& target = arg == "--mpd" ? options.mpd : options.darts;
        if (!pcl_frontier::parse::parseNumber (value, target) || !(target > 0.0))
        {
          fail ("option %s: '%s' is not a positive number.", arg.c_str (), value.c_str ());
          return (1);
        }
      }
    }
    if (options.out.empty ())
    {
      fail ("no output folder: give --out DIR (see --help).");
      return (1);
    }
    if (options.quick)
      options.seeds = 1;
    return (0);
  }

  /** The method's published best thresholds; NaN where it published none. */
  double
  publishedThreshold (const std::string& row, ScoreMethod method, std::size_t ratio_index)
  {
    static const std::map<std::string, std::vector<double> > plain = {
      {"plane", {0.23, 0.18, 0.17, 0.20, 0.23}},
      {"cube", {0.33, 0.25, 0.24, 0.24, 0.25}},
      {"sphere", {0.23, 0.18, 0.21, 0.23, 0.26}},
      {"tunnel", {0.24, 0.20, 0.19, 0.21, 0.24}},
      {"mean", {0.26, 0.21, 0.20, 0.22, 0.25}}};
    static const std::map<std::string, std::vector<double> > projected = {
      {"cube", {0.24, 0.19, 0.19, 0.20, 0.20}}, {"tunnel", {0.21, 0.19, 0.19, 0.19, 0.21}}};
    const auto& table = method == ScoreMethod::Plain ? plain : projected;
    const auto it = table.find (row);
    if (it == table.end () || ratio_index >= it->second.size ())
      return (std::nan (""));
    return (it->second[ratio_index]);
  }

  std::string
  format (const char* fmt, double value)
  {
    char buffer[64];
    std::snprintf (buffer, sizeof (buffer), fmt, value);
    return (buffer);
  }

  std::string
  ratioTag (double ratio)
  {
    return (format ("%g", ratio));
  }

  /** Progress on the terminal: one updating line on a tty, a line per tenth otherwise. */
  class Progress
  {
    public:
      Progress () : tty_ (::isatty (STDERR_FILENO) != 0)
      {
        timer_.tic ();
      }

      void
      update (std::size_t done, std::size_t total, const std::string& step)
      {
        const double fraction = total > 0 ? static_cast<double> (done) / total : 1.0;
        const double seconds = timer_.toc () / 1000.0;
        if (tty_)
        {
          constexpr int width = 30;
          const int filled = static_cast<int> (fraction * width);
          std::string bar (filled, '#');
          bar.resize (width, '.');
          std::fprintf (stderr, "\r[%s] %3.0f%% %zu/%zu %-36s %6.1f s", bar.c_str (),
                        100.0 * fraction, done, total, step.c_str (), seconds);
          if (done == total)
            std::fputc ('\n', stderr);
          std::fflush (stderr);
        }
        else
        {
          const int tenth = static_cast<int> (fraction * 10.0);
          if (tenth > last_tenth_ || done == total)
          {
            last_tenth_ = tenth;
            std::fprintf (stderr, "%3.0f%% %zu/%zu %s %.1f s\n", 100.0 * fraction, done, total,
                          step.c_str (), seconds);
          }
        }
      }

    private:
      bool tty_;
      int last_tenth_ = -1;
      pcl::console::TicToc timer_;
  };

  struct Row
  {
      std::string name;
      double auc, threshold, tpr, fpr;
  };

  /** The rows of one method: the shapes, then the mean of the shapes, for one ratio. */
  std::vector<Row>
  rowsFor (const std::vector<ShapeStudyCell>& cells, const std::vector<Shape>& shapes, double ratio,
           ScoreMethod method)
  {
    std::vector<Row> rows;
    for (const Shape shape : shapes)
    {
      const ShapeStudyCell* cell = pcl_frontier::findStudyCell (cells, shape, ratio, method);
      rows.push_back (Row{pcl_frontier::shapeName (shape), cell->roc.auc, cell->roc.best.threshold,
                          cell->roc.best.tpr, cell->roc.best.fpr});
    }
    const auto mean = pcl_frontier::meanOverShapes (cells, ratio, method);
    rows.push_back (Row{"mean", mean.auc, mean.best_threshold, mean.tpr, mean.fpr});
    return (rows);
  }

  std::string
  thresholdsCsv (const std::vector<ShapeStudyCell>& cells, const pcl_frontier::ShapeStudy& study)
  {
    std::ostringstream csv;
    csv << "shape,r,method,auc,best_threshold,tpr,fpr\n";
    for (const ScoreMethod method : study.getMethods ())
    {
      std::vector<std::vector<Row> > by_ratio;
      for (const double r : study.getRatios ())
        by_ratio.push_back (rowsFor (cells, study.getShapes (), r, method));
      for (std::size_t row = 0; row < by_ratio.front ().size (); ++row)
        for (std::size_t ri = 0; ri < by_ratio.size (); ++ri)
        {
          const Row& x = by_ratio[ri][row];
          csv << x.name << ',' << ratioTag (study.getRatios ()[ri]) << ','
              << pcl_frontier::scoreMethodName (method) << ',' << format ("%.4f", x.auc) << ','
              << format ("%.4f", x.threshold) << ',' << format ("%.4f", x.tpr) << ','
              << format ("%.4f", x.fpr) << '\n';
        }
    }
    return (csv.str ());
  }

  std::string
  rocCsv (const ShapeStudyCell& cell)
  {
    std::ostringstream csv;
    csv << "threshold,tpr,fpr,best\n";
    for (const auto& p : pcl_frontier::thinRoc (cell.roc, kRocPoints))
      csv << format ("%.6g", p.threshold) << ',' << format ("%.6f", p.tpr) << ','
          << format ("%.6f", p.fpr) << ',' << (p.threshold == cell.roc.best.threshold ? 1 : 0)
          << '\n';
    return (csv.str ());
  }

  /** Half-width of the J band reported in tables.md. */
  constexpr double kJTolerance = 0.01;

  /** The head of a markdown table with a row per shape and a column per ratio. */
  std::string
  ratioTableHead (const pcl_frontier::ShapeStudy& study)
  {
    std::ostringstream md;
    md << "| shape |";
    for (const double r : study.getRatios ())
      md << " r = " << ratioTag (r) << " |";
    md << "\n|---|";
    for (std::size_t i = 0; i < study.getRatios ().size (); ++i)
      md << "---|";
    md << '\n';
    return (md.str ());
  }

  /** A row per shape, a column per ratio: the thresholds whose J is within kJTolerance of the
    * best. */
  std::string
  bandTable (const std::vector<ShapeStudyCell>& cells, const pcl_frontier::ShapeStudy& study,
             ScoreMethod method)
  {
    std::ostringstream md;
    md << ratioTableHead (study);
    for (const Shape shape : study.getShapes ())
    {
      md << "| " << pcl_frontier::shapeName (shape) << " |";
      for (const double r : study.getRatios ())
      {
        double low, high;
        pcl_frontier::nearOptimalThresholds (
          pcl_frontier::findStudyCell (cells, shape, r, method)->roc, kJTolerance, low, high);
        md << ' ' << format ("%.2f", low) << "–" << format ("%.2f", high) << " |";
      }
      md << '\n';
    }
    return (md.str ());
  }

  /** One markdown table: a row per shape and the mean, a column per ratio, each cell "ours
    * (published)"; \a value picks the quantity. Cells more than kMarkDifference away from the
    * published value are bold. */
  std::string
  markdownTable (const std::vector<ShapeStudyCell>& cells, const pcl_frontier::ShapeStudy& study,
                 ScoreMethod method, bool thresholds)
  {
    std::ostringstream md;
    md << ratioTableHead (study);
    std::vector<std::vector<Row> > by_ratio;
    for (const double r : study.getRatios ())
      by_ratio.push_back (rowsFor (cells, study.getShapes (), r, method));
    const bool published_ratios =
      study.getRatios () == pcl_frontier::ShapeStudy::publishedRatios ();
    for (std::size_t row = 0; row < by_ratio.front ().size (); ++row)
    {
      md << "| " << by_ratio.front ()[row].name << " |";
      for (std::size_t ri = 0; ri < by_ratio.size (); ++ri)
      {
        const Row& x = by_ratio[ri][row];
        if (!thresholds)
        {
          md << ' ' << format ("%.3f", x.auc) << " |";
          continue;
        }
        const double published =
          published_ratios ? publishedThreshold (x.name, method, ri) : std::nan ("");
        const std::string ours = format ("%.2f", x.threshold);
        if (std::isnan (published))
          md << ' ' << ours << " (—) |";
        else if (std::abs (x.threshold - published) > kMarkDifference)
          md << " **" << ours << "** (" << format ("%.2f", published) << ") |";
        else
          md << ' ' << ours << " (" << format ("%.2f", published) << ") |";
      }
      md << '\n';
    }
    return (md.str ());
  }

  std::string
  tablesMarkdown (const std::vector<ShapeStudyCell>& cells, const pcl_frontier::ShapeStudy& study)
  {
    std::ostringstream md;
    md << "Study: MPD = " << format ("%g", study.getMinPointDistance ()) << " m, LNR = r * MPD, "
       << study.getNumberOfSeeds () << " seed(s) from " << study.getFirstSeed () << ", "
       << format ("%g", study.getDartsPerArea ()) << " darts per MPD^2"
       << ", the points of all seeds pooled into one ROC per shape, r and score. "
       << "Each cell: ours (published); bold where they differ by more than "
       << format ("%.2f", kMarkDifference) << ".\n\n";
    for (const ScoreMethod method : study.getMethods ())
    {
      if (method == ScoreMethod::Plain)
        md << "### Best threshold, plain score (the method's table 3.2)\n\n";
      else
        md << "### Best threshold, plane-projected score (the method's table 3.3: cube and "
              "tunnel only)\n\n";
      md << markdownTable (cells, study, method, true) << '\n';
    }
    for (const ScoreMethod method : study.getMethods ())
    {
      md << "### AUC, " << (method == ScoreMethod::Plain ? "plain" : "plane-projected")
         << " score\n\n"
         << markdownTable (cells, study, method, false) << '\n';
    }
    for (const ScoreMethod method : study.getMethods ())
      md << "### Thresholds whose Youden's J is within " << format ("%.2f", kJTolerance)
         << " of the best, " << (method == ScoreMethod::Plain ? "plain" : "plane-projected")
         << " score\n\n"
         << bandTable (cells, study, method) << '\n';
    md
      << "### Points per shape (all seeds)\n\n| shape | points | true frontiers |\n|---|---|---|\n";
    for (const Shape shape : study.getShapes ())
    {
      const ShapeStudyCell* cell = pcl_frontier::findStudyCell (
        cells, shape, study.getRatios ().front (), study.getMethods ().front ());
      md << "| " << pcl_frontier::shapeName (shape) << " | " << cell->points << " | "
         << cell->roc.positives << " |\n";
    }
    return (md.str ());
  }

  /** x,y,z,score,class of one sampled shape classified with "score > threshold". */
  std::string
  classifiedCsv (const pcl_frontier::LabelledCloud& shape, const std::vector<float>& scores,
                 double threshold)
  {
    static const char* names[] = {"TN", "FP", "FN", "TP"};
    const auto classes = pcl_frontier::classifyScores (scores, shape.frontier, threshold);
    std::ostringstream csv;
    csv << "x,y,z,score,class\n";
    for (std::size_t i = 0; i < classes.size (); ++i)
    {
      const auto& p = (*shape.cloud)[i];
      csv << format ("%.4f", p.x) << ',' << format ("%.4f", p.y) << ',' << format ("%.4f", p.z)
          << ',' << format ("%.4f", scores[i]) << ',' << names[classes[i]] << '\n';
    }
    return (csv.str ());
  }

  /** The pictures of classified shapes: every shape at r = 3.5, T = 0.22 with both scores
    * (figure 3.2) and the cube at every ratio of the study, plain, T = 0.22 (figure 3.1). */
  bool
  writeClassified (const Options& options, const pcl_frontier::ShapeStudy& study,
                   const std::string& folder)
  {
    pcl_frontier::ShapeGenerator generator;
    generator.setMinPointDistance (options.mpd);
    generator.setSeed (study.getFirstSeed ());
    generator.setDartsPerArea (options.darts);
    for (const Shape shape : study.getShapes ())
    {
      const auto sample = generator.generate (shape);
      std::vector<double> ratios{kPictureRatio};
      if (shape == Shape::Cube)
        ratios.insert (ratios.end (), study.getRatios ().begin (), study.getRatios ().end ());
      for (const double r : ratios)
        for (const ScoreMethod method : study.getMethods ())
        {
          if (r != kPictureRatio && method != ScoreMethod::Plain)
            continue;
          const auto scores =
            pcl_frontier::computeShapeScores (sample, r * options.mpd, method, options.threads);
          if (scores.size () != sample.cloud->size ())
          {
            fail ("scoring the %s at r = %g failed.", pcl_frontier::shapeName (shape).c_str (), r);
            return (false);
          }
          const std::string file = folder + "/" + pcl_frontier::shapeName (shape) + "_r" +
                                   ratioTag (r) + "_T" + ratioTag (kPictureThreshold) + "_" +
                                   pcl_frontier::scoreMethodName (method) + ".csv";
          if (!pcl_frontier_cli::saveText (file, classifiedCsv (sample, scores, kPictureThreshold)))
            return (false);
        }
    }
    return (true);
  }

  std::string
  shellQuote (const std::string& text)
  {
    std::string quoted = "'";
    for (const char c : text)
      quoted += c == '\'' ? std::string ("'\\''") : std::string (1, c);
    return (quoted + "'");
  }

  /** A python3 that imports matplotlib: the one on PATH, else Debian's; empty when none. */
  std::string
  findMatplotlibPython ()
  {
    for (const char* candidate : {"python3", "/usr/bin/python3"})
    {
      const std::string probe =
        std::string (candidate) + " -c 'import matplotlib' > /dev/null 2>&1";
      if (std::system (probe.c_str ()) == 0)
        return (candidate);
    }
    return ("");
  }
} // namespace

int
main (int argc, char** argv)
{
  // Organized depth scans (doc/real_scans.md): --organized SCAN.pcd|sim:...|shapes --out DIR.
  for (int i = 1; i < argc; ++i)
    if (std::string (argv[i]) == "--organized")
      return (pcl_frontier_cli::runOrganizedEvaluation (argc, argv));
  // Two views of one scene (doc/real_scans.md): --pair A.pcd B.pcd [options].
  for (int i = 1; i < argc; ++i)
    if (std::string (argv[i]) == "--pair")
      return (pcl_frontier_cli::runPairEvaluation (argc, argv));
  Options options;
  const int parsed = parseOptions (argc, argv, options);
  if (parsed != 0)
    return (parsed == 2 ? 0 : 1);

  std::error_code error;
  std::filesystem::create_directories (options.out + "/roc", error);
  if (!error)
    std::filesystem::create_directories (options.out + "/classified", error);
  if (error)
  {
    fail ("cannot create the output folder '%s': %s", options.out.c_str (),
          error.message ().c_str ());
    return (1);
  }

  pcl_frontier::ShapeStudy study;
  study.setMinPointDistance (options.mpd);
  study.setNumberOfSeeds (options.seeds);
  study.setFirstSeed (options.first_seed);
  study.setDartsPerArea (options.darts);
  study.setNumberOfThreads (options.threads);
  Progress progress;
  study.setProgressCallback (
    [&progress] (std::size_t done, std::size_t total, const std::string& step)
    {
      progress.update (done, total, step);
    });
  std::printf ("Shape study: 4 shapes x %zu ratios x 2 scores, %u seed(s), MPD %g m%s.\n",
               study.getRatios ().size (), options.seeds, options.mpd,
               options.quick ? " (quick)" : "");
  std::fflush (stdout);

  pcl::console::TicToc timer;
  timer.tic ();
  std::vector<ShapeStudyCell> cells;
  if (!study.compute (cells))
  {
    fail ("the study failed: MPD %g m with %g darts per MPD^2 is not usable.", options.mpd,
          options.darts);
    return (1);
  }
  const double study_ms = timer.toc ();

  if (!pcl_frontier_cli::saveText (options.out + "/thresholds.csv", thresholdsCsv (cells, study)))
    return (1);
  for (const auto& cell : cells)
  {
    const std::string file = options.out + "/roc/" + pcl_frontier::shapeName (cell.shape) + "_r" +
                             ratioTag (cell.ratio) + "_" +
                             pcl_frontier::scoreMethodName (cell.method) + ".csv";
    if (!pcl_frontier_cli::saveText (file, rocCsv (cell)))
      return (1);
  }
  if (!pcl_frontier_cli::saveText (options.out + "/tables.md", tablesMarkdown (cells, study)))
    return (1);
  if (!writeClassified (options, study, options.out + "/classified"))
    return (1);

  for (const ScoreMethod method : study.getMethods ())
  {
    std::printf ("\nBest threshold of the %s score, ours (published):\n%-9s",
                 pcl_frontier::scoreMethodName (method).c_str (), "r");
    for (const double r : study.getRatios ())
      std::printf ("  %-13s", ratioTag (r).c_str ());
    std::printf ("\n");
    std::vector<std::vector<Row> > by_ratio;
    for (const double r : study.getRatios ())
      by_ratio.push_back (rowsFor (cells, study.getShapes (), r, method));
    for (std::size_t row = 0; row < by_ratio.front ().size (); ++row)
    {
      std::printf ("%-9s", by_ratio.front ()[row].name.c_str ());
      for (std::size_t ri = 0; ri < by_ratio.size (); ++ri)
      {
        const double published = publishedThreshold (by_ratio[ri][row].name, method, ri);
        const std::string pub = std::isnan (published) ? " -  " : format ("%.2f", published);
        std::printf ("  %.2f (%s)  ", by_ratio[ri][row].threshold, pub.c_str ());
      }
      std::printf ("\n");
    }
  }
  std::printf ("Study took %.1f s. Wrote %s/thresholds.csv, tables.md, roc/ (%zu curves), "
               "classified/.\n",
               study_ms / 1000.0, options.out.c_str (), cells.size ());

  if (!options.plots)
  {
    std::printf ("Plots: skipped (--no-plots).\n");
    return (0);
  }
  if (!std::filesystem::is_regular_file (options.plot_script))
  {
    std::printf ("Plots: skipped, the plotting script '%s' is not there (--plot-script).\n",
                 options.plot_script.c_str ());
    return (0);
  }
  const std::string python = findMatplotlibPython ();
  if (python.empty ())
  {
    std::printf ("Plots: skipped, no python3 with matplotlib found (apt-get install "
                 "python3-matplotlib); the numbers above are complete without them.\n");
    return (0);
  }
  std::fflush (stdout);
  const std::string command =
    python + " " + shellQuote (options.plot_script) + " " + shellQuote (options.out);
  if (std::system (command.c_str ()) != 0)
  {
    fail ("the plotting script failed (%s); the CSV and markdown files are complete.",
          command.c_str ());
    return (1);
  }
  std::printf ("Plots: wrote %s/*.png.\n", options.out.c_str ());
  return (0);
}
