/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file pcl_frontier_explore_sim.cpp
 *  \brief pcl_frontier_explore_sim: the method's chapter 4 chain in a simulated underground
 *  world, beside the OctoMap voxel-frontier baseline, scored against the world's ground truth.
 */
#include "cli_common.h"
#include "analysis/explore_sim_autonomous.h"
#ifdef PCL_FRONTIER_HAVE_ROSBAG
#include "scan_bag_writer.h"
#endif

#include <pcl_frontier/evaluation/exploration_simulation.h>
#include <pcl_frontier/sim/moving_placement.h>
#include <pcl_frontier/sim/trajectory.h>
#include <pcl_frontier/sim/world.h>
#include <pcl_frontier/sim/world_generator.h>

#include <pcl/conversions.h>
#include <pcl/io/vtk_lib_io.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <string>

namespace
{
#ifdef PCL_FRONTIER_HAVE_ROSBAG
  constexpr const char* kBagNote = "";
#else
  constexpr const char* kBagNote = "\n                      (not in this build: it has no rosbag)";
#endif

  using pcl_frontier_cli::fail;
  using pcl_frontier_cli::formatNumber;
  using pcl_frontier_cli::integer;
  using pcl_frontier_cli::number;

  void
  printHelp (const char* program)
  {
    const pcl_frontier::ExplorationParameters defaults;
    std::printf (
      "Usage: %s (--world FILE | --scenario tunnel|cave|urban|mine|labyrinth) "
      "[--autonomous --start x,y,z] --out DIR [options]\n"
      "  Drives a simulated lidar through a world, maps each scan with the method's chapter 4 "
      "chain\n  (pcl::VoxelGrid, PointCloudMap with MPD, FrontierDetection with the neighbour-"
      "count filter)\n  and with the OctoMap voxel-frontier baseline, and scores both against the "
      "world's ground truth.\n"
      "  --world FILE        a triangle mesh (PLY, OBJ, STL); needs --trajectory\n"
      "  --scenario NAME     a procedural world: tunnel, cave, urban, mine or labyrinth\n"
      "  --trajectory FILE   sensor poses, x,y,z,qw,qx,qy,qz per line (default: along the "
      "scenario's centre line)\n"
      "  --seed N            world, noise and sampling seed (default 1)\n"
      "  --mpd X             minimal point distance MPD of the map, m (default %g)\n"
      "  --radius X          local neighbourhood radius LNR, m (default %g)\n"
      "  --threshold X       score threshold T (default %g)\n"
      "  --voxel X           VoxelGrid leaf and OctoMap resolution, m (default %g)\n"
      "  --lidar NAME        os1-64 (64 x 1024, +-22.5 deg, 30 m; default) or vlp-16\n"
      "  --rings N           override the lidar's number of rings\n"
      "  --columns N         override the lidar's number of columns\n"
      "  --range X           override the lidar's maximal range, m\n"
      "  --noise X           Gaussian range noise standard deviation, m (default 0.02)\n"
      "  --step X            distance between poses along the centre line, m (default 1.5)\n"
      "  --route NAME        main (the trunk / corridors; default) or all (every passage)\n"
      "  --max-scans N       stop after N scans (default 0: the whole trajectory)\n"
      "  --plane-projection B  1: also run the chain with the plane-projection filter "
      "(default 0)\n"
      "  --hole B            1: append the hole filter (HoleFilter, its defaults) to each chain;"
      "\n                      the rows are then named *_hole (default 0)\n"
      "  --register B        1: align each scan to the map before inserting it (PointCloudMap's\n"
      "                      ScanRegistration); given at all (0 or 1), the mapping's quality is\n"
      "                      also written: mapping.csv (exploration_summary.csv's last columns\n"
      "                      with --autonomous) and timings.csv's last columns (default 0)\n"
      "  --registration NAME gicp (default), ndt or icp: PCL's registration of --register 1\n"
      "  --see-through B     1: remove the map points later scans see through (PointCloudMap's\n"
      "                      see-through removal); given at all, see_through.csv says how many\n"
      "                      went and how many of them lay on the true surface (default 0)\n"
      "  --threads N         OpenMP threads (default 0: all cores)\n"
      "  --search NAME       neighbour search of the frontier update: cell_hash "
      "(IncrementalFrontiers\n"
      "                      over a CellHash of the map; default) or kdtree (a KdTreeFLANN built "
      "each\n"
      "                      scan over the map near the added points); the same frontiers\n"
      "  --people N          N people (cylinders 0.25 m x 1.75 m) walking back and forth at\n"
      "                      1.4 m/s, person k along 4 + 6k to 12 + 6k m of the main route\n"
      "                      (default 0); the scans' clock: metres travelled / 1 m/s\n"
      "  --door T            a door across the main route 20 m from the start, closed until\n"
      "                      T s, then open; with --people or --door and --autonomous, also\n"
      "                      moving_things.csv (doc/exploration.md)\n"
      "  --save-world FILE   also write the world mesh (PLY, OBJ or STL by extension)\n"
      "  --bag FILE          also write each scan into a ROS 1 bag: /scan (PointCloud2, frame\n"
      "                      os_sensor) and /tf (map -> base_link -> os_sensor), 10 Hz%s\n"
      "  --out DIR           output folder: summary.csv, timings.csv, openings.csv, map.pcd,\n"
      "                      frontiers_point_cloud.pcd, frontiers_voxel.pcd, top_view.png\n",
      program, defaults.min_point_distance, defaults.radius, defaults.threshold,
      defaults.voxel_leaf, kBagNote);
    pcl_frontier_cli::printAutonomousHelp ();
  }

