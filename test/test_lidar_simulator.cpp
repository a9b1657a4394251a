/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** Tests of the simulated world and lidar: TriangleBvh against brute force, scans of a box room
 *  against analytic ranges, the beam pattern, range noise, worlds from mesh files, the procedural
 *  worlds (closed meshes, reproducible) and the trajectories. */
#include <pcl_frontier/sim/lidar_simulator.h>
#include <pcl_frontier/sim/trajectory.h>
#include <pcl_frontier/sim/triangle_bvh.h>
#include <pcl_frontier/sim/world.h>
#include <pcl_frontier/sim/world_generator.h>

#include <pcl/common/transforms.h>
#include <pcl/io/vtk_lib_io.h>

#include "box_world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <set>

namespace
{
  using pcl_frontier::World;
  using pcl_frontier_test::boxWorld;

  /** Distance along a ray from inside the box to its wall. */
  float
  exitDistance (const Eigen::Vector3f& o, const Eigen::Vector3f& d, const Eigen::Vector3f& lo,
                const Eigen::Vector3f& hi)
  {
    float t = std::numeric_limits<float>::max ();
    for (int k = 0; k < 3; ++k)
    {
      if (d[k] > 0.0f)
        t = std::min (t, (hi[k] - o[k]) / d[k]);
      else if (d[k] < 0.0f)
        t = std::min (t, (lo[k] - o[k]) / d[k]);
    }
    return (t);
  }

  /** Brute force: the nearest hit over all triangles (double precision). */
  bool
  bruteForce (const World& world, const Eigen::Vector3f& o, const Eigen::Vector3f& d, float max_t,
              float& best)
  {
    bool hit = false;
    best = max_t;
    const Eigen::Vector3d od = o.cast<double> (), dd = d.cast<double> ();
    for (const auto& t : world.triangles)
    {
      const Eigen::Vector3d a = world.vertices[t[0]].cast<double> ();
      const Eigen::Vector3d e1 = world.vertices[t[1]].cast<double> () - a;
      const Eigen::Vector3d e2 = world.vertices[t[2]].cast<double> () - a;
      Eigen::Matrix3d m;
      m << -dd, e1, e2;
      if (std::abs (m.determinant ()) < 1e-14)
        continue;
      const Eigen::Vector3d x = m.colPivHouseholderQr ().solve (od - a); // (t, u, v)
      if (x[1] >= 0 && x[2] >= 0 && x[1] + x[2] <= 1 && x[0] > 0 && x[0] <= best)
      {
        best = static_cast<float> (x[0]);
        hit = true;
      }
    }
    return (hit);
  }

  /** A small tunnel world: a straight tunnel with a side branch. */
  World
  smallTunnels ()
  {
    pcl_frontier::CentreLine line;
    line.nodes = {Eigen::Vector3f (0, 0, 1), Eigen::Vector3f (8, 0, 1), Eigen::Vector3f (8, 6, 1)};
    line.edges = {{0, 1, {line.nodes[0], line.nodes[1]}}, {1, 2, {line.nodes[1], line.nodes[2]}}};
    pcl_frontier::WorldGenerator generator;
    generator.setCellSize (0.3);
    return (generator.generateTunnels (line, {3.0f, 2.5f}));
  }
} // namespace

TEST (TriangleBvh, AgreesWithBruteForceOnRandomTriangles)
{
  std::mt19937 rng (7);
  std::uniform_real_distribution<float> u (-5.0f, 5.0f), s (-0.6f, 0.6f);
  World world;
  for (int i = 0; i < 600; ++i)
  {
    const Eigen::Vector3f c (u (rng), u (rng), u (rng));
    for (int k = 0; k < 3; ++k)
      world.vertices.push_back (c + Eigen::Vector3f (s (rng), s (rng), s (rng)));
    const auto base = static_cast<std::uint32_t> (3 * i);
    world.triangles.push_back ({base, base + 1, base + 2});
  }
  pcl_frontier::TriangleBvh bvh;
  bvh.build (world);
  ASSERT_EQ (bvh.size (), world.triangles.size ());
  int hits = 0;
  for (int r = 0; r < 3000; ++r)
  {
    const Eigen::Vector3f o (u (rng), u (rng), u (rng));
    Eigen::Vector3f d (u (rng), u (rng), u (rng));
    d.normalize ();
    float expected = 0.0f, got = 0.0f;
    const bool brute = bruteForce (world, o, d, 8.0f, expected);
    const bool fast = bvh.intersect (o, d, 8.0f, got);
    ASSERT_EQ (brute, fast) << "ray " << r;
    if (brute)
    {
      ++hits;
      EXPECT_NEAR (got, expected, 1e-4f) << "ray " << r;
    }
  }
  EXPECT_GT (hits, 300); // the comparison covered hits, not only misses
}

