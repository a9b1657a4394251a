/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file large_maps.cpp
 *  \brief large_maps: the frontiers of a map of millions of points (10 M by default), found
 *  twice as doc/large_maps.md describes: by a FrontierDetection built as in the README (its first
 *  call, which builds its CellHash), and by a PointCloudMap kept with IncrementalFrontiers. It
 *  prints the time of each and the memory each holds beyond the points.
 *
 *  Usage: large_maps [points=10000000] [threads=0 (all cores)]
 *
 *  The map: a tunnel surface (half cylinder of radius 2.5 m over a 5 m floor) on a jittered
 *  grid of 0.11 m, as long as the point count asks (10 M points: 9.5 km), open at both ends.
 */
#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/filters/neighbour_count_filter.h>
#include <pcl_frontier/mapping/incremental_frontiers.h>
#include <pcl_frontier/mapping/point_cloud_map.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>

#include <unistd.h>

namespace
{
  using Point = pcl::PointXYZ;
  using Cloud = pcl::PointCloud<Point>;

  /** The tunnel between x0 and x1 (seeded), appended to \a cloud. */
  void
  appendTunnel (double x0, double x1, unsigned seed, Cloud& cloud)
  {
    const double spacing = 0.11, radius = 2.5, floor_width = 5.0;
    std::mt19937 rng (seed);
    std::uniform_real_distribution<double> jitter (-0.02, 0.02);
    const int across = static_cast<int> ((M_PI * radius + floor_width) / spacing);
    for (double x_row = x0 + 0.5 * spacing; x_row < x1; x_row += spacing)
      for (int j = 0; j < across; ++j)
      {
        const double x = x_row + jitter (rng), s = (j + 0.5) * spacing + jitter (rng);
        const double a = (s - floor_width) / radius;
        const double y = s < floor_width ? s - 0.5 * floor_width : radius * std::cos (a);
        const double z = s < floor_width ? 0.0 : radius * std::sin (a);
        cloud.push_back (
          Point (static_cast<float> (x), static_cast<float> (y), static_cast<float> (z)));
      }
  }

  /** Resident memory of this process now, in bytes (Linux: /proc/self/statm). */
  double
  residentBytes ()
  {
    std::ifstream statm ("/proc/self/statm");
    double pages = 0.0, resident = 0.0;
    statm >> pages >> resident;
    return (resident * static_cast<double> (sysconf (_SC_PAGESIZE)));
  }

  double
  msSince (std::chrono::steady_clock::time_point start)
  {
    return (std::chrono::duration<double, std::milli> (std::chrono::steady_clock::now () - start)
              .count ());
  }
} // namespace

int
main (int argc, char** argv)
{
  const std::size_t points = argc > 1 ? std::strtoull (argv[1], nullptr, 10) : 10000000;
  const auto threads = static_cast<unsigned> (argc > 2 ? std::atoi (argv[2]) : 0);
  const double metres = static_cast<double> (points) / 1054.5; // 116 points a row, 9.09 rows a m

  // 1. One detection over the whole map, as the README builds it.
  {
    Cloud::Ptr map (new Cloud);
    map->reserve (points + points / 50);
    appendTunnel (0.0, metres, 1, *map);
    const double before = residentBytes ();
    const auto start = std::chrono::steady_clock::now ();
    pcl_frontier::FrontierDetection<Point> fd;
    fd.setNumberOfThreads (threads);
    fd.addFalsePositiveFilter (pcl::make_shared<pcl_frontier::NeighbourCountFilter<Point>> ());
    fd.setInputCloud (map);
    pcl::Indices frontiers;
    fd.filter (frontiers);
    const double first_ms = msSince (start);
    std::printf ("FrontierDetection: %zu points, %zu frontier points, first call %.0f ms, "
                 "%.1f bytes per point beyond the points\n",
                 map->size (), frontiers.size (), first_ms,
                 (residentBytes () - before) / static_cast<double> (map->size ()));
  }

  // 2. A map of as many points kept by a PointCloudMap (which drops the points closer than MPD,
  //    about a third of this grid), filled in pieces of 100 m, and its frontiers by
  //    IncrementalFrontiers' first update.
  pcl_frontier::PointCloudMap<Point> map;
  map.setNumberOfThreads (threads);
  for (double x = 0.0; map.size () < points; x += 100.0)
  {
    Cloud piece;
    appendTunnel (x, x + 100.0, 1 + static_cast<unsigned> (x), piece);
    map.insert (piece);
  }
  pcl_frontier::IncrementalFrontiers<Point> incremental;
  incremental.getDetector ()->setNumberOfThreads (threads);
  incremental.getDetector ()->addFalsePositiveFilter (
    pcl::make_shared<pcl_frontier::NeighbourCountFilter<Point>> ());
  incremental.setInputCloud (map.getCloud ());
  const auto start = std::chrono::steady_clock::now ();
  const auto changes = incremental.update ();
  const double update_ms = msSince (start);
  const auto size = static_cast<double> (map.size ());
  std::printf ("IncrementalFrontiers: %zu map points, %zu frontier points, first update %.0f ms, "
               "%.1f bytes per point beyond the points (PointCloudMap %.1f, "
               "IncrementalFrontiers %.1f)\n",
               map.size (), changes.became_frontier.size (), update_ms,
               static_cast<double> (map.overheadBytes () + incremental.memoryBytes ()) / size,
               static_cast<double> (map.overheadBytes ()) / size,
               static_cast<double> (incremental.memoryBytes ()) / size);
  return (0);
}