  /** --name value options; false after one error line on a malformed command line. */
  bool
  parseOptions (int argc, char** argv, std::map<std::string, std::string>& options)
  {
    static std::set<std::string> known{"--world",
                                       "--scenario",
                                       "--trajectory",
                                       "--seed",
                                       "--mpd",
                                       "--radius",
                                       "--threshold",
                                       "--voxel",
                                       "--lidar",
                                       "--rings",
                                       "--columns",
                                       "--range",
                                       "--noise",
                                       "--step",
                                       "--route",
                                       "--max-scans",
                                       "--plane-projection",
                                       "--hole",
                                       "--threads",
                                       "--register",
                                       "--registration",
                                       "--see-through",
                                       "--search",
                                       "--people",
                                       "--door",
                                       "--save-world",
                                       "--bag",
                                       "--out"};
    known.insert (std::begin (pcl_frontier_cli::kAutonomousOptions),
                  std::end (pcl_frontier_cli::kAutonomousOptions));
    for (int i = 1; i < argc; ++i)
    {
      const std::string name = argv[i];
      if (name == "--autonomous")
      {
        options[name] = "1";
        continue;
      }
      if (!known.count (name))
      {
        fail ("unknown argument '%s' (see --help).", name.c_str ());
        return (false);
      }
      if (i + 1 >= argc)
      {
        fail ("option %s needs a value.", name.c_str ());
        return (false);
      }
      options[name] = argv[++i];
    }
    return (true);
  }

  bool
  writeCloud (const std::string& file, const pcl::PointCloud<pcl::PointXYZ>& cloud)
  {
    pcl::PCLPointCloud2 blob;
    pcl::toPCLPointCloud2 (cloud, blob);
    return (pcl_frontier_cli::saveCloud (file, blob, pcl_frontier_cli::LoadedCloud ()));
  }

  /** top_view.png with gnuplot; false (and nothing written) when gnuplot fails. */
  bool
  plotTopView (const std::string& dir, const pcl::PointCloud<pcl::PointXYZ>& map,
               const pcl::PointCloud<pcl::PointXYZ>& point_cloud,
               const pcl::PointCloud<pcl::PointXYZ>& voxel, const std::string& title)
  {
    std::ostringstream data, gp;
    for (const auto* cloud : {&map, &point_cloud, &voxel})
    {
      for (const auto& p : *cloud)
        data << p.x << " " << p.y << "\n";
      data << "\n\n";
    }
    gp << "set size ratio -1\nset key top left opaque\nset xlabel 'x [m]'\nset ylabel 'y [m]'\n"
       << "set title '" << title << "' noenhanced\n"
       << "plot DATA index 0 using 1:2 with dots lc rgb '#a8a8a8' title 'map (top view)', "
       << "'' index 2 using 1:2 with points pt 7 ps 0.35 lc rgb '#1f4fd0' title 'voxel frontiers "
          "(OctoMap)', "
       << "'' index 1 using 1:2 with points pt 7 ps 0.35 lc rgb '#10a020' title 'point-cloud "
          "frontiers (mean vector)'\n";
    return (pcl_frontier_cli::gnuplotPng (dir, dir + "/top_view.png", "1600,1200", data.str (),
                                          gp.str ()));
  }

  using Options = std::map<std::string, std::string>;

  /** What the command line sets: the chain's parameters, the lidar, the route and the run. */
  struct Settings
  {
      pcl_frontier::ExplorationParameters parameters;
      pcl_frontier::BeamPattern pattern;
      pcl_frontier::Route route = pcl_frontier::Route::MainRoute;
      double seed = 1.0, noise = 0.02, step = 1.5, max_scans = 0.0;
  };