TEST (LidarSimulator, BoxRoomRangesAreAnalytic)
{
  const Eigen::Vector3f lo (-6, -4, 0), hi (7, 3, 3);
  pcl_frontier::LidarSimulator lidar;
  lidar.setWorld (boxWorld (lo, hi));
  pcl_frontier::BeamPattern pattern;
  pattern.rings = 16;
  pattern.columns = 180;
  lidar.setBeamPattern (pattern);
  lidar.setRangeNoiseStdDev (0.0);
  Eigen::Affine3f pose = Eigen::Affine3f::Identity ();
  pose.translation () = Eigen::Vector3f (1.0f, -0.5f, 1.2f);
  pose.linear () = Eigen::AngleAxisf (0.7f, Eigen::Vector3f::UnitZ ()).toRotationMatrix ();
  pcl::PointCloud<pcl::PointXYZ> scan;
  ASSERT_TRUE (lidar.scan (pose, scan));
  // The room is closed and within 30 m: every beam returns.
  ASSERT_EQ (scan.size (), static_cast<std::size_t> (pattern.beams ()));
  std::set<long> elevations;
  for (const auto& p : scan)
  {
    const Eigen::Vector3f local = p.getVector3fMap ();
    const float range = local.norm ();
    const Eigen::Vector3f dir_world = pose.linear () * (local / range);
    EXPECT_NEAR (range, exitDistance (pose.translation (), dir_world, lo, hi), 1e-3f);
    elevations.insert (std::lround (std::asin (local.z () / range) * 180.0 / M_PI * 100.0));
  }
  // 16 rings from -22.5 to +22.5 degrees.
  EXPECT_EQ (elevations.size (), 16u);
  EXPECT_EQ (*elevations.begin (), -2250);
  EXPECT_EQ (*elevations.rbegin (), 2250);
}

TEST (LidarSimulator, PatternsAndRangeLimit)
{
  const auto os1 = pcl_frontier::BeamPattern::os1_64 ();
  EXPECT_EQ (os1.beams (), 64 * 1024);
  EXPECT_DOUBLE_EQ (os1.min_elevation_deg, -22.5);
  EXPECT_DOUBLE_EQ (os1.max_range, 30.0);
  pcl_frontier::BeamPattern vlp;
  ASSERT_TRUE (pcl_frontier::BeamPattern::fromName ("vlp-16", vlp));
  EXPECT_EQ (vlp.rings, 16);
  EXPECT_DOUBLE_EQ (vlp.max_elevation_deg, 15.0);
  EXPECT_FALSE (pcl_frontier::BeamPattern::fromName ("hdl-64", vlp));

  // In a 100 m hall, a 30 m lidar at the centre sees only the floor and the ceiling near it.
  pcl_frontier::LidarSimulator lidar;
  lidar.setWorld (boxWorld (Eigen::Vector3f (-50, -50, 0), Eigen::Vector3f (50, 50, 4)));
  pcl_frontier::BeamPattern pattern;
  pattern.rings = 8;
  pattern.columns = 64;
  lidar.setBeamPattern (pattern);
  lidar.setRangeNoiseStdDev (0.0);
  Eigen::Affine3f pose = Eigen::Affine3f::Identity ();
  pose.translation () = Eigen::Vector3f (0, 0, 1);
  pcl::PointCloud<pcl::PointXYZ> scan;
  ASSERT_TRUE (lidar.scan (pose, scan));
  EXPECT_GT (scan.size (), 0u);
  EXPECT_LT (scan.size (), static_cast<std::size_t> (pattern.beams ()));
  for (const auto& p : scan)
    EXPECT_LE (p.getVector3fMap ().norm (), 30.0f + 1e-4f);

  pattern.rings = 0;
  lidar.setBeamPattern (pattern);
  EXPECT_FALSE (lidar.scan (pose, scan));
  EXPECT_TRUE (scan.empty ());
}

