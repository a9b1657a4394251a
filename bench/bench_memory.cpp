/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file bench_memory.cpp
 *  \brief pcl_frontier_bench_memory: the peak resident size (getrusage, ru_maxrss) of one
 *  FrontierDetection run over a large map, 10 M points by default, against the 2 GB budget of
 *  issue 8. A separate program, not a Google Benchmark: the peak is a high-water mark of the
 *  whole process, so each configuration needs a fresh process. Not run by CI (it takes minutes).
 *
 *  Usage: pcl_frontier_bench_memory [points=10000000] [cell_hash|kdtree] [threads=0 (all)]
 *
 *  The map is a sparse surface map as a SLAM system keeps it: a cylindrical tunnel of radius
 *  2.5 m, sampled on a grid at the default MPD 0.1 m (arc and axis), as long as the point count
 *  asks (10 M points: 6.4 km), with its two open ends as frontiers. Default parameters (MPD 0.1,
 *  LNR 0.35, T 0.22), no false-positive filter, extract_removed_indices off (as the CLI does
 *  not need it). Prints one line per stage and exits 1 when the peak exceeds 2 GiB.
 */
#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/search/cell_hash.h>

#include <pcl/search/kdtree.h>

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace
{
  /** Peak resident size of this process so far, in MiB (ru_maxrss is in KiB on Linux). */
  double
  peakMiB ()
  {
    rusage usage;
    getrusage (RUSAGE_SELF, &usage);
    return (static_cast<double> (usage.ru_maxrss) / 1024.0);
  }

  double
  seconds (std::chrono::steady_clock::time_point since)
  {
    return (std::chrono::duration<double> (std::chrono::steady_clock::now () - since).count ());
  }
} // namespace

int
main (int argc, char** argv)
{
  const std::size_t points = argc > 1 ? std::strtoull (argv[1], nullptr, 10) : 10000000u;
  const std::string search = argc > 2 ? argv[2] : "cell_hash";
  const unsigned int threads = argc > 3 ? static_cast<unsigned int> (std::atoi (argv[3])) : 0u;
  if (points == 0 || (search != "cell_hash" && search != "kdtree"))
  {
    std::fprintf (stderr, "usage: %s [points] [cell_hash|kdtree] [threads]\n", argv[0]);
    return (2);
  }
  const double budget_mib = 2048.0;
  std::printf ("start: peak RSS %.1f MiB\n", peakMiB ());

  // The tunnel: arc steps of MPD around a radius-2.5 m circle, rings MPD apart along x.
  const double mpd = 0.1, tunnel_radius = 2.5;
  const auto per_ring = static_cast<std::size_t> (std::floor (2.0 * M_PI * tunnel_radius / mpd));
  auto start = std::chrono::steady_clock::now ();
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud (new pcl::PointCloud<pcl::PointXYZ>);
  cloud->resize (points);
  for (std::size_t i = 0; i < points; ++i)
  {
    const std::size_t ring = i / per_ring, k = i % per_ring;
    const double angle = 2.0 * M_PI * static_cast<double> (k) / static_cast<double> (per_ring);
    (*cloud)[i] = pcl::PointXYZ (static_cast<float> (ring * mpd),
                                 static_cast<float> (tunnel_radius * std::cos (angle)),
                                 static_cast<float> (tunnel_radius * std::sin (angle)));
  }
  const double cloud_mib = points * sizeof (pcl::PointXYZ) / (1024.0 * 1024.0);
  std::printf ("map: %zu points (%zu rings of %zu, %.0f m of tunnel), %.1f MiB of points, "
               "built in %.1f s; peak RSS %.1f MiB\n",
               points, (points + per_ring - 1) / per_ring, per_ring, points / per_ring * mpd,
               cloud_mib, seconds (start), peakMiB ());

  pcl_frontier::FrontierDetection<pcl::PointXYZ> detector (false);
  detector.setInputCloud (cloud);
  detector.setNumberOfThreads (threads);
  if (search == "kdtree")
    detector.setSearchMethod (pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ> > (false));
  else
    detector.setSearchMethod (
      pcl::make_shared<pcl_frontier::search::CellHash<pcl::PointXYZ> > (0.35));
  start = std::chrono::steady_clock::now ();
  pcl::Indices frontiers;
  detector.filter (frontiers);
  const double detect_s = seconds (start);
  const double peak = peakMiB ();
  std::printf ("detect: search %s, %zu frontier points, %.1f s; peak RSS %.1f MiB "
               "(%.0f bytes per point), budget %.0f MiB: %s\n",
               search.c_str (), frontiers.size (), detect_s, peak,
               peak * 1024.0 * 1024.0 / static_cast<double> (points), budget_mib,
               peak <= budget_mib ? "within" : "EXCEEDED");
  return (peak <= budget_mib ? 0 : 1);
}
