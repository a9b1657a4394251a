/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file pcl_frontier_goals.cpp
 *  \brief pcl_frontier_goals: the ranked exploration goals of a PCD map (detection, false-positive
 *  filtering, clustering), as a CSV table and optionally as a PCD, in the manner of PCL's tools.
 */
#include "cli_common.h"

#include <pcl_frontier/exploration/frontier_clustering.h>
#include <pcl_frontier/filters/frontier_defaults.h>
#include <pcl_frontier/filters/frontier_detection.h>

#include <pcl/common/io.h>
#include <pcl/console/parse.h>
#include <pcl/console/print.h>
#include <pcl/console/time.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

using namespace pcl::console;

namespace
{
  const char* const kCsvHeader =
    "rank,size,goal_x,goal_y,goal_z,dir_x,dir_y,dir_z,centroid_x,centroid_y,centroid_z,utility";

  void
  printHelp (const char* program)
  {
    const pcl_frontier::FrontierClustering<pcl::PointXYZ> clustering;
    print_error ("Syntax is: %s input.pcd goals.csv <options>\n", program);
    print_info ("  Finds the exploration goals of a point-cloud map: frontier points (mean-vector "
                "method, false-positive filters) grouped into clusters by Euclidean connectivity "
                "(tolerance LNR + MPD / 2), each with a goal beyond it, ranked by the utility "
                "size - distance from the robot to the goal (in points and metres).\n");
    print_info ("  where options are:\n");
    pcl_frontier_cli::printDetectionOptionsHelp (pcl_frontier::FrontierDefaults::filter_chain);
    print_info ("     -robot x,y,z        = robot position in metres, for the ranking (default: ");
    print_value ("0,0,0");
    print_info (")\n");
    print_info ("     -min_size N         = smallest cluster, in frontier points (default: ");
    print_value ("%u", clustering.getMinClusterSize ());
    print_info (")\n");
    print_info ("     -standoff S         = distance of the goal from the cluster's centroid "
                "along its outward direction, in metres (default: ");
    print_value ("%g", clustering.getStandOff ());
    print_info (")\n");
    print_info ("     -goals FILE         = also write the clustered frontier points and the goals "
                "as PCD: x y z rgb (by cluster) rank goal (0 frontier point, 1 goal) "
                "direction_x/y/z\n");
    print_info ("  goals.csv has the header %s, one row per goal, best (rank 1) first.\n",
                kCsvHeader);
  }

  /** Parse "x,y,z" into three finite numbers. */
  bool
  parsePosition (const std::string& text, Eigen::Vector3f& position)
  {
    std::vector<double> values;
    if (!pcl_frontier::parse::parseNumberList (text, values) || values.size () != 3)
      return (false);
    position = Eigen::Vector3f (static_cast<float> (values[0]), static_cast<float> (values[1]),
                                static_cast<float> (values[2]));
    return (true);
  }

  /** The -goals file, field by field: x y z (float, or double where the map's x y z were
    * double: in the file's frame), rgb (by cluster), rank (1 = best), goal (0 a clustered
    * frontier point, 1 the cluster's goal), direction_x/y/z (the point's own FrontierScore
    * direction, or the cluster's outward direction). */
  class GoalCloudWriter
  {
    public:
      explicit GoalCloudWriter (bool double_xyz) : xyz_size_ (double_xyz ? 8 : 4)
      {
        const std::uint8_t xyz_type =
          double_xyz ? pcl::PCLPointField::FLOAT64 : pcl::PCLPointField::FLOAT32;
        add ("x", xyz_type, xyz_size_);
        add ("y", xyz_type, xyz_size_);
        add ("z", xyz_type, xyz_size_);
        add ("rgb", pcl::PCLPointField::FLOAT32, 4);
        add ("rank", pcl::PCLPointField::UINT32, 4);
        add ("goal", pcl::PCLPointField::UINT8, 1);
        add ("direction_x", pcl::PCLPointField::FLOAT32, 4);
        add ("direction_y", pcl::PCLPointField::FLOAT32, 4);
        add ("direction_z", pcl::PCLPointField::FLOAT32, 4);
        blob_.point_step = offset_;
        blob_.height = 1;
        blob_.is_dense = true;
      }

