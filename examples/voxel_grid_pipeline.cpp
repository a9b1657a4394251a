/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file voxel_grid_pipeline.cpp
 *  \brief A PCL pipeline: a dense cloud thinned by pcl::VoxelGrid to about MPD, then its
 *  frontiers with the plane projection filter, written as PCD.
 *
 *  Usage: voxel_grid_pipeline input.pcd frontiers.pcd [-mpd 0.1] [-radius 0.35]
 */
#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/filters/plane_projection_filter.h>
#include <pcl_frontier/io/cloud_io.h>

#include <pcl/common/io.h>
#include <pcl/console/parse.h>
#include <pcl/conversions.h>
#include <pcl/filters/voxel_grid.h>

#include <cstdio>
#include <string>
#include <vector>

int
main (int argc, char** argv)
{
  using Point = pcl::PointXYZ;
  const std::vector<int> files = pcl::console::parse_file_extension_argument (argc, argv, ".pcd");
  if (files.size () != 2)
  {
    std::fprintf (stderr, "Usage: %s input.pcd frontiers.pcd [-mpd 0.1] [-radius 0.35]\n", argv[0]);
    return (1);
  }
  double mpd = 0.1, radius = 0.35;
  pcl::console::parse_argument (argc, argv, "-mpd", mpd);
  pcl::console::parse_argument (argc, argv, "-radius", radius);

  // The strict reader: a broken file gives one line, never a crash.
  pcl_frontier::io::LoadedCloud input;
  std::string error = pcl_frontier::io::loadCloud (argv[files[0]], input);
  if (!error.empty ())
  {
    std::fprintf (stderr, "Error: %s\n", error.c_str ());
    return (1);
  }

  // 1. Thin the cloud to about one point per MPD cube, as the method's map has it.
  pcl::PointCloud<Point>::Ptr map (new pcl::PointCloud<Point>);
  pcl::VoxelGrid<Point> grid;
  grid.setInputCloud (input.xyz);
  grid.setLeafSize (static_cast<float> (mpd), static_cast<float> (mpd), static_cast<float> (mpd));
  grid.filter (*map);

  // 2. Frontier points: the mean-vector score, then the plane projection filter.
  pcl_frontier::FrontierDetection<Point> detector;
  detector.setInputCloud (map);
  detector.setMinPointDistance (mpd);
  detector.setRadiusSearch (radius);
  detector.addFalsePositiveFilter (
    pcl::make_shared<pcl_frontier::PlaneProjectionFilter<Point> > ());
  pcl::Indices frontiers;
  detector.filter (frontiers);
  std::printf ("%zu points, %zu after VoxelGrid at %g m, %zu frontier points.\n",
               input.xyz->size (), map->size (), mpd, frontiers.size ());

  // 3. Write them as float x y z; a double-precision (UTM-scale) map stays relative to its
  //    local origin, which float could not resolve.
  if (!input.local_origin.isZero ())
    std::printf ("Output relative to the local origin (%.0f, %.0f, %.0f).\n",
                 input.local_origin.x (), input.local_origin.y (), input.local_origin.z ());
  pcl::PointCloud<Point> out;
  pcl::copyPointCloud (*map, frontiers, out);
  pcl::PCLPointCloud2 blob;
  pcl::toPCLPointCloud2 (out, blob);
  error = pcl_frontier::io::saveCloud (argv[files[1]], blob, input);
  if (!error.empty ())
  {
    std::fprintf (stderr, "Error: %s\n", error.c_str ());
    return (1);
  }
  return (0);
}
