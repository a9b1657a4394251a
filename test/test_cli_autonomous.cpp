/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** pcl_frontier_explore_sim --autonomous run as a user runs it, on a small mesh world: the files
 *  and their columns, and one error line, a non-zero exit and no files for each bad option. */
#include "cli_test_helpers.h"

#include <pcl_frontier/sim/world_generator.h>

#include <pcl/io/vtk_lib_io.h>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace
{
  using pcl_frontier_test::run;

  const std::string kExe = PCL_FRONTIER_EXPLORE_SIM_EXE;

  /** A 3 m tunnel 12 m long with a side branch, written as a PLY mesh into \a folder. */
  std::string
  writeWorld (const pcl_frontier_test::ScratchFolder& folder)
  {
    pcl_frontier::CentreLine line;
    line.nodes = {Eigen::Vector3f (0, 0, 1), Eigen::Vector3f (6, 0, 1), Eigen::Vector3f (12, 0, 1),
                  Eigen::Vector3f (6, 6, 1)};
    line.edges = {{0, 1, {line.nodes[0], line.nodes[1]}},
                  {1, 2, {line.nodes[1], line.nodes[2]}},
                  {1, 3, {line.nodes[1], line.nodes[3]}}};
    pcl_frontier::WorldGenerator generator;
    generator.setCellSize (0.3);
    pcl::PolygonMesh mesh;
    generator.generateTunnels (line, {3.0f, 3.0f, 3.0f}).toPolygonMesh (mesh);
    const std::string file = folder / "world.ply";
    pcl::io::savePolygonFile (file, mesh, true);
    return (file);
  }

  std::string
  firstLine (const std::string& file)
  {
    std::ifstream in (file);
    std::string line;
    std::getline (in, line);
    return (line);
  }

  const std::string kLight = " --rings 32 --columns 512 --threads 2";
} // namespace

TEST (ExploreSimAutonomous, WritesTheTablesAndPlots)
{
  pcl_frontier_test::ScratchFolder folder;
  const std::string world = writeWorld (folder);
  const std::string out = folder / "out";
  const auto result =
    run (kExe + " --world " + world + " --autonomous --start 0.5,0,1" +
         " --max-path 25 --max-cycles 3 --methods point_cloud,voxel" + kLight + " --out " + out);
  ASSERT_EQ (result.exit_code, 0) << result.output;
  EXPECT_NE (result.output.find ("point_cloud drift 0: cycle 0:"), std::string::npos);
  EXPECT_NE (result.output.find ("voxel drift 0: cycle 0:"), std::string::npos);
  EXPECT_EQ (firstLine (out + "/exploration.csv"),
             "method,cycle,path_length,observed_fraction,goals_left,cpu_ms,pose_drift");
  EXPECT_EQ (firstLine (out + "/exploration_summary.csv"),
             "method,cycles,path_length,observed_fraction,finished,cpu_s,pose_drift,precision,"
             "frontier_points,scans");
  std::ifstream summary (out + "/exploration_summary.csv");
  std::stringstream text;
  text << summary.rdbuf ();
  // A header and one row per method, each within the cycle budget.
  EXPECT_EQ (pcl_frontier_test::lineCount (text.str ()), 3u);
  EXPECT_NE (text.str ().find ("\npoint_cloud,"), std::string::npos);
  EXPECT_NE (text.str ().find ("\nvoxel,"), std::string::npos);
  EXPECT_TRUE (std::filesystem::exists (out + "/paths.csv"));
  if (run ("gnuplot --version").exit_code == 0)
  {
    EXPECT_TRUE (std::filesystem::exists (out + "/coverage.png"));
    EXPECT_TRUE (std::filesystem::exists (out + "/paths_top_view.png"));
  }
}

