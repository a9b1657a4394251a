/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "explore_sim_autonomous.h"
#include "cli_common.h"
#ifdef PCL_FRONTIER_HAVE_ROSBAG
#include "scan_bag_writer.h"
#endif

#include <pcl_frontier/evaluation/autonomous_exploration.h>

#include <pcl/console/print.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sstream>
#include <vector>

namespace pcl_frontier_cli
{
  namespace
  {
    /** The settings of --autonomous. */
    struct LoopSettings
    {
        pcl_frontier::AutonomousParameters loop;
        Eigen::Vector3f start = Eigen::Vector3f::Zero ();
        std::vector<pcl_frontier::ExplorationMethod> methods;
        std::vector<double> drifts{0.0};
    };

    /** The names of --ranking: true for the nearest goal first. */
    constexpr pcl_frontier::parse::EnumName<bool> kRankingNames[] = {{false, "utility"},
                                                                     {true, "nearest"}};

    /** Read and check the --autonomous options; false after one error line. */
    bool
    parseLoop (const OptionMap& options, const pcl_frontier::World& world, LoopSettings& s)
    {
      std::vector<double> start;
      if (!options.count ("--start") ||
          !pcl_frontier::parse::parseNumberList (options.at ("--start"), start) ||
          start.size () != 3)
      {
        fail ("option --start needs x,y,z (the sensor's start, metres), got '%s'.",
              options.count ("--start") ? options.at ("--start").c_str () : "");
        return (false);
      }
      s.start = Eigen::Vector3f (static_cast<float> (start[0]), static_cast<float> (start[1]),
                                 static_cast<float> (start[2]));
      double max_path = 0.0, max_cycles = 0.0, visits = s.loop.max_visits,
             spacing = s.loop.scan_spacing, close = s.loop.close_scans,
             close_radius = s.loop.close_radius, view_share = s.loop.view_share;
      if (!number (options, "--max-path", max_path) ||
          !integer (options, "--max-cycles", 0, 1e9, max_cycles) ||
          !integer (options, "--max-visits", 1, 1e6, visits) ||
          !integer (options, "--close-scans", 0, 1e6, close) ||
          !number (options, "--close-radius", close_radius) ||
          !number (options, "--view-share", view_share) ||
          !number (options, "--scan-spacing", spacing))
        return (false);
      if (options.count ("--max-path") && !(max_path > 0.0))
      {
        fail ("option --max-path must be positive, got %g.", max_path);
        return (false);
      }
      if (!(spacing > 0.0))
      {
        fail ("option --scan-spacing must be positive, got %g.", spacing);
        return (false);
      }
      if (!(view_share >= 0.0 && view_share <= 1.0))
      {
        fail ("option --view-share must be in [0, 1], got %g.", view_share);
        return (false);
      }
      s.loop.view_share = view_share;
      const double passages = pcl_frontier::passageLength (world.centre_line);
      if (!options.count ("--max-path"))
      {
        if (!(passages > 0.0))
        {
          fail ("the world has no centre line to size the path budget: give --max-path METRES.");
          return (false);
        }
        max_path = 3.0 * passages;
      }
      s.loop.max_path = max_path;
      s.loop.max_cycles = static_cast<std::size_t> (max_cycles);
      s.loop.max_visits = static_cast<unsigned int> (visits);
      s.loop.close_scans = static_cast<unsigned int> (close);
      s.loop.close_radius = close_radius;
      s.loop.nearest_first = true;
      if (options.count ("--ranking") &&
          !pcl_frontier::parse::enumFromName (kRankingNames, options.at ("--ranking"),
                                              s.loop.nearest_first))
      {
        fail ("option --ranking must be %s, got '%s'.",
              pcl_frontier::parse::enumNames (kRankingNames).c_str (),
              options.at ("--ranking").c_str ());
        return (false);
      }
      s.loop.scan_spacing = spacing;
      const std::string methods =
        options.count ("--methods") ? options.at ("--methods") : "point_cloud,voxel";
      std::stringstream stream (methods);
      std::string name;
      while (std::getline (stream, name, ','))
      {
        pcl_frontier::ExplorationMethod m;
        if (!pcl_frontier::parseExplorationMethod (name, m) ||
            std::find (s.methods.begin (), s.methods.end (), m) != s.methods.end ())
        {
          fail ("option --methods: unknown or repeated method '%s' in '%s' (use point_cloud, "
                "voxel, voxel_nearest).",
                name.c_str (), methods.c_str ());
          return (false);
        }
        s.methods.push_back (m);
      }
      if (s.methods.empty () || methods.back () == ',')
      {
        fail ("option --methods needs a list of point_cloud, voxel, voxel_nearest, got '%s'.",
              methods.c_str ());
        return (false);
      }
      if (options.count ("--pose-drift"))
      {
        bool ok = pcl_frontier::parse::parseNumberList (options.at ("--pose-drift"), s.drifts);
        for (const double d : s.drifts)
          ok = ok && d >= 0.0;
        if (!ok)
        {
          fail ("option --pose-drift needs SIGMA[,SIGMA...] (>= 0, metres and degrees per "
                "metre), got '%s'.",
                options.at ("--pose-drift").c_str ());
          return (false);
        }
      }
      return (true);
    }