  /** The names of --registration. */
  constexpr pcl_frontier::parse::EnumName<pcl_frontier::RegistrationMethod> kRegistrationNames[] = {
    {pcl_frontier::RegistrationMethod::GeneralizedIcp, "gicp"},
    {pcl_frontier::RegistrationMethod::Ndt, "ndt"},
    {pcl_frontier::RegistrationMethod::Icp, "icp"}};

  /** --register, --registration and --see-through into \a parameters; false after one error
    * line. */
  bool
  parseRegistration (const Options& options, pcl_frontier::ExplorationParameters& parameters)
  {
    double register_scans = 0.0, see_through = 0.0;
    if (!integer (options, "--register", 0, 1, register_scans) ||
        !integer (options, "--see-through", 0, 1, see_through))
      return (false);
    parameters.see_through = see_through > 0.0;
    parameters.register_scans = register_scans > 0.0;
    if (!options.count ("--registration"))
      return (true);
    if (!parameters.register_scans)
    {
      fail ("option --registration needs --register 1.");
      return (false);
    }
    if (!pcl_frontier::parse::enumFromName (kRegistrationNames, options.at ("--registration"),
                                            parameters.registration_method))
    {
      fail ("unknown --registration '%s': use %s.", options.at ("--registration").c_str (),
            pcl_frontier::parse::enumNames (kRegistrationNames).c_str ());
      return (false);
    }
    return (true);
  }

  /** The names of --route. */
  constexpr pcl_frontier::parse::EnumName<pcl_frontier::Route> kRouteNames[] = {
    {pcl_frontier::Route::MainRoute, "main"}, {pcl_frontier::Route::AllEdges, "all"}};

  /** Read and check every numeric and named option; false after one error line. */
  bool
  parseSettings (const Options& options, Settings& settings)
  {
    auto has = [&] (const char* name)
    {
      return (options.count (name) > 0);
    };
    pcl_frontier::ExplorationParameters& parameters = settings.parameters;
    double voxel = parameters.voxel_leaf, plane_projection = 0.0, hole = 0.0, threads = 0.0,
           rings = 0.0, columns = 0.0, range = 0.0;
    if (!integer (options, "--seed", 0, 4294967295.0, settings.seed) ||
        !number (options, "--mpd", parameters.min_point_distance) ||
        !number (options, "--radius", parameters.radius) ||
        !number (options, "--threshold", parameters.threshold) ||
        !number (options, "--voxel", voxel) || !number (options, "--noise", settings.noise) ||
        !number (options, "--step", settings.step) || !number (options, "--range", range) ||
        !integer (options, "--rings", 1, 4096, rings) ||
        !integer (options, "--columns", 1, 65536, columns) ||
        !integer (options, "--max-scans", 0, 1e9, settings.max_scans) ||
        !integer (options, "--plane-projection", 0, 1, plane_projection) ||
        !integer (options, "--hole", 0, 1, hole) ||
        !integer (options, "--threads", 0, 1024, threads) ||
        !parseRegistration (options, parameters))
      return (false);
    const std::pair<const char*, double> positive[] = {{"--mpd", parameters.min_point_distance},
                                                       {"--radius", parameters.radius},
                                                       {"--voxel", voxel},
                                                       {"--step", settings.step}};
    for (const auto& value : positive)
      if (!(value.second > 0.0))
      {
        fail ("option %s must be positive, got %g.", value.first, value.second);
        return (false);
      }
    if (!(parameters.radius > parameters.min_point_distance))
    {
      fail ("--radius (LNR = %g m) must exceed --mpd (MPD = %g m).", parameters.radius,
            parameters.min_point_distance);
      return (false);
    }
    if (!(parameters.threshold > 0.0 && parameters.threshold < 1.0))
    {
      fail ("--threshold must lie in (0, 1), got %g.", parameters.threshold);
      return (false);
    }
    if (settings.noise < 0.0)
    {
      fail ("--noise must be >= 0, got %g.", settings.noise);
      return (false);
    }
    if (has ("--range") && !(range > 0.0))
    {
      fail ("--range must be positive, got %g.", range);
      return (false);
    }
    parameters.voxel_leaf = voxel;
    parameters.octomap_resolution = voxel;
    parameters.plane_projection = plane_projection > 0.0;
    parameters.hole_filter = hole > 0.0;
    parameters.threads = static_cast<unsigned int> (threads);
    if (has ("--search"))
    {
      pcl_frontier_cli::SearchKind search = pcl_frontier_cli::SearchKind::CellHash;
      const bool known = pcl_frontier::parse::enumFromName (pcl_frontier_cli::kSearchNames,
                                                            options.at ("--search"), search);
      if (search == pcl_frontier_cli::SearchKind::KdTree && parameters.hole_filter)
      {
        fail ("--hole 1 needs --search cell_hash (the kd-tree update looks within LNR only).");
        return (false);
      }
      if (!known)
      {
        fail ("unknown --search '%s': use %s.", options.at ("--search").c_str (),
              pcl_frontier::parse::enumNames (pcl_frontier_cli::kSearchNames).c_str ());
        return (false);
      }
      if (search == pcl_frontier_cli::SearchKind::KdTree)
        parameters.search = pcl_frontier::ExplorationSearch::KdTree;
    }

    pcl_frontier::BeamPattern& pattern = settings.pattern;
    if (has ("--lidar") && !pcl_frontier::BeamPattern::fromName (options.at ("--lidar"), pattern))
    {
      fail ("unknown --lidar '%s': use os1-64 or vlp-16.", options.at ("--lidar").c_str ());
      return (false);
    }
    if (rings > 0.0)
      pattern.rings = static_cast<int> (rings);
    if (columns > 0.0)
      pattern.columns = static_cast<int> (columns);
    if (range > 0.0)
      pattern.max_range = range;
    if (has ("--route") &&
        !pcl_frontier::parse::enumFromName (kRouteNames, options.at ("--route"), settings.route))
    {
      fail ("unknown --route '%s': use %s.", options.at ("--route").c_str (),
            pcl_frontier::parse::enumNames (kRouteNames).c_str ());
      return (false);
    }
    return (true);
  }

