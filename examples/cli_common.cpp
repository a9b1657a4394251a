/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "cli_common.h"

#include <pcl_frontier/neighbour_count_filter.h>
#include <pcl_frontier/plane_distance_filter.h>
#include <pcl_frontier/plane_projection_filter.h>

#include <pcl/conversions.h>
#include <pcl/console/parse.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>

#include <cctype>
#include <cerrno>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace pcl_frontier_cli
{
namespace
{
  /** Silences PCL's own console messages for its lifetime: the CLI says what went wrong itself,
    * in one line. */
  class QuietPcl
  {
    public:
      QuietPcl () : level_ (pcl::console::getVerbosityLevel ())
      {
        pcl::console::setVerbosityLevel (pcl::console::L_ALWAYS);
      }
      ~QuietPcl ()
      {
        pcl::console::setVerbosityLevel (level_);
      }
    private:
      pcl::console::VERBOSITY_LEVEL level_;
  };

  std::string
  temporaryName (const std::string& file)
  {
    return (file + ".tmp" + std::to_string (static_cast<long> (::getpid ())));
  }

  bool
  commit (const std::string& temporary, const std::string& file)
  {
    if (std::rename (temporary.c_str (), file.c_str ()) != 0)
    {
      const int error = errno;
      std::remove (temporary.c_str ());
      fail ("cannot write '%s': %s", file.c_str (), std::strerror (error));
      return (false);
    }
    return (true);
  }
} // namespace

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
  return (true);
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
      fail ("option -filter: unknown filter '%s' (none, count, plane_distance, plane_projection).",
            name.c_str ());
      return (false);
    }
  }
  return (true);
}

bool
loadCloud (const std::string& file, LoadedCloud& cloud)
{
  struct stat info;
  if (::stat (file.c_str (), &info) != 0)
  {
    fail ("cannot read '%s': %s", file.c_str (), std::strerror (errno));
    return (false);
  }
  if (!S_ISREG (info.st_mode))
  {
    fail ("cannot read '%s': not a regular file.", file.c_str ());
    return (false);
  }
  if (info.st_size == 0)
  {
    fail ("cannot read '%s': the file is empty.", file.c_str ());
    return (false);
  }
  {
    QuietPcl quiet;
    pcl::PCDReader reader;
    int version = 0;
    int result = -1;
    try
    {
      result = reader.read (file, cloud.blob, cloud.origin, cloud.orientation, version);
    }
    catch (const std::exception& e)
    {
      fail ("cannot read '%s': %s", file.c_str (), e.what ());
      return (false);
    }
    if (result < 0)
    {
      fail ("cannot read '%s': not a valid PCD file, or truncated.", file.c_str ());
      return (false);
    }
  }
  const std::size_t expected =
      static_cast<std::size_t> (cloud.blob.width) * cloud.blob.height * cloud.blob.point_step;
  if (cloud.blob.data.size () != expected)
  {
    fail ("cannot read '%s': it holds %zu bytes of points where its header announces %zu.",
          file.c_str (), cloud.blob.data.size (), expected);
    return (false);
  }
  for (const char* axis : {"x", "y", "z"})
  {
    const int index = pcl::getFieldIndex (cloud.blob, axis);
    if (index < 0)
    {
      fail ("'%s' has no %s field: a map needs x y z.", file.c_str (), axis);
      return (false);
    }
    const auto& field = cloud.blob.fields[index];
    if (field.datatype != pcl::PCLPointField::FLOAT32 || field.count != 1)
    {
      fail ("'%s': field %s must be a single float (SIZE 4 TYPE F).", file.c_str (), axis);
      return (false);
    }
  }
  cloud.xyz.reset (new pcl::PointCloud<pcl::PointXYZ>);
  pcl::fromPCLPointCloud2 (cloud.blob, *cloud.xyz);
  return (true);
}

bool
saveCloud (const std::string& file, const pcl::PCLPointCloud2& blob, const LoadedCloud& frame)
{
  const std::string temporary = temporaryName (file);
  int result = -1;
  {
    QuietPcl quiet;
    pcl::PCDWriter writer;
    try
    {
      result = writer.writeBinary (temporary, blob, frame.origin, frame.orientation);
    }
    catch (const std::exception&)
    {
      result = -1;
    }
  }
  if (result != 0)
  {
    std::remove (temporary.c_str ());
    fail ("cannot write '%s'.", file.c_str ());
    return (false);
  }
  return (commit (temporary, file));
}

bool
saveText (const std::string& file, const std::string& text)
{
  const std::string temporary = temporaryName (file);
  {
    std::ofstream out (temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.close ();
    if (!out)
    {
      std::remove (temporary.c_str ());
      fail ("cannot write '%s'.", file.c_str ());
      return (false);
    }
  }
  return (commit (temporary, file));
}
} // namespace pcl_frontier_cli
