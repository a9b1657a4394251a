/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file pcl_frontier_detect.cpp
 *  \brief pcl_frontier_detect: the frontier points of a PCD map, in the manner of PCL's tools.
 */
#include "cli_common.h"

#include <pcl_frontier/features/frontier_confidence.h>
#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/features/mean_vector_estimation.h>

#include <pcl/common/io.h>
#include <pcl/conversions.h>
#include <pcl/console/parse.h>
#include <pcl/console/print.h>
#include <pcl/console/time.h>

#include <cstdio>
#include <string>
#include <vector>

using namespace pcl::console;

namespace
{
  /** What the detector says of every input point: the -scores file's fields after x y z. */
  struct ScoreFields
  {
      float score;
      std::uint32_t neighbours;
      float direction_x;
      float direction_y;
      float direction_z;
      float projected_score;
      float confidence;
      std::uint8_t frontier;
  };
} // namespace

// One field a line, as PCL registers its own types.
// clang-format off
POINT_CLOUD_REGISTER_POINT_STRUCT (ScoreFields,
                                   (float, score, score)
                                   (std::uint32_t, neighbours, neighbours)
                                   (float, direction_x, direction_x)
                                   (float, direction_y, direction_y)
                                   (float, direction_z, direction_z)
                                   (float, projected_score, projected_score)
                                   (float, confidence, confidence)
                                   (std::uint8_t, frontier, frontier))
// clang-format on

namespace
{
  void
  printHelp (const char* program)
  {
    print_error ("Syntax is: %s input.pcd output.pcd <options>\n", program);
    print_info ("  Finds the exploration frontiers of a point-cloud map with the mean-vector "
                "method: a point P_t is a frontier when ||P_t - P_m|| / LNR > T, P_m the mean "
                "of the map points within LNR.\n");
    print_info ("  where options are:\n");
    pcl_frontier_cli::printDetectionOptionsHelp (pcl_frontier::FrontierDefaults::filter_chain);
    print_info ("     -scores FILE        = also write every input point, in input order, with x y "
                "z, score, neighbours, direction_x/y/z, projected_score, confidence "
                "(frontier_confidence.h) and frontier (0/1)\n");
    print_info ("  output.pcd holds the frontier points with all the input's fields (binary "
                "PCD); with -voxel, the frontier voxel centroids' x y z.\n");
  }
} // namespace

int
main (int argc, char** argv)
{
  if (argc < 2)
  {
    print_info (
      "Find exploration frontiers in a point-cloud map. For more information, use: %s -h\n",
      argv[0]);
    printHelp (argv[0]);
    return (1);
  }
  if (find_switch (argc, argv, "-h") || find_switch (argc, argv, "--help"))
  {
    printHelp (argv[0]);
    return (0);
  }
  const std::vector<std::string> files = pcl_frontier_cli::positionalArguments (argc, argv);
  if (files.size () != 2)
  {
    pcl_frontier_cli::fail ("expected an input and an output PCD file, got %zu file arguments.",
                            files.size ());
    return (1);
  }
  const std::string& input_file = files[0];
  const std::string& output_file = files[1];

  pcl_frontier_cli::DetectionOptions options;
  if (!pcl_frontier_cli::parseDetectionOptions (argc, argv, options))
    return (1);
  std::string scores_file;
  parse_argument (argc, argv, "-scores", scores_file);

  pcl_frontier_cli::LoadedCloud input;
  pcl_frontier::FrontierDetection<pcl::PointXYZ> detector (true);
  if (!pcl_frontier_cli::prepareDetection (input_file, options, input, detector))
    return (1);

  TicToc tt;
  tt.tic ();
  pcl::Indices frontiers;
  {
    const pcl_frontier_cli::Progress progress ("detecting frontiers in " +
                                               std::to_string (input.xyz->size ()) + " points");
    detector.filter (frontiers);
  }
  const double detect_ms = tt.toc ();

  pcl::PCLPointCloud2 output;
  pcl::copyPointCloud (input.blob, frontiers, output);
  if (!pcl_frontier_cli::saveCloud (output_file, output, input))
    return (1);

  if (!scores_file.empty ())
  {
    const pcl_frontier_cli::Progress progress ("computing the scores of " + scores_file);
    pcl_frontier::MeanVectorEstimation<pcl::PointXYZ> projected (options.threads);
    projected.setInputCloud (input.xyz);
    projected.setRadiusSearch (options.parameters.radius);
    projected.setPlaneProjection (true);
    projected.setSearchMethod (pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ> > (false));
    pcl::PointCloud<pcl_frontier::FrontierScore> projected_scores;
    projected.compute (projected_scores);
    std::vector<pcl_frontier::NeighbourhoodScores> confidences;
    pcl_frontier::computeNeighbourhoodScores<pcl::PointXYZ> (input.xyz, options.parameters.radius,
                                                             options.threads, confidences);

    const auto& scores = detector.getScores ();
    std::vector<std::uint8_t> is_frontier (input.xyz->size (), 0);
    for (const auto index : frontiers)
      is_frontier[index] = 1;
    pcl::PointCloud<ScoreFields> scored;
    scored.resize (input.xyz->size ());
    scored.width = input.xyz->width;
    scored.height = input.xyz->height;
    for (std::size_t i = 0; i < scored.size (); ++i)
    {
      ScoreFields& p = scored[i];
      p.score = scores[i].score;
      p.neighbours = scores[i].neighbours;
      p.direction_x = scores[i].direction_x;
      p.direction_y = scores[i].direction_y;
      p.direction_z = scores[i].direction_z;
      p.projected_score = projected_scores[i].score;
      p.confidence = confidences[i].confidence;
      p.frontier = is_frontier[i];
    }
    // x y z as the input has them (its frame and type), then the scores.
    pcl::PCLPointCloud2 score_blob, blob;
    pcl::toPCLPointCloud2 (scored, score_blob);
    pcl::concatenateFields (pcl_frontier_cli::xyzFields (input), score_blob, blob);
    blob.is_dense = scores.is_dense;
    if (!pcl_frontier_cli::saveCloud (scores_file, blob, input))
      return (1);
  }

  print_info ("Found ");
  print_value ("%zu", frontiers.size ());
  print_info (" frontier points of ");
  print_value ("%zu", input.xyz->size ());
  pcl_frontier_cli::printDetectionSettings (options);
  print_info (") in ");
  print_value ("%g", detect_ms);
  print_info (" ms: ");
  print_value ("%s", output_file.c_str ());
  print_info ("\n");
  return (0);
}