  /** The world of --world or --scenario and its name for the output; false after one error line. */
  bool
  makeWorld (const Options& options, const Settings& settings, pcl_frontier::World& world,
             std::string& world_name)
  {
    if (options.count ("--world"))
    {
      const std::string& file = options.at ("--world");
      if (!pcl_frontier::loadWorld (file, world))
      {
        fail ("cannot load the mesh world '%s' (PLY, OBJ or STL with triangles expected).",
              file.c_str ());
        return (false);
      }
      world_name = std::filesystem::path (file).filename ().string ();
      return (true);
    }
    const std::string& scenario = options.at ("--scenario");
    pcl_frontier::WorldType type;
    if (!pcl_frontier::parseWorldType (scenario, type))
    {
      fail ("unknown --scenario '%s': use tunnel, cave, urban, mine or labyrinth.",
            scenario.c_str ());
      return (false);
    }
    pcl_frontier::WorldGenerator generator;
    generator.setSeed (static_cast<std::uint32_t> (settings.seed));
    world = generator.generate (type);
    if (world.empty ())
    {
      fail ("generating the %s world failed.", scenario.c_str ());
      return (false);
    }
    world_name = scenario;
    return (true);
  }

  /** The people of --people and the door of --door on the world's main route; false after one
    * error line. */
  bool
  addMovingObjects (const Options& options, pcl_frontier::World& world)
  {
    double people = 0.0, door = 0.0;
    if (!integer (options, "--people", 0, 100, people) || !number (options, "--door", door))
      return (false);
    if (options.count ("--door") && !(door >= 0.0))
    {
      fail ("option --door needs the opening time, s >= 0, got %g.", door);
      return (false);
    }
    pcl_frontier::MovingPlacement placement;
    placement.people = static_cast<unsigned int> (people);
    placement.door = options.count ("--door") > 0;
    placement.door_open_time = door;
    if (!pcl_frontier::placeMovingObjects (world, placement))
    {
      fail ("cannot place the people or the door on the world's main route (a --world mesh has "
            "none; the route may be too short).");
      return (false);
    }
    for (const auto& person : world.moving.people)
      std::fprintf (stderr, "person: %.1f m walk from (%.1f, %.1f, %.1f) to (%.1f, %.1f, %.1f)\n",
                    person.pathLength (), person.path.front ().x (), person.path.front ().y (),
                    person.path.front ().z (), person.path.back ().x (), person.path.back ().y (),
                    person.path.back ().z ());
    for (const auto& d : world.moving.doors)
      std::fprintf (stderr, "door: %.1f x %.1f m at (%.1f, %.1f, %.1f), open from %g s\n", d.width,
                    d.height, d.centre.x (), d.centre.y (), d.centre.z (), d.open_time);
    return (true);
  }

