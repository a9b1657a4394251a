/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file hole_sweep.cpp
 *  \brief doc/underground.md's hole-filter tables: one standard run of a world as
 *  pcl_frontier_explore_sim makes it (map only), then, on the final map and one ground truth,
 *  the count and plane_projection chains with and without the hole filter, over a grid of the
 *  score threshold T and the hole filter's reach R and N_h, and the best operating point with
 *  recall at least 0.9 and every opening found.
 *
 *  hole_sweep (--scenario WORLD [--seed S] | --world MESH --trajectory CSV [--seed S])
 *             [--rings N] [--columns N] [--max-scans N] [--threads N] [--grid full|default]
 *             --out FILE.csv
 *
 *  The run is pcl_frontier_explore_sim's with the same options (OS1-64, noise 0.02 m, poses
 *  every 1.5 m along the main route, MPD 0.1 m, LNR 0.35 m); the chains are FrontierDetection
 *  on the final map, which the simulation's incremental update equals. A filter's decision
 *  does not read T, so each chain is detected once at the grid's lowest T and its frontiers at
 *  a higher T are those whose plain score exceeds it. Every row is scored by
 *  SurfaceGroundTruth::evaluate, as the CLI scores its rows.
 */
#include <pcl_frontier/evaluation/exploration_simulation.h>
#include <pcl_frontier/filters/filter_chain.h>
#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/sim/trajectory.h>
#include <pcl_frontier/sim/world_generator.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace
{
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;

  /** The recall floor and the default threshold of doc/underground.md's target. */
  constexpr double kRecallFloor = 0.9, kDefaultThreshold = 0.22;

  /** One chain: its filters and the hole filter's reach and N_h (reach 0: no hole filter). */
  struct Variant
  {
      std::string chain;
      double reach = 0.0;
      unsigned int min_points = 0;
  };

  /** One scored row of the sweep. */
  struct Row
  {
      Variant variant;
      double threshold = 0.0;
      pcl_frontier::FrontierEvaluation score;
  };

  /** The frontiers of \a variant at \a threshold on \a map, with their plain scores. */
  void
  detect (const Cloud::ConstPtr& map, const Variant& variant, double threshold,
          unsigned int threads, pcl::Indices& found, std::vector<float>& scores)
  {
    pcl_frontier::FilterChainThresholds thresholds;
    std::string names = variant.chain;
    if (variant.reach > 0.0)
    {
      names += ",hole";
      thresholds.hole_reach = variant.reach;
      thresholds.hole_min_points = variant.min_points;
    }
    std::vector<pcl_frontier::FrontierFilter<pcl::PointXYZ>::Ptr> filters;
    pcl_frontier::makeFalsePositiveFilters<pcl::PointXYZ> (pcl_frontier::splitFilterChain (names),
                                                           filters, thresholds);
    pcl_frontier::FrontierDetection<pcl::PointXYZ> detector;
    detector.setMinPointDistance (pcl_frontier::FrontierDefaults::min_point_distance);
    detector.setRadiusSearch (pcl_frontier::FrontierDefaults::radius);
    detector.setThreshold (threshold);
    detector.setNumberOfThreads (threads);
    detector.setFalsePositiveFilters (filters);
    detector.setInputCloud (map);
    detector.filter (found);
    scores.clear ();
    for (const auto i : found)
      scores.push_back (detector.getScores ()[i].score);
  }

  /** The options, as "--name value" pairs; false on a malformed line. */
  bool
  parseOptions (int argc, char** argv, std::map<std::string, std::string>& options)
  {
    for (int i = 1; i < argc; i += 2)
    {
      const std::string name = argv[i];
      if (name.rfind ("--", 0) != 0 || i + 1 >= argc)
        return (false);
      options[name] = argv[i + 1];
    }
    return (options.count ("--out") > 0 &&
            (options.count ("--scenario") > 0) !=
              (options.count ("--world") > 0 && options.count ("--trajectory") > 0));
  }

  /** The world and poses of the options, as pcl_frontier_explore_sim makes them. */
  bool
  makeRun (const std::map<std::string, std::string>& options, std::uint32_t seed,
           pcl_frontier::World& world, pcl_frontier::PoseVector& poses, std::string& name)
  {
    if (options.count ("--scenario"))
    {
      pcl_frontier::WorldType type;
      if (!pcl_frontier::parseWorldType (options.at ("--scenario"), type))
        return (false);
      pcl_frontier::WorldGenerator generator;
      generator.setSeed (seed);
      world = generator.generate (type);
      poses = pcl_frontier::centreLineTrajectory (world.centre_line, 1.5);
      name = options.at ("--scenario");
    }
    else
    {
      if (!pcl_frontier::loadWorld (options.at ("--world"), world) ||
          !pcl_frontier::loadTrajectory (options.at ("--trajectory"), poses))
        return (false);
      name = "mesh";
    }
    if (options.count ("--max-scans"))
    {
      const std::size_t max_scans = std::stoul (options.at ("--max-scans"));
      if (max_scans > 0 && poses.size () > max_scans)
        poses.resize (max_scans);
    }
    return (!world.empty () && !poses.empty ());
  }

  /** The chains of the sweep: each chain alone, and with the hole filter over R x N_h (the
    * "default" grid: its defaults only). */
  std::vector<Variant>
  makeVariants (bool full)
  {
    const double reaches[] = {2.0, 2.5, 3.0, 4.0};
    const unsigned int min_points[] = {1, 2, 3, 5, 8, 12};
    std::vector<Variant> variants;
    for (const char* chain : {"count", "plane_projection"})
    {
      variants.push_back ({chain, 0.0, 0});
      variants.push_back ({chain, pcl_frontier::FrontierDefaults::hole_reach,
                           pcl_frontier::FrontierDefaults::hole_min_points});
      if (!full)
        continue;
      for (const double reach : reaches)
        for (const unsigned int n : min_points)
          if (reach != pcl_frontier::FrontierDefaults::hole_reach ||
              n != pcl_frontier::FrontierDefaults::hole_min_points)
            variants.push_back ({chain, reach, n});
    }
    return (variants);
  }

  /** Whether \a row meets the target's recall floor and finds every opening. */
  bool
  meetsFloor (const Row& row)
  {
    return (row.score.recall >= kRecallFloor &&
            row.score.openings_found == row.score.openings_total);
  }

  /** "points P / R / found of total" of \a row. */
  std::string
  cell (const Row& row)
  {
    char text[160];
    std::snprintf (
      text, sizeof (text), "%s%s R %g N_h %u T %.2f: %zu points, %.3f / %.3f, %zu of %zu",
      row.variant.chain.c_str (), row.variant.reach > 0.0 ? "+hole" : "", row.variant.reach,
      row.variant.min_points, row.threshold, row.score.frontier_points, row.score.precision,
      row.score.recall, row.score.openings_found, row.score.openings_total);
    return (text);
  }
} // namespace

