/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "cli_common.h"
#include "pcd_reader.h"

#include <pcl_frontier/neighbour_count_filter.h>
#include <pcl_frontier/plane_distance_filter.h>
#include <pcl_frontier/plane_projection_filter.h>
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
  pcl::console::parse_argument (argc, argv, "-search", options.search);
  if (options.search != "cell_hash" && options.search != "kdtree")
  {
    fail ("option -search: '%s' is not a search (cell_hash or kdtree).", options.search.c_str ());
    return (false);
  }
  return (true);
}

void
printDetectionOptionsHelp (const char* default_filter)
{
  using namespace pcl::console;
  const pcl_frontier::FrontierParameters defaults;
    print_info ("     -radius X           = local neighbourhood radius LNR in metres (default: ");
    print_value ("%g", defaults.radius); print_info (")\n");
    print_info ("     -mpd X              = minimal point distance MPD of the map in metres (default: ");
    print_value ("%g", defaults.min_point_distance); print_info (")\n");
    print_info ("     -thresh X           = score threshold T in (0, 1) (default: ");
    print_value ("%g", defaults.threshold); print_info (")\n");
    print_info ("     -filter NAME        = false-positive filter: none, count, plane_distance or "
                "plane_projection; a comma-separated list chains them (default: ");
    print_value ("%s", default_filter); print_info (")\n");
    print_info ("     -count_thresh N     = count filter: largest neighbour count of a frontier "
                "(default: pi LNR^2 / (2 MPD^2) = ");
    print_value ("%.2f", M_PI * defaults.radius * defaults.radius /
                             (2 * defaults.min_point_distance * defaults.min_point_distance));
    print_info (" at the defaults)\n");
    print_info ("     -plane_dist X       = plane_distance filter: largest distance of P_t from "
                "its fitted plane in metres (default: ");
    print_value ("0.05"); print_info (")\n");
    print_info ("     -projected_thresh X = plane_projection filter: threshold on the projected "
                "score (default: ");
    print_value ("0.2"); print_info (")\n");
    print_info ("     -threads N          = OpenMP threads, 0 = all cores (default: ");
    print_value ("0"); print_info (")\n");
    print_info ("     -search S           = neighbour search: cell_hash or kdtree (PCL's KdTreeFLANN), "
                "identical results (default: ");
    print_value ("cell_hash"); print_info (")\n");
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
    detector.setSearchMethod (
        pcl::make_shared<pcl_frontier::search::CellHash<Point> > (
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
  const std::string problem = readPcdFile (file, cloud.blob, cloud.origin, cloud.orientation);
  if (!problem.empty ())
  {
    fail ("cannot read '%s': not a valid PCD file: %s.", file.c_str (), problem.c_str ());
    return (false);
  }
  int offsets[3];
  bool is_double = false;
  for (int axis = 0; axis < 3; ++axis)
  {
    const char* name = axis == 0 ? "x" : (axis == 1 ? "y" : "z");
    const int index = pcl::getFieldIndex (cloud.blob, name);
    if (index < 0)
    {
      fail ("'%s' has no %s field: a map needs x y z.", file.c_str (), name);
      return (false);
    }
    const auto& field = cloud.blob.fields[index];
    const bool f32 = field.datatype == pcl::PCLPointField::FLOAT32;
    const bool f64 = field.datatype == pcl::PCLPointField::FLOAT64;
    if ((!f32 && !f64) || field.count != 1 || (axis > 0 && f64 != is_double))
    {
      fail ("'%s': x y z must all be single floats (SIZE 4 TYPE F) or all doubles (SIZE 8 TYPE F).",
            file.c_str ());
      return (false);
    }
    is_double = f64;
    offsets[axis] = static_cast<int> (field.offset);
  }
  cloud.xyz.reset (new pcl::PointCloud<pcl::PointXYZ>);
  if (!is_double)
  {
    // PCL 1.13's fromPCLPointCloud2 binds a reference to element 0 of an empty cloud when the
    // header gives no points (undefined behaviour, found by the fuzzer:
    // test/fuzz_regressions/no_points.pcd), so an empty map is made here.
    if (static_cast<std::size_t> (cloud.blob.width) * cloud.blob.height > 0)
      pcl::fromPCLPointCloud2 (cloud.blob, *cloud.xyz);
    return (true);
  }
  // Double coordinates: shift to a local origin before going to float.
  const std::size_t n = static_cast<std::size_t> (cloud.blob.width) * cloud.blob.height;
  auto coordinate = [&] (std::size_t i, int axis) {
    double v;
    std::memcpy (&v, &cloud.blob.data[i * cloud.blob.point_step + offsets[axis]], sizeof (v));
    return (v);
  };
  bool origin_set = false;
  cloud.xyz->resize (n);
  cloud.xyz->width = cloud.blob.width;
  cloud.xyz->height = cloud.blob.height;
  cloud.xyz->is_dense = true;
  for (std::size_t i = 0; i < n; ++i)
  {
    const Eigen::Vector3d p (coordinate (i, 0), coordinate (i, 1), coordinate (i, 2));
    if (!p.allFinite ())
    {
      const float nan = std::numeric_limits<float>::quiet_NaN ();
      (*cloud.xyz)[i] = pcl::PointXYZ (nan, nan, nan);
      cloud.xyz->is_dense = false;
      continue;
    }
    if (!origin_set)
    {
      cloud.local_origin = Eigen::Vector3d (std::round (p.x ()), std::round (p.y ()), std::round (p.z ()));
      origin_set = true;
    }
    const Eigen::Vector3d local = p - cloud.local_origin;
    (*cloud.xyz)[i] = pcl::PointXYZ (static_cast<float> (local.x ()), static_cast<float> (local.y ()),
                                     static_cast<float> (local.z ()));
  }
  return (true);
}

pcl::PCLPointCloud2
xyzFields (const LoadedCloud& cloud)
{
  pcl::PCLPointCloud2 out;
  out.header = cloud.blob.header;
  out.width = cloud.blob.width;
  out.height = cloud.blob.height;
  out.is_bigendian = cloud.blob.is_bigendian;
  out.is_dense = cloud.blob.is_dense;
  std::vector<const pcl::PCLPointField*> sources;
  for (const char* name : {"x", "y", "z"})
  {
    const auto& field = cloud.blob.fields[pcl::getFieldIndex (cloud.blob, name)];
    pcl::PCLPointField copy = field;
    copy.offset = out.point_step;
    out.point_step += pcl::getFieldSize (field.datatype);
    out.fields.push_back (copy);
    sources.push_back (&field);
  }
  const std::size_t n = static_cast<std::size_t> (out.width) * out.height;
  out.row_step = out.point_step * out.width;
  out.data.resize (n * out.point_step);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t f = 0; f < 3; ++f)
      std::memcpy (&out.data[i * out.point_step + out.fields[f].offset],
                   &cloud.blob.data[i * cloud.blob.point_step + sources[f]->offset],
                   pcl::getFieldSize (sources[f]->datatype));
  return (out);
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