TEST (LidarSimulator, GaussianRangeNoiseIsUnbiasedWithTheSetDeviation)
{
  const Eigen::Vector3f lo (-6, -4, 0), hi (7, 3, 3);
  const World world = boxWorld (lo, hi);
  pcl_frontier::BeamPattern pattern;
  pattern.rings = 32;
  pattern.columns = 512;
  const double sigma = 0.05;
  Eigen::Affine3f pose = Eigen::Affine3f::Identity ();
  pose.translation () = Eigen::Vector3f (0.5f, 0.2f, 1.5f);
  pcl_frontier::LidarSimulator lidar;
  lidar.setWorld (world);
  lidar.setBeamPattern (pattern);
  lidar.setRangeNoiseStdDev (sigma);
  lidar.setSeed (3);
  pcl::PointCloud<pcl::PointXYZ> scan;
  ASSERT_TRUE (lidar.scan (pose, scan));
  ASSERT_EQ (scan.size (), static_cast<std::size_t> (pattern.beams ()));
  double sum = 0.0, sum2 = 0.0;
  for (const auto& p : scan)
  {
    const Eigen::Vector3f local = p.getVector3fMap ();
    const float range = local.norm ();
    const double error =
      range - exitDistance (pose.translation (), pose.linear () * (local / range), lo, hi);
    sum += error;
    sum2 += error * error;
  }
  const double n = static_cast<double> (scan.size ());
  const double mean = sum / n, deviation = std::sqrt (sum2 / n - mean * mean);
  EXPECT_LT (std::abs (mean), 4.0 * sigma / std::sqrt (n));
  // The sample deviation's own standard error is sigma / sqrt(2 n): allow 5 of them.
  EXPECT_NEAR (deviation, sigma, 5.0 * sigma / std::sqrt (2.0 * n));

  // The same seed and scan index give the same scan, for any thread count.
  pcl_frontier::LidarSimulator again;
  again.setWorld (world);
  again.setBeamPattern (pattern);
  again.setRangeNoiseStdDev (sigma);
  again.setSeed (3);
  again.setNumberOfThreads (1);
  pcl::PointCloud<pcl::PointXYZ> repeat;
  ASSERT_TRUE (again.scan (pose, repeat));
  ASSERT_EQ (repeat.size (), scan.size ());
  for (std::size_t i = 0; i < scan.size (); ++i)
    ASSERT_EQ (repeat[i].getVector3fMap (), scan[i].getVector3fMap ());
  // The next scan draws new noise.
  ASSERT_TRUE (again.scan (pose, repeat));
  std::size_t different = 0;
  for (std::size_t i = 0; i < scan.size (); ++i)
    different += repeat[i].getVector3fMap () != scan[i].getVector3fMap () ? 1 : 0;
  EXPECT_GT (different, scan.size () / 2);
}

TEST (World, MeshFilesScanLikeTheGeneratedWorld)
{
  const World world = smallTunnels ();
  ASSERT_FALSE (world.empty ());
  const std::string dir =
    (std::filesystem::temp_directory_path () / "pcl_frontier_world_test").string ();
  std::filesystem::create_directories (dir);
  pcl::PolygonMesh mesh;
  world.toPolygonMesh (mesh);
  const std::string ply = dir + "/world.ply", stl = dir + "/world.stl";
  ASSERT_TRUE (pcl::io::savePolygonFile (ply, mesh, true));
  ASSERT_TRUE (pcl::io::savePolygonFile (stl, mesh, true));

  pcl_frontier::BeamPattern pattern;
  pattern.rings = 8;
  pattern.columns = 128;
  Eigen::Affine3f pose = Eigen::Affine3f::Identity ();
  pose.translation () = Eigen::Vector3f (2.0f, 0.0f, 1.0f);
  auto scanOf = [&] (const World& w)
  {
    pcl_frontier::LidarSimulator lidar;
    lidar.setWorld (w);
    lidar.setBeamPattern (pattern);
    lidar.setRangeNoiseStdDev (0.0);
    pcl::PointCloud<pcl::PointXYZ> scan;
    lidar.scan (pose, scan);
    return (scan);
  };
  const auto reference = scanOf (world);
  ASSERT_GT (reference.size (), 0u);
  for (const std::string& file : {ply, stl})
  {
    World loaded;
    ASSERT_TRUE (pcl_frontier::loadWorld (file, loaded)) << file;
    EXPECT_EQ (loaded.triangles.size (), world.triangles.size ()) << file;
    EXPECT_NEAR (loaded.area (), world.area (), 1e-3 * world.area ()) << file;
    const auto scan = scanOf (loaded);
    ASSERT_EQ (scan.size (), reference.size ()) << file;
    for (std::size_t i = 0; i < scan.size (); ++i)
      EXPECT_LT ((scan[i].getVector3fMap () - reference[i].getVector3fMap ()).norm (), 1e-4f)
        << file;
  }
  World missing;
  EXPECT_FALSE (pcl_frontier::loadWorld (dir + "/no_such_file.ply", missing));
  EXPECT_TRUE (missing.empty ());
  std::filesystem::remove_all (dir);
}

