/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file bench_python_detect.cpp
 *  \brief The C++ side of python/bench/bench_python.py: the library calls of
 *  pcl_frontier.detect (FrontierDetection with the count filter over a CellHash, then, in the
 *  mode "full", computeNeighbourhoodScores), timed by the wall clock on a PCD file, one line per
 *  run (wall clock and CPU time of the process). detectOnce is the unit the callgrind counts
 *  of callgrind_python.sh cover.
 */
#include <pcl_frontier/features/frontier_confidence.h>
#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/filters/neighbour_count_filter.h>
#include <pcl_frontier/io/cloud_io.h>
#include <pcl_frontier/search/cell_hash.h>

#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using Point = pcl::PointXYZ;

/** What pcl_frontier.detect (points, threads=threads) does after converting the array
  * (confidence: the projected score and the confidence too); the number of frontier points. */
__attribute__ ((noinline)) std::size_t
detectOnce (const pcl::PointCloud<Point>::ConstPtr& cloud, bool confidence, unsigned int threads)
{
  pcl_frontier::FrontierDetection<Point> detector;
  detector.setInputCloud (cloud);
  detector.setNumberOfThreads (threads);
  detector.setSearchMethod (pcl::make_shared<pcl_frontier::search::CellHash<Point> > (
    pcl_frontier::search::kBlockCellSizeInRadii * detector.getRadiusSearch ()));
  detector.addFalsePositiveFilter (pcl::make_shared<pcl_frontier::NeighbourCountFilter<Point> > ());
  pcl::Indices frontiers;
  detector.filter (frontiers);
  if (confidence)
  {
    std::vector<pcl_frontier::NeighbourhoodScores> scores;
    pcl_frontier::computeNeighbourhoodScores<Point> (cloud, detector.getRadiusSearch (), 0, scores);
  }
  return (frontiers.size ());
}

int
main (int argc, char** argv)
{
  if (argc < 2)
  {
    std::fprintf (stderr,
                  "Usage: %s map.pcd [runs (default 5)] [full (default) | plain] [threads "
                  "(default 0: all cores, as pcl_frontier.detect)]\n",
                  argv[0]);
    return (1);
  }
  const int runs = argc > 2 ? std::atoi (argv[2]) : 5;
  const bool confidence = argc <= 3 || std::string (argv[3]) != "plain";
  const unsigned int threads = argc > 4 ? static_cast<unsigned int> (std::atoi (argv[4])) : 0;
  pcl_frontier::io::LoadedCloud input;
  const std::string error = pcl_frontier::io::loadCloud (argv[1], input);
  if (!error.empty ())
  {
    std::fprintf (stderr, "%s\n", error.c_str ());
    return (1);
  }
  for (int run = 0; run < runs; ++run)
  {
    const auto start = std::chrono::steady_clock::now ();
    const std::clock_t cpu_start = std::clock ();
    const std::size_t frontiers = detectOnce (input.xyz, confidence, threads);
    const double cpu_ms = 1000.0 * static_cast<double> (std::clock () - cpu_start) / CLOCKS_PER_SEC;
    const std::chrono::duration<double, std::milli> elapsed =
      std::chrono::steady_clock::now () - start;
    std::printf ("run %d: %.1f ms, %zu frontiers of %zu points, %.1f ms CPU\n", run,
                 elapsed.count (), frontiers, input.xyz->size (), cpu_ms);
  }
  return (0);
}