int
main (int argc, char** argv)
{
  std::map<std::string, std::string> options;
  if (!parseOptions (argc, argv, options))
  {
    std::fprintf (stderr,
                  "usage: %s (--scenario WORLD | --world MESH --trajectory CSV) [--seed S] "
                  "[--rings N] [--columns N] [--max-scans N] [--threads N] "
                  "[--grid full|default] --out FILE.csv\n",
                  argv[0]);
    return (1);
  }
  auto value = [&] (const char* name, double fallback)
  {
    return (options.count (name) ? std::stod (options.at (name)) : fallback);
  };
  const auto seed = static_cast<std::uint32_t> (value ("--seed", 1.0));
  const auto threads = static_cast<unsigned int> (value ("--threads", 2.0));
  const bool full = !options.count ("--grid") || options.at ("--grid") == "full";
  pcl_frontier::World world;
  pcl_frontier::PoseVector poses;
  std::string name;
  if (!makeRun (options, seed, world, poses, name))
  {
    std::fprintf (stderr, "cannot make the world or its poses\n");
    return (1);
  }
  pcl_frontier::BeamPattern pattern;
  pattern.rings = static_cast<int> (value ("--rings", pattern.rings));
  pattern.columns = static_cast<int> (value ("--columns", pattern.columns));
  pcl_frontier::ExplorationParameters parameters;
  parameters.threads = threads;
  parameters.voxel_baseline = false;
  parameters.point_cloud_frontiers = false;
  pcl_frontier::ExplorationSimulation simulation;
  simulation.setParameters (parameters);
  simulation.getLidar ().setBeamPattern (pattern);
  simulation.getLidar ().setRangeNoiseStdDev (0.02);
  simulation.getLidar ().setSeed (seed);
  simulation.getGroundTruth ().setSeed (seed);
  if (!simulation.setWorld (world))
    return (1);
  const auto start = std::chrono::steady_clock::now ();
  for (const auto& pose : poses)
  {
    pcl_frontier::ScanRecord record;
    simulation.step (pose, record);
  }
  const Cloud::ConstPtr map = simulation.getMap ().getCloud ();
  const double run_s =
    std::chrono::duration<double> (std::chrono::steady_clock::now () - start).count ();

  std::vector<double> thresholds{kDefaultThreshold};
  if (full)
    thresholds = {0.10, 0.12, 0.14, 0.16, 0.18, 0.20, 0.22,
                  0.24, 0.26, 0.28, 0.30, 0.33, 0.36, 0.40};
  std::vector<Row> rows;
  std::vector<Cloud::ConstPtr> clouds;
  for (const auto& variant : makeVariants (full))
  {
    pcl::Indices found;
    std::vector<float> scores;
    detect (map, variant, thresholds.front (), threads, found, scores);
    for (const double t : thresholds)
    {
      Cloud::Ptr cloud (new Cloud);
      for (std::size_t k = 0; k < found.size (); ++k)
        if (static_cast<double> (scores[k]) > t)
          cloud->push_back ((*map)[found[k]]);
      clouds.push_back (cloud);
      rows.push_back ({variant, t, {}});
    }
  }
  const auto evaluations = simulation.getGroundTruth ().evaluate (clouds);
  for (std::size_t k = 0; k < rows.size (); ++k)
    rows[k].score = evaluations[k];
  const double total_s =
    std::chrono::duration<double> (std::chrono::steady_clock::now () - start).count ();

  std::ofstream out (options.at ("--out"));
  out << "world,seed,map_points,chain,hole_reach,hole_min_points,threshold,frontier_points,"
         "precision,recall,openings_total,openings_found,meets_floor\n";
  for (const auto& row : rows)
  {
    char text[256];
    std::snprintf (text, sizeof (text), "%s,%u,%zu,%s,%g,%u,%g,%zu,%.6g,%.6g,%zu,%zu,%d\n",
                   name.c_str (), seed, map->size (), row.variant.chain.c_str (), row.variant.reach,
                   row.variant.min_points, row.threshold, row.score.frontier_points,
                   row.score.precision, row.score.recall, row.score.openings_total,
                   row.score.openings_found, meetsFloor (row) ? 1 : 0);
    out << text;
  }
  if (!out)
  {
    std::fprintf (stderr, "cannot write %s\n", options.at ("--out").c_str ());
    return (1);
  }
  std::printf ("%s seed %u: %zu scans, %zu map points, %zu rows; run %.1f s, total %.1f s\n",
               name.c_str (), seed, poses.size (), map->size (), rows.size (), run_s, total_s);
  for (const auto& row : rows)
    if (row.threshold == kDefaultThreshold &&
        (row.variant.reach == 0.0 ||
         (row.variant.reach == pcl_frontier::FrontierDefaults::hole_reach &&
          row.variant.min_points == pcl_frontier::FrontierDefaults::hole_min_points)))
      std::printf ("  default %s\n", cell (row).c_str ());
  for (const char* chain : {"count", "plane_projection"})
  {
    const Row* best = nullptr;
    for (const auto& row : rows)
      if (row.variant.chain == chain && meetsFloor (row) &&
          (!best || row.score.precision > best->score.precision))
        best = &row;
    if (best)
      std::printf ("  best at recall >= %.1f, every opening: %s\n", kRecallFloor,
                   cell (*best).c_str ());
    else
      std::printf ("  best at recall >= %.1f, every opening: none for %s\n", kRecallFloor, chain);
  }
  return (0);
}
