/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "eval_organized.h"

#include <pcl_frontier/common/parse.h>
#include <pcl_frontier/evaluation/organized_report.h>
#include <pcl_frontier/evaluation/organized_study.h>
#include <pcl_frontier/sim/scene_generator.h>

#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace pcl_frontier_cli
{
  namespace
  {
    /** The options of --organized; the study's own defaults where absent. */
    struct OrganizedOptions
    {
        std::string scan, out;
        double mpd = 0.0, ratio = 3.5;
        unsigned int threads = 0;
    };

    /** Read every "--name value" pair of argv into \a options; false after one error line. */
    bool
    parseOrganizedOptions (int argc, char** argv, OrganizedOptions& options)
    {
      for (int i = 1; i < argc; ++i)
      {
        const std::string arg = argv[i];
        if (i + 1 >= argc)
        {
          std::fprintf (stderr, "pcl_frontier_eval: error: %s needs a value.\n", arg.c_str ());
          return (false);
        }
        const std::string value = argv[++i];
        if (arg == "--organized")
          options.scan = value;
        else if (arg == "--out")
          options.out = value;
        else if (arg == "--mpd" || arg == "--r" || arg == "--threads")
        {
          double number = 0.0;
          if (!pcl_frontier::parse::parseNumber (value, number) || number < 0.0 ||
              (arg == "--r" && !(number > 1.0)))
          {
            std::fprintf (stderr, "pcl_frontier_eval: error: invalid %s value '%s'.\n",
                          arg.c_str (), value.c_str ());
            return (false);
          }
          if (arg == "--mpd")
            options.mpd = number;
          else if (arg == "--r")
            options.ratio = number;
          else
            options.threads = static_cast<unsigned int> (number);
        }
        else
        {
          std::fprintf (stderr,
                        "pcl_frontier_eval: error: unknown option '%s' with --organized "
                        "(use --organized SCAN --out DIR [--mpd M] [--r R] [--threads N]).\n",
                        arg.c_str ());
          return (false);
        }
      }
      if (options.scan.empty () || options.out.empty ())
      {
        std::fprintf (stderr, "pcl_frontier_eval: error: --organized needs SCAN and --out DIR.\n");
        return (false);
      }
      return (true);
    }

    /** SCAN "shapes": write shapes.md into the output folder and print it. */
    int
    runShapes (const OrganizedOptions& options)
    {
      std::string text;
      if (!pcl_frontier::writeShapeConfidenceReport (options.ratio, options.threads, options.out,
                                                     text))
      {
        std::fprintf (stderr, "pcl_frontier_eval: error: cannot write '%s/shapes.md'.\n",
                      options.out.c_str ());
        return (1);
      }
      std::printf ("%s", text.c_str ());
      return (0);
    }

    /** Simulate ("sim:...") or read (a PCD file) the scan, PCL's own messages silenced; false
      * after one error line when it fails or the cloud is not organized. */
    bool
    loadOrganizedScan (const std::string& scan, pcl::PointCloud<pcl::PointXYZ>& cloud)
    {
      const pcl::console::VERBOSITY_LEVEL level = pcl::console::getVerbosityLevel ();
      pcl::console::setVerbosityLevel (pcl::console::L_ALWAYS);
      const bool simulated = scan.rfind ("sim:", 0) == 0;
      const bool loaded = simulated ? pcl_frontier::simulateScanSpec (scan, cloud)
                                    : pcl::io::loadPCDFile (scan, cloud) >= 0;
      pcl::console::setVerbosityLevel (level);
      if (!loaded && simulated)
        std::fprintf (stderr,
                      "pcl_frontier_eval: error: invalid simulated scan '%s' (use sim:SEED or "
                      "sim:FAMILY:SEED[:SENSOR]).\n",
                      scan.c_str ());
      else if (!loaded)
        std::fprintf (stderr, "pcl_frontier_eval: error: cannot read the PCD file '%s'.\n",
                      scan.c_str ());
      else if (cloud.height <= 1)
        std::fprintf (stderr,
                      "pcl_frontier_eval: error: '%s' is not an organized scan (height %u).\n",
                      scan.c_str (), cloud.height);
      return (loaded && cloud.height > 1);
    }

    /** Run OrganizedStudy on \a cloud with the options; false after one error line. */
    bool
    runStudy (const OrganizedOptions& options,
              const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud,
              pcl_frontier::OrganizedStudyResult& result)
    {
      pcl_frontier::OrganizedStudy study;
      study.setMinPointDistance (options.mpd);
      study.setRatio (options.ratio);
      study.setNumberOfThreads (options.threads);
      if (study.compute (cloud, result))
        return (true);
      std::fprintf (stderr, "pcl_frontier_eval: error: the study of '%s' failed.\n",
                    options.scan.c_str ());
      return (false);
    }

    /** Write the report (named after the scan's file name) and print its summary.md. */
    int
    writeAndPrint (const OrganizedOptions& options,
                   const pcl_frontier::OrganizedStudyResult& result)
    {
      const std::string name = std::filesystem::path (options.scan).filename ().string ();
      if (!pcl_frontier::writeOrganizedReport (result, name, options.out))
      {
        std::fprintf (stderr, "pcl_frontier_eval: error: cannot write the report into '%s'.\n",
                      options.out.c_str ());
        return (1);
      }
      std::ifstream summary (options.out + "/summary.md");
      std::printf ("%s", std::string ((std::istreambuf_iterator<char> (summary)),
                                      std::istreambuf_iterator<char> ())
                           .c_str ());
      return (0);
    }
  } // namespace

  int
  runOrganizedEvaluation (int argc, char** argv)
  {
    OrganizedOptions options;
    if (!parseOrganizedOptions (argc, argv, options))
      return (1);
    if (options.scan == "shapes")
      return (runShapes (options));
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud (new pcl::PointCloud<pcl::PointXYZ>);
    pcl_frontier::OrganizedStudyResult result;
    if (!loadOrganizedScan (options.scan, *cloud) || !runStudy (options, cloud, result))
      return (1);
    return (writeAndPrint (options, result));
  }
} // namespace pcl_frontier_cli