      void
      push (const Eigen::Vector3d& position, std::uint32_t rgb, std::uint32_t rank, bool goal,
            const Eigen::Vector3f& direction)
      {
        const std::size_t at = blob_.data.size ();
        blob_.data.resize (at + blob_.point_step, 0);
        std::uint8_t* p = &blob_.data[at];
        for (int k = 0; k < 3; ++k)
        {
          if (xyz_size_ == 8)
          {
            const double v = position[k];
            std::memcpy (p + blob_.fields[k].offset, &v, 8);
          }
          else
          {
            const float v = static_cast<float> (position[k]);
            std::memcpy (p + blob_.fields[k].offset, &v, 4);
          }
        }
        std::memcpy (p + blob_.fields[3].offset, &rgb, 4);
        std::memcpy (p + blob_.fields[4].offset, &rank, 4);
        p[blob_.fields[5].offset] = goal ? 1 : 0;
        for (int k = 0; k < 3; ++k)
        {
          const float v = direction[k];
          std::memcpy (p + blob_.fields[6 + k].offset, &v, 4);
        }
        ++blob_.width;
        blob_.row_step = blob_.width * blob_.point_step;
      }

      const pcl::PCLPointCloud2&
      blob () const
      {
        return (blob_);
      }

    private:
      void
      add (const char* name, std::uint8_t type, std::uint32_t size)
      {
        pcl::PCLPointField field;
        field.name = name;
        field.offset = offset_;
        field.datatype = type;
        field.count = 1;
        blob_.fields.push_back (field);
        offset_ += size;
      }

      std::uint32_t xyz_size_;
      std::uint32_t offset_ = 0;
      pcl::PCLPointCloud2 blob_;
  };

  /** A colour per rank: hues spread by the golden angle, full saturation. */
  std::uint32_t
  rankColour (std::size_t rank)
  {
    const double hue = std::fmod (static_cast<double> (rank) * 137.508, 360.0) / 60.0;
    const double x = 1.0 - std::abs (std::fmod (hue, 2.0) - 1.0);
    double rgb[3] = {0.0, 0.0, 0.0};
    const int sector = static_cast<int> (hue);
    // Per sector: the channel at full value, the channel at x (HSV with S = V = 1).
    const int order[6][2] = {{0, 1}, {1, 0}, {1, 2}, {2, 1}, {2, 0}, {0, 2}};
    rgb[order[sector][0]] = 1.0;
    rgb[order[sector][1]] = x;
    const auto channel = [&] (int c)
    {
      return (static_cast<std::uint32_t> (std::lround (255.0 * rgb[c])));
    };
    return ((channel (0) << 16) | (channel (1) << 8) | channel (2)); // PCL's packed rgb
  }
} // namespace