TEST (ExploreSimAutonomous, BadOptionsGiveOneLineAndNoFiles)
{
  pcl_frontier_test::ScratchFolder folder;
  const std::string world = writeWorld (folder);
  const std::string base = kExe + " --world " + world + " --autonomous" + kLight;
  const std::pair<std::string, std::string> cases[] = {
    {" --max-path 10", "--start"},
    {" --start 1,2 --max-path 10", "--start"},
    {" --start 0.5,0,1", "--max-path"},
    {" --start 0.5,0,1 --max-path 0", "--max-path"},
    {" --start 0.5,0,1 --max-path 10 --max-cycles 1.5", "--max-cycles"},
    {" --start 0.5,0,1 --max-path 10 --methods point_cloud,octomap", "octomap"},
    {" --start 0.5,0,1 --max-path 10 --methods voxel,voxel", "--methods"},
    {" --start 0.5,0,1 --max-path 10 --pose-drift 0.01,-1", "--pose-drift"},
    {" --start 0.5,0,1 --max-path 10 --scan-spacing 0", "--scan-spacing"},
    {" --start 0.5,0,1 --max-path 10 --trajectory x.csv", "--trajectory"},
    {" --start 50,50,1 --max-path 10", "start"}};
  for (const auto& c : cases)
  {
    const std::string out = folder / "bad";
    const auto result = run (base + c.first + " --out " + out);
    EXPECT_NE (result.exit_code, 0) << c.first;
    EXPECT_EQ (pcl_frontier_test::lineCount (result.output),
               c.second == "start" ? 2u : 1u) // the budget line, then the error
      << c.first << ": " << result.output;
    EXPECT_NE (result.output.find (c.second), std::string::npos)
      << c.first << ": " << result.output;
    EXPECT_FALSE (std::filesystem::exists (out + "/exploration.csv")) << c.first;
    std::error_code ignored;
    std::filesystem::remove_all (out, ignored);
  }
  // An option of the loop without --autonomous.
  const auto result = run (kExe + " --world " + world + " --start 0,0,1 --out " + (folder / "x"));
  EXPECT_NE (result.exit_code, 0);
  EXPECT_NE (result.output.find ("--autonomous"), std::string::npos);
}

TEST (ExploreSimAutonomous, MovingThingsWriteTheirTable)
{
  pcl_frontier_test::ScratchFolder folder;
  const std::string out = folder / "out";
  const auto result =
    run (kExe + " --scenario tunnel --autonomous --start 0,0,1" +
         " --max-cycles 2 --methods point_cloud --people 1 --door 5" + kLight + " --out " + out);
  ASSERT_EQ (result.exit_code, 0) << result.output;
  EXPECT_NE (result.output.find ("person: 8.0 m walk"), std::string::npos) << result.output;
  EXPECT_NE (result.output.find ("door: "), std::string::npos) << result.output;
  EXPECT_EQ (firstLine (out + "/moving_things.csv"),
             "method,pose_drift,scans,trail_inserted,trail_checked,trail_left,trail_left_share,"
             "trail_present,door_inserted,door_present,static_inserted,static_removed,"
             "static_removed_share,clusters,trail_clusters,trail_cluster_cycles,door_open_scan,"
             "door_frontier_scan");
  std::ifstream table (out + "/moving_things.csv");
  std::stringstream text;
  text << table.rdbuf ();
  EXPECT_EQ (pcl_frontier_test::lineCount (text.str ()), 2u);
  // The person stands in the first scan's view: its trail is in the map.
  std::string row = text.str ().substr (text.str ().find ('\n') + 1);
  std::vector<std::string> fields;
  std::stringstream cells (row);
  for (std::string cell; std::getline (cells, cell, ',');)
    fields.push_back (cell);
  ASSERT_EQ (fields.size (), 18u);
  EXPECT_GT (std::stoul (fields[3]), 0u) << row;

  // Without them no table; a mesh without a centre line has no route to place them on.
  const std::string plain = folder / "plain";
  ASSERT_EQ (run (kExe + " --scenario tunnel --autonomous --start 0,0,1 --max-cycles 1" +
                  " --methods point_cloud" + kLight + " --out " + plain)
               .exit_code,
             0);
  EXPECT_FALSE (std::filesystem::exists (plain + "/moving_things.csv"));
  const std::string world = writeWorld (folder);
  const auto bad = run (kExe + " --world " + world + " --autonomous --start 0.5,0,1" +
                        " --max-path 10 --people 1" + kLight + " --out " + (folder / "bad"));
  EXPECT_NE (bad.exit_code, 0);
  EXPECT_NE (bad.output.find ("main route"), std::string::npos) << bad.output;
  EXPECT_FALSE (std::filesystem::exists (folder / "bad/exploration.csv"));
  const auto negative = run (kExe + " --scenario tunnel --autonomous --start 0,0,1 --door -1" +
                             kLight + " --out " + (folder / "bad"));
  EXPECT_NE (negative.exit_code, 0);
  EXPECT_NE (negative.output.find ("--door"), std::string::npos) << negative.output;
}
