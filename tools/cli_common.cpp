/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "cli_common.h"
#include <pcl_frontier/io/pcd_reader.h>

#include <pcl_frontier/filters/neighbour_count_filter.h>
#include <pcl_frontier/filters/plane_distance_filter.h>
#include <pcl_frontier/filters/plane_projection_filter.h>
#include <pcl_frontier/search/cell_hash.h>

#include <pcl/conversions.h>
#include <pcl/console/parse.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <cmath>
#include <limits>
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
    char* end = nullptr;
    errno = 0;
    const double parsed = std::strtod (text, &end);
    if (end == text || *end != '\0' || errno == ERANGE)
    {
      fail ("option %s: '%s' is not a number.", name, text);
      return (false);
    }
    value = parsed;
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
        !parseNumber (argc, argv, "-threads", threads))
      return (false);
    if (!(threads >= 0.0 && threads <= 1024.0) || threads != static_cast<unsigned int> (threads))
    {
      fail ("option -threads: %g is not a thread count (0 = all cores).", threads);
      return (false);
    }
    options.threads = static_cast<unsigned int> (threads);
    pcl::console::parse_argument (argc, argv, "-filter", options.filter_names);
    pcl::console::parse_argument (argc, argv, "-search", options.search);
    if (options.search != "cell_hash" && options.search != "kdtree")
    {
      fail ("option -search: '%s' is not a search (cell_hash or kdtree).", options.search.c_str ());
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
    print_info ("     -filter NAME        = false-positive filter: none, count, plane_distance or "
                "plane_projection; a comma-separated list chains them (default: ");
    print_value ("%s", default_filter);
    print_info (")\n");
    print_info ("     -count_thresh N     = count filter: largest neighbour count of a frontier "
                "(default: pi LNR^2 / (2 MPD^2) = ");
    print_value ("%.2f", M_PI * defaults.radius * defaults.radius /
                           (2 * defaults.min_point_distance * defaults.min_point_distance));
    print_info (" at the defaults)\n");
    print_info ("     -plane_dist X       = plane_distance filter: largest distance of P_t from "
                "its fitted plane in metres (default: ");
    print_value ("0.05");
    print_info (")\n");
    print_info ("     -projected_thresh X = plane_projection filter: threshold on the projected "
                "score (default: ");
    print_value ("0.2");
    print_info (")\n");
    print_info ("     -threads N          = OpenMP threads, 0 = all cores (default: ");
    print_value ("0");
    print_info (")\n");
    print_info (
      "     -search S           = neighbour search: cell_hash or kdtree (PCL's KdTreeFLANN), "
      "identical results (default: ");
    print_value ("cell_hash");
    print_info (")\n");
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
    if (options.search == "kdtree")
      detector.setSearchMethod (pcl::make_shared<pcl::search::KdTree<Point> > (false));
    else
      detector.setSearchMethod (pcl::make_shared<pcl_frontier::search::CellHash<Point> > (
        pcl_frontier::search::kBlockCellSizeInRadii * options.parameters.radius));
    detector.setFalsePositiveFilters ({});
    std::stringstream names (options.filter_names);
    std::string name;
    while (std::getline (names, name, ','))
    {
      if (name == "none")
        continue;
      if (name == "count")
      {
        auto filter = pcl::make_shared<pcl_frontier::NeighbourCountFilter<Point> > ();
        filter->setCountThreshold (options.count_threshold);
        detector.addFalsePositiveFilter (filter);
      }
      else if (name == "plane_distance")
      {
        auto filter = pcl::make_shared<pcl_frontier::PlaneDistanceFilter<Point> > ();
        filter->setPlaneDistanceThreshold (options.plane_distance_threshold);
        detector.addFalsePositiveFilter (filter);
      }
      else if (name == "plane_projection")
      {
        auto filter = pcl::make_shared<pcl_frontier::PlaneProjectionFilter<Point> > ();
        filter->setProjectedThreshold (options.projected_threshold);
        detector.addFalsePositiveFilter (filter);
      }
      else
      {
        fail (
          "option -filter: unknown filter '%s' (none, count, plane_distance, plane_projection).",
          name.c_str ());
        return (false);
      }
    }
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
  prepareDetection (const std::string& file, const DetectionOptions& options, LoadedCloud& input,
                    pcl_frontier::FrontierDetection<pcl::PointXYZ>& detector)
  {
    if (!pcl_frontier_cli::loadCloud (file, input) || !configureDetector (options, detector))
      return (false);
    detector.setInputCloud (input.xyz);
    return (detector.checkParameters ());
  }

  bool
  saveText (const std::string& file, const std::string& text)
  {
    return (succeeded (pcl_frontier::io::saveText (file, text)));
  }
} // namespace pcl_frontier_cli
