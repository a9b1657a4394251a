/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** Tests of tools/analysis/hole_sweep, doc/underground.md's hole-filter sweep, on a small
 *  tunnel with one branch: its rows for the standard chains equal pcl_frontier_explore_sim's
 *  summary on the same world, poses and seed (with and without the hole filter, and at
 *  another threshold, which the sweep derives from one detection), its grid behaves as the
 *  rules do (a higher T, a smaller N_h or the gap test never keeps more points), and its small
 *  grid of the fresh-seed rule gives the full grid's rows. */
#include "branch_world.h"
#include "cli_test_helpers.h"

#include <pcl_frontier/sim/trajectory.h>
#include <pcl_frontier/sim/world_generator.h>

#include <pcl/io/vtk_lib_io.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

namespace
{
  using pcl_frontier_test::branchWorld;

  /** One CSV line split at its commas. */
  std::vector<std::string>
  fields (const std::string& line)
  {
    std::vector<std::string> out;
    std::stringstream in (line);
    std::string field;
    while (std::getline (in, field, ','))
      out.push_back (field);
    return (out);
  }

  /** The rows of a CSV file, each as column name -> text. */
  std::vector<std::map<std::string, std::string> >
  readCsv (const std::string& file)
  {
    std::ifstream in (file);
    std::string line;
    std::getline (in, line);
    const auto header = fields (line);
    std::vector<std::map<std::string, std::string> > rows;
    while (std::getline (in, line))
    {
      const auto values = fields (line);
      std::map<std::string, std::string> row;
      for (std::size_t k = 0; k < header.size () && k < values.size (); ++k)
        row[header[k]] = values[k];
      rows.push_back (row);
    }
    return (rows);
  }

  /** The world, the poses (the trunk from x = 0 to 4, short of the junction) and the sweep's
    * rows, made once for the tests below. */
  struct Sweep
  {
      pcl_frontier_test::ScratchFolder folder;
      std::string world, poses, common;
      std::vector<std::map<std::string, std::string> > rows, fixed_rows;

      Sweep ()
      {
        pcl::PolygonMesh mesh;
        branchWorld ().toPolygonMesh (mesh);
        world = folder / "world.ply";
        poses = folder / "poses.csv";
        pcl::io::savePolygonFile (world, mesh, true);
        pcl_frontier::PoseVector trunk;
        for (int i = 0; i <= 4; ++i)
        {
          Eigen::Affine3f pose = Eigen::Affine3f::Identity ();
          pose.translation () = Eigen::Vector3f (static_cast<float> (i), 0.0f, 1.0f);
          trunk.push_back (pose);
        }
        pcl_frontier::saveTrajectory (poses, trunk);
        common =
          " --world " + world + " --trajectory " + poses + " --seed 3 --rings 32 --columns 512";
        const auto result = pcl_frontier_test::run (std::string (PCL_FRONTIER_HOLE_SWEEP_EXE) +
                                                    common + " --out " + (folder / "sweep.csv"));
        if (result.exit_code == 0)
          rows = readCsv (folder / "sweep.csv");
        const auto fixed =
          pcl_frontier_test::run (std::string (PCL_FRONTIER_HOLE_SWEEP_EXE) + common +
                                  " --grid fixed --out " + (folder / "fixed.csv"));
        if (fixed.exit_code == 0)
          fixed_rows = readCsv (folder / "fixed.csv");
      }
  };

  const Sweep&
  sweep ()
  {
    static const Sweep s;
    return (s);
  }

  /** The sweep's row of \a chain with hole reach \a reach (0: none), N_h \a n and T \a t,
    * without the gap test. */
  const std::map<std::string, std::string>*
  findRow (const Sweep& s, const std::string& chain, const std::string& reach, const std::string& n,
           const std::string& t)
  {
    for (const auto& row : s.rows)
      if (row.at ("chain") == chain && row.at ("hole_reach") == reach &&
          row.at ("hole_min_points") == n && row.at ("threshold") == t && row.at ("gap") == "0")
        return (&row);
    return (nullptr);
  }

