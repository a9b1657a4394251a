/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** Tests of AutonomousExploration on a small U-shaped pair of tunnels: the loop's invariants
 *  (paths only over mapped traversable floor, blacklisted places never chosen, the point-cloud
 *  frontiers equal to a whole-map detection at every cycle, goals ranked by path cost),
 *  determinism (the same seed, 1 or 2 threads) and bad parameters. */
#include <pcl_frontier/evaluation/autonomous_exploration.h>
#include <pcl_frontier/exploration/goal_pose_finder.h>
#include <pcl_frontier/exploration/grid_planner.h>
#include <pcl_frontier/sim/world_generator.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

namespace
{
  using pcl_frontier::AutonomousExploration;
  using pcl_frontier::AutonomousParameters;
  using pcl_frontier::CycleRecord;
  using pcl_frontier::CycleState;
  using pcl_frontier::ExplorationMethod;
  using pcl_frontier::ExplorationSummary;

  /** Two parallel 3 m tunnels 7 m apart (rock between them), joined at x = 10: from the start
    * at the origin the far tunnel is near in a straight line but far along the floor. */
  const pcl_frontier::World&
  uWorld ()
  {
    static const pcl_frontier::World world = []
    {
      pcl_frontier::CentreLine line;
      line.nodes = {Eigen::Vector3f (0, 0, 1), Eigen::Vector3f (10, 0, 1),
                    Eigen::Vector3f (10, 7, 1), Eigen::Vector3f (0, 7, 1)};
      line.edges = {{0, 1, {line.nodes[0], line.nodes[1]}},
                    {1, 2, {line.nodes[1], line.nodes[2]}},
                    {2, 3, {line.nodes[2], line.nodes[3]}}};
      pcl_frontier::WorldGenerator generator;
      generator.setSeed (3);
      generator.setCellSize (0.3);
      return (generator.generateTunnels (line, {3.0f, 3.0f, 3.0f}));
    }();
    return (world);
  }

  /** A loop with a light lidar (the OS1's 64 rings, 512 columns) and few cycles. */
  void
  configure (AutonomousExploration& exploration, ExplorationMethod method, unsigned int threads = 2,
             std::size_t cycles = 6)
  {
    AutonomousParameters p;
    p.method = method;
    p.max_cycles = cycles;
    p.max_path = 60.0;
    exploration.setParameters (p);
    pcl_frontier::ExplorationParameters chain;
    chain.threads = threads;
    exploration.getSimulation ().setParameters (chain);
    pcl_frontier::BeamPattern pattern;
    pattern.columns = 512;
    exploration.getSimulation ().getLidar ().setBeamPattern (pattern);
  }

  const Eigen::Vector3f kStart (0.5f, 0.0f, 1.0f);

  /** Adds the quad a, b, c, d (in order around it) to \a world as two triangles. */
  void
  addQuad (pcl_frontier::World& world, const Eigen::Vector3f& a, const Eigen::Vector3f& b,
           const Eigen::Vector3f& c, const Eigen::Vector3f& d)
  {
    const auto base = static_cast<std::uint32_t> (world.vertices.size ());
    world.vertices.insert (world.vertices.end (), {a, b, c, d});
    world.triangles.push_back ({base, base + 1, base + 2});
    world.triangles.push_back ({base, base + 2, base + 3});
  }

