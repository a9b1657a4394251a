/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** Tests of the exploration chain on a small tunnel with one branch: the mapper keeps the
 *  minimal point distance, the local frontier update equals detection on the whole map, both
 *  methods find the branch opening, and the precision is measured and reported (not assumed).
 *  Then the CLI, run as a user runs it. */
#include "branch_world.h"
#include "cli_test_helpers.h"

#include <pcl_frontier/evaluation/exploration_simulation.h>
#include <pcl_frontier/filters/neighbour_count_filter.h>
#include <pcl_frontier/sim/trajectory.h>
#include <pcl_frontier/sim/world_generator.h>

#include <pcl/io/vtk_lib_io.h>
#include <pcl/kdtree/kdtree_flann.h>

#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>

namespace
{
  using pcl_frontier_test::branchWorld;

  /** The sensor drives the trunk from x = 0 to x = 7 and never reaches the junction. */
  pcl_frontier::PoseVector
  trunkPoses ()
  {
    pcl_frontier::PoseVector poses;
    for (int i = 0; i <= 7; ++i)
    {
      Eigen::Affine3f pose = Eigen::Affine3f::Identity ();
      pose.translation () = Eigen::Vector3f (static_cast<float> (i), 0.0f, 1.0f);
      poses.push_back (pose);
    }
    return (poses);
  }

  pcl_frontier::BeamPattern
  sparsePattern ()
  {
    pcl_frontier::BeamPattern pattern; // OS1 field of view, a quarter of the beams
    pattern.rings = 32;
    pattern.columns = 512;
    return (pattern);
  }

  /** One run of the chain, shared by the tests below (it is the expensive part). */
  struct ChainRun
  {
      pcl_frontier::World world;
      pcl_frontier::ExplorationSimulation simulation;
      std::vector<pcl_frontier::FrontierEvaluation> scores;
      std::vector<pcl_frontier::Opening> openings;
      pcl::PointCloud<pcl::PointXYZ>::Ptr point_cloud{new pcl::PointCloud<pcl::PointXYZ>};
      pcl::PointCloud<pcl::PointXYZ>::Ptr voxel{new pcl::PointCloud<pcl::PointXYZ>};

      explicit ChainRun (const pcl_frontier::ExplorationParameters& parameters = {})
      {
        world = branchWorld ();
        simulation.setParameters (parameters);
        simulation.getLidar ().setBeamPattern (sparsePattern ());
        if (!simulation.setWorld (world))
          return;
        for (const auto& pose : trunkPoses ())
        {
          pcl_frontier::ScanRecord record;
          simulation.step (pose, record);
        }
        simulation.getMapPoints (simulation.getFrontierIndices (), *point_cloud);
        simulation.getVoxelDetector ().getFrontierCloud (*voxel);
        scores = simulation.getGroundTruth ().evaluate ({point_cloud, voxel}, &openings);
      }
  };

  const ChainRun&
  run ()
  {
    static const ChainRun r;
    return (r);
  }

  /** Both chains (neighbour count and plane projection), with the given neighbour search. */
  const ChainRun&
  runBothChains (pcl_frontier::ExplorationSearch search)
  {
    auto make = [] (pcl_frontier::ExplorationSearch s)
    {
      pcl_frontier::ExplorationParameters parameters;
      parameters.plane_projection = true;
      parameters.search = s;
      return (parameters);
    };
    static const ChainRun cell_hash (make (pcl_frontier::ExplorationSearch::CellHash));
    static const ChainRun kd_tree (make (pcl_frontier::ExplorationSearch::KdTree));
    return (search == pcl_frontier::ExplorationSearch::KdTree ? kd_tree : cell_hash);
  }

  /** The opening that holds the surface sample nearest to the branch's dead end. */
  int
  branchOpening (const ChainRun& r)
  {
    const auto& samples = r.simulation.getGroundTruth ().getSamples ();
    const Eigen::Vector3f dead_end (10.0f, 10.5f, 1.0f);
    int best = -1;
    float best_distance = 1e9f;
    for (std::size_t k = 0; k < r.openings.size (); ++k)
      for (const int i : r.openings[k].samples)
      {
        const float d = (samples[i].getVector3fMap () - dead_end).norm ();
        if (d < best_distance)
        {
          best_distance = d;
          best = static_cast<int> (k);
        }
      }
    return (best_distance < 1.0f ? best : -1);
  }

