/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file pcl_frontier_demo.cpp
 *  \brief The built-in default job: a tunnel section open at both ends, sampled at MPD 0.1 m,
 *  its frontiers found with and without the false-positive filters, written as PCD and scored
 *  against the ground truth.
 *
 *  Usage: pcl_frontier_demo [OUTPUT_DIR] (default: the current folder)
 */
#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/filters/neighbour_count_filter.h>
#include <pcl_frontier/filters/plane_distance_filter.h>
#include <pcl_frontier/filters/plane_projection_filter.h>
#include <pcl_frontier/io/cloud_io.h>
#include <pcl_frontier/sim/shape_generator.h>

#include <pcl/common/io.h>
#include <pcl/conversions.h>
#include <pcl/console/print.h>
#include <pcl/console/time.h>

#include <cstdio>
#include <string>

int
main (int argc, char** argv)
{
  using Point = pcl::PointXYZ;
  const std::string out_dir = argc > 1 ? argv[1] : ".";

  pcl_frontier::ShapeGenerator generator;
  generator.setMinPointDistance (0.1);
  generator.setSeed (1);
  const pcl_frontier::LabelledCloud tunnel = generator.generate (pcl_frontier::Shape::Tunnel);
  std::size_t true_frontiers = 0, edge_points = 0;
  for (std::size_t i = 0; i < tunnel.frontier.size (); ++i)
  {
    true_frontiers += tunnel.frontier[i];
    edge_points += tunnel.geometric_edge[i] && !tunnel.frontier[i];
  }
  std::printf ("Scene: a tunnel 4 m long, radius 1.5 m, floor and vault, open at both ends: %zu "
               "points at MPD 0.1 m, %zu true frontier points, %zu on the wall-floor creases.\n",
               tunnel.cloud->size (), true_frontiers, edge_points);

  // Written through a temporary file and a rename: no partial file, whatever happens.
  const pcl_frontier::io::LoadedCloud frame;
  auto save = [&frame] (const std::string& file, const pcl::PCLPointCloud2& cloud)
  {
    const std::string error = pcl_frontier::io::saveCloud (file, cloud, frame);
    if (!error.empty ())
      std::fprintf (stderr, "Error: %s\n", error.c_str ());
    return (error.empty ());
  };
  pcl::PCLPointCloud2 blob;
  pcl::toPCLPointCloud2 (*tunnel.cloud, blob);
  if (!save (out_dir + "/tunnel.pcd", blob))
    return (1);

  struct Run
  {
      const char* name;
      pcl_frontier::FrontierFilter<Point>::Ptr filter;
  };
  const Run runs[] = {
    {"none", nullptr},
    {"count", pcl::make_shared<pcl_frontier::NeighbourCountFilter<Point> > ()},
    {"plane_distance", pcl::make_shared<pcl_frontier::PlaneDistanceFilter<Point> > ()},
    {"plane_projection", pcl::make_shared<pcl_frontier::PlaneProjectionFilter<Point> > ()}};

  std::printf ("%-17s %9s %9s %9s %12s %9s\n", "filter", "frontiers", "precision", "recall",
               "crease hits", "ms");
  for (const Run& run : runs)
  {
    pcl_frontier::FrontierDetection<Point> detector;
    detector.setInputCloud (tunnel.cloud);
    detector.setMinPointDistance (0.1);
    detector.setRadiusSearch (0.35);
    detector.setThreshold (0.22);
    detector.addFalsePositiveFilter (run.filter);
    pcl::console::TicToc tt;
    tt.tic ();
    pcl::Indices frontiers;
    detector.filter (frontiers);
    const double ms = tt.toc ();

    std::size_t tp = 0, crease = 0;
    for (const auto index : frontiers)
    {
      tp += tunnel.frontier[index];
      crease += tunnel.geometric_edge[index] && !tunnel.frontier[index];
    }
    const double precision = frontiers.empty () ? 0.0 : double (tp) / frontiers.size ();
    const double recall = true_frontiers == 0 ? 0.0 : double (tp) / true_frontiers;
    std::printf ("%-17s %9zu %9.3f %9.3f %12zu %9.1f\n", run.name, frontiers.size (), precision,
                 recall, crease, ms);

    pcl::PCLPointCloud2 out;
    pcl::copyPointCloud (blob, frontiers, out);
    if (!save (out_dir + "/frontiers_" + run.name + ".pcd", out))
      return (1);
  }
  std::printf ("Wrote %s/tunnel.pcd and %s/frontiers_<filter>.pcd (view with pcl_viewer).\n",
               out_dir.c_str (), out_dir.c_str ());
  return (0);
}