    /** One run: a method at a drift, its records and path. */
    struct RunResult
    {
        pcl_frontier::ExplorationMethod method;
        double drift = 0.0;
        std::vector<pcl_frontier::CycleRecord> cycles;
        pcl_frontier::ExplorationSummary summary;
        pcl_frontier::PoseVector path;
        double wall_s = 0.0;
        /** With --register given: the map's size and share within 2 MPD of the surface. */
        std::size_t map_points = 0;
        double surface_share = 0.0;
        /** With --see-through given: the map's points within 2 MPD of the surface. */
        std::size_t near_surface = 0;
    };

    std::string
    runLabel (const RunResult& r, bool with_drift)
    {
      std::string label = pcl_frontier::methodName (r.method);
      if (with_drift)
        label += " drift " + formatNumber (r.drift);
      return (label);
    }

    /** exploration.csv, exploration_summary.csv and paths.csv into \a dir. */
    bool
    writeTables (const std::string& dir, const std::vector<RunResult>& runs, int registering,
                 int see_through)
    {
      std::ostringstream cycles, summary, paths;
      cycles << "method,cycle,path_length,observed_fraction,goals_left,cpu_ms,pose_drift\n";
      summary << "method,cycles,path_length,observed_fraction,finished,cpu_s,pose_drift,"
                 "precision,frontier_points,scans"
              << (registering >= 0 ? ",register,rejected_alignments,map_points,"
                                     "map_surface_share_2mpd,trajectory_error_mean,"
                                     "trajectory_error_max"
                                   : "")
              << (see_through >= 0 ? ",see_through,removed_points,removed_near_surface,"
                                     "map_near_surface"
                                   : "")
              << "\n";
      paths << "method,pose_drift,scan,x,y,z\n";
      for (const auto& r : runs)
      {
        const char* name = pcl_frontier::methodName (r.method);
        const std::string drift = formatNumber (r.drift);
        for (const auto& c : r.cycles)
          cycles << name << "," << c.cycle << "," << formatNumber (c.path_length) << ","
                 << formatNumber (c.observed_fraction) << "," << c.goals_left << ","
                 << formatNumber (c.cpu_ms) << "," << drift << "\n";
        const auto& s = r.summary;
        summary << name << "," << s.cycles << "," << formatNumber (s.path_length) << ","
                << formatNumber (s.observed_fraction) << "," << int (s.finished) << ","
                << formatNumber (s.cpu_s) << "," << drift << "," << formatNumber (s.precision)
                << "," << s.frontier_points << "," << s.scans;
        if (registering >= 0)
          summary << "," << registering << "," << s.rejected_alignments << "," << r.map_points
                  << "," << formatNumber (r.surface_share) << ","
                  << formatNumber (s.trajectory_error_mean) << ","
                  << formatNumber (s.trajectory_error_max);
        if (see_through >= 0)
          summary << "," << see_through << "," << s.removed_points << "," << s.removed_near_surface
                  << "," << r.near_surface;
        summary << "\n";
        for (std::size_t k = 0; k < r.path.size (); ++k)
        {
          const Eigen::Vector3f t = r.path[k].translation ();
          paths << name << "," << drift << "," << k << "," << formatNumber (t.x ()) << ","
                << formatNumber (t.y ()) << "," << formatNumber (t.z ()) << "\n";
        }
      }
      return (saveText (dir + "/exploration.csv", cycles.str ()) &&
              saveText (dir + "/exploration_summary.csv", summary.str ()) &&
              saveText (dir + "/paths.csv", paths.str ()));
    }