  /** A closed corridor, x in [0, 12], y in [-1.5, 1.5], z in [0, 3], with a 1 m square shaft
    * rising 5 m from its ceiling over x in [5.5, 6.5]. The lidar (elevation up to 22.5 degrees,
    * 0.6 m above the floor) sees into the shaft at most 0.4 m from any floor pose: its walls'
    * seen rim is a frontier that no scan from the corridor can close. */
  const pcl_frontier::World&
  shaftWorld ()
  {
    static const pcl_frontier::World world = []
    {
      using V = Eigen::Vector3f;
      pcl_frontier::World w;
      const float x0 = 0.f, x1 = 12.f, y = 1.5f, h = 3.f, s0 = 5.5f, s1 = 6.5f, r = 0.5f, top = 8.f;
      addQuad (w, V (x0, -y, 0), V (x1, -y, 0), V (x1, y, 0), V (x0, y, 0));
      addQuad (w, V (x0, -y, 0), V (x1, -y, 0), V (x1, -y, h), V (x0, -y, h));
      addQuad (w, V (x0, y, 0), V (x1, y, 0), V (x1, y, h), V (x0, y, h));
      addQuad (w, V (x0, -y, 0), V (x0, y, 0), V (x0, y, h), V (x0, -y, h));
      addQuad (w, V (x1, -y, 0), V (x1, y, 0), V (x1, y, h), V (x1, -y, h));
      // The ceiling around the shaft's mouth.
      addQuad (w, V (x0, -y, h), V (s0, -y, h), V (s0, y, h), V (x0, y, h));
      addQuad (w, V (s1, -y, h), V (x1, -y, h), V (x1, y, h), V (s1, y, h));
      addQuad (w, V (s0, -y, h), V (s1, -y, h), V (s1, -r, h), V (s0, -r, h));
      addQuad (w, V (s0, r, h), V (s1, r, h), V (s1, y, h), V (s0, y, h));
      // The shaft.
      addQuad (w, V (s0, -r, h), V (s1, -r, h), V (s1, -r, top), V (s0, -r, top));
      addQuad (w, V (s0, r, h), V (s1, r, h), V (s1, r, top), V (s0, r, top));
      addQuad (w, V (s0, -r, h), V (s0, r, h), V (s0, r, top), V (s0, -r, top));
      addQuad (w, V (s1, -r, h), V (s1, r, h), V (s1, r, top), V (s1, -r, top));
      addQuad (w, V (s0, -r, top), V (s1, -r, top), V (s1, r, top), V (s0, r, top));
      w.name = "shaft";
      return (w);
    }();
    return (world);
  }

  /** The records without their times. */
  void
  expectSameRun (const std::vector<CycleRecord>& a, const std::vector<CycleRecord>& b)
  {
    ASSERT_EQ (a.size (), b.size ());
    for (std::size_t i = 0; i < a.size (); ++i)
    {
      EXPECT_EQ (a[i].path_length, b[i].path_length) << "cycle " << i;
      EXPECT_EQ (a[i].observed_fraction, b[i].observed_fraction) << "cycle " << i;
      EXPECT_EQ (a[i].goals_left, b[i].goals_left) << "cycle " << i;
      EXPECT_EQ (a[i].scans, b[i].scans) << "cycle " << i;
      EXPECT_EQ (a[i].frontiers, b[i].frontiers) << "cycle " << i;
      EXPECT_EQ (a[i].blacklisted, b[i].blacklisted) << "cycle " << i;
      EXPECT_TRUE (a[i].goal.cwiseEqual (b[i].goal).all () ||
                   (a[i].goal.hasNaN () && b[i].goal.hasNaN ()))
        << "cycle " << i;
    }
  }

  float
  polylineLength (const std::vector<Eigen::Vector3f>& path)
  {
    float length = 0.f;
    for (std::size_t k = 1; k < path.size (); ++k)
      length += (path[k] - path[k - 1]).norm ();
    return (length);
  }
} // namespace