  /** Writes the branch world (PLY) and the first \a scans trunk poses into \a folder; returns
    * the command that runs the tool on them, ending in "--out " for the output folder. */
  std::string
  branchCommand (const pcl_frontier_test::ScratchFolder& folder, std::size_t scans)
  {
    pcl::PolygonMesh mesh;
    branchWorld ().toPolygonMesh (mesh);
    EXPECT_TRUE (pcl::io::savePolygonFile (folder / "world.ply", mesh, true));
    pcl_frontier::PoseVector poses = trunkPoses ();
    poses.resize (scans);
    EXPECT_TRUE (pcl_frontier::saveTrajectory (folder / "poses.csv", poses));
    return (std::string (PCL_FRONTIER_EXPLORE_SIM_EXE) + " --world " + (folder / "world.ply") +
            " --trajectory " + (folder / "poses.csv") + " --rings 16 --columns 256 --out ");
  }

  /** The bytes of \a file (empty when it cannot be read). */
  std::string
  fileBytes (const std::string& file)
  {
    std::ifstream in (file, std::ios::binary);
    return (std::string ((std::istreambuf_iterator<char> (in)), std::istreambuf_iterator<char> ()));
  }
} // namespace

TEST (ExplorationSimulation, MapperKeepsTheMinimalPointDistance)
{
  const ChainRun& r = run ();
  const auto map = r.simulation.getMap ().getCloud ();
  ASSERT_GT (map->size (), 1000u);
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud (map);
  pcl::Indices nn (2);
  std::vector<float> d2 (2);
  const double mpd = r.simulation.getParameters ().min_point_distance;
  double closest = 1e9;
  for (const auto& p : *map)
  {
    ASSERT_EQ (tree.nearestKSearch (p, 2, nn, d2), 2);
    closest = std::min (closest, std::sqrt (static_cast<double> (d2[1])));
  }
  EXPECT_GE (closest, mpd * (1.0 - 1e-6));
}

TEST (ExplorationSimulation, LocalUpdateEqualsDetectionOnTheWholeMap)
{
  const ChainRun& r = run ();
  const pcl::Indices local = r.simulation.getFrontierIndices ();
  ASSERT_GT (local.size (), 0u);
  EXPECT_EQ (local, r.simulation.detectOnWholeMap ());
}

TEST (ExplorationSimulation, DefaultSearchIsTheIncrementalCellHash)
{
  EXPECT_EQ (pcl_frontier::ExplorationParameters ().search,
             pcl_frontier::ExplorationSearch::CellHash);
}

TEST (ExplorationSimulation, PlaneProjectionChainEqualsDetectionOnTheWholeMap)
{
  for (const auto search :
       {pcl_frontier::ExplorationSearch::CellHash, pcl_frontier::ExplorationSearch::KdTree})
  {
    const ChainRun& r = runBothChains (search);
    const char* name = search == pcl_frontier::ExplorationSearch::KdTree ? "kdtree" : "cellhash";
    const pcl::Indices count = r.simulation.getFrontierIndices ();
    const pcl::Indices projected = r.simulation.getPlaneProjectionFrontierIndices ();
    ASSERT_GT (count.size (), 0u) << name;
    ASSERT_GT (projected.size (), 0u) << name;
    EXPECT_EQ (count, r.simulation.detectOnWholeMap ()) << name;
    EXPECT_EQ (projected, r.simulation.detectOnWholeMapWithPlaneProjection ()) << name;
  }
}

