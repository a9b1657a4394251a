/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file bench_python_detect.cpp
 *  \brief The C++ side of python/bench/bench_python.py: the library calls of
 *  pcl_frontier.detect (FrontierDetection with the count filter over a CellHash, then
 *  computeNeighbourhoodScores), timed by the wall clock on a PCD file, one line per run.
 */
#include <pcl_frontier/features/frontier_confidence.h>
#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/filters/neighbour_count_filter.h>
#include <pcl_frontier/io/cloud_io.h>
#include <pcl_frontier/search/cell_hash.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

int
main (int argc, char** argv)
{
  if (argc < 2)
  {
    std::fprintf (stderr, "Usage: %s map.pcd [runs (default 5)]\n", argv[0]);
    return (1);
  }
  const int runs = argc > 2 ? std::atoi (argv[2]) : 5;
  pcl_frontier::io::LoadedCloud input;
  const std::string error = pcl_frontier::io::loadCloud (argv[1], input);
  if (!error.empty ())
  {
    std::fprintf (stderr, "%s\n", error.c_str ());
    return (1);
  }
  using Point = pcl::PointXYZ;
  for (int run = 0; run < runs; ++run)
  {
    const auto start = std::chrono::steady_clock::now ();
    pcl_frontier::FrontierDetection<Point> detector;
    detector.setInputCloud (input.xyz);
    detector.setSearchMethod (pcl::make_shared<pcl_frontier::search::CellHash<Point> > (
      pcl_frontier::search::kBlockCellSizeInRadii * detector.getRadiusSearch ()));
    detector.addFalsePositiveFilter (
      pcl::make_shared<pcl_frontier::NeighbourCountFilter<Point> > ());
    pcl::Indices frontiers;
    detector.filter (frontiers);
    std::vector<pcl_frontier::NeighbourhoodScores> scores;
    pcl_frontier::computeNeighbourhoodScores<Point> (input.xyz, detector.getRadiusSearch (), 0,
                                                     scores);
    const std::chrono::duration<double, std::milli> elapsed =
      std::chrono::steady_clock::now () - start;
    std::printf ("run %d: %.1f ms, %zu frontiers of %zu points\n", run, elapsed.count (),
                 frontiers.size (), input.xyz->size ());
  }
  return (0);
}