  /** The poses of --trajectory, or along the world's centre line, cut after --max-scans. */
  bool
  makePoses (const Options& options, const Settings& settings, const pcl_frontier::World& world,
             pcl_frontier::PoseVector& poses)
  {
    if (options.count ("--trajectory"))
    {
      if (!pcl_frontier::loadTrajectory (options.at ("--trajectory"), poses))
      {
        fail ("cannot read the trajectory '%s' (x,y,z,qw,qx,qy,qz per line expected).",
              options.at ("--trajectory").c_str ());
        return (false);
      }
    }
    else
      poses = pcl_frontier::centreLineTrajectory (world.centre_line, settings.step, settings.route);
    if (settings.max_scans > 0.0 && poses.size () > static_cast<std::size_t> (settings.max_scans))
      poses.resize (static_cast<std::size_t> (settings.max_scans));
    if (poses.empty ())
    {
      fail ("the trajectory has no pose.");
      return (false);
    }
    return (true);
  }

  /** timings.csv's columns of --register. */
  constexpr const char* kQualityColumns =
    "mapper_cpu_ms,voxel_cpu_ms,aligned,accepted,alignment_translation,alignment_rotation_deg,"
    "trajectory_error";

  /** The mapping's quality over a run (--register given): the trajectory error against the
    * true poses and the rejected alignments. */
  struct MappingQuality
  {
      bool registering = false;
      double error_sum = 0.0, error_max = 0.0;
      std::size_t scans = 0, rejected = 0;

      /** Count scan \a r, taken at \a truth; its timings.csv columns. */
      std::string
      add (const pcl_frontier::ScanRecord& r, const Eigen::Affine3f& truth)
      {
        const pcl_frontier::RegistrationResult& a = r.registration;
        const Eigen::Affine3f& mapped = registering ? a.pose : truth;
        const auto error =
          static_cast<double> ((mapped.translation () - truth.translation ()).norm ());
        error_sum += error;
        error_max = std::max (error_max, error);
        ++scans;
        rejected += a.attempted && !a.accepted ? 1 : 0;
        return (formatNumber (r.mapper_cpu_ms) + "," + formatNumber (r.voxel_cpu_ms) + "," +
                std::to_string (int (a.attempted)) + "," + std::to_string (int (a.accepted)) + "," +
                formatNumber (a.translation) + "," + formatNumber (a.rotation_deg) + "," +
                formatNumber (error));
      }
  };

  /** Summed milliseconds of each method over the run. */
  struct MethodTimes
  {
      double point_cloud = 0.0, projection = 0.0, voxel = 0.0;
  };

  /** Every scan in turn, one progress line each; timings.csv's text in \a timings. */
  bool
  runScans (pcl_frontier::ExplorationSimulation& simulation, const pcl_frontier::PoseVector& poses,
            std::ostringstream& timings, MethodTimes& times,
            const std::function<bool (std::size_t, const Eigen::Affine3f&)>& each_scan,
            MappingQuality* quality)
  {
    timings << "scan,beams,scan_points,filtered_points,added_points,rescored_points,map_points,"
               "raycast_ms,ground_truth_ms,voxel_filter_ms,mapper_ms,frontier_ms,"
               "plane_projection_ms,octomap_insert_ms,voxel_frontier_ms,point_cloud_frontiers,"
               "plane_projection_frontiers,voxel_frontiers,frontier_cpu_ms,plane_projection_cpu_ms"
            << (quality != nullptr ? "," + std::string (kQualityColumns) : "") << "\n";
    for (std::size_t i = 0; i < poses.size (); ++i)
    {
      pcl_frontier::ScanRecord r;
      if (!simulation.step (poses[i], r))
      {
        fail ("scan %zu failed.", i);
        return (false);
      }
      if (each_scan && !each_scan (i, poses[i]))
        return (false);
      times.point_cloud += r.mapper_ms + r.frontier_ms;
      times.projection += r.mapper_ms + r.plane_projection_ms;
      times.voxel += r.octomap_insert_ms + r.voxel_frontier_ms;
      timings << r.scan << "," << r.beams << "," << r.scan_points << "," << r.filtered_points << ","
              << r.added_points << "," << r.rescored_points << "," << r.map_points << ","
              << formatNumber (r.raycast_ms) << "," << formatNumber (r.ground_truth_ms) << ","
              << formatNumber (r.voxel_filter_ms) << "," << formatNumber (r.mapper_ms) << ","
              << formatNumber (r.frontier_ms) << "," << formatNumber (r.plane_projection_ms) << ","
              << formatNumber (r.octomap_insert_ms) << "," << formatNumber (r.voxel_frontier_ms)
              << "," << r.point_cloud_frontiers << "," << r.plane_projection_frontiers << ","
              << r.voxel_frontiers << "," << formatNumber (r.frontier_cpu_ms) << ","
              << formatNumber (r.plane_projection_cpu_ms);
      if (quality != nullptr)
        timings << "," << quality->add (r, poses[i]);
      timings << "\n";
      std::printf (
        "scan %zu/%zu: %zu returns, %zu after the voxel filter, map %zu points; frontiers "
        "%zu (point cloud) %zu (voxel); ms: mapper %.1f + frontiers %.1f | OctoMap %.1f + "
        "voxel frontiers %.1f\n",
        i + 1, poses.size (), r.scan_points, r.filtered_points, r.map_points,
        r.point_cloud_frontiers, r.voxel_frontiers, r.mapper_ms, r.frontier_ms, r.octomap_insert_ms,
        r.voxel_frontier_ms);
      std::fflush (stdout);
    }
    return (true);
  }