// With the hole filter appended (it reads the map up to 2.5 LNR), both chains' local updates
// still equal detection on the whole map; the filter only removes frontiers of the same map,
// and it refuses the kd-tree update, which looks within LNR only.
TEST (ExplorationSimulation, HoleFilterChainsEqualDetectionOnTheWholeMap)
{
  pcl_frontier::ExplorationParameters parameters;
  parameters.plane_projection = true;
  parameters.hole_filter = true;
  const ChainRun with_hole (parameters);
  const pcl::Indices count = with_hole.simulation.getFrontierIndices ();
  const pcl::Indices projected = with_hole.simulation.getPlaneProjectionFrontierIndices ();
  ASSERT_GT (count.size (), 0u);
  ASSERT_GT (projected.size (), 0u);
  EXPECT_EQ (count, with_hole.simulation.detectOnWholeMap ());
  EXPECT_EQ (projected, with_hole.simulation.detectOnWholeMapWithPlaneProjection ());
  pcl_frontier::FrontierDetection<pcl::PointXYZ> count_only;
  count_only.setNumberOfThreads (2);
  count_only.addFalsePositiveFilter (
    pcl::make_shared<pcl_frontier::NeighbourCountFilter<pcl::PointXYZ> > ());
  count_only.setInputCloud (with_hole.simulation.getMap ().getCloud ());
  pcl::Indices all;
  count_only.filter (all);
  EXPECT_TRUE (std::includes (all.begin (), all.end (), count.begin (), count.end ()));
  EXPECT_LT (count.size (), all.size ());

  parameters.search = pcl_frontier::ExplorationSearch::KdTree;
  pcl_frontier::ExplorationSimulation refused;
  refused.setParameters (parameters);
  EXPECT_FALSE (refused.setWorld (with_hole.world));
}

TEST (ExplorationSimulation, KdTreeAndCellHashSearchesGiveTheSameFrontiers)
{
  const ChainRun& cell_hash = runBothChains (pcl_frontier::ExplorationSearch::CellHash);
  const ChainRun& kd_tree = runBothChains (pcl_frontier::ExplorationSearch::KdTree);
  const auto& a = *cell_hash.simulation.getMap ().getCloud ();
  const auto& b = *kd_tree.simulation.getMap ().getCloud ();
  ASSERT_EQ (a.size (), b.size ());
  for (std::size_t i = 0; i < a.size (); ++i)
    ASSERT_TRUE (a[i].x == b[i].x && a[i].y == b[i].y && a[i].z == b[i].z) << i;
  EXPECT_EQ (cell_hash.simulation.getFrontierIndices (), kd_tree.simulation.getFrontierIndices ());
  EXPECT_EQ (cell_hash.simulation.getPlaneProjectionFrontierIndices (),
             kd_tree.simulation.getPlaneProjectionFrontierIndices ());
}

TEST (ExplorationSimulation, BothMethodsFindTheBranchOpening)
{
  const ChainRun& r = run ();
  ASSERT_EQ (r.scores.size (), 2u);
  const int branch = branchOpening (r);
  ASSERT_GE (branch, 0) << "the branch beyond its mouth must be unobserved from the trunk";
  // The opening borders the observed surface near the branch mouth (x 8.5..11.5, y = 1.5).
  const Eigen::Vector3f mouth (10.0f, 1.5f, 1.0f);
  EXPECT_LT ((r.openings[branch].border_centroid - mouth).head<2> ().norm (), 4.0f);
  EXPECT_EQ (r.scores[0].opening_found[branch], 1) << "point-cloud chain";
  EXPECT_EQ (r.scores[1].opening_found[branch], 1) << "voxel baseline";
}

