/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file bench_explore_sim.cpp
 *  \brief Cost per lidar scan of the two frontier methods of issue 5, in the procedural tunnel
 *  network (seed 1) along its main route: the point-cloud chain (PointCloudMap insert and the
 *  local frontier update with the neighbour-count filter) and the OctoMap baseline (ray-casting
 *  insert at 0.1 m and the voxel-frontier update). The argument is the number of lidar rings
 *  over +-22.5 deg at 1024 columns: 32 rings = 32k beams (the reference), 64 = OS1-64.
 *  Each iteration is the next scan of the route; its time is the method's own time (manual
 *  timing), so ray casting and ground truth are not counted.
 */
#include <pcl_frontier/evaluation/exploration_simulation.h>
#include <pcl_frontier/sim/trajectory.h>
#include <pcl_frontier/sim/world_generator.h>

#include <benchmark/benchmark.h>

#include <map>
#include <memory>

namespace
{
  struct Scenario
  {
      pcl_frontier::World world;
      pcl_frontier::PoseVector poses;
      std::unique_ptr<pcl_frontier::ExplorationSimulation> simulation;
      std::size_t next = 0;
  };

  /** One simulation per (rings, method), so both methods see the same scans. */
  Scenario&
  scenario (int rings, int method)
  {
    static std::map<std::pair<int, int>, Scenario> scenarios;
    Scenario& s = scenarios[{rings, method}];
    if (!s.simulation || s.next >= s.poses.size ())
    {
      if (s.world.empty ())
      {
        pcl_frontier::WorldGenerator generator;
        s.world = generator.generate (pcl_frontier::WorldType::Tunnel);
        s.poses = pcl_frontier::centreLineTrajectory (s.world.centre_line, 1.5);
      }
      s.simulation.reset (new pcl_frontier::ExplorationSimulation);
      pcl_frontier::BeamPattern pattern;
      pattern.rings = rings;
      s.simulation->getLidar ().setBeamPattern (pattern);
      s.simulation->getGroundTruth ().setSampleSpacing (0.2); // not measured: keep it cheap
      s.simulation->setWorld (s.world);
      s.next = 0;
    }
    return (s);
  }

  template <typename Pick>
  void
  perScan (benchmark::State& state, int method, Pick pick)
  {
    const int rings = static_cast<int> (state.range (0));
    double filtered = 0.0;
    for (auto _ : state)
    {
      Scenario& s = scenario (rings, method);
      pcl_frontier::ScanRecord record;
      s.simulation->step (s.poses[s.next++], record);
      state.SetIterationTime (pick (record) / 1000.0);
      filtered += static_cast<double> (record.filtered_points);
    }
    state.counters["beams"] = rings * 1024.0;
    state.counters["filtered_points"] =
      benchmark::Counter (filtered, benchmark::Counter::kAvgIterations);
  }

  void
  BM_PointCloudChainPerScan (benchmark::State& state)
  {
    perScan (state, 0,
             [] (const pcl_frontier::ScanRecord& r)
             {
               return (r.mapper_ms + r.frontier_ms);
             });
  }

  void
  BM_OctoMapPerScan (benchmark::State& state)
  {
    perScan (state, 1,
             [] (const pcl_frontier::ScanRecord& r)
             {
               return (r.octomap_insert_ms + r.voxel_frontier_ms);
             });
  }
} // namespace

BENCHMARK (BM_PointCloudChainPerScan)
  ->Arg (32)
  ->Arg (64)
  ->Iterations (8)
  ->UseManualTime ()
  ->Unit (benchmark::kMillisecond);
BENCHMARK (BM_OctoMapPerScan)
  ->Arg (32)
  ->Arg (64)
  ->Iterations (8)
  ->UseManualTime ()
  ->Unit (benchmark::kMillisecond);

BENCHMARK_MAIN ();
