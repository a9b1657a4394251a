/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "eval_pair.h"

#include "cli_common.h"

#include <pcl_frontier/common/parse.h>
#include <pcl_frontier/evaluation/two_view_report.h>
#include <pcl_frontier/evaluation/two_view_study.h>

#include <pcl/common/point_tests.h>
#include <pcl/console/print.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace pcl_frontier_cli
{
  namespace
  {
    /** The options of --pair; the study's own defaults where absent. */
    struct PairOptions
    {
        std::string map, second, out;
        double mpd = pcl_frontier::FrontierDefaults::min_point_distance;
        double ratio = pcl_frontier::FrontierDefaults::radius /
                       pcl_frontier::FrontierDefaults::min_point_distance;
        double range_min = 0.0, range_max = std::numeric_limits<double>::infinity ();
        unsigned int threads = 0;
        Eigen::Matrix4f guess = Eigen::Matrix4f::Identity ();
    };

    /** --guess: "x,y,z,yaw" (metres, degrees) or the 16 numbers of a 4 x 4 matrix, row by
      * row. */
    bool
    parseGuess (const std::string& text, Eigen::Matrix4f& guess)
    {
      std::vector<double> values;
      if (!pcl_frontier::parse::parseNumberList (text, values) ||
          (values.size () != 4 && values.size () != 16))
      {
        fail ("option --guess: '%s' is not x,y,z,yaw (metres, degrees) or 16 numbers of a 4 x 4 "
              "matrix.",
              text.c_str ());
        return (false);
      }
      if (values.size () == 16)
      {
        for (int k = 0; k < 16; ++k)
          guess (k / 4, k % 4) = static_cast<float> (values[k]);
        return (true);
      }
      Eigen::Affine3f pose = Eigen::Affine3f::Identity ();
      pose.translation () = Eigen::Vector3f (values[0], values[1], values[2]);
      pose.rotate (Eigen::AngleAxisf (static_cast<float> (values[3] * M_PI / 180.0),
                                      Eigen::Vector3f::UnitZ ()));
      guess = pose.matrix ();
      return (true);
    }

    /** Read one "--name value" option with a number; false after one error line. */
    bool
    parseNumberOption (const std::string& name, const std::string& value, PairOptions& options)
    {
      double number = 0.0;
      const bool parsed = pcl_frontier::parse::parseNumber (value, number);
      const bool valid = parsed && (name == "--mpd"       ? number > 0.0
                                    : name == "--ratio"   ? number > 1.5
                                    : name == "--threads" ? number >= 0.0 && number <= 1024.0 &&
                                                              number == std::floor (number)
                                                          : number >= 0.0);
      if (!valid)
      {
        fail ("option %s: '%s' is not %s.", name.c_str (), value.c_str (),
              name == "--mpd"       ? "a positive number of metres"
              : name == "--ratio"   ? "a number above 1.5 (LNR / MPD)"
              : name == "--threads" ? "a thread count (0 = all cores)"
                                    : "a range in metres (0 or more)");
        return (false);
      }
      if (name == "--threads")
        options.threads = static_cast<unsigned int> (number);
      else
        (name == "--mpd"         ? options.mpd
         : name == "--ratio"     ? options.ratio
         : name == "--range-min" ? options.range_min
                                 : options.range_max) = number;
      return (true);
    }

    /** Read argv into \a options; false after one error line. */
    bool
    parsePairOptions (int argc, char** argv, PairOptions& options)
    {
      for (int i = 1; i < argc; ++i)
      {
        const std::string arg = argv[i];
        const int values = arg == "--pair" ? 2 : 1;
        const bool missing =
          i + values >= argc || (values == 2 && std::string (argv[i + 2]).rfind ("--", 0) == 0);
        if (missing)
        {
          fail ("option %s needs %s.", arg.c_str (), values == 2 ? "two PCD files" : "a value");
          return (false);
        }
        const std::string value = argv[++i];
        if (arg == "--pair")
        {
          options.map = value;
          options.second = argv[++i];
        }
        else if (arg == "--out")
          options.out = value;
        else if (arg == "--guess")
        {
          if (!parseGuess (value, options.guess))
            return (false);
        }
        else if (arg == "--mpd" || arg == "--ratio" || arg == "--threads" || arg == "--range-min" ||
                 arg == "--range-max")
        {
          if (!parseNumberOption (arg, value, options))
            return (false);
        }
        else
        {
          fail ("unknown option '%s' with --pair (use --pair A.pcd B.pcd [--guess x,y,z,yaw] "
                "[--mpd M] [--ratio r] [--range-min M] [--range-max M] [--threads N] "
                "[--out DIR]).",
                arg.c_str ());
          return (false);
        }
      }
      if (!(options.range_max > options.range_min))
      {
        fail ("options --range-min %g and --range-max %g: the maximum must exceed the minimum.",
              options.range_min, options.range_max);
        return (false);
      }
      return (true);
    }

    /** Load \a file as a view; false after one error line when it cannot be read or holds no
      * finite point. The sensor origin (VIEWPOINT) is kept for the range limits. */
    bool
    loadView (const std::string& file, pcl::PointCloud<pcl::PointXYZ>::Ptr& cloud)
    {
      LoadedCloud loaded;
      if (!pcl_frontier_cli::loadCloud (file, loaded))
        return (false);
      std::size_t finite = 0;
      for (const auto& p : *loaded.xyz)
        finite += pcl::isXYZFinite (p);
      if (finite == 0)
      {
        fail ("'%s' holds no finite point (%zu points).", file.c_str (), loaded.xyz->size ());
        return (false);
      }
      cloud = loaded.xyz;
      cloud->sensor_origin_ =
        loaded.origin - Eigen::Vector4f (static_cast<float> (loaded.local_origin.x ()),
                                         static_cast<float> (loaded.local_origin.y ()),
                                         static_cast<float> (loaded.local_origin.z ()), 0.0f);
      return (true);
    }

    /** The one error line of a failed study, from what \a result holds. */
    void
    reportFailure (const PairOptions& options, const pcl_frontier::TwoViewStudyResult& result)
    {
      const pcl_frontier::TwoViewRegistration& reg = result.registration;
      if (reg.points == 0)
        fail ("no finite point of '%s' or '%s' within the range limits %g to %g m, or the extent "
              "is too large for MPD %g m.",
              options.map.c_str (), options.second.c_str (), options.range_min, options.range_max,
              options.mpd);
      else if (!(reg.rmse <= 0.5 * options.mpd))
        fail ("registration of '%s' into '%s' refused: RMSE %g m over %zu inliers (fitness %.3f) "
              "exceeds MPD / 2 = %g m; give --guess near the true pose.",
              options.second.c_str (), options.map.c_str (), reg.rmse, reg.inliers, reg.fitness,
              0.5 * options.mpd);
      else
        fail ("the two-view truth of '%s' has %zu frontier and %zu non-frontier points: both are "
              "needed.",
              options.map.c_str (),
              result.counts.count[static_cast<int> (pcl_frontier::TwoViewClass::Frontier)],
              result.counts.count[static_cast<int> (pcl_frontier::TwoViewClass::Covered)] +
                result.counts.count[static_cast<int> (pcl_frontier::TwoViewClass::PhysicalEdge)]);
    }
  } // namespace

  int
  runPairEvaluation (int argc, char** argv)
  {
    PairOptions options;
    if (!parsePairOptions (argc, argv, options))
      return (1);
    pcl::PointCloud<pcl::PointXYZ>::Ptr map, second;
    if (!loadView (options.map, map) || !loadView (options.second, second))
      return (1);
    pcl_frontier::TwoViewStudy study;
    study.setMinPointDistance (options.mpd);
    study.setRatio (options.ratio);
    study.setNumberOfThreads (options.threads);
    study.setInitialGuess (options.guess);
    study.setRangeLimits (options.range_min, options.range_max);
    pcl_frontier::TwoViewStudyResult result;
    // PCL's own messages (the registration's, the library's error) give way to one line here.
    const pcl::console::VERBOSITY_LEVEL level = pcl::console::getVerbosityLevel ();
    pcl::console::setVerbosityLevel (pcl::console::L_ALWAYS);
    bool computed = false;
    {
      const Progress progress ("evaluating the pair");
      computed = study.compute (map, second, result);
    }
    pcl::console::setVerbosityLevel (level);
    if (!computed)
    {
      reportFailure (options, result);
      return (1);
    }
    const std::string summary = pcl_frontier::twoViewSummary (result, options.map, options.second);
    if (!options.out.empty ())
    {
      if (!pcl_frontier::writeTwoViewReport (result, summary, options.out))
      {
        fail ("cannot write the report into '%s'.", options.out.c_str ());
        return (1);
      }
    }
    std::printf ("%s", summary.c_str ());
    if (!options.out.empty ())
      std::printf ("\nWrote %s/summary.md, table.csv, labelled.pcd, classified.png.\n",
                   options.out.c_str ());
    return (0);
  }
} // namespace pcl_frontier_cli