TEST (ExplorationSimulation, PrecisionAndRecallAreMeasured)
{
  const ChainRun& r = run ();
  for (std::size_t m = 0; m < r.scores.size (); ++m)
  {
    const auto& s = r.scores[m];
    const char* name = m == 0 ? "point_cloud" : "voxel";
    ASSERT_GT (s.frontier_points, 0u) << name;
    ASSERT_GT (s.true_frontier_samples, 0u) << name;
    EXPECT_TRUE (s.precision >= 0.0 && s.precision <= 1.0) << name;
    EXPECT_TRUE (s.recall >= 0.0 && s.recall <= 1.0) << name;
    ::testing::Test::RecordProperty (std::string (name) + "_precision",
                                     std::to_string (s.precision));
    ::testing::Test::RecordProperty (std::string (name) + "_recall", std::to_string (s.recall));
    std::printf ("%s: %zu frontier points, precision %.3f, recall %.3f, openings %zu of %zu\n",
                 name, s.frontier_points, s.precision, s.recall, s.openings_found,
                 s.openings_total);
  }
  // Precision by its definition: recount the reported points near a true frontier sample.
  std::vector<pcl_frontier::Opening> openings;
  std::vector<std::uint8_t> truth;
  r.simulation.getGroundTruth ().computeOpenings (openings, truth);
  const auto& samples = r.simulation.getGroundTruth ().getSamples ();
  std::size_t correct = 0;
  for (const auto& p : *r.point_cloud)
  {
    bool near = false;
    for (std::size_t i = 0; i < samples.size () && !near; ++i)
      near = truth[i] && (samples[i].getVector3fMap () - p.getVector3fMap ()).norm () <= 0.35f;
    correct += near ? 1 : 0;
  }
  EXPECT_NEAR (r.scores[0].precision,
               static_cast<double> (correct) / static_cast<double> (r.point_cloud->size ()), 1e-9);
}

#ifdef PCL_FRONTIER_EXPLORE_SIM_EXE
TEST (ExploreSimCli, WritesTheResultsForAMeshWorldAndATrajectory)
{
  pcl_frontier_test::ScratchFolder folder;
  const std::string out = folder / "out";
  const auto result = pcl_frontier_test::run (branchCommand (folder, 3) + out);
  ASSERT_EQ (result.exit_code, 0) << result.output;
  std::ifstream summary (out + "/summary.csv");
  std::string header, point_cloud, voxel, extra;
  std::getline (summary, header);
  std::getline (summary, point_cloud);
  std::getline (summary, voxel);
  EXPECT_FALSE (std::getline (summary, extra));
  EXPECT_EQ (header, "method,scans,map_points,frontier_points,precision,recall,openings_total,"
                     "openings_found,ms_per_scan");
  EXPECT_EQ (point_cloud.rfind ("point_cloud,3,", 0), 0u) << point_cloud;
  EXPECT_EQ (voxel.rfind ("voxel,3,", 0), 0u) << voxel;
  std::ifstream timings (out + "/timings.csv");
  std::string line;
  std::size_t lines = 0;
  while (std::getline (timings, line))
    ++lines;
  EXPECT_EQ (lines, 4u); // header and one line per scan
  for (const char* file :
       {"map.pcd", "frontiers_point_cloud.pcd", "frontiers_voxel.pcd", "openings.csv"})
    EXPECT_TRUE (std::filesystem::exists (out + "/" + file)) << file;
  // The progress shows every scan.
  EXPECT_NE (result.output.find ("scan 3/3"), std::string::npos);
}

TEST (ExploreSimCli, RegisterWritesTheMappingQualityAndZeroChangesNothingElse)
{
  pcl_frontier_test::ScratchFolder folder;
  const std::string common = branchCommand (folder, 3);
  const std::string plain = folder / "plain", off = folder / "off", on = folder / "on";
  ASSERT_EQ (pcl_frontier_test::run (common + plain).exit_code, 0);
  ASSERT_EQ (pcl_frontier_test::run (common + off + " --register 0").exit_code, 0);
  const auto result = pcl_frontier_test::run (common + on + " --register 1");
  ASSERT_EQ (result.exit_code, 0) << result.output;
  // --register 0 maps as before; it only adds the quality.
  for (const char* file : {"map.pcd", "frontiers_point_cloud.pcd", "openings.csv"})
    EXPECT_EQ (fileBytes (plain + "/" + file), fileBytes (off + "/" + file)) << file;
  EXPECT_FALSE (std::filesystem::exists (plain + "/mapping.csv"));
  std::ifstream mapping (on + "/mapping.csv");
  std::string header, row;
  std::getline (mapping, header);
  std::getline (mapping, row);
  EXPECT_EQ (header, "register,registration,scans,rejected_alignments,map_points,"
                     "map_surface_share_2mpd,trajectory_error_mean,trajectory_error_max");
  // No drift: every alignment stays on the true poses, the map on the surface.
  EXPECT_EQ (row.rfind ("1,gicp,3,0,", 0), 0u) << row;
  std::vector<double> values;
  std::stringstream fields (row);
  for (std::string field; std::getline (fields, field, ',');)
    values.push_back (std::atof (field.c_str ()));
  ASSERT_EQ (values.size (), 8u);
  EXPECT_GE (values[5], 0.99);
  EXPECT_LT (values[7], 0.05);
  std::ifstream timings (on + "/timings.csv");
  std::getline (timings, header);
  EXPECT_NE (header.find (",aligned,accepted,alignment_translation,alignment_rotation_deg,"
                          "trajectory_error"),
             std::string::npos);
}