TEST (WorldGenerator, TunnelsAreClosedMeshes)
{
  // Marching tetrahedra with shared edge vertices: every edge borders exactly two triangles,
  // so no ray can leak out of the world between triangles.
  const World world = smallTunnels ();
  ASSERT_FALSE (world.empty ());
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (const auto& t : world.triangles)
    for (int k = 0; k < 3; ++k)
    {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      ++edges[{std::min (a, b), std::max (a, b)}];
    }
  for (const auto& e : edges)
    ASSERT_EQ (e.second, 2) << "edge " << e.first.first << "-" << e.first.second;
  // From inside, every beam of a 30 m lidar returns (the world is closed and small).
  pcl_frontier::LidarSimulator lidar;
  lidar.setWorld (world);
  pcl_frontier::BeamPattern pattern;
  pattern.rings = 16;
  pattern.columns = 256;
  lidar.setBeamPattern (pattern);
  Eigen::Affine3f pose = Eigen::Affine3f::Identity ();
  pose.translation () = Eigen::Vector3f (4.0f, 0.0f, 1.0f);
  pcl::PointCloud<pcl::PointXYZ> scan;
  ASSERT_TRUE (lidar.scan (pose, scan));
  EXPECT_EQ (scan.size (), static_cast<std::size_t> (pattern.beams ()));
}

TEST (WorldGenerator, SeededAndReproducible)
{
  pcl_frontier::WorldGenerator generator;
  generator.setCellSize (0.5); // coarse: the test is about reproducibility, not detail
  for (const auto type : {pcl_frontier::WorldType::Tunnel, pcl_frontier::WorldType::Cave,
                          pcl_frontier::WorldType::Urban})
  {
    generator.setSeed (4);
    const World a = generator.generate (type), b = generator.generate (type);
    generator.setSeed (5);
    const World c = generator.generate (type);
    ASSERT_FALSE (a.empty ());
    ASSERT_EQ (a.vertices.size (), b.vertices.size ());
    for (std::size_t i = 0; i < a.vertices.size (); ++i)
      ASSERT_EQ (a.vertices[i], b.vertices[i]);
    EXPECT_TRUE (a.vertices.size () != c.vertices.size () || a.vertices != c.vertices);
    // The centre line is a tree from node 0 with a main route of at least two nodes.
    EXPECT_EQ (a.centre_line.edges.size () + 1, a.centre_line.nodes.size ());
    EXPECT_GE (a.centre_line.main_route.size (), 2u);
    EXPECT_GE (a.centre_line.edges.size (), 3u) << pcl_frontier::worldTypeName (type);
  }
  pcl_frontier::WorldType type;
  EXPECT_TRUE (pcl_frontier::parseWorldType ("cave", type));
  EXPECT_EQ (type, pcl_frontier::WorldType::Cave);
  EXPECT_FALSE (pcl_frontier::parseWorldType ("quarry", type));
  generator.setCellSize (-1.0);
  EXPECT_TRUE (generator.generate (pcl_frontier::WorldType::Tunnel).empty ());
}