    /** moving_things.csv (a world with people or a door): TrailAudit's figures per run. */
    bool
    writeMovingThings (const std::string& dir, const std::vector<RunResult>& runs)
    {
      std::ostringstream out;
      out << "method,pose_drift,scans,trail_inserted,trail_checked,trail_left,trail_left_share,"
             "trail_present,door_inserted,door_present,static_inserted,static_removed,static_"
             "removed_share,clusters,"
             "trail_clusters,trail_cluster_cycles,door_open_scan,door_frontier_scan\n";
      for (const auto& r : runs)
      {
        const pcl_frontier::TrailAuditResult& m = r.summary.moving;
        out << pcl_frontier::methodName (r.method) << "," << formatNumber (r.drift) << ","
            << r.summary.scans << "," << m.trail_inserted << "," << m.trail_checked << ","
            << m.trail_left << "," << formatNumber (m.trailLeftShare ()) << "," << m.trail_present
            << "," << m.door_inserted << "," << m.door_present << "," << m.static_inserted << ","
            << m.static_removed << "," << formatNumber (m.staticRemovedShare ()) << ","
            << m.clusters << "," << m.trail_clusters << "," << m.trail_cluster_cycles << ","
            << m.door_open_scan << "," << m.door_frontier_scan << "\n";
      }
      std::fprintf (stderr, "%s", out.str ().c_str ());
      return (saveText (dir + "/moving_things.csv", out.str ()));
    }

    /** coverage.png and paths_top_view.png; false when gnuplot fails. */
    bool
    plot (const std::string& dir, const std::string& world_name, const std::vector<RunResult>& runs,
          const pcl::PointCloud<pcl::PointXYZ>& map)
    {
      const bool with_drift = runs.size () > 1 && runs.front ().drift != runs.back ().drift;
      std::ostringstream data, gp;
      for (const auto& r : runs)
      {
        data << "0 0\n";
        for (const auto& c : r.cycles)
          data << c.path_length << " " << 100.0 * c.observed_fraction << "\n";
        data << "\n\n";
      }
      gp << "set key bottom right\nset grid\nset xlabel 'path length [m]'\n"
         << "set ylabel 'observed surface [%]'\nset yrange [0:100]\n"
         << "set title '" << world_name << ": coverage against distance driven' noenhanced\n"
         << "plot ";
      for (std::size_t k = 0; k < runs.size (); ++k)
        gp << (k ? ", " : "") << "DATA index " << k << " using 1:2 with linespoints pt 7 ps 0.5 "
           << "title '" << runLabel (runs[k], with_drift) << "' noenhanced";
      gp << "\n";
      if (!gnuplotPng (dir, dir + "/coverage.png", "1200,800", data.str (), gp.str ()))
        return (false);

      std::ostringstream top, gq;
      for (const auto& p : map)
        top << p.x << " " << p.y << "\n";
      top << "\n\n";
      for (const auto& r : runs)
      {
        for (const auto& pose : r.path)
          top << pose.translation ().x () << " " << pose.translation ().y () << "\n";
        top << "\n\n";
      }
      gq << "set size ratio -1\nset key top left opaque\nset xlabel 'x [m]'\nset ylabel 'y [m]'\n"
         << "set title '" << world_name << ": map from above and each run''s path (true poses)' "
         << "noenhanced\nplot DATA index 0 using 1:2 with dots lc rgb '#a8a8a8' title 'map ("
         << runLabel (runs.front (), with_drift) << ")' noenhanced";
      for (std::size_t k = 0; k < runs.size (); ++k)
        gq << ", '' index " << k + 1 << " using 1:2 with linespoints lw 2 pt 7 ps 0.4 title '"
           << runLabel (runs[k], with_drift) << "' noenhanced";
      gq << "\n";
      return (gnuplotPng (dir, dir + "/paths_top_view.png", "1600,1200", top.str (), gq.str ()));
    }
  } // namespace