TEST (ExploreSimCli, SeeThroughWritesItsCountsAndOffMapsAsBefore)
{
  pcl_frontier_test::ScratchFolder folder;
  const std::string common = branchCommand (folder, 4);
  const std::string plain = folder / "plain", off = folder / "off", on = folder / "on";
  ASSERT_EQ (pcl_frontier_test::run (common + plain).exit_code, 0);
  ASSERT_EQ (pcl_frontier_test::run (common + off + " --see-through 0").exit_code, 0);
  const auto result = pcl_frontier_test::run (common + on + " --see-through 1");
  ASSERT_EQ (result.exit_code, 0) << result.output;
  for (const char* file : {"map.pcd", "frontiers_point_cloud.pcd", "openings.csv"})
    EXPECT_EQ (fileBytes (plain + "/" + file), fileBytes (off + "/" + file)) << file;
  EXPECT_FALSE (std::filesystem::exists (plain + "/see_through.csv"));
  std::ifstream counts (on + "/see_through.csv");
  std::string header, row;
  std::getline (counts, header);
  std::getline (counts, row);
  EXPECT_EQ (header, "see_through,removed_points,removed_near_surface,map_points,"
                     "map_near_surface");
  std::vector<double> values;
  std::stringstream fields (row);
  for (std::string field; std::getline (fields, field, ',');)
    values.push_back (std::atof (field.c_str ()));
  ASSERT_EQ (values.size (), 5u) << row;
  EXPECT_EQ (values[0], 1.0);
  // A static world: the map stays on the surface, and at most 0.1 % of its surface points go.
  EXPECT_GT (values[3], 1000.0);
  EXPECT_GE (values[4], 0.99 * values[3]);
  EXPECT_LE (values[2], 0.001 * (values[4] + values[2])) << row;
}

TEST (ExploreSimCli, BadInputGivesOneLineAndNoFiles)
{
  pcl_frontier_test::ScratchFolder folder;
  const std::string exe = PCL_FRONTIER_EXPLORE_SIM_EXE;
  const std::string out = folder / "out";
  for (const std::string& arguments :
       {std::string ("--scenario tunnel"), "--scenario quarry --out " + out,
        "--world " + (folder / "missing.ply") + " --trajectory x.csv --out " + out,
        "--scenario tunnel --world a.ply --out " + out, "--scenario cave --mpd 0.5 --out " + out,
        "--scenario cave --seed -1 --out " + out, "--scenario urban --frobnicate 1 --out " + out,
        "--scenario tunnel --search octree --out " + out,
        "--scenario tunnel --register 2 --out " + out,
        "--scenario tunnel --registration ndt --out " + out,
        "--scenario tunnel --register 1 --registration lsq --out " + out,
        "--scenario tunnel --see-through 2 --out " + out})
  {
    const auto result = pcl_frontier_test::run (exe + " " + arguments);
    EXPECT_NE (result.exit_code, 0) << arguments;
    EXPECT_EQ (pcl_frontier_test::lineCount (result.output), 1u) << arguments << "\n"
                                                                 << result.output;
    EXPECT_FALSE (std::filesystem::exists (out)) << arguments;
  }
}
#endif
