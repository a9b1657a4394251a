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
 *             [--rings N] [--columns N] [--max-scans N] [--threads N] [--grid full|default|fixed]
 *             [--gap-disc M] [--gap-observed M] [--gap-area M2] [--causes FILE.csv] --out FILE.csv
 *
 *  Each chain is scored without and with the gap test (gapIsOpening below, a local test that
 *  lives here only); --causes writes the false frontiers of the standard rows and of each
 *  chain's best row by cause.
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

#include <pcl/kdtree/kdtree_flann.h>

#include <Eigen/Eigenvalues>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <deque>
#include <map>
#include <string>
#include <vector>

namespace
{
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;

  /** The recall floor and the default threshold of doc/underground.md's target. */
  constexpr double kRecallFloor = 0.9, kDefaultThreshold = 0.22;

  /** One chain: its filters, the hole filter's reach and N_h (reach 0: no hole filter), and
    * whether the gap test follows. */
  struct Variant
  {
      std::string chain;
      double reach = 0.0;
      unsigned int min_points = 0;
      bool gap = false;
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

  /** The gap test (analysis only): the ground truth's own rule, rebuilt from the map around one
    * candidate. The map points within the disc radius of it, near its fitted plane, are
    * projected onto the plane and rasterised; a cell is observed within the observation radius
    * of a projected point (the truth's 0.25 m and half an MPD for the thinning). The unobserved
    * cells within the seed radius of the candidate (a correct point lies within two match
    * distances of an opening) seed connected regions; the candidate is kept when one of them
    * reaches the disc's edge or covers the area (the truth's smallest opening), and is a hole
    * rim otherwise. Defaults: disc 1.5 m, observation 0.3 m, seed 0.7 m, area 1 m^2. */
  struct GapSettings
  {
      double disc = 1.5, observed = 0.3, seed = 0.7, area = 1.0;
  };
  /** The gap test's settings (--gap-disc, --gap-observed, --gap-area), in metres and m^2. */
  GapSettings gap_settings;
  constexpr double kGapCell = 0.05, kGapLnr = 0.35;

  /** Whether the gap test keeps the candidate \a index of \a map (searched by \a tree). */
  bool
  gapIsOpening (const Cloud& map, const pcl::KdTreeFLANN<pcl::PointXYZ>& tree, int index)
  {
    const Eigen::Vector3d p = map[index].getVector3fMap ().cast<double> ();
    pcl::Indices nn;
    std::vector<float> d2;
    tree.radiusSearch (map[index], gap_settings.disc, nn, d2);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero ();
    Eigen::Matrix3d outer = Eigen::Matrix3d::Zero ();
    int n = 0;
    for (std::size_t k = 0; k < nn.size (); ++k)
      if (d2[k] <= kGapLnr * kGapLnr)
      {
        const Eigen::Vector3d q = map[nn[k]].getVector3fMap ().cast<double> () - p;
        sum += q;
        outer += q * q.transpose ();
        ++n;
      }
    const Eigen::Vector3d mean = sum / n;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver (outer / n - mean * mean.transpose ());
    const Eigen::Vector3d normal = solver.eigenvectors ().col (0);
    const Eigen::Vector3d e1 = solver.eigenvectors ().col (2), e2 = normal.cross (e1);
    const int half = static_cast<int> (std::ceil (gap_settings.disc / kGapCell));
    const int side = 2 * half + 1;
    // 0 unobserved, 1 observed, 2 outside the disc.
    std::vector<std::uint8_t> grid (side * side, 0);
    for (int y = 0; y < side; ++y)
      for (int x = 0; x < side; ++x)
        if (std::hypot (x - half, y - half) * kGapCell > gap_settings.disc)
          grid[y * side + x] = 2;
    const int stamp = static_cast<int> (std::ceil (gap_settings.observed / kGapCell));
    for (const auto j : nn)
    {
      const Eigen::Vector3d v = map[j].getVector3fMap ().cast<double> () - p;
      const double u = v.dot (e1), w = v.dot (e2);
      // Near the plane: a margin for noise and a wall curving away with a radius of 3 m.
      if (std::abs (v.dot (normal)) > 0.1 + (u * u + w * w) / 6.0)
        continue;
      const int cx = static_cast<int> (std::lround (u / kGapCell)) + half;
      const int cy = static_cast<int> (std::lround (w / kGapCell)) + half;
      for (int y = std::max (0, cy - stamp); y <= std::min (side - 1, cy + stamp); ++y)
        for (int x = std::max (0, cx - stamp); x <= std::min (side - 1, cx + stamp); ++x)
          if (grid[y * side + x] == 0 &&
              std::hypot (x * kGapCell - u - half * kGapCell, y * kGapCell - w - half * kGapCell) <=
                gap_settings.observed)
            grid[y * side + x] = 1;
    }
    std::vector<std::uint8_t> seen (side * side, 0);
    const int seed = static_cast<int> (gap_settings.seed / kGapCell);
    for (int sy = half - seed; sy <= half + seed; ++sy)
      for (int sx = half - seed; sx <= half + seed; ++sx)
      {
        const int start = sy * side + sx;
        if (grid[start] != 0 || seen[start] || std::hypot (sx - half, sy - half) > seed)
          continue;
        std::deque<int> queue{start};
        seen[start] = 1;
        std::size_t area = 0;
        bool edge = false;
        while (!queue.empty ())
        {
          const int c = queue.front ();
          queue.pop_front ();
          ++area;
          const int cx = c % side, cy = c / side;
          const int next[4][2] = {{cx + 1, cy}, {cx - 1, cy}, {cx, cy + 1}, {cx, cy - 1}};
          for (const auto& q : next)
          {
            if (q[0] < 0 || q[1] < 0 || q[0] >= side || q[1] >= side)
            {
              edge = true;
              continue;
            }
            const int k = q[1] * side + q[0];
            edge = edge || grid[k] == 2;
            if (grid[k] == 0 && !seen[k])
            {
              seen[k] = 1;
              queue.push_back (k);
            }
          }
        }
        if (edge || area * kGapCell * kGapCell >= gap_settings.area)
          return (true);
      }
    return (false);
  }

