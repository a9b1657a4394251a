/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file test_scene_generator.cpp
 *  \brief SceneGenerator: every family is seeded, cluttered and distinct from the others;
 *  simulateScanSpec parses the scan names of pcl_frontier_eval --organized.
 */
#include <pcl_frontier/sim/scene_generator.h>

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace
{
  using pcl_frontier::OrganizedScene;
  using pcl_frontier::SceneFamily;
  using pcl_frontier::SceneGenerator;

  OrganizedScene
  sceneOf (SceneFamily family, std::uint32_t seed)
  {
    SceneGenerator generator;
    generator.setSeed (seed);
    return (generator.generate (family));
  }

  /** A fingerprint of a scene: its parts' count and the sum of their coordinates. */
  double
  fingerprint (const OrganizedScene& scene)
  {
    double sum = scene.boxes.size () + 100.0 * scene.cylinders.size () + scene.camera_pitch_deg;
    for (const auto& b : scene.boxes)
      sum += (b.min_pt + 2.0f * b.max_pt).sum () + b.albedo;
    for (const auto& c : scene.cylinders)
      sum += c.x + 2.0f * c.z + 3.0f * c.radius + c.y_min + c.y_max + c.albedo;
    return (sum);
  }
} // namespace

TEST (SceneGenerator, FamiliesAreSeededClutteredAndDistinct)
{
  const auto families = pcl_frontier::allSceneFamilies ();
  ASSERT_GE (families.size (), 7u);
  std::set<double> prints;
  for (const SceneFamily family : families)
  {
    SceneFamily parsed;
    ASSERT_TRUE (pcl_frontier::parseSceneFamily (pcl_frontier::sceneFamilyName (family), parsed));
    EXPECT_EQ (parsed, family);
    const double a = fingerprint (sceneOf (family, 3));
    EXPECT_EQ (a, fingerprint (sceneOf (family, 3))) << pcl_frontier::sceneFamilyName (family);
    EXPECT_NE (a, fingerprint (sceneOf (family, 4))) << pcl_frontier::sceneFamilyName (family);
    prints.insert (a);
    const OrganizedScene scene = sceneOf (family, 3);
    // Furniture: more than a floor and walls; every part has a valid albedo.
    EXPECT_GE (scene.boxes.size () + scene.cylinders.size (), 8u)
      << pcl_frontier::sceneFamilyName (family);
    for (const auto& b : scene.boxes)
    {
      EXPECT_TRUE ((b.min_pt.array () <= b.max_pt.array ()).all ());
      EXPECT_TRUE (b.albedo >= 0.0f && b.albedo <= 1.0f);
    }
    for (const auto& c : scene.cylinders)
      EXPECT_TRUE (c.radius > 0.0f && c.y_min < c.y_max && c.albedo >= 0.0f && c.albedo <= 1.0f);
  }
  EXPECT_EQ (prints.size (), families.size ());
  // People are cylinders.
  EXPECT_GE (sceneOf (SceneFamily::People, 1).cylinders.size (), 2u * 5u);
  SceneFamily unused;
  EXPECT_FALSE (pcl_frontier::parseSceneFamily ("kitchen", unused));
}

TEST (SceneGenerator, SpecsGiveOrganizedScansAndRejectMalformedNames)
{
  pcl::PointCloud<pcl::PointXYZ> scan;
  ASSERT_TRUE (pcl_frontier::simulateScanSpec ("sim:office:2:tof", scan));
  EXPECT_EQ (scan.width, 640u);
  EXPECT_EQ (scan.height, 480u);
  std::size_t valid = 0;
  for (const auto& p : scan)
    valid += std::isfinite (p.z);
  EXPECT_GT (valid, scan.size () / 4);
  EXPECT_LT (valid, scan.size ());
  // sim:SEED is the table scene with the original model.
  pcl::PointCloud<pcl::PointXYZ> table;
  ASSERT_TRUE (pcl_frontier::simulateScanSpec ("sim:3", table));
  pcl_frontier::OrganizedScanSimulator simulator;
  simulator.setImageSize (640, 480);
  simulator.setFocalLength (525.0);
  simulator.setSeed (3);
  simulator.setScene (pcl_frontier::OrganizedScanSimulator::tableScene (3));
  pcl::PointCloud<pcl::PointXYZ> reference;
  simulator.scan (reference);
  ASSERT_EQ (table.size (), reference.size ());
  for (std::size_t i = 0; i < table.size (); ++i)
    ASSERT_TRUE ((std::isnan (table[i].z) && std::isnan (reference[i].z)) ||
                 table[i].z == reference[i].z);
  for (const char* bad : {"sim:", "sim:x", "sim:room", "sim:room:1:sonar", "sim:kitchen:1",
                          "sim:room:-1", "room:1", "sim:room:1:kinect:2"})
  {
    EXPECT_FALSE (pcl_frontier::simulateScanSpec (bad, scan)) << bad;
    EXPECT_TRUE (scan.empty ()) << bad;
  }
}