  /** pcl_frontier_explore_sim's summary rows on the sweep's world, keyed by method. */
  std::map<std::string, std::map<std::string, std::string> >
  cliSummary (const Sweep& s, const std::string& extra, const std::string& out)
  {
    const auto result =
      pcl_frontier_test::run (std::string (PCL_FRONTIER_EXPLORE_SIM_EXE) + s.common +
                              " --plane-projection 1 " + extra + " --out " + (s.folder / out));
    EXPECT_EQ (result.exit_code, 0) << result.output;
    std::map<std::string, std::map<std::string, std::string> > rows;
    for (const auto& row : readCsv (s.folder / (out + "/summary.csv")))
      rows[row.at ("method")] = row;
    return (rows);
  }

  /** The sweep's row equals the CLI's: same points, precision, recall and openings. */
  void
  expectSameScore (const std::map<std::string, std::string>* sweep_row,
                   const std::map<std::string, std::string>& cli_row, const std::string& what)
  {
    ASSERT_NE (sweep_row, nullptr) << what;
    ASSERT_FALSE (cli_row.empty ()) << what;
    EXPECT_EQ (sweep_row->at ("frontier_points"), cli_row.at ("frontier_points")) << what;
    EXPECT_EQ (sweep_row->at ("map_points"), cli_row.at ("map_points")) << what;
    EXPECT_NEAR (std::stod (sweep_row->at ("precision")), std::stod (cli_row.at ("precision")),
                 1e-6)
      << what;
    EXPECT_NEAR (std::stod (sweep_row->at ("recall")), std::stod (cli_row.at ("recall")), 1e-6)
      << what;
    EXPECT_EQ (sweep_row->at ("openings_found"), cli_row.at ("openings_found")) << what;
    EXPECT_EQ (sweep_row->at ("openings_total"), cli_row.at ("openings_total")) << what;
    std::printf ("%s: %s points, precision %s, recall %s, openings %s of %s\n", what.c_str (),
                 sweep_row->at ("frontier_points").c_str (), sweep_row->at ("precision").c_str (),
                 sweep_row->at ("recall").c_str (), sweep_row->at ("openings_found").c_str (),
                 sweep_row->at ("openings_total").c_str ());
  }
} // namespace

TEST (HoleSweep, DefaultChainsEqualTheExplorationCli)
{
  const Sweep& s = sweep ();
  ASSERT_FALSE (s.rows.empty ());
  auto plain = cliSummary (s, "", "plain");
  expectSameScore (findRow (s, "count", "0", "0", "0.22"), plain["point_cloud"], "count");
  expectSameScore (findRow (s, "plane_projection", "0", "0", "0.22"),
                   plain["point_cloud_plane_projection"], "plane_projection");
  ASSERT_GT (std::stoul (plain["point_cloud"].at ("frontier_points")), 0u);
  auto hole = cliSummary (s, "--hole 1", "hole");
  expectSameScore (findRow (s, "count", "2.5", "5", "0.22"), hole["point_cloud_hole"],
                   "count,hole");
  expectSameScore (findRow (s, "plane_projection", "2.5", "5", "0.22"),
                   hole["point_cloud_plane_projection_hole"], "plane_projection,hole");
}

TEST (HoleSweep, AnotherThresholdEqualsTheCliRunAtIt)
{
  const Sweep& s = sweep ();
  ASSERT_FALSE (s.rows.empty ());
  auto high = cliSummary (s, "--hole 1 --threshold 0.3", "high");
  expectSameScore (findRow (s, "count", "2.5", "5", "0.3"), high["point_cloud_hole"],
                   "count,hole at T 0.3");
  expectSameScore (findRow (s, "plane_projection", "2.5", "5", "0.3"),
                   high["point_cloud_plane_projection_hole"], "plane_projection,hole at T 0.3");
  // A threshold below the default finds more points: the sweep did not cut at 0.22.
  EXPECT_GT (std::stoul (findRow (s, "count", "0", "0", "0.14")->at ("frontier_points")),
             std::stoul (findRow (s, "count", "0", "0", "0.22")->at ("frontier_points")));
}