  void
  printAutonomousHelp ()
  {
    std::printf (
      "\n  --autonomous        explore instead of following a trajectory: scan, map, frontiers,\n"
      "                      goals, plan on the mapped floor, drive, repeat (doc/tools.md)\n"
      "  --start x,y,z       the sensor's start position, m (required with --autonomous)\n"
      "  --max-path M        path budget, m (default 3 x the passages' length; a --world\n"
      "                      mesh has no centre line and needs it)\n"
      "  --max-cycles N      cycle budget (default 0: none)\n"
      "  --methods LIST      point_cloud, voxel, voxel_nearest (default point_cloud,voxel)\n"
      "  --pose-drift LIST   odometry drift SIGMA[,SIGMA...]: metres and degrees per metre\n"
      "                      driven, one run per method and value (default 0)\n"
      "  --scan-spacing X    metres driven between scans (default 2)\n"
      "  --max-visits N      visits after which a goal still chosen is retired (default 2)\n"
      "  --close-scans N     scans within --close-radius of a goal whose cluster grew by no\n"
      "                      tenth since, after which it is set aside as a shadow\n"
      "                      (default 0: never)\n"
      "  --close-radius M    that distance, m (default 2)\n"
      "  --view-share S      share of a cluster a goal pose must have in the lidar's\n"
      "                      elevation band and range; 0: no test (default 0.5)\n"
      "  --ranking R         nearest (path cost alone; voxel_nearest always) or utility\n"
      "                      (size against path cost), for every method (default nearest)\n"
      "  --out DIR           (with --autonomous) exploration.csv, exploration_summary.csv,\n"
      "                      paths.csv, coverage.png, paths_top_view.png (and\n"
      "                      moving_things.csv with --people or --door)\n");
  }