  using Cloud = pcl::PointCloud<pcl::PointXYZ>;

  /** mapping.csv (--register given): the map's share near the true surface, the trajectory
    * error, the rejected alignments; printed too. */
  bool
  writeQuality (const pcl_frontier::ExplorationSimulation& simulation, const MappingQuality& q,
                const std::string& dir)
  {
    const pcl_frontier::ExplorationParameters& p = simulation.getParameters ();
    std::ostringstream out;
    out << "register,registration,scans,rejected_alignments,map_points,"
           "map_surface_share_2mpd,trajectory_error_mean,trajectory_error_max\n"
        << int (p.register_scans) << ","
        << pcl_frontier::parse::enumName (kRegistrationNames, p.registration_method, "gicp") << ","
        << q.scans << "," << q.rejected << "," << simulation.getMap ().size () << ","
        << formatNumber (simulation.mapSurfaceShare (2.0 * p.min_point_distance)) << ","
        << formatNumber (q.scans > 0 ? q.error_sum / static_cast<double> (q.scans) : 0.0) << ","
        << formatNumber (q.error_max) << "\n";
    std::printf ("%s", out.str ().c_str ());
    return (pcl_frontier_cli::saveText (dir + "/mapping.csv", out.str ()));
  }

  /** see_through.csv (--see-through given): the points removed over the run, those of them
    * within 2 MPD of the true surface, and the map's points within 2 MPD of it at the end;
    * printed too. */
  bool
  writeSeeThrough (const pcl_frontier::ExplorationSimulation& simulation, const std::string& dir)
  {
    const pcl_frontier::ExplorationParameters& p = simulation.getParameters ();
    const double share = simulation.mapSurfaceShare (2.0 * p.min_point_distance);
    const std::size_t size = simulation.getMap ().size ();
    const auto near = static_cast<std::size_t> (
      std::llround (std::isfinite (share) ? share * static_cast<double> (size) : 0.0));
    std::ostringstream out;
    out << "see_through,removed_points,removed_near_surface,map_points,map_near_surface\n"
        << int (p.see_through) << "," << simulation.getMap ().getRemovedCount () << ","
        << simulation.getRemovedNearSurface () << "," << size << "," << near << "\n";
    std::printf ("%s", out.str ().c_str ());
    return (pcl_frontier_cli::saveText (dir + "/see_through.csv", out.str ()));
  }