TEST (Trajectory, CsvRoundTripAndErrors)
{
  const std::string dir =
    (std::filesystem::temp_directory_path () / "pcl_frontier_traj_test").string ();
  std::filesystem::create_directories (dir);
  pcl_frontier::PoseVector poses;
  for (int i = 0; i < 5; ++i)
  {
    Eigen::Affine3f pose = Eigen::Affine3f::Identity ();
    pose.translation () = Eigen::Vector3f (1.5f * i, -0.25f * i, 1.0f);
    pose.linear () = Eigen::AngleAxisf (0.3f * i, Eigen::Vector3f (0.2f, 0.1f, 1.0f).normalized ())
                       .toRotationMatrix ();
    poses.push_back (pose);
  }
  const std::string file = dir + "/poses.csv";
  ASSERT_TRUE (pcl_frontier::saveTrajectory (file, poses));
  pcl_frontier::PoseVector loaded;
  ASSERT_TRUE (pcl_frontier::loadTrajectory (file, loaded));
  ASSERT_EQ (loaded.size (), poses.size ());
  for (std::size_t i = 0; i < poses.size (); ++i)
    EXPECT_TRUE (loaded[i].matrix ().isApprox (poses[i].matrix (), 1e-5f)) << i;

  auto write = [&] (const std::string& text)
  {
    std::ofstream (file) << text;
    return (pcl_frontier::loadTrajectory (file, loaded));
  };
  // A header, a comment and a non-unit quaternion are fine.
  ASSERT_TRUE (write ("x,y,z,qw,qx,qy,qz\n# start\n1,2,3,2,0,0,0\n"));
  ASSERT_EQ (loaded.size (), 1u);
  EXPECT_TRUE (loaded[0].linear ().isIdentity (1e-6f));
  // CR line ends and spaces around the fields are fine.
  ASSERT_TRUE (write ("x,y,z,qw,qx,qy,qz\r\n 4, 5 ,6,1,0,0,0\r\n"));
  ASSERT_EQ (loaded.size (), 1u);
  EXPECT_TRUE (loaded[0].translation ().isApprox (Eigen::Vector3f (4.0f, 5.0f, 6.0f)));
  EXPECT_FALSE (write ("1,2,3,1,0,0\n"));                  // six fields
  EXPECT_FALSE (write ("1,2,3,1,0,0,0,\n"));               // a trailing comma
  EXPECT_FALSE (write ("1,2,3,1,0,0,0\n1,2,x,1,0,0,0\n")); // not a number
  EXPECT_FALSE (write ("1,2,3,0,0,0,0\n"));                // zero quaternion
  EXPECT_FALSE (write ("# nothing\n"));
  EXPECT_TRUE (loaded.empty ());
  EXPECT_FALSE (pcl_frontier::loadTrajectory (dir + "/missing.csv", loaded));
  std::filesystem::remove_all (dir);
}

TEST (Trajectory, AlongTheCentreLine)
{
  pcl_frontier::CentreLine line;
  line.nodes = {Eigen::Vector3f (0, 0, 1), Eigen::Vector3f (10, 0, 1), Eigen::Vector3f (10, 6, 1),
                Eigen::Vector3f (20, 0, 1)};
  line.edges = {{0, 1, {line.nodes[0], line.nodes[1]}},
                {1, 2, {line.nodes[1], line.nodes[2]}},
                {1, 3, {line.nodes[1], line.nodes[3]}}};
  // Main route unset: the longest path from node 0, 0 -> 1 -> 3, 20 m: poses at 0, 2, ..., 20.
  const auto main = pcl_frontier::centreLineTrajectory (line, 2.0);
  ASSERT_EQ (main.size (), 11u);
  for (std::size_t i = 0; i < main.size (); ++i)
  {
    EXPECT_NEAR (main[i].translation ().x (), 2.0f * i, 1e-4f);
    EXPECT_NEAR (main[i].translation ().y (), 0.0f, 1e-4f);
    // Looking along the direction of travel (+x), level.
    EXPECT_TRUE (
      (main[i].linear () * Eigen::Vector3f::UnitX ()).isApprox (Eigen::Vector3f::UnitX (), 1e-5f));
  }
  // Every edge: 0-1 and 1-2 (0..16 m of arc: 9 poses) and then 1-3 after a jump (10 m: 6 poses).
  const auto all = pcl_frontier::centreLineTrajectory (line, 2.0, pcl_frontier::Route::AllEdges);
  ASSERT_EQ (all.size (), 15u);
  EXPECT_TRUE (
    (all[7].linear () * Eigen::Vector3f::UnitX ()).isApprox (Eigen::Vector3f::UnitY (), 1e-5f));
  EXPECT_NEAR (all[9].translation ().x (), 10.0f, 1e-4f);
  EXPECT_NEAR (all[9].translation ().y (), 0.0f, 1e-4f);
  EXPECT_TRUE (pcl_frontier::centreLineTrajectory (line, 0.0).empty ());
  EXPECT_TRUE (pcl_frontier::centreLineTrajectory (pcl_frontier::CentreLine (), 1.0).empty ());
}