  /** The false frontiers of \\a cloud by cause: no unobserved surface within 1 m (a hole in the
    * map that the truth's observation radius closes), unobserved surface within 1 m but no
    * opening (a patch below the smallest opening), an opening within 1 m but no true frontier
    * sample within the match distance (off the opening's band). */
  struct Causes
  {
      std::size_t correct = 0, closed_hole = 0, small_patch = 0, off_band = 0;
  };

  Causes
  falseFrontierCauses (const pcl_frontier::SurfaceGroundTruth& truth, const Cloud& cloud)
  {
    std::vector<pcl_frontier::Opening> openings;
    std::vector<std::uint8_t> frontier;
    truth.computeOpenings (openings, frontier);
    const auto& samples = truth.getSamples ();
    const auto& observed = truth.getObserved ();
    auto treeOf = [&] (const std::vector<int>& indices)
    {
      Cloud::Ptr subset (new Cloud);
      for (const int i : indices)
        subset->push_back (samples[i]);
      pcl::KdTreeFLANN<pcl::PointXYZ> tree;
      if (!subset->empty ())
        tree.setInputCloud (subset);
      return (std::make_pair (tree, !subset->empty ()));
    };
    std::vector<int> true_samples, unobserved, opening_samples;
    for (std::size_t i = 0; i < samples.size (); ++i)
    {
      if (frontier[i])
        true_samples.push_back (static_cast<int> (i));
      if (!observed[i])
        unobserved.push_back (static_cast<int> (i));
    }
    for (const auto& o : openings)
      opening_samples.insert (opening_samples.end (), o.samples.begin (), o.samples.end ());
    const auto truth_tree = treeOf (true_samples), unobserved_tree = treeOf (unobserved),
               opening_tree = treeOf (opening_samples);
    auto within = [] (const std::pair<pcl::KdTreeFLANN<pcl::PointXYZ>, bool>& tree,
                      const pcl::PointXYZ& p, double r)
    {
      pcl::Indices nn;
      std::vector<float> d2;
      return (tree.second && tree.first.radiusSearch (p, r, nn, d2, 1) > 0);
    };
    Causes causes;
    for (const auto& p : cloud)
      if (within (truth_tree, p, 0.35))
        ++causes.correct;
      else if (!within (unobserved_tree, p, 1.0))
        ++causes.closed_hole;
      else if (!within (opening_tree, p, 1.0))
        ++causes.small_patch;
      else
        ++causes.off_band;
    return (causes);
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

  /** The fresh-seed rule's second setting (doc/underground.md): the hole filter with R 2.5 LNR
    * and N_h 8 at T 0.20, then the gap test. */
  constexpr double kFixedReach = 2.5, kFixedThreshold = 0.20;
  constexpr unsigned int kFixedMinPoints = 8;

  /** The grids: every setting, the standard chains at T 0.22 only, or those and the rule's
    * second setting at T 0.10, 0.20 and 0.22 with two bounds on recall: the plain score alone
    * (chain "none") and every map point (chain "map", T 0). */
  enum class Grid
  {
    Full,
    Default,
    Fixed
  };

  /** The chains of the sweep: each chain alone, and with the hole filter over R x N_h (the
    * default and fixed grids: its defaults, and the rule's setting), each without and with the
    * gap test. */
  std::vector<Variant>
  makeVariants (Grid grid)
  {
    const double reaches[] = {2.0, 2.5, 3.0, 4.0};
    const unsigned int min_points[] = {1, 2, 3, 5, 8, 12};
    std::vector<Variant> variants;
    if (grid == Grid::Fixed)
      variants.push_back ({"none", 0.0, 0, false});
    for (const bool gap : {false, true})
      for (const char* chain : {"count", "plane_projection"})
      {
        variants.push_back ({chain, 0.0, 0, gap});
        variants.push_back ({chain, pcl_frontier::FrontierDefaults::hole_reach,
                             pcl_frontier::FrontierDefaults::hole_min_points, gap});
        if (grid == Grid::Fixed)
          variants.push_back ({chain, kFixedReach, kFixedMinPoints, gap});
        if (grid != Grid::Full)
          continue;
        for (const double reach : reaches)
          for (const unsigned int n : min_points)
            if (reach != pcl_frontier::FrontierDefaults::hole_reach ||
                n != pcl_frontier::FrontierDefaults::hole_min_points)
              variants.push_back ({chain, reach, n, gap});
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
    std::snprintf (text, sizeof (text),
                   "%s%s%s R %g N_h %u T %.2f: %zu points, %.3f / %.3f, %zu of %zu",
                   row.variant.chain.c_str (), row.variant.reach > 0.0 ? "+hole" : "",
                   row.variant.gap ? "+gap" : "", row.variant.reach, row.variant.min_points,
                   row.threshold, row.score.frontier_points, row.score.precision, row.score.recall,
                   row.score.openings_found, row.score.openings_total);
    return (text);
  }

  /** Every variant's frontiers at every threshold of \a thresholds on \a map, as rows to
    * score and their clouds. */
  void
  sweepRows (const Cloud::ConstPtr& map, const std::vector<double>& thresholds, Grid grid,
             unsigned int threads, std::vector<Row>& rows, std::vector<Cloud::ConstPtr>& clouds)
  {
    // The gap test's verdict per map point, computed for the candidates of the chains alone
    // (every variant's frontiers are among them).
    std::vector<std::int8_t> gap (map->size (), -1);
    if (grid == Grid::Fixed)
    {
      clouds.push_back (map);
      rows.push_back ({{"map", 0.0, 0, false}, 0.0, {}});
    }
    pcl::KdTreeFLANN<pcl::PointXYZ> tree;
    tree.setInputCloud (map);
    for (const auto& variant : makeVariants (grid))
    {
      pcl::Indices found;
      std::vector<float> scores;
      detect (map, variant, thresholds.front (), threads, found, scores);
      if (variant.gap)
      {
#pragma omp parallel for num_threads(threads) schedule(dynamic, 16)
        for (std::ptrdiff_t k = 0; k < static_cast<std::ptrdiff_t> (found.size ()); ++k)
          if (gap[found[k]] < 0)
            gap[found[k]] = gapIsOpening (*map, tree, found[k]) ? 1 : 0;
      }
      for (const double t : thresholds)
      {
        Cloud::Ptr cloud (new Cloud);
        for (std::size_t k = 0; k < found.size (); ++k)
          if (static_cast<double> (scores[k]) > t && (!variant.gap || gap[found[k]] == 1))
            cloud->push_back ((*map)[found[k]]);
        clouds.push_back (cloud);
        rows.push_back ({variant, t, {}});
      }
    }
  }

  /** Whether \a row is one of the standard chains at the default T (no hole filter or its
    * defaults, without the gap test). */
  bool
  isDefault (const Row& row)
  {
    return (row.threshold == kDefaultThreshold && !row.variant.gap &&
            (row.variant.reach == 0.0 ||
             (row.variant.reach == pcl_frontier::FrontierDefaults::hole_reach &&
              row.variant.min_points == pcl_frontier::FrontierDefaults::hole_min_points)));
  }

  /** Print the standard rows and each chain's best row at the recall floor (without and with
    * the gap test), with their false frontiers by cause; into \a causes_out as CSV too. */
  void
  report (const pcl_frontier::SurfaceGroundTruth& truth, const std::vector<Row>& rows,
          const std::vector<Cloud::ConstPtr>& clouds, const std::string& head,
          std::ostream* causes_out)
  {
    std::vector<std::pair<std::string, std::size_t> > picked;
    for (std::size_t k = 0; k < rows.size (); ++k)
      if (isDefault (rows[k]))
        picked.emplace_back ("default", k);
      else if (rows[k].variant.gap && rows[k].variant.reach == kFixedReach &&
               rows[k].variant.min_points == kFixedMinPoints &&
               rows[k].threshold == kFixedThreshold)
        picked.emplace_back ("fixed", k);
    for (const bool gap : {false, true})
      for (const char* chain : {"count", "plane_projection"})
      {
        std::size_t best = rows.size ();
        for (std::size_t k = 0; k < rows.size (); ++k)
          if (rows[k].variant.chain == chain && rows[k].variant.gap == gap &&
              meetsFloor (rows[k]) &&
              (best == rows.size () || rows[k].score.precision > rows[best].score.precision))
            best = k;
        if (best < rows.size ())
          picked.emplace_back ("best", best);
        else
          std::printf ("  best at recall >= %.1f, every opening: none for %s%s\n", kRecallFloor,
                       chain, gap ? "+gap" : "");
      }
    for (const auto& pick : picked)
    {
      const Row& row = rows[pick.second];
      const Causes c = falseFrontierCauses (truth, *clouds[pick.second]);
      std::printf ("  %s %s; false: %zu closed holes, %zu small patches, %zu off the band\n",
                   pick.first.c_str (), cell (row).c_str (), c.closed_hole, c.small_patch,
                   c.off_band);
      if (causes_out)
        *causes_out << head << pick.first << "," << row.variant.chain << "," << row.variant.reach
                    << "," << row.variant.min_points << "," << int (row.variant.gap) << ","
                    << row.threshold << "," << row.score.frontier_points << ","
                    << row.score.precision << "," << row.score.recall << ","
                    << row.score.openings_found << "," << row.score.openings_total << ","
                    << c.correct << "," << c.closed_hole << "," << c.small_patch << ","
                    << c.off_band << "\n";
    }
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
                  "[--grid full|default|fixed] [--causes FILE.csv] --out FILE.csv\n",
                  argv[0]);
    return (1);
  }
  auto value = [&] (const char* name, double fallback)
  {
    return (options.count (name) ? std::stod (options.at (name)) : fallback);
  };
  const auto seed = static_cast<std::uint32_t> (value ("--seed", 1.0));
  const auto threads = static_cast<unsigned int> (value ("--threads", 2.0));
  const std::string grid_name = options.count ("--grid") ? options.at ("--grid") : "full";
  const Grid grid = grid_name == "fixed"     ? Grid::Fixed
                    : grid_name == "default" ? Grid::Default
                                             : Grid::Full;
  gap_settings.disc = value ("--gap-disc", gap_settings.disc);
  gap_settings.observed = value ("--gap-observed", gap_settings.observed);
  gap_settings.area = value ("--gap-area", gap_settings.area);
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
  if (grid == Grid::Fixed)
    thresholds = {0.10, kFixedThreshold, kDefaultThreshold};
  if (grid == Grid::Full)
    thresholds = {0.10, 0.12, 0.14, 0.16, 0.18, 0.20, 0.22,
                  0.24, 0.26, 0.28, 0.30, 0.33, 0.36, 0.40};
  std::vector<Row> rows;
  std::vector<Cloud::ConstPtr> clouds;
  sweepRows (map, thresholds, grid, threads, rows, clouds);
  const auto evaluations = simulation.getGroundTruth ().evaluate (clouds);
  for (std::size_t k = 0; k < rows.size (); ++k)
    rows[k].score = evaluations[k];
  const double total_s =
    std::chrono::duration<double> (std::chrono::steady_clock::now () - start).count ();

  std::ofstream out (options.at ("--out"));
  out << "world,seed,map_points,chain,hole_reach,hole_min_points,gap,threshold,frontier_points,"
         "precision,recall,openings_total,openings_found,meets_floor\n";
  for (const auto& row : rows)
  {
    char text[256];
    std::snprintf (text, sizeof (text), "%s,%u,%zu,%s,%g,%u,%d,%g,%zu,%.6g,%.6g,%zu,%zu,%d\n",
                   name.c_str (), seed, map->size (), row.variant.chain.c_str (), row.variant.reach,
                   row.variant.min_points, int (row.variant.gap), row.threshold,
                   row.score.frontier_points, row.score.precision, row.score.recall,
                   row.score.openings_total, row.score.openings_found, meetsFloor (row) ? 1 : 0);
    out << text;
  }
  if (!out)
  {
    std::fprintf (stderr, "cannot write %s\n", options.at ("--out").c_str ());
    return (1);
  }
  std::printf ("%s seed %u: %zu scans, %zu map points, %zu rows; run %.1f s, total %.1f s\n",
               name.c_str (), seed, poses.size (), map->size (), rows.size (), run_s, total_s);
  std::ofstream causes;
  if (options.count ("--causes"))
  {
    causes.open (options.at ("--causes"));
    causes << "world,seed,row,chain,hole_reach,hole_min_points,gap,threshold,frontier_points,"
              "precision,recall,openings_found,openings_total,correct,closed_hole,small_patch,"
              "off_band\n";
  }
  report (simulation.getGroundTruth (), rows, clouds, name + "," + std::to_string (seed) + ",",
          options.count ("--causes") ? &causes : nullptr);
  return (0);
}