TEST (AutonomousExploration, PathsCrossOnlyMappedTraversableFloorAndFrontiersStayExact)
{
  AutonomousExploration exploration;
  configure (exploration, ExplorationMethod::PointCloud);
  std::size_t planned = 0, checked_waypoints = 0;
  exploration.setCycleCallback (
    [&] (const CycleState& state)
    {
      // The local frontier update equals FrontierDetection on the whole map, every cycle.
      EXPECT_EQ (state.simulation->getFrontierIndices (), state.simulation->detectOnWholeMap ())
        << "cycle " << state.cycle;
      if (state.goal == nullptr)
        return;
      ++planned;
      for (const auto& w : *state.path)
      {
        const auto cell = state.grid->cellOf (w);
        EXPECT_TRUE (state.grid->isKnown (cell)) << "cycle " << state.cycle;
        EXPECT_TRUE (state.grid->isTraversable (cell)) << "cycle " << state.cycle;
        ++checked_waypoints;
      }
      // Goals are ranked by the planner's path cost, nearest first (the default ranking).
      for (std::size_t k = 1; k < state.goals->size (); ++k)
        EXPECT_LE ((*state.goals)[k - 1].path_cost, (*state.goals)[k].path_cost);
      // The cost is the path's length; from a blind start (no mapped floor under the robot),
      // plus the straight distance to the path's first cell.
      const Eigen::Vector3f robot = exploration.getMapperPoses ().back ().translation ();
      const float length = polylineLength (*state.path);
      const float blind = (state.path->front () - robot).head<2> ().norm ();
      const float tolerance = 1e-3f * (1.f + state.goal->path_cost);
      EXPECT_TRUE (std::abs (state.goal->path_cost - length) < tolerance ||
                   std::abs (state.goal->path_cost - length - blind) < tolerance)
        << "cycle " << state.cycle << ": cost " << state.goal->path_cost << ", path " << length
        << ", blind " << blind;
    });
  std::vector<CycleRecord> cycles;
  ExplorationSummary summary;
  ASSERT_TRUE (exploration.run (uWorld (), kStart, cycles, summary));
  EXPECT_GT (planned, 2u);
  EXPECT_GT (checked_waypoints, planned);
  EXPECT_GT (summary.path_length, 5.0);
  // The path budget and the records agree; coverage never falls.
  for (std::size_t i = 1; i < cycles.size (); ++i)
  {
    EXPECT_GE (cycles[i].path_length, cycles[i - 1].path_length);
    EXPECT_GE (cycles[i].observed_fraction, cycles[i - 1].observed_fraction);
  }
  EXPECT_EQ (summary.path_length, cycles.back ().path_length);
}

TEST (AutonomousExploration, NearestFrontierRunChoosesTheLeastPathCost)
{
  AutonomousExploration exploration;
  configure (exploration, ExplorationMethod::VoxelNearest, 2, 8);
  std::size_t choices = 0;
  exploration.setCycleCallback (
    [&] (const CycleState& state)
    {
      if (state.goal == nullptr)
        return;
      ++choices;
      const Eigen::Vector3f robot = exploration.getMapperPoses ().back ().translation ();
      std::vector<const pcl_frontier::GoalPose*> open;
      for (const auto& g : *state.goals)
        if (!state.blacklist->contains (g.position)) // not retired while choosing
          open.push_back (&g);
      for (const auto* g : open)
      {
        EXPECT_GE (g->path_cost, state.goal->path_cost) << "cycle " << state.cycle;
        // A path is never shorter than the straight line (after the start, which plans from
        // the nearest mapped floor).
        if (state.cycle > 0)
          EXPECT_GE (g->path_cost + 0.5f, (g->position - robot).head<2> ().norm ());
      }
    });
  std::vector<CycleRecord> cycles;
  ExplorationSummary summary;
  ASSERT_TRUE (exploration.run (uWorld (), kStart, cycles, summary));
  EXPECT_GT (choices, 2u);
}

TEST (AutonomousExploration, UtilityRankingPutsTheHighestUtilityFirst)
{
  AutonomousExploration exploration;
  configure (exploration, ExplorationMethod::PointCloud, 2, 3);
  AutonomousParameters p = exploration.getParameters ();
  p.nearest_first = false;
  exploration.setParameters (p);
  std::size_t ranked = 0;
  exploration.setCycleCallback (
    [&] (const CycleState& state)
    {
      for (std::size_t k = 1; k < state.goals->size (); ++k, ++ranked)
        EXPECT_GE ((*state.goals)[k - 1].utility, (*state.goals)[k].utility);
    });
  std::vector<CycleRecord> cycles;
  ExplorationSummary summary;
  ASSERT_TRUE (exploration.run (uWorld (), kStart, cycles, summary));
  EXPECT_GT (ranked, 0u);
}