int
main (int argc, char** argv)
{
  if (find_switch (argc, argv, "-h") || find_switch (argc, argv, "--help"))
  {
    printHelp (argv[0]);
    return (0);
  }
  if (argc < 3)
  {
    print_info ("Find ranked exploration goals in a point-cloud map. For more information, use: "
                "%s -h\n",
                argv[0]);
    printHelp (argv[0]);
    return (1);
  }
  const std::vector<std::string> files = pcl_frontier_cli::positionalArguments (argc, argv);
  if (files.size () != 2)
  {
    pcl_frontier_cli::fail ("expected an input PCD file and an output CSV file, got %zu file "
                            "arguments.",
                            files.size ());
    return (1);
  }
  const std::string& input_file = files[0];
  const std::string& csv_file = files[1];

  pcl_frontier_cli::DetectionOptions options;
  options.filter_names = pcl_frontier::FrontierDefaults::filter_chain;
  if (!pcl_frontier_cli::parseDetectionOptions (argc, argv, options))
    return (1);

  pcl_frontier::FrontierClustering<pcl::PointXYZ> clustering;
  Eigen::Vector3f robot = Eigen::Vector3f::Zero ();
  if (find_argument (argc, argv, "-robot") >= 0)
  {
    std::string text;
    if (parse_argument (argc, argv, "-robot", text) < 0 || !parsePosition (text, robot))
    {
      pcl_frontier_cli::fail ("option -robot: '%s' is not a position x,y,z in metres.",
                              text.c_str ());
      return (1);
    }
  }
  double min_size = clustering.getMinClusterSize ();
  double stand_off = clustering.getStandOff ();
  if (!pcl_frontier_cli::parseNumber (argc, argv, "-min_size", min_size) ||
      !pcl_frontier_cli::parseNumber (argc, argv, "-standoff", stand_off))
    return (1);
  if (!(min_size >= 1.0 && min_size <= 4e9) || min_size != std::floor (min_size))
  {
    pcl_frontier_cli::fail ("option -min_size: %g is not a point count (1 or more).", min_size);
    return (1);
  }
  if (!(stand_off >= 0.0) || !std::isfinite (stand_off))
  {
    pcl_frontier_cli::fail ("option -standoff: %g m must be >= 0 and finite.", stand_off);
    return (1);
  }
  std::string goals_file;
  parse_argument (argc, argv, "-goals", goals_file);

  pcl_frontier_cli::LoadedCloud input;
  pcl_frontier::FrontierDetection<pcl::PointXYZ> detector;
  if (!pcl_frontier_cli::prepareDetection (input_file, options, input, detector))
    return (1);

  TicToc tt;
  tt.tic ();
  pcl::IndicesPtr frontiers (new pcl::Indices);
  {
    const pcl_frontier_cli::Progress progress ("detecting frontiers in " +
                                               std::to_string (input.xyz->size ()) + " points");
    detector.filter (*frontiers);
  }
  const double detect_ms = tt.toc ();

  tt.tic ();
  clustering.setInputCloud (input.xyz);
  clustering.setIndices (frontiers);
  clustering.setScores (detector);
  clustering.setClusterTolerance (options.parameters.radius +
                                  0.5 * options.parameters.min_point_distance);
  clustering.setMinClusterSize (static_cast<unsigned int> (min_size));
  clustering.setStandOff (stand_off);
  // The library works relative to the map's local origin (non-zero for double x y z).
  const Eigen::Vector3d origin = input.local_origin;
  clustering.setRobotPosition ((robot.cast<double> () - origin).cast<float> ());
  if (!clustering.checkParameters ())
    return (1);
  std::vector<pcl_frontier::FrontierCluster> goals;
  clustering.extract (goals);
  const double cluster_ms = tt.toc ();

  std::string csv = std::string (kCsvHeader) + "\n";
  char row[512];
  for (std::size_t i = 0; i < goals.size (); ++i)
  {
    const auto& g = goals[i];
    const Eigen::Vector3d goal = g.goal.cast<double> () + origin;
    const Eigen::Vector3d centroid = g.centroid.cast<double> () + origin;
    std::snprintf (row, sizeof (row), "%zu,%zu,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n",
                   i + 1, g.size (), goal.x (), goal.y (), goal.z (), g.direction.x (),
                   g.direction.y (), g.direction.z (), centroid.x (), centroid.y (), centroid.z (),
                   g.utility);
    csv += row;
  }

  GoalCloudWriter writer (origin != Eigen::Vector3d::Zero ());
  if (!goals_file.empty ())
  {
    const auto& scores = *clustering.getScores ();
    const auto& scored = *clustering.getScoredIndices ();
    std::vector<std::size_t> slot_of (input.xyz->size (), 0);
    for (std::size_t k = 0; k < scored.size (); ++k)
      slot_of[scored[k]] = k;
    for (std::size_t i = 0; i < goals.size (); ++i)
    {
      const std::uint32_t rgb = rankColour (i);
      const auto rank = static_cast<std::uint32_t> (i + 1);
      for (const auto index : goals[i].indices)
      {
        const auto& s = scores[slot_of[index]];
        writer.push ((*input.xyz)[index].getVector3fMap ().cast<double> () + origin, rgb, rank,
                     false, Eigen::Vector3f (s.direction_x, s.direction_y, s.direction_z));
      }
      writer.push (goals[i].goal.cast<double> () + origin, rgb, rank, true, goals[i].direction);
    }
  }

  if (!pcl_frontier_cli::saveText (csv_file, csv))
    return (1);
  if (!goals_file.empty () && !pcl_frontier_cli::saveCloud (goals_file, writer.blob (), input))
    return (1);

  print_info ("Found ");
  print_value ("%zu", goals.size ());
  print_info (" goals from ");
  print_value ("%zu", frontiers->size ());
  print_info (" frontier points of ");
  print_value ("%zu", input.xyz->size ());
  pcl_frontier_cli::printDetectionSettings (options);
  print_info (", tolerance ");
  print_value ("%g", clustering.getClusterTolerance ());
  print_info (" m, min size ");
  print_value ("%u", clustering.getMinClusterSize ());
  print_info (", stand-off ");
  print_value ("%g", stand_off);
  print_info (" m) in ");
  print_value ("%g", detect_ms);
  print_info (" ms detection + ");
  print_value ("%g", cluster_ms);
  print_info (" ms clustering: ");
  print_value ("%s", csv_file.c_str ());
  print_info ("\n");
  if (!goals.empty ())
  {
    const Eigen::Vector3d best = goals[0].goal.cast<double> () + origin;
    print_info ("Best goal: (");
    print_value ("%.2f, %.2f, %.2f", best.x (), best.y (), best.z ());
    print_info (") looking along (");
    print_value ("%.2f, %.2f, %.2f", goals[0].direction.x (), goals[0].direction.y (),
                 goals[0].direction.z ());
    print_info ("), ");
    print_value ("%zu", goals[0].size ());
    print_info (" frontier points, ");
    print_value ("%.2f", goals[0].distance);
    print_info (" m from the robot\n");
  }
  return (0);
}
