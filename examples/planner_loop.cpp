/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file planner_loop.cpp
 *  \brief The loop of an exploration planner on a point-cloud map: detect the frontiers, cluster
 *  them into ranked goals, pick the best goal not visited yet, print it, drive there, repeat.
 *
 *  Usage: planner_loop [map.pcd] [-robot x,y,z] [-steps N]
 *  Without a map it plans on the shape generator's tunnel (4 m long, open at both ends), from
 *  the robot position (default: 1,0,0.5, inside the tunnel near its x = 0 end).
 *
 *  This example has no sensor: the map does not grow when the robot reaches a goal. A real
 *  planner inserts the new scan into the map (pcl::VoxelGrid at MPD) before the next step, and
 *  the frontier it drove to disappears by itself. Here a visited list stands in for that: a goal
 *  within 1.5 m of a goal already visited is skipped.
 */
#include <pcl_frontier/exploration/frontier_clustering.h>
#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/filters/plane_projection_filter.h>
#include <pcl_frontier/io/cloud_io.h>
#include <pcl_frontier/sim/shape_generator.h>

#include <pcl/console/parse.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
  using Point = pcl::PointXYZ;

  /** One planning step: the ranked goals of \a map seen from \a robot. */
  std::vector<pcl_frontier::FrontierCluster>
  planStep (const pcl::PointCloud<Point>::Ptr& map, const Eigen::Vector3f& robot)
  {
    // 1. Frontier points: mean-vector score, then the plane projection filter against object
    //    edges (defaults: MPD 0.1 m, LNR 0.35 m, T 0.22, T_p 0.20).
    pcl_frontier::FrontierDetection<Point> detector;
    detector.setInputCloud (map);
    detector.addFalsePositiveFilter (
      pcl::make_shared<pcl_frontier::PlaneProjectionFilter<Point> > ());
    pcl::IndicesPtr frontiers (new pcl::Indices);
    detector.filter (*frontiers);

    // 2. Goals: clusters of frontier points with a goal 1 m beyond each, ranked by
    //    size - distance from the robot.
    pcl_frontier::FrontierClustering<Point> clustering;
    clustering.setInputCloud (map);
    clustering.setIndices (frontiers);
    clustering.setScores (detector);
    clustering.setRobotPosition (robot);
    std::vector<pcl_frontier::FrontierCluster> goals;
    clustering.extract (goals);
    return (goals);
  }
} // namespace

int
main (int argc, char** argv)
{
  const std::vector<int> files = pcl::console::parse_file_extension_argument (argc, argv, ".pcd");
  pcl::PointCloud<Point>::Ptr map;
  if (!files.empty ())
  {
    pcl_frontier::io::LoadedCloud loaded;
    const std::string error = pcl_frontier::io::loadCloud (argv[files[0]], loaded);
    if (!error.empty ())
    {
      std::fprintf (stderr, "Error: %s\n", error.c_str ());
      return (1);
    }
    map = loaded.xyz;
  }
  else
    map = pcl_frontier::ShapeGenerator ().generate (pcl_frontier::Shape::Tunnel).cloud;

  Eigen::Vector3f robot (1.0f, 0.0f, 0.5f);
  std::string robot_text;
  if (pcl::console::parse_argument (argc, argv, "-robot", robot_text) >= 0 &&
      std::sscanf (robot_text.c_str (), "%f,%f,%f", &robot.x (), &robot.y (), &robot.z ()) != 3)
  {
    std::fprintf (stderr, "Error: option -robot: '%s' is not a position x,y,z.\n",
                  robot_text.c_str ());
    return (1);
  }
  int steps = 5;
  pcl::console::parse_argument (argc, argv, "-steps", steps);

  std::printf ("Map: %zu points. Robot at (%.2f, %.2f, %.2f).\n", map->size (), robot.x (),
               robot.y (), robot.z ());
  std::vector<Eigen::Vector3f> visited;
  for (int step = 1; step <= steps; ++step)
  {
    const auto goals = planStep (map, robot);
    const pcl_frontier::FrontierCluster* best = nullptr;
    for (const auto& goal : goals) // best first
    {
      bool seen = false;
      for (const auto& v : visited)
        seen = seen || (goal.goal - v).norm () < 1.5f;
      if (!seen)
      {
        best = &goal;
        break;
      }
    }
    if (!best)
    {
      std::printf ("Step %d: %zu goals, all visited: exploration of this map is complete.\n", step,
                   goals.size ());
      return (0);
    }
    std::printf ("Step %d: %zu goals; best: go to (%.2f, %.2f, %.2f), heading %.0f deg, looking "
                 "along (%.2f, %.2f, %.2f); %zu frontier points, %.2f m away, utility %.1f; "
                 "on the map: point %d\n",
                 step, goals.size (), best->goal.x (), best->goal.y (), best->goal.z (),
                 best->heading * 180.0 / M_PI, best->direction.x (), best->direction.y (),
                 best->direction.z (), best->size (), best->distance, best->utility,
                 static_cast<int> (best->nearest_index));
    // Drive there (a real robot also scans there, and the map grows).
    robot = best->goal;
    visited.push_back (best->goal);
  }
  std::printf ("Stopped after %d steps.\n", static_cast<int> (steps));
  return (0);
}