TEST (AutonomousExploration, BlacklistedPlacesAreNeverChosenAgain)
{
  AutonomousExploration exploration;
  configure (exploration, ExplorationMethod::PointCloud, 2, 8);
  AutonomousParameters p = exploration.getParameters ();
  p.max_visits = 1; // every goal reached is retired at its next choice
  exploration.setParameters (p);
  std::vector<Eigen::Vector3f> chosen;
  exploration.setCycleCallback (
    [&] (const CycleState& state)
    {
      if (state.goal == nullptr)
        return;
      EXPECT_FALSE (state.blacklist->contains (state.goal->position)) << "cycle " << state.cycle;
      for (const auto& entry : state.blacklist->getEntries ())
        EXPECT_GT ((state.goal->position - entry.centre).norm (), entry.radius);
      chosen.push_back (state.goal->position);
    });
  std::vector<CycleRecord> cycles;
  ExplorationSummary summary;
  ASSERT_TRUE (exploration.run (uWorld (), kStart, cycles, summary));
  EXPECT_GT (chosen.size (), 2u);
  EXPECT_GT (exploration.getBlacklist ().size (), 0u);
}

TEST (AutonomousExploration, SameSeedSameRunWhateverTheThreads)
{
  for (const auto method : {ExplorationMethod::PointCloud, ExplorationMethod::Voxel})
  {
    // The voxel runs cost more: 2 threads against 1 is also the same seed twice.
    const bool voxel = method == ExplorationMethod::Voxel;
    std::vector<CycleRecord> runs[3];
    pcl_frontier::PoseVector poses[3];
    const unsigned int threads[3] = {1, 2, 2};
    for (int k = 0; k < (voxel ? 2 : 3); ++k)
    {
      AutonomousExploration exploration;
      configure (exploration, method, threads[k], voxel ? 3 : 4);
      AutonomousParameters p = exploration.getParameters ();
      p.drift_translation = 0.02;
      p.drift_rotation_deg = 0.5;
      p.seed = 5;
      exploration.setParameters (p);
      ExplorationSummary summary;
      ASSERT_TRUE (exploration.run (uWorld (), kStart, runs[k], summary));
      poses[k] = exploration.getTruePoses ();
    }
    expectSameRun (runs[0], runs[1]);
    if (!voxel)
      expectSameRun (runs[1], runs[2]);
    ASSERT_EQ (poses[0].size (), poses[1].size ());
    for (std::size_t i = 0; i < poses[0].size (); ++i)
      EXPECT_TRUE (poses[0][i].matrix ().cwiseEqual (poses[1][i].matrix ()).all ());
  }
}

TEST (AutonomousExploration, DriftMovesTheMapperPosesOnly)
{
  AutonomousExploration exploration;
  configure (exploration, ExplorationMethod::PointCloud, 2, 3);
  AutonomousParameters p = exploration.getParameters ();
  p.drift_translation = 0.05;
  p.drift_rotation_deg = 1.0;
  exploration.setParameters (p);
  std::vector<CycleRecord> cycles;
  ExplorationSummary summary;
  ASSERT_TRUE (exploration.run (uWorld (), kStart, cycles, summary));
  const auto& truth = exploration.getTruePoses ();
  const auto& mapper = exploration.getMapperPoses ();
  ASSERT_EQ (truth.size (), mapper.size ());
  ASSERT_GT (truth.size (), 2u);
  // The first scan is taken before any metre is driven: no error yet; later ones drift.
  EXPECT_TRUE (truth[0].matrix ().isApprox (mapper[0].matrix ()));
  EXPECT_GT ((truth.back ().translation () - mapper.back ().translation ()).norm (), 0.f);
}