  /** Score the run against the ground truth and write summary.csv, timings.csv, openings.csv
    * and the clouds into \a dir; false after a write error. */
  bool
  writeResults (const pcl_frontier::ExplorationSimulation& simulation, std::size_t scan_count,
                const std::string& dir, const std::string& timings, const MethodTimes& times,
                const Cloud::ConstPtr& point_cloud, const Cloud::ConstPtr& voxel_cloud)
  {
    const bool plane_projection = simulation.getParameters ().plane_projection;
    Cloud::Ptr projected (new Cloud);
    simulation.getMapPoints (simulation.getPlaneProjectionFrontierIndices (), *projected);
    std::vector<pcl_frontier::Opening> openings;
    std::vector<Cloud::ConstPtr> clouds{point_cloud, voxel_cloud};
    if (plane_projection)
      clouds.push_back (projected);
    const auto scores = simulation.getGroundTruth ().evaluate (clouds, &openings);
    const double scans = static_cast<double> (scan_count);
    std::ostringstream summary;
    summary << "method,scans,map_points,frontier_points,precision,recall,openings_total,"
               "openings_found,ms_per_scan\n";
    auto row = [&] (const char* method, std::size_t map_points,
                    const pcl_frontier::FrontierEvaluation& e, double ms)
    {
      summary << method << "," << scan_count << "," << map_points << "," << e.frontier_points << ","
              << formatNumber (e.precision) << "," << formatNumber (e.recall) << ","
              << e.openings_total << "," << e.openings_found << "," << formatNumber (ms / scans)
              << "\n";
    };
    const bool hole = simulation.getParameters ().hole_filter;
    row (hole ? "point_cloud_hole" : "point_cloud", simulation.getMap ().size (), scores[0],
         times.point_cloud);
    row ("voxel", simulation.getVoxelDetector ().occupiedCount (), scores[1], times.voxel);
    if (plane_projection)
      row (hole ? "point_cloud_plane_projection_hole" : "point_cloud_plane_projection",
           simulation.getMap ().size (), scores[2], times.projection);
    std::ostringstream opening_rows;
    opening_rows << "opening,area_m2,border_x,border_y,border_z,found_point_cloud,found_voxel"
                 << (plane_projection ? ",found_plane_projection" : "") << "\n";
    for (std::size_t k = 0; k < openings.size (); ++k)
    {
      const auto& o = openings[k];
      opening_rows << k << "," << formatNumber (o.area) << ","
                   << formatNumber (o.border_centroid.x ()) << ","
                   << formatNumber (o.border_centroid.y ()) << ","
                   << formatNumber (o.border_centroid.z ()) << ","
                   << int (scores[0].opening_found[k]) << "," << int (scores[1].opening_found[k]);
      if (plane_projection)
        opening_rows << "," << int (scores[2].opening_found[k]);
      opening_rows << "\n";
    }
    if (!pcl_frontier_cli::saveText (dir + "/summary.csv", summary.str ()) ||
        !pcl_frontier_cli::saveText (dir + "/timings.csv", timings) ||
        !pcl_frontier_cli::saveText (dir + "/openings.csv", opening_rows.str ()) ||
        !writeCloud (dir + "/map.pcd", *simulation.getMap ().getCloud ()) ||
        !writeCloud (dir + "/frontiers_point_cloud.pcd", *point_cloud) ||
        !writeCloud (dir + "/frontiers_voxel.pcd", *voxel_cloud) ||
        (plane_projection && !writeCloud (dir + "/frontiers_plane_projection.pcd", *projected)))
      return (false);
    std::printf ("%s", summary.str ().c_str ());
    std::printf ("observed %.1f %% of the surface; %zu openings\n",
                 100.0 * simulation.getGroundTruth ().observedFraction (), openings.size ());
    return (true);
  }
} // namespace

