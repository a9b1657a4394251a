/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** Tests of SurfaceGroundTruth's reproducibility: the same world and scans give the same truth
 *  bit for bit, whatever the lidar's thread count, and the samples depend on the surface alone
 *  (not on the triangles' order, their vertex order, or zero-area slivers in the mesh). */
#include <pcl_frontier/evaluation/surface_ground_truth.h>
#include <pcl_frontier/sim/lidar_simulator.h>
#include <pcl_frontier/sim/world_generator.h>

#include <pcl/common/transforms.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <vector>

namespace
{
  using pcl_frontier::World;

  /** A 3 m tunnel along x to 14 m with a 3 m branch from x = 8 towards +y, 7 m long. */
  const World&
  branchWorld ()
  {
    static const World world = []
    {
      pcl_frontier::CentreLine line;
      line.nodes = {Eigen::Vector3f (0, 0, 1), Eigen::Vector3f (8, 0, 1),
                    Eigen::Vector3f (14, 0, 1), Eigen::Vector3f (8, 7, 1)};
      line.edges = {{0, 1, {line.nodes[0], line.nodes[1]}},
                    {1, 2, {line.nodes[1], line.nodes[2]}},
                    {1, 3, {line.nodes[1], line.nodes[3]}}};
      pcl_frontier::WorldGenerator generator;
      generator.setSeed (3);
      return (generator.generateTunnels (line, {3.0f, 3.0f, 3.0f}));
    }();
    return (world);
  }

  /** What a ground truth holds after the scans: samples, observation, openings, frontiers. */
  struct Truth
  {
      std::vector<float> samples; ///< x y z of every sample
      std::vector<std::uint8_t> observed, true_frontier;
      std::vector<std::vector<int> > openings;
      double fraction = 0.0;
  };

  /** Three scans of \a world (world frame) from poses in the trunk, by a lidar of \a threads
    * threads. */
  std::vector<pcl::PointCloud<pcl::PointXYZ> >
  scans (const World& world, unsigned int threads)
  {
    pcl_frontier::LidarSimulator lidar;
    lidar.setWorld (world);
    pcl_frontier::BeamPattern pattern;
    pattern.rings = 16;
    pattern.columns = 256;
    lidar.setBeamPattern (pattern);
    lidar.setNumberOfThreads (threads);
    std::vector<pcl::PointCloud<pcl::PointXYZ> > result;
    for (const float x : {1.0f, 3.5f, 6.0f})
    {
      Eigen::Affine3f pose = Eigen::Affine3f::Identity ();
      pose.translation () = Eigen::Vector3f (x, 0.0f, 1.0f);
      pcl::PointCloud<pcl::PointXYZ> scan;
      EXPECT_TRUE (lidar.scan (pose, scan));
      result.emplace_back ();
      pcl::transformPointCloud (scan, result.back (), pose);
    }
    return (result);
  }

  /** The ground truth of \a world after observing \a world_scans. */
  Truth
  observe (const World& world, const std::vector<pcl::PointCloud<pcl::PointXYZ> >& world_scans)
  {
    pcl_frontier::SurfaceGroundTruth truth;
    EXPECT_TRUE (truth.setWorld (world));
    for (const auto& scan : world_scans)
      truth.observe (scan);
    Truth result;
    for (const auto& p : truth.getSamples ())
      result.samples.insert (result.samples.end (), {p.x, p.y, p.z});
    result.observed = truth.getObserved ();
    std::vector<pcl_frontier::Opening> openings;
    truth.computeOpenings (openings, result.true_frontier);
    for (const auto& opening : openings)
      result.openings.push_back (opening.samples);
    result.fraction = truth.observedFraction ();
    return (result);
  }

  /** The samples of \a world, sorted, as x y z bit patterns. */
  std::vector<std::array<std::uint32_t, 3> >
  sortedSampleBits (const World& world)
  {
    pcl_frontier::SurfaceGroundTruth truth;
    EXPECT_TRUE (truth.setWorld (world));
    std::vector<std::array<std::uint32_t, 3> > bits;
    for (const auto& p : truth.getSamples ())
    {
      std::array<std::uint32_t, 3> b;
      std::memcpy (b.data (), p.data, sizeof (b));
      bits.push_back (b);
    }
    std::sort (bits.begin (), bits.end ());
    return (bits);
  }
} // namespace

TEST (SurfaceGroundTruth, SameWorldAndScansGiveTheSameTruthForAnyThreadCount)
{
  const World& world = branchWorld ();
  ASSERT_FALSE (world.empty ());
  const Truth a = observe (world, scans (world, 1)), b = observe (world, scans (world, 1)),
              c = observe (world, scans (world, 2));
  ASSERT_FALSE (a.samples.empty ());
  ASSERT_GT (a.fraction, 0.0);
  ASSERT_LT (a.fraction, 1.0);
  ASSERT_FALSE (a.openings.empty ()); // the branch and the trunk's far end
  for (const Truth* other : {&b, &c})
  {
    ASSERT_EQ (a.samples.size (), other->samples.size ());
    EXPECT_EQ (0, std::memcmp (a.samples.data (), other->samples.data (),
                               a.samples.size () * sizeof (float)));
    EXPECT_EQ (a.observed, other->observed);
    EXPECT_EQ (a.true_frontier, other->true_frontier);
    EXPECT_EQ (a.openings, other->openings);
    EXPECT_EQ (a.fraction, other->fraction); // bit for bit, not nearly
  }
}

TEST (SurfaceGroundTruth, SamplesDependOnTheSurfaceNotOnTheTriangleList)
{
  const World& world = branchWorld ();
  World shuffled = world;
  // Reverse the triangle list, rotate each triangle's vertices, and add zero-area slivers (a
  // repeated corner, three collinear corners): the same surface.
  std::reverse (shuffled.triangles.begin (), shuffled.triangles.end ());
  for (auto& t : shuffled.triangles)
    t = World::Triangle{t[1], t[2], t[0]};
  const auto n = static_cast<std::uint32_t> (shuffled.vertices.size ());
  shuffled.vertices.push_back (0.5f * (world.vertices[0] + world.vertices[1]));
  shuffled.triangles.insert (shuffled.triangles.begin () + 7, World::Triangle{0, n, 1});
  shuffled.triangles.insert (shuffled.triangles.begin () + 100, World::Triangle{2, 2, 3});
  EXPECT_TRUE (sortedSampleBits (world) == sortedSampleBits (shuffled));
  // And the same scans observe the same share of it (the scans are the original world's: a
  // triangle's vertex order changes the float ray hits in their last bits).
  const auto same_scans = scans (world, 1);
  EXPECT_EQ (observe (world, same_scans).fraction, observe (shuffled, same_scans).fraction);
}