TEST (AutonomousExploration, RegistrationKeepsTheMapperPosesOnTheTruth)
{
  // The same drifted run, with scans aligned to the map and without, on 1 and 2 threads.
  ExplorationSummary summaries[3];
  pcl_frontier::PoseVector poses[3];
  for (int k = 0; k < 3; ++k)
  {
    AutonomousExploration exploration;
    configure (exploration, ExplorationMethod::PointCloud, k == 2 ? 1 : 2, 3);
    AutonomousParameters p = exploration.getParameters ();
    p.drift_translation = 0.05;
    p.drift_rotation_deg = 1.0;
    exploration.setParameters (p);
    pcl_frontier::ExplorationParameters chain = exploration.getSimulation ().getParameters ();
    chain.register_scans = k > 0;
    exploration.getSimulation ().setParameters (chain);
    std::vector<CycleRecord> cycles;
    ASSERT_TRUE (exploration.run (uWorld (), kStart, cycles, summaries[k]));
    poses[k] = exploration.getMapperPoses ();
  }
  EXPECT_EQ (summaries[0].rejected_alignments, 0u);
  EXPECT_GT (summaries[0].trajectory_error_max, 0.0);
  EXPECT_LT (summaries[1].trajectory_error_max, summaries[0].trajectory_error_max);
  EXPECT_LT (summaries[1].trajectory_error_mean, 0.05);
  EXPECT_EQ (summaries[1].rejected_alignments, 0u);
  ASSERT_EQ (poses[1].size (), poses[2].size ());
  for (std::size_t i = 0; i < poses[1].size (); ++i)
    EXPECT_TRUE (poses[1][i].matrix ().cwiseEqual (poses[2][i].matrix ()).all ());
}

TEST (AutonomousExploration, BadParametersFail)
{
  std::vector<CycleRecord> cycles;
  ExplorationSummary summary;
  const auto bad = [&] (const std::function<void (AutonomousParameters&)>& change)
  {
    AutonomousExploration exploration;
    configure (exploration, ExplorationMethod::PointCloud);
    AutonomousParameters p = exploration.getParameters ();
    change (p);
    exploration.setParameters (p);
    return (!exploration.run (uWorld (), kStart, cycles, summary) && cycles.empty ());
  };
  EXPECT_TRUE (bad (
    [] (AutonomousParameters& p)
    {
      p.scan_spacing = 0.0;
    }));
  EXPECT_TRUE (bad (
    [] (AutonomousParameters& p)
    {
      p.cell_size = -1.0;
    }));
  EXPECT_TRUE (bad (
    [] (AutonomousParameters& p)
    {
      p.max_visits = 0;
    }));
  EXPECT_TRUE (bad (
    [] (AutonomousParameters& p)
    {
      p.drift_translation = -0.1;
    }));
  EXPECT_TRUE (bad (
    [] (AutonomousParameters& p)
    {
      p.max_path = std::numeric_limits<double>::quiet_NaN ();
    }));
  for (const double share : {-0.1, 1.5, std::numeric_limits<double>::quiet_NaN ()})
    EXPECT_TRUE (bad (
      [share] (AutonomousParameters& p)
      {
        p.view_share = share;
      }));
  AutonomousExploration exploration;
  configure (exploration, ExplorationMethod::PointCloud);
  EXPECT_FALSE (exploration.run (uWorld (), Eigen::Vector3f (0.f, 0.f, NAN), cycles, summary));
  EXPECT_FALSE (exploration.run (pcl_frontier::World (), kStart, cycles, summary));
  // A start far outside the world sees nothing: no floor to stand on.
  EXPECT_FALSE (exploration.run (uWorld (), Eigen::Vector3f (100.f, 100.f, 1.f), cycles, summary));
}

TEST (AutonomousExploration, MethodNames)
{
  for (const auto m :
       {ExplorationMethod::PointCloud, ExplorationMethod::Voxel, ExplorationMethod::VoxelNearest})
  {
    ExplorationMethod parsed = ExplorationMethod::PointCloud;
    ASSERT_TRUE (pcl_frontier::parseExplorationMethod (pcl_frontier::methodName (m), parsed));
    EXPECT_EQ (parsed, m);
  }
  ExplorationMethod parsed;
  EXPECT_FALSE (pcl_frontier::parseExplorationMethod ("octomap", parsed));
}