TEST (HoleSweep, HigherThresholdsSmallerHoleCountsAndTheGapTestKeepNoMorePoints)
{
  const Sweep& s = sweep ();
  ASSERT_FALSE (s.rows.empty ());
  // Per chain, reach, N_h and gap test: the points at each T, in the file's order (T ascending).
  std::map<std::string, std::vector<std::size_t> > by_variant;
  std::map<std::string, std::size_t> by_setting;
  auto key = [] (const std::map<std::string, std::string>& row, const std::string& reach,
                 const std::string& n, const std::string& gap)
  {
    return (row.at ("chain") + " " + reach + " " + n + " " + gap + " " + row.at ("threshold"));
  };
  for (const auto& row : s.rows)
  {
    const std::size_t points = std::stoul (row.at ("frontier_points"));
    by_variant[row.at ("chain") + " " + row.at ("hole_reach") + " " + row.at ("hole_min_points") +
               " " + row.at ("gap")]
      .push_back (points);
    by_setting[key (row, row.at ("hole_reach"), row.at ("hole_min_points"), row.at ("gap"))] =
      points;
    const bool floor = std::stod (row.at ("recall")) >= 0.9 &&
                       row.at ("openings_found") == row.at ("openings_total");
    EXPECT_EQ (row.at ("meets_floor"), floor ? "1" : "0");
  }
  EXPECT_EQ (by_variant.size (), 2u * 2u * (2u + 4u * 6u - 1u));
  for (const auto& variant : by_variant)
    for (std::size_t k = 1; k < variant.second.size (); ++k)
      EXPECT_LE (variant.second[k], variant.second[k - 1]) << variant.first;
  std::size_t gap_removed = 0;
  for (const auto& row : s.rows)
  {
    const std::size_t points = std::stoul (row.at ("frontier_points"));
    const std::string reach = row.at ("hole_reach"), gap = row.at ("gap");
    const std::string n = row.at ("hole_min_points");
    // The gap test only removes points; no hole filter keeps the most.
    if (gap == "1")
    {
      EXPECT_LE (points, by_setting[key (row, reach, n, "0")]);
      gap_removed += by_setting[key (row, reach, n, "0")] - points;
    }
    EXPECT_LE (points, by_setting[key (row, "0", "0", gap)]);
    if (reach == "0")
      continue;
    // A larger N_h rejects fewer candidates.
    for (const unsigned int larger : {1u, 2u, 3u, 5u, 8u, 12u})
      if (larger > std::stoul (n) &&
          by_setting.count (key (row, reach, std::to_string (larger), gap)))
        EXPECT_LE (points, by_setting[key (row, reach, std::to_string (larger), gap)])
          << key (row, reach, n, gap);
  }
  EXPECT_GT (gap_removed, 0u) << "the gap test removes some candidate of this map";
}

TEST (HoleSweep, TheFixedGridGivesTheFullGridsRows)
{
  const Sweep& s = sweep ();
  ASSERT_FALSE (s.rows.empty ());
  // Both chains, with and without the gap test: alone, hole defaults, the rule's setting; T 0.1,
  // 0.2 and 0.22. Then the plain score at each T and the whole map.
  ASSERT_EQ (s.fixed_rows.size (), 2u * 2u * 3u * 3u + 3u + 1u);
  std::size_t plain_points = 0, map_points = 0;
  for (const auto& fixed : s.fixed_rows)
  {
    const std::size_t points = std::stoul (fixed.at ("frontier_points"));
    if (fixed.at ("chain") == "map")
    {
      map_points = points;
      EXPECT_EQ (fixed.at ("map_points"), fixed.at ("frontier_points"));
    }
    if (fixed.at ("chain") == "none" && fixed.at ("threshold") == "0.1")
      plain_points = points;
    if (fixed.at ("chain") == "map" || fixed.at ("chain") == "none")
      continue;
    bool found = false;
    for (const auto& row : s.rows)
      if (row == fixed)
        found = true;
    EXPECT_TRUE (found) << fixed.at ("chain") << " R " << fixed.at ("hole_reach") << " N_h "
                        << fixed.at ("hole_min_points") << " gap " << fixed.at ("gap") << " T "
                        << fixed.at ("threshold");
  }
  // The bounds: every chain's points are among the plain score's, which are among the map's.
  EXPECT_LE (plain_points, map_points);
  for (const auto& fixed : s.fixed_rows)
    if (fixed.at ("chain") != "map")
      EXPECT_LE (std::stoul (fixed.at ("frontier_points")), plain_points);
}
