/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "cli_common.h"
#include <pcl_frontier/io/pcd_reader.h>

#include <pcl_frontier/filters/filter_chain.h>
#include <pcl_frontier/search/cell_hash.h>

#include <pcl_frontier/common/point_spacing.h>

#include <pcl/common/common.h>
#include <pcl/conversions.h>
#include <pcl/console/parse.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdint>
#include <cerrno>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <cmath>
#include <limits>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace pcl_frontier_cli
{

  void
  fail (const char* format, ...)
  {
    std::va_list args;
    va_start (args, format);
    std::fputs ("Error: ", stderr);
    std::vfprintf (stderr, format, args);
    std::fputc ('\n', stderr);
    va_end (args);
  }

  std::vector<std::string>
  positionalArguments (int argc, char** argv)
  {
    std::vector<std::string> positional;
    for (int i = 1; i < argc; ++i)
    {
      const std::string arg = argv[i];
      if (arg == "-h" || arg == "--help")
        continue;
      if (arg.size () > 1 && arg[0] == '-' && !std::isdigit (static_cast<unsigned char> (arg[1])) &&
          arg[1] != '.')
      {
        ++i; // the option's value
        continue;
      }
      positional.push_back (arg);
    }
    return (positional);
  }

  bool
  parseNumber (int argc, char** argv, const char* name, double& value)
  {
    const int index = pcl::console::find_argument (argc, argv, name);
    if (index < 0)
      return (true);
    if (index + 1 >= argc)
    {
      fail ("option %s needs a value.", name);
      return (false);
    }
    const char* text = argv[index + 1];
    const pcl_frontier::parse::NumberText read = pcl_frontier::parse::readNumber (text, value);
    if (read != pcl_frontier::parse::NumberText::Finite &&
        read != pcl_frontier::parse::NumberText::NotFinite)
    {
      fail ("option %s: '%s' is not a number.", name, text);
      return (false);
    }
    return (true);
  }

  bool
  parseDetectionOptions (int argc, char** argv, DetectionOptions& options)
  {
    double threads = options.threads;
    if (!parseNumber (argc, argv, "-radius", options.parameters.radius) ||
        !parseNumber (argc, argv, "-mpd", options.parameters.min_point_distance) ||
        !parseNumber (argc, argv, "-thresh", options.parameters.threshold) ||
        !parseNumber (argc, argv, "-count_thresh", options.count_threshold) ||
        !parseNumber (argc, argv, "-plane_dist", options.plane_distance_threshold) ||
        !parseNumber (argc, argv, "-projected_thresh", options.projected_threshold) ||
        !parseNumber (argc, argv, "-threads", threads) ||
        !parseNumber (argc, argv, "-voxel", options.voxel_leaf) ||
        !parseNumber (argc, argv, "-score_thresh", options.score_threshold))
      return (false);
    if (pcl::console::find_argument (argc, argv, "-voxel") >= 0 &&
        !(options.voxel_leaf > 0.0 && std::isfinite (options.voxel_leaf)))
    {
      fail ("option -voxel: leaf size %g m must be positive and finite.", options.voxel_leaf);
      return (false);
    }
    if (!(threads >= 0.0 && threads <= 1024.0) || threads != static_cast<unsigned int> (threads))
    {
      fail ("option -threads: %g is not a thread count (0 = all cores).", threads);
      return (false);
    }
    options.threads = static_cast<unsigned int> (threads);
    pcl::console::parse_argument (argc, argv, "-filter", options.filter_names);
    using pcl_frontier::parse::enumFromName;
    using pcl_frontier::parse::enumName;
    using pcl_frontier::parse::enumNames;
    std::string search = enumName (kSearchNames, options.search);
    pcl::console::parse_argument (argc, argv, "-search", search);
    if (!enumFromName (kSearchNames, search, options.search))
    {
      fail ("option -search: '%s' is not a search (%s).", search.c_str (),
            enumNames (kSearchNames).c_str ());
      return (false);
    }
    std::string score = enumName (pcl_frontier::kFrontierDecisionNames, options.score);
    pcl::console::parse_argument (argc, argv, "-score", score);
    if (!enumFromName (pcl_frontier::kFrontierDecisionNames, score, options.score))
    {
      fail ("option -score: '%s' is not a score (%s).", score.c_str (),
            enumNames (pcl_frontier::kFrontierDecisionNames).c_str ());
      return (false);
    }
    return (true);
  }

  void
  printDetectionSettings (const DetectionOptions& options)
  {
    using namespace pcl::console;
    print_info (" (filter: ");
    print_value ("%s", options.filter_names.c_str ());
    print_info (", LNR ");
    print_value ("%g", options.parameters.radius);
    print_info (" m, MPD ");
    print_value ("%g", options.parameters.min_point_distance);
    print_info (" m, T ");
    print_value ("%g", options.parameters.threshold);
    if (options.score != pcl_frontier::FrontierDecision::PlainScore)
    {
      print_info (", score ");
      print_value (
        "%s > %g",
        pcl_frontier::parse::enumName (pcl_frontier::kFrontierDecisionNames, options.score),
        options.score_threshold);
    }
    if (options.voxel_leaf > 0.0)
    {
      print_info (", voxelised at ");
      print_value ("%g", options.voxel_leaf);
      print_info (" m");
    }
  }

  void
  printDetectionOptionsHelp (const char* default_filter)
  {
    using namespace pcl::console;
    const pcl_frontier::FrontierParameters defaults;
    print_info ("     -radius X           = local neighbourhood radius LNR in metres (default: ");
    print_value ("%g", defaults.radius);
    print_info (")\n");
    print_info (
      "     -mpd X              = minimal point distance MPD of the map in metres (default: ");
    print_value ("%g", defaults.min_point_distance);
    print_info (")\n");
    print_info ("     -thresh X           = score threshold T in (0, 1) (default: ");
    print_value ("%g", defaults.threshold);
    print_info (")\n");
    print_info (
      "     -score NAME         = the deciding score: plain (||P_t - P_m|| / LNR > T, the "
      "method's original) or confidence (frontierConfidence() > -score_thresh; "
      "doc/real_scans.md) (default: ");
    print_value ("%s", pcl_frontier::parse::enumName (pcl_frontier::kFrontierDecisionNames,
                                                      DetectionOptions ().score));
    print_info (")\n");
    print_info ("     -score_thresh X     = threshold of the confidence score (default: ");
    print_value ("%g", DetectionOptions ().score_threshold);
    print_info (")\n");
    print_info ("     -filter NAME        = false-positive filter: none, count, plane_distance, "
                "plane_projection or hole; a comma-separated list chains them (default: ");
    print_value ("%s", default_filter);
    print_info (")\n");
    print_info ("     -count_thresh N     = count filter: largest neighbour count of a frontier "
                "(default: pi LNR^2 / (2 MPD^2) = ");
    print_value ("%.2f", M_PI * defaults.radius * defaults.radius /
                           (2 * defaults.min_point_distance * defaults.min_point_distance));
    print_info (" at the defaults)\n");
    print_info ("     -plane_dist X       = plane_distance filter: largest distance of P_t from "
                "its fitted plane in metres (default: ");
    print_value ("%g", DetectionOptions ().plane_distance_threshold);
    print_info (")\n");
    print_info ("     -projected_thresh X = plane_projection filter: threshold on the projected "
                "score (default: ");
    print_value ("%g", DetectionOptions ().projected_threshold);
    print_info (")\n");
    print_info ("     -threads N          = OpenMP threads, 0 = all cores (default: ");
    print_value ("0");
    print_info (")\n");
    print_info (
      "     -search S           = neighbour search: cell_hash or kdtree (PCL's KdTreeFLANN), "
      "identical results (default: ");
    print_value ("%s", pcl_frontier::parse::enumName (kSearchNames, DetectionOptions ().search));
    print_info (")\n");
    print_info ("     -voxel LEAF         = thin the input with pcl::VoxelGrid at LEAF metres "
                "before detection (e.g. the MPD, for a scan denser than the map the method "
                "expects); the outputs then hold the voxel centroids' x y z, not the input's "
                "points (default: off)\n");
  }

  bool
  configureDetector (const DetectionOptions& options,
                     pcl_frontier::FrontierDetection<pcl::PointXYZ>& detector)
  {
    using Point = pcl::PointXYZ;
    detector.setMinPointDistance (options.parameters.min_point_distance);
    detector.setRadiusSearch (options.parameters.radius);
    detector.setThreshold (options.parameters.threshold);
    detector.setNumberOfThreads (options.threads);
    if (options.score == pcl_frontier::FrontierDecision::PlainScore)
      detector.setDecision (options.score);
    else
      detector.setDecision (options.score, options.score_threshold);
    if (options.search == SearchKind::KdTree)
      detector.setSearchMethod (pcl::make_shared<pcl::search::KdTree<Point> > (false));
    else
      detector.setSearchMethod (pcl::make_shared<pcl_frontier::search::CellHash<Point> > (
        pcl_frontier::search::kBlockCellSizeInRadii * options.parameters.radius));
    pcl_frontier::FilterChainThresholds thresholds;
    thresholds.count_threshold = options.count_threshold;
    thresholds.plane_distance_threshold = options.plane_distance_threshold;
    thresholds.projected_threshold = options.projected_threshold;
    std::vector<pcl_frontier::FrontierFilter<Point>::Ptr> filters;
    const std::string error = pcl_frontier::makeFalsePositiveFilters<Point> (
      pcl_frontier::splitFilterChain (options.filter_names), filters, thresholds);
    if (!error.empty ())
    {
      fail ("option -filter: %s.", error.c_str ());
      return (false);
    }
    detector.setFalsePositiveFilters (filters);
    return (true);
  }

  namespace
  {
    bool
    succeeded (const std::string& error)
    {
      if (!error.empty ())
        fail ("%s", error.c_str ());
      return (error.empty ());
    }
  } // namespace

  bool
  loadCloud (const std::string& file, LoadedCloud& cloud)
  {
    return (succeeded (pcl_frontier::io::loadCloud (file, cloud)));
  }

  bool
  saveCloud (const std::string& file, const pcl::PCLPointCloud2& blob, const LoadedCloud& frame)
  {
    return (succeeded (pcl_frontier::io::saveCloud (file, blob, frame)));
  }

  bool
  voxelise (double leaf, LoadedCloud& cloud)
  {
    pcl::PointXYZ lo, hi;
    pcl::getMinMax3D (*cloud.xyz, lo, hi);
    // pcl::VoxelGrid returns its input unchanged (with a warning) above 2^31 voxels.
    double voxels = 1.0;
    for (int axis = 0; axis < 3; ++axis)
      voxels *= std::floor ((static_cast<double> (hi.data[axis]) - lo.data[axis]) / leaf) + 1.0;
    if (lo.x <= hi.x && !(voxels < static_cast<double> (std::numeric_limits<std::int32_t>::max ())))
    {
      fail ("option -voxel: leaf size %g m is too small for the cloud's extent (%g x %g x %g m, "
            "%.3g voxels; pcl::VoxelGrid takes at most 2^31).",
            leaf, hi.x - lo.x, hi.y - lo.y, hi.z - lo.z, voxels);
      return (false);
    }
    pcl::PointCloud<pcl::PointXYZ>::Ptr thinned (new pcl::PointCloud<pcl::PointXYZ>);
    pcl::VoxelGrid<pcl::PointXYZ> grid;
    const auto f = static_cast<float> (leaf);
    grid.setLeafSize (f, f, f);
    grid.setInputCloud (cloud.xyz);
    grid.filter (*thinned);
    // x y z in the file's own type: float, or double shifted back by the local origin.
    const bool doubles = cloud.blob.fields[pcl::getFieldIndex (cloud.blob, "x")].datatype ==
                         pcl::PCLPointField::FLOAT64;
    const std::uint32_t size = doubles ? 8 : 4;
    pcl::PCLPointCloud2 blob;
    blob.header = cloud.blob.header;
    blob.width = static_cast<std::uint32_t> (thinned->size ());
    blob.height = 1;
    blob.is_dense = true;
    const char* names[3] = {"x", "y", "z"};
    for (std::uint32_t axis = 0; axis < 3; ++axis)
    {
      pcl::PCLPointField field;
      field.name = names[axis];
      field.offset = axis * size;
      field.datatype = doubles ? pcl::PCLPointField::FLOAT64 : pcl::PCLPointField::FLOAT32;
      field.count = 1;
      blob.fields.push_back (field);
    }
    blob.point_step = 3 * size;
    blob.row_step = blob.point_step * blob.width;
    blob.data.resize (static_cast<std::size_t> (blob.row_step));
    for (std::size_t i = 0; i < thinned->size (); ++i)
      for (int axis = 0; axis < 3; ++axis)
      {
        std::uint8_t* at = &blob.data[i * blob.point_step + static_cast<std::size_t> (axis) * size];
        const float value = (*thinned)[i].data[axis];
        if (doubles)
        {
          const double shifted = static_cast<double> (value) + cloud.local_origin[axis];
          std::memcpy (at, &shifted, sizeof (shifted));
        }
        else
          std::memcpy (at, &value, sizeof (value));
      }
    cloud.blob = std::move (blob);
    cloud.xyz = thinned;
    return (true);
  }

  void
  warnIfUnfitData (const DetectionOptions& options,
                   pcl_frontier::FrontierDetection<pcl::PointXYZ>& detector)
  {
    detector.setWarnOnUnfitData (false);
    const auto search = detector.getSearchMethod ();
    const auto cloud = detector.getInputCloud ();
    if (!search || !cloud)
      return;
    if (search->getInputCloud () != cloud)
      search->setInputCloud (cloud);
    const pcl_frontier::PointSpacing spacing =
      pcl_frontier::estimatePointSpacing (*cloud, *search, options.parameters.radius);
    pcl_frontier::DataFitFixes fixes;
    fixes.voxel = "-voxel";
    fixes.voxel_note = " (the outputs then hold the voxel centroids, not the input's points)";
    fixes.mpd = "-mpd";
    fixes.radius = "-radius";
    const std::string warning = pcl_frontier::describeDataFit (
      spacing, options.parameters.min_point_distance, options.parameters.radius, fixes);
    if (!warning.empty ())
      std::fprintf (stderr, "Warning: %s\n", warning.c_str ());
  }

  bool
  prepareDetection (const std::string& file, const DetectionOptions& options, LoadedCloud& input,
                    pcl_frontier::FrontierDetection<pcl::PointXYZ>& detector)
  {
    if (!pcl_frontier_cli::loadCloud (file, input) ||
        (options.voxel_leaf > 0.0 && !voxelise (options.voxel_leaf, input)) ||
        !configureDetector (options, detector))
      return (false);
    detector.setInputCloud (input.xyz);
    if (!detector.checkParameters ())
      return (false);
    warnIfUnfitData (options, detector);
    return (true);
  }

  Progress::Progress (std::string what)
  {
    thread_ = std::thread (
      [this, what]
      {
        const auto start = std::chrono::steady_clock::now ();
        std::unique_lock<std::mutex> lock (mutex_);
        auto next = start + std::chrono::seconds (3);
        while (!done_signal_.wait_until (lock, next,
                                         [this]
                                         {
                                           return (done_);
                                         }))
        {
          const double seconds =
            std::chrono::duration<double> (std::chrono::steady_clock::now () - start).count ();
          std::fprintf (stderr, "... %s: %.0f s so far\n", what.c_str (), seconds);
          next += std::chrono::seconds (next == start + std::chrono::seconds (3) ? 7 : 10);
        }
      });
  }

  Progress::~Progress ()
  {
    {
      std::lock_guard<std::mutex> lock (mutex_);
      done_ = true;
    }
    done_signal_.notify_one ();
    thread_.join ();
  }

  bool
  saveText (const std::string& file, const std::string& text)
  {
    return (succeeded (pcl_frontier::io::saveText (file, text)));
  }

  std::string
  formatNumber (double value)
  {
    if (std::isnan (value))
      return ("nan");
    char text[64];
    std::snprintf (text, sizeof (text), "%.6g", value);
    return (text);
  }

  bool
  gnuplotPng (const std::string& dir, const std::string& target, const std::string& size,
              const std::string& data, const std::string& plot)
  {
    const std::string name = std::filesystem::path (target).filename ().string ();
    const std::string data_file = dir + "/." + name + ".dat", script = dir + "/." + name + ".gp";
    const std::string temporary = dir + "/." + name + ".tmp";
    {
      std::ofstream out (data_file);
      out << data;
      std::ofstream gp (script);
      gp << "set terminal pngcairo size " << size << " font ',14'\n"
         << "set output '" << temporary << "'\n"
         << "DATA = '" << data_file << "'\n"
         << plot;
      if (!out || !gp)
        return (false);
    }
    const std::string command = "gnuplot '" + script + "' > /dev/null 2>&1";
    const bool ok = std::system (command.c_str ()) == 0 && std::filesystem::exists (temporary);
    std::error_code error;
    if (ok)
      std::filesystem::rename (temporary, target, error);
    std::filesystem::remove (temporary, error);
    std::filesystem::remove (data_file, error);
    std::filesystem::remove (script, error);
    return (ok && std::filesystem::exists (target));
  }

  bool
  number (const OptionMap& options, const std::string& name, double& value)
  {
    const auto it = options.find (name);
    if (it == options.end ())
      return (true);
    if (!pcl_frontier::parse::parseNumber (it->second, value))
    {
      fail ("option %s needs a number, got '%s'.", name.c_str (), it->second.c_str ());
      return (false);
    }
    return (true);
  }

  bool
  integer (const OptionMap& options, const std::string& name, double low, double high,
           double& value)
  {
    if (!options.count (name))
      return (true);
    if (!number (options, name, value))
      return (false);
    if (value != std::floor (value) || value < low || value > high)
    {
      fail ("option %s needs a whole number in [%g, %g], got %g.", name.c_str (), low, high, value);
      return (false);
    }
    return (true);
  }
} // namespace pcl_frontier_cli