TEST (AutonomousExploration, GoalsAreRankedByPathCostNotStraightLine)
{
  // Mapped floor in a U: two strips 5 m apart, joined at x = 9..10; unmapped rock between.
  pcl::PointCloud<pcl::PointXYZ>::Ptr map (new pcl::PointCloud<pcl::PointXYZ>);
  for (int i = 0; i <= 100; ++i)
    for (int j = -10; j <= 80; ++j)
    {
      const float x = 0.1f * static_cast<float> (i), y = 0.1f * static_cast<float> (j);
      if (y <= 1.f || y >= 6.f || x >= 9.f)
        map->push_back (pcl::PointXYZ (x, y, 0.f));
    }
  pcl_frontier::TraversabilityGrid<pcl::PointXYZ> grid;
  grid.setCellSize (0.3f);
  grid.setMinFloorPoints (1);
  grid.setInputCloud (map);
  ASSERT_TRUE (grid.compute ());
  pcl_frontier::GridPlanner<pcl::PointXYZ> planner;
  planner.setGrid (grid);
  const Eigen::Vector3f robot (1.f, 0.f, 0.f);
  ASSERT_TRUE (planner.computeCosts (robot));
  // Goal a: across the rock, 7 m in a straight line; goal b: along the strip, 7.5 m.
  std::vector<pcl_frontier::FrontierCluster> clusters (2);
  clusters[0].goal = clusters[0].centroid = Eigen::Vector3f (1.f, 7.f, 0.5f);
  clusters[1].goal = clusters[1].centroid = Eigen::Vector3f (8.5f, 0.f, 0.5f);
  for (auto& c : clusters)
    c.indices = pcl::Indices (20, 0);
  EXPECT_LT ((clusters[0].goal - robot).head<2> ().norm (),
             (clusters[1].goal - robot).head<2> ().norm ());
  pcl_frontier::GoalPoseFinder<pcl::PointXYZ> finder;
  std::vector<pcl_frontier::GoalPose> poses;
  ASSERT_TRUE (finder.compute (clusters, grid, planner, poses));
  ASSERT_EQ (poses.size (), 2u);
  // Ranked by the path (about 7.5 m against 8 + 7 + 8 m), so b comes first.
  EXPECT_EQ (poses[0].cluster, 1u);
  EXPECT_GT (poses[1].path_cost, 20.f);
  EXPECT_LT (poses[0].path_cost, 8.5f);
}

namespace
{
  // The shaft world explored with max_visits 100 (no retiring by visits), 24 cycles at most.
  ExplorationSummary
  exploreShaft (unsigned int close_scans, double view_share)
  {
    AutonomousExploration exploration;
    configure (exploration, ExplorationMethod::PointCloud, 2, 24);
    AutonomousParameters p = exploration.getParameters ();
    p.max_visits = 100;
    p.close_scans = close_scans;
    p.view_share = view_share;
    exploration.setParameters (p);
    std::vector<CycleRecord> cycles;
    ExplorationSummary summary;
    EXPECT_TRUE (
      exploration.run (shaftWorld (), Eigen::Vector3f (1.f, 0.f, 0.6f), cycles, summary));
    return (summary);
  }
} // namespace

TEST (AutonomousExploration, ShaftAboveTheLidarsViewIsSetAsideAfterCloseScans)
{
  // The shaft's walls above 3.4 m (4 x 1 m x 4.6 m) and its 1 m^2 cap are out of the lidar's
  // view from every floor pose: 19.4 of the world's 182 m^2, so at most 89.3 % is observable.
  // Without the view test (the close-scans rule's own premise) and without the rule, goals
  // that scanning cannot close hold the loop until its cycle budget.
  const ExplorationSummary kept = exploreShaft (0, 0.0);
  const ExplorationSummary given_up = exploreShaft (2, 0.0);
  EXPECT_FALSE (kept.finished);
  EXPECT_EQ (kept.cycles, 24u);
  // With it, the loop ends with no goal left, having seen nearly all that can be seen.
  EXPECT_TRUE (given_up.finished);
  EXPECT_LT (given_up.cycles, 24u);
  EXPECT_LE (given_up.observed_fraction, 0.893 + 0.005);
  EXPECT_GT (given_up.observed_fraction, 0.85);
  EXPECT_GE (given_up.observed_fraction, kept.observed_fraction - 0.002);
}