  int
  runAutonomous (const OptionMap& options, const pcl_frontier::World& world,
                 const AutonomousInputs& inputs)
  {
    LoopSettings settings;
    if (!parseLoop (options, world, settings))
      return (1);
    const std::string dir = options.at ("--out");
    std::error_code error;
    std::filesystem::create_directories (dir, error);
    if (error || !std::filesystem::is_directory (dir))
    {
      fail ("cannot create the output folder '%s'.", dir.c_str ());
      return (1);
    }
#ifdef PCL_FRONTIER_HAVE_ROSBAG
    ScanBagWriter bag;
    if (options.count ("--bag") && !bag.open (options.at ("--bag")))
      return (1);
#endif
    std::vector<RunResult> runs;
    pcl::PointCloud<pcl::PointXYZ> first_map;
    std::fprintf (stderr, "%s: path budget %.0f m, %s\n", inputs.world_name.c_str (),
                  settings.loop.max_path,
                  options.count ("--max-path") ? "from --max-path" : "3 x the passages");
    for (const double drift : settings.drifts)
      for (const auto method : settings.methods)
      {
        RunResult r;
        r.method = method;
        r.drift = drift;
        pcl_frontier::AutonomousExploration exploration;
        pcl_frontier::AutonomousParameters loop = settings.loop;
        loop.method = method;
        loop.drift_translation = drift;
        loop.drift_rotation_deg = drift;
        loop.seed = inputs.seed;
        exploration.setParameters (loop);
        pcl_frontier::ExplorationSimulation& sim = exploration.getSimulation ();
        sim.setParameters (inputs.parameters);
        sim.getLidar ().setBeamPattern (inputs.pattern);
        sim.getLidar ().setRangeNoiseStdDev (inputs.noise);
        sim.getLidar ().setSeed (inputs.seed);
        sim.getGroundTruth ().setSeed (inputs.seed);
        const std::string label = runLabel (r, true);
        exploration.setRecordCallback (
          [&label] (const pcl_frontier::CycleRecord& c)
          {
            std::fprintf (stderr,
                          "%s: cycle %zu: path %.1f m, observed %.1f %%, %zu goals left, %zu "
                          "scans, %.0f ms\n",
                          label.c_str (), c.cycle, c.path_length, 100.0 * c.observed_fraction,
                          c.goals_left, c.scans, c.cpu_ms);
          });
#ifdef PCL_FRONTIER_HAVE_ROSBAG
        if (options.count ("--bag") && method == pcl_frontier::ExplorationMethod::PointCloud &&
            drift == settings.drifts.front ())
          exploration.setScanCallback (
            [&bag] (std::size_t i, const pcl::PointCloud<pcl::PointXYZ>& scan,
                    const Eigen::Affine3f& pose)
            {
              return (bag.write (i, scan, pose));
            });
#endif
        const auto begin = std::chrono::steady_clock::now ();
        if (!exploration.run (world, settings.start, r.cycles, r.summary))
        {
          fail ("the %s run failed (is the start %g,%g,%g above mapped floor, inside the "
                "world?).",
                label.c_str (), settings.start.x (), settings.start.y (), settings.start.z ());
          return (1);
        }
        r.wall_s =
          std::chrono::duration<double> (std::chrono::steady_clock::now () - begin).count ();
        r.path = exploration.getTruePoses ();
        if (options.count ("--register"))
        {
          r.map_points = sim.getMap ().size ();
          r.surface_share = sim.mapSurfaceShare (2.0 * inputs.parameters.min_point_distance);
        }
        if (options.count ("--see-through"))
        {
          const double share = sim.mapSurfaceShare (2.0 * inputs.parameters.min_point_distance);
          r.near_surface = static_cast<std::size_t> (std::llround (
            std::isfinite (share) ? share * static_cast<double> (sim.getMap ().size ()) : 0.0));
        }
        if (runs.empty ())
          first_map = *sim.getMap ().getCloud ();
        std::fprintf (stderr,
                      "%s: %s after %zu cycles, %.1f m, observed %.1f %%, %.1f s CPU, %.1f s "
                      "wall\n",
                      label.c_str (), r.summary.finished ? "finished" : "budget spent",
                      r.summary.cycles, r.summary.path_length, 100.0 * r.summary.observed_fraction,
                      r.summary.cpu_s, r.wall_s);
        runs.push_back (std::move (r));
      }
#ifdef PCL_FRONTIER_HAVE_ROSBAG
    if (options.count ("--bag") && !bag.close ())
      return (1);
#endif
    // -1: no --register, no mapping columns.
    const int registering =
      options.count ("--register") ? int (inputs.parameters.register_scans) : -1;
    const int see_through =
      options.count ("--see-through") ? int (inputs.parameters.see_through) : -1;
    if (!writeTables (dir, runs, registering, see_through) ||
        (!world.moving.empty () && !writeMovingThings (dir, runs)))
      return (1);
    if (!plot (dir, inputs.world_name, runs, first_map))
      std::fprintf (stderr,
                    "warning: gnuplot could not draw the plots in %s; the numbers are "
                    "written.\n",
                    dir.c_str ());
    return (0);
  }
} // namespace pcl_frontier_cli
