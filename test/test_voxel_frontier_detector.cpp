/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** Tests of VoxelFrontierDetector: the definition on a single ray (analytic), agreement with a
 *  brute-force classification of every voxel, and the incremental update against recomputing
 *  from scratch over a sequence of simulated scans. */
#include <pcl_frontier/sim/lidar_simulator.h>
#include <pcl_frontier/sim/trajectory.h>
#include <pcl_frontier/evaluation/voxel_frontier_detector.h>
#include <pcl_frontier/sim/world_generator.h>

#include <gtest/gtest.h>

#include <set>
#include <tuple>

namespace
{
  using Detector = pcl_frontier::VoxelFrontierDetector<pcl::PointXYZ>;
  using Key = std::tuple<int, int, int>;

  std::set<Key>
  keysOf (const Detector& detector, const pcl::PointCloud<pcl::PointXYZ>& cloud)
  {
    std::set<Key> keys;
    for (const auto& p : cloud)
    {
      const octomap::OcTreeKey k = detector.getOctree ().coordToKey (p.x, p.y, p.z);
      keys.emplace (k[0], k[1], k[2]);
    }
    return (keys);
  }

  /** Brute force over the bounding box: classify every voxel as unknown / free / occupied with
    * OcTree::search and apply the definition of the method's 4.1.1 literally. */
  std::set<Key>
  bruteForceFrontiers (const Detector& detector)
  {
    const octomap::OcTree& tree = detector.getOctree ();
    double x0, y0, z0, x1, y1, z1;
    tree.getMetricMin (x0, y0, z0);
    tree.getMetricMax (x1, y1, z1);
    const octomap::OcTreeKey lo = tree.coordToKey (x0, y0, z0), hi = tree.coordToKey (x1, y1, z1);
    auto state = [&] (int x, int y, int z) { // 0 unknown, 1 free, 2 occupied
      const octomap::OcTreeNode* node = tree.search (octomap::OcTreeKey (x, y, z));
      return (node ? (tree.isNodeOccupied (node) ? 2 : 1) : 0);
    };
    const int face[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    std::set<Key> frontiers;
    for (int x = lo[0]; x <= hi[0]; ++x)
      for (int y = lo[1]; y <= hi[1]; ++y)
        for (int z = lo[2]; z <= hi[2]; ++z)
        {
          if (state (x, y, z) != 2)
            continue;
          bool frontier = false;
          for (const auto& f : face)
          {
            const int fx = x + f[0], fy = y + f[1], fz = z + f[2];
            if (state (fx, fy, fz) != 1)
              continue;
            for (const auto& g : face)
              frontier |= state (fx + g[0], fy + g[1], fz + g[2]) == 0;
          }
          if (frontier)
            frontiers.emplace (x, y, z);
        }
    return (frontiers);
  }

  pcl_frontier::World
  smallTunnels ()
  {
    pcl_frontier::CentreLine line;
    line.nodes = {Eigen::Vector3f (0, 0, 1), Eigen::Vector3f (6, 0, 1), Eigen::Vector3f (6, 5, 1)};
    line.edges = {{0, 1, {line.nodes[0], line.nodes[1]}}, {1, 2, {line.nodes[1], line.nodes[2]}}};
    pcl_frontier::WorldGenerator generator;
    generator.setCellSize (0.3);
    return (generator.generateTunnels (line, {2.5f, 2.2f}));
  }
} // namespace

TEST (VoxelFrontierDetector, SingleRayEndsInOneFrontierVoxel)
{
  // One ray: the voxels it crosses are free, its end voxel occupied; the free voxel before the
  // end touches unknown space on its sides, so the end voxel is the only frontier.
  Detector detector;
  detector.setResolution (0.1);
  pcl::PointCloud<pcl::PointXYZ> hit;
  hit.push_back (pcl::PointXYZ (1.05f, 0.05f, 0.05f));
  ASSERT_TRUE (detector.insert (hit, Eigen::Vector3f (0.05f, 0.05f, 0.05f)));
  pcl::PointCloud<pcl::PointXYZ> frontiers;
  detector.getFrontierCloud (frontiers);
  ASSERT_EQ (frontiers.size (), 1u);
  EXPECT_NEAR (frontiers[0].x, 1.05f, 1e-4f);
  EXPECT_NEAR (frontiers[0].y, 0.05f, 1e-4f);
  EXPECT_NEAR (frontiers[0].z, 0.05f, 1e-4f);
  EXPECT_EQ (detector.occupiedCount (), 1u);
}

TEST (VoxelFrontierDetector, IncrementalEqualsFromScratchEqualsBruteForce)
{
  const pcl_frontier::World world = smallTunnels ();
  ASSERT_FALSE (world.empty ());
  pcl_frontier::LidarSimulator lidar;
  lidar.setWorld (world);
  pcl_frontier::BeamPattern pattern;
  pattern.rings = 16;
  pattern.columns = 256;
  pattern.max_range = 12.0;
  lidar.setBeamPattern (pattern);
  const auto poses = pcl_frontier::centreLineTrajectory (world.centre_line, 1.5);
  ASSERT_GE (poses.size (), 4u);
  Detector detector;
  detector.setResolution (0.1);
  for (std::size_t i = 0; i < 4; ++i)
  {
    pcl::PointCloud<pcl::PointXYZ> scan;
    ASSERT_TRUE (lidar.scan (poses[i], scan));
    ASSERT_TRUE (detector.insert (scan, poses[i]));
    pcl::PointCloud<pcl::PointXYZ> incremental, scratch;
    detector.getFrontierCloud (incremental);
    detector.computeAllFrontiers (scratch);
    ASSERT_GT (incremental.size (), 0u);
    EXPECT_EQ (keysOf (detector, incremental), keysOf (detector, scratch)) << "after scan " << i;
  }
  pcl::PointCloud<pcl::PointXYZ> frontiers;
  detector.getFrontierCloud (frontiers);
  EXPECT_EQ (keysOf (detector, frontiers), bruteForceFrontiers (detector));
  // Sorted by key: the same cloud twice.
  pcl::PointCloud<pcl::PointXYZ> again;
  detector.getFrontierCloud (again);
  ASSERT_EQ (again.size (), frontiers.size ());
  for (std::size_t i = 0; i < again.size (); ++i)
    EXPECT_EQ (again[i].getVector3fMap (), frontiers[i].getVector3fMap ());
  detector.recomputeFrontiers ();
  EXPECT_EQ (detector.size (), frontiers.size ());
  detector.clear ();
  EXPECT_EQ (detector.size (), 0u);
  EXPECT_EQ (detector.occupiedCount (), 0u);
}

TEST (VoxelFrontierDetector, InvalidResolutionIsRefused)
{
  Detector detector;
  detector.setResolution (-0.1);
  pcl::PointCloud<pcl::PointXYZ> hit;
  hit.push_back (pcl::PointXYZ (1.0f, 0.0f, 0.0f));
  EXPECT_FALSE (detector.insert (hit, Eigen::Vector3f::Zero ()));
  EXPECT_EQ (detector.size (), 0u);
}