int
main (int argc, char** argv)
{
  for (int i = 1; i < argc; ++i)
    if (std::string (argv[i]) == "-h" || std::string (argv[i]) == "--help")
    {
      printHelp (argv[0]);
      return (0);
    }
  pcl::console::setVerbosityLevel (pcl::console::L_ALWAYS); // our own one-line errors only
  Options options;
  if (!parseOptions (argc, argv, options))
    return (1);
  auto has = [&] (const char* name)
  {
    return (options.count (name) > 0);
  };
  if (has ("--world") == has ("--scenario"))
  {
    fail ("give exactly one of --world FILE and --scenario tunnel|cave|urban|mine|labyrinth.");
    return (1);
  }
  if (!has ("--out"))
  {
    fail ("--out DIR is required.");
    return (1);
  }
#ifndef PCL_FRONTIER_HAVE_ROSBAG
  if (has ("--bag"))
  {
    fail (
      "--bag: this build has no rosbag (it needs Debian's ROS 1 and PCL_FRONTIER_BUILD_ROS=ON).");
    return (1);
  }
#endif
  const bool autonomous = has ("--autonomous");
  for (const char* name : {"--trajectory", "--route", "--max-scans", "--search", "--step"})
    if (autonomous && has (name))
    {
      fail ("option %s does not apply to --autonomous.", name);
      return (1);
    }
  for (const char* name : pcl_frontier_cli::kAutonomousOptions)
    if (!autonomous && has (name))
    {
      fail ("option %s needs --autonomous.", name);
      return (1);
    }
  if (has ("--world") && !has ("--trajectory") && !autonomous)
  {
    fail ("a mesh world from --world has no centre line: give --trajectory FILE.");
    return (1);
  }
  Settings settings;
  if (!parseSettings (options, settings))
    return (1);
  const pcl_frontier::BeamPattern& pattern = settings.pattern;

  pcl_frontier::World world;
  std::string world_name;
  pcl_frontier::PoseVector poses;
  if (!makeWorld (options, settings, world, world_name) || !addMovingObjects (options, world))
    return (1);
  if (autonomous)
  {
    pcl_frontier_cli::AutonomousInputs inputs;
    inputs.parameters = settings.parameters;
    inputs.pattern = pattern;
    // The OS1-64's 512-column mode unless the lidar is chosen: it halves the ray casting and
    // the OctoMap inserts, and a floor cell needs the rings, not the columns.
    if (!has ("--lidar") && !has ("--columns"))
      inputs.pattern.columns = 512;
    inputs.noise = settings.noise;
    inputs.seed = static_cast<std::uint32_t> (settings.seed);
    inputs.world_name = world_name;
    return (pcl_frontier_cli::runAutonomous (options, world, inputs));
  }
  if (!makePoses (options, settings, world, poses))
    return (1);

  pcl_frontier::ExplorationSimulation simulation;
  simulation.setParameters (settings.parameters);
  simulation.getLidar ().setBeamPattern (pattern);
  simulation.getLidar ().setRangeNoiseStdDev (settings.noise);
  simulation.getLidar ().setSeed (static_cast<std::uint32_t> (settings.seed));
  simulation.getGroundTruth ().setSeed (static_cast<std::uint32_t> (settings.seed));
  if (!simulation.getLidar ().checkParameters ())
  {
    fail ("invalid lidar pattern (rings %d, columns %d, range %g m).", pattern.rings,
          pattern.columns, pattern.max_range);
    return (1);
  }

  const std::string dir = options["--out"];
  std::error_code error;
  std::filesystem::create_directories (dir, error);
  if (error || !std::filesystem::is_directory (dir))
  {
    fail ("cannot create the output folder '%s'.", dir.c_str ());
    return (1);
  }
  if (has ("--save-world"))
  {
    pcl::PolygonMesh mesh;
    world.toPolygonMesh (mesh);
    if (pcl::io::savePolygonFile (options["--save-world"], mesh, true) == 0)
    {
      fail ("cannot write the world mesh '%s'.", options["--save-world"].c_str ());
      return (1);
    }
  }
  if (!simulation.setWorld (world))
  {
    fail ("the world cannot be simulated (see the parameters).");
    return (1);
  }
  std::printf ("%s: %zu triangles, %.0f m^2 of surface, %zu ground-truth samples; %zu poses, "
               "%d x %d beams, %g m range\n",
               world_name.c_str (), world.triangles.size (), world.area (),
               simulation.getGroundTruth ().getSamples ().size (), poses.size (), pattern.rings,
               pattern.columns, pattern.max_range);

  std::function<bool (std::size_t, const Eigen::Affine3f&)> each_scan;
#ifdef PCL_FRONTIER_HAVE_ROSBAG
  // A second lidar with the same seed casts the same scans (noise depends on seed, scan, beam).
  pcl_frontier::LidarSimulator bag_lidar = simulation.getLidar ();
  pcl_frontier_cli::ScanBagWriter bag;
  if (has ("--bag"))
  {
    if (!bag.open (options["--bag"]))
      return (1);
    each_scan = [&bag_lidar, &bag, &simulation] (std::size_t i, const Eigen::Affine3f& pose)
    {
      pcl::PointCloud<pcl::PointXYZ> scan;
      bag_lidar.setTime (simulation.getLastScanTime ()); // where the people stood in the scan
      return (bag_lidar.scan (pose, scan) && bag.write (i, scan, pose));
    };
  }
#endif
  std::ostringstream timings;
  MethodTimes times;
  MappingQuality quality;
  quality.registering = settings.parameters.register_scans;
  if (!runScans (simulation, poses, timings, times, each_scan,
                 has ("--register") ? &quality : nullptr))
    return (1);
  if (has ("--register") && !writeQuality (simulation, quality, dir))
    return (1);
  if (has ("--see-through") && !writeSeeThrough (simulation, dir))
    return (1);
#ifdef PCL_FRONTIER_HAVE_ROSBAG
  if (has ("--bag") && !bag.close ())
    return (1);
#endif
  Cloud::Ptr point_cloud (new Cloud), voxel_cloud (new Cloud);
  simulation.getMapPoints (simulation.getFrontierIndices (), *point_cloud);
  simulation.getVoxelDetector ().getFrontierCloud (*voxel_cloud);
  if (!writeResults (simulation, poses.size (), dir, timings.str (), times, point_cloud,
                     voxel_cloud))
    return (1);

  // The picture comes last: the numbers never depend on it.
  if (!plotTopView (dir, *simulation.getMap ().getCloud (), *point_cloud, *voxel_cloud,
                    world_name + ": map from above, frontiers of both methods"))
    std::fprintf (stderr,
                  "warning: gnuplot could not draw %s/top_view.png; the numbers are "
                  "written.\n",
                  dir.c_str ());
  return (0);
}