TEST (AutonomousExploration, GoalsNoPoseSeesAreNoGoals)
{
  // The shaft's upper rims lie above the lidar's band from every pose within the goal search
  // radius: with the view test (the default share) they are no goals, and the loop finishes
  // without the close-scans rule and without retiring by visits, having seen nearly all that
  // can be seen; without the test (view share 0) they hold it until its cycle budget.
  const ExplorationSummary plain = exploreShaft (0, 0.0);
  const ExplorationSummary viewed = exploreShaft (0, AutonomousParameters ().view_share);
  EXPECT_GT (AutonomousParameters ().view_share, 0.0);
  EXPECT_FALSE (plain.finished);
  EXPECT_TRUE (viewed.finished);
  EXPECT_LT (viewed.cycles, 24u);
  EXPECT_LE (viewed.observed_fraction, 0.893 + 0.005);
  EXPECT_GT (viewed.observed_fraction, 0.85);
}

TEST (AutonomousExploration, CloseScansRuleKeepsRealPassages)
{
  // The U's far tunnel is reached only along the floor: a rule that dropped real passages
  // would end the run before it is seen. Both runs go until no goal is left.
  const auto run = [] (unsigned int close_scans)
  {
    AutonomousExploration exploration;
    configure (exploration, ExplorationMethod::PointCloud, 2, 60);
    AutonomousParameters p = exploration.getParameters ();
    p.close_scans = close_scans;
    p.max_path = 200.0;
    exploration.setParameters (p);
    std::vector<CycleRecord> cycles;
    ExplorationSummary summary;
    EXPECT_TRUE (exploration.run (uWorld (), kStart, cycles, summary));
    return (summary);
  };
  const ExplorationSummary without = run (0);
  const ExplorationSummary with = run (2);
  EXPECT_TRUE (with.finished);
  EXPECT_GE (with.observed_fraction, without.observed_fraction - 0.005);
  EXPECT_GT (with.observed_fraction, 0.9);
}

TEST (AutonomousExploration, SeeThroughRemovalKeepsFrontiersAndGridExact)
{
  // A drifted run places points where later scans see through them: the loop removes them,
  // and after every cycle its frontiers equal FrontierDetection on the map that remains and
  // its grid a grid built from that map.
  AutonomousExploration exploration;
  configure (exploration, ExplorationMethod::PointCloud, 2, 6);
  AutonomousParameters p = exploration.getParameters ();
  p.drift_translation = 0.05;
  p.drift_rotation_deg = 1.0;
  exploration.setParameters (p);
  pcl_frontier::ExplorationParameters chain = exploration.getSimulation ().getParameters ();
  chain.see_through = true;
  exploration.getSimulation ().setParameters (chain);
  std::size_t cycles_checked = 0;
  exploration.setCycleCallback (
    [&] (const CycleState& state)
    {
      EXPECT_EQ (state.simulation->getFrontierIndices (), state.simulation->detectOnWholeMap ())
        << "cycle " << state.cycle;
      // The loop's grid, with its settings, built again from the whole map.
      pcl_frontier::TraversabilityGrid<pcl::PointXYZ> fresh = *state.grid;
      fresh.setInputCloud (state.simulation->getMap ().getCloud ());
      ASSERT_TRUE (fresh.compute ());
      EXPECT_EQ (fresh.getTraversableCells (), state.grid->getTraversableCells ())
        << "cycle " << state.cycle;
      ++cycles_checked;
    });
  std::vector<CycleRecord> cycles;
  ExplorationSummary summary;
  ASSERT_TRUE (exploration.run (uWorld (), kStart, cycles, summary));
  EXPECT_GT (cycles_checked, 2u);
  EXPECT_GT (summary.removed_points, 0u);
  EXPECT_LE (summary.removed_near_surface, summary.removed_points);
}
