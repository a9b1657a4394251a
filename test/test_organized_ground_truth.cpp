/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file test_organized_ground_truth.cpp
 *  \brief OrganizedGroundTruth: the pixel rule on a hand-made 5 x 5 organized cloud, the voxel
 *  labels against their pixels, and OrganizedScanSimulator's scans.
 */
#include <pcl_frontier/evaluation/organized_ground_truth.h>
#include <pcl_frontier/sim/organized_scan_simulator.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace
{
  using pcl_frontier::kPixelFrontier;
  using pcl_frontier::kPixelInterior;
  using pcl_frontier::kPixelNoReturn;
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;

  /** 5 x 5 pixels 1 cm apart at depth 1 m, except: (u 4, v 0) no return, (u 1, v 3) at depth
    * 1.2 m (a 20 % jump), (u 3, v 3) at 1.04 m (4 %: below the 5 % jump). */
  Cloud::Ptr
  handMade ()
  {
    Cloud::Ptr cloud (new Cloud (5, 5));
    for (int v = 0; v < 5; ++v)
      for (int u = 0; u < 5; ++u)
        (*cloud) (u, v) = pcl::PointXYZ (0.01f * u, 0.01f * v, 1.0f);
    const float nan = std::numeric_limits<float>::quiet_NaN ();
    (*cloud) (4, 0) = pcl::PointXYZ (nan, nan, nan);
    (*cloud) (1, 3).z = 1.2f;
    (*cloud) (3, 3).z = 1.04f;
    cloud->is_dense = false;
    return (cloud);
  }
} // namespace

TEST (OrganizedGroundTruth, HandMadeFiveByFive)
{
  pcl_frontier::OrganizedGroundTruth<pcl::PointXYZ> truth;
  truth.setInputCloud (handMade ());
  std::vector<std::uint8_t> labels;
  ASSERT_TRUE (truth.labelPixels (labels));
  ASSERT_EQ (labels.size (), 25u);
  // Derived by hand from the rule: every border pixel has a neighbour outside the image; (3, 1)
  // touches the missing (4, 0); (1, 3) differs by 0.2 m from its neighbours, so it and its
  // inner neighbours (1, 2), (2, 2), (2, 3) are frontiers; (3, 3)'s 4 cm is under 5 % of 1 m
  // and of 1.04 m, so (3, 3) and its neighbours stay interior.
  const char* expected[5] = {"FFFFN",  // v = 0
                             "FIIFF",  // v = 1
                             "FFFIF",  // v = 2
                             "FFFIF",  // v = 3
                             "FFFFF"}; // v = 4
  for (int v = 0; v < 5; ++v)
    for (int u = 0; u < 5; ++u)
    {
      const std::uint8_t want = expected[v][u] == 'F'   ? kPixelFrontier
                                : expected[v][u] == 'I' ? kPixelInterior
                                                        : kPixelNoReturn;
      EXPECT_EQ (labels[v * 5 + u], want) << "pixel u " << u << ", v " << v;
    }
  // The adjacent valid pairs without a jump are 1 cm apart, except those touching (3, 3).
  EXPECT_NEAR (truth.medianPixelSpacing (), 0.01, 1e-6);
}

TEST (OrganizedGroundTruth, DepthJumpRatioIsASetting)
{
  pcl_frontier::OrganizedGroundTruth<pcl::PointXYZ> truth;
  truth.setInputCloud (handMade ());
  truth.setDepthJumpRatio (0.03); // now the 4 % step of (3, 3) is an occlusion
  std::vector<std::uint8_t> labels;
  ASSERT_TRUE (truth.labelPixels (labels));
  EXPECT_EQ (labels[3 * 5 + 3], kPixelFrontier);
  EXPECT_EQ (labels[2 * 5 + 3], kPixelFrontier); // (3, 2) touches (3, 3)
  EXPECT_EQ (labels[1 * 5 + 1], kPixelInterior);
}

TEST (OrganizedGroundTruth, VoxelIsFrontierWhenAnyPixelIs)
{
  pcl_frontier::OrganizedScanSimulator simulator;
  simulator.setImageSize (160, 120);
  simulator.setFocalLength (131.25);
  simulator.setScene (pcl_frontier::OrganizedScanSimulator::tableScene (3));
  Cloud::Ptr scan (new Cloud);
  simulator.scan (*scan);
  ASSERT_EQ (scan->width, 160u);
  ASSERT_EQ (scan->height, 120u);

  pcl_frontier::OrganizedGroundTruth<pcl::PointXYZ> truth;
  truth.setInputCloud (scan);
  std::vector<std::uint8_t> pixels;
  ASSERT_TRUE (truth.labelPixels (pixels));
  const double mpd = 2.0 * truth.medianPixelSpacing ();
  ASSERT_TRUE (std::isfinite (mpd));
  Cloud voxels;
  std::vector<std::uint8_t> voxel_labels;
  pcl::Indices voxel_of_pixel;
  ASSERT_TRUE (truth.downsample (mpd, voxels, voxel_labels, voxel_of_pixel));
  ASSERT_EQ (voxel_labels.size (), voxels.size ());
  ASSERT_EQ (voxel_of_pixel.size (), scan->size ());

  // Recompute, per voxel, the OR of its pixels' labels and the mean of its pixels.
  std::vector<std::uint8_t> any (voxels.size (), 0);
  std::vector<Eigen::Vector3d> sum (voxels.size (), Eigen::Vector3d::Zero ());
  std::vector<int> count (voxels.size (), 0);
  std::size_t valid = 0;
  for (std::size_t p = 0; p < scan->size (); ++p)
  {
    if (pixels[p] == kPixelNoReturn)
    {
      EXPECT_EQ (voxel_of_pixel[p], -1);
      continue;
    }
    ++valid;
    const auto v = voxel_of_pixel[p];
    ASSERT_GE (v, 0);
    ASSERT_LT (static_cast<std::size_t> (v), voxels.size ());
    any[v] |= pixels[p] == kPixelFrontier;
    sum[v] += (*scan)[p].getVector3fMap ().cast<double> ();
    ++count[v];
  }
  EXPECT_GT (valid, scan->size () / 2);
  EXPECT_LT (voxels.size (), valid);
  std::size_t frontiers = 0;
  for (std::size_t v = 0; v < voxels.size (); ++v)
  {
    ASSERT_GT (count[v], 0) << "voxel " << v << " has no pixel";
    EXPECT_EQ (voxel_labels[v], any[v]);
    // pcl::VoxelGrid's output is the centroid of the voxel's points.
    EXPECT_LT ((sum[v] / count[v] - voxels[v].getVector3fMap ().cast<double> ()).norm (), 1e-5);
    frontiers += voxel_labels[v];
  }
  EXPECT_GT (frontiers, 0u);
  EXPECT_LT (frontiers, voxels.size ());
}

TEST (OrganizedGroundTruth, SimulatorIsDeterministicAndDepthIsZ)
{
  pcl_frontier::OrganizedScanSimulator simulator;
  simulator.setImageSize (64, 48);
  simulator.setFocalLength (52.5);
  simulator.setScene (pcl_frontier::OrganizedScanSimulator::tableScene (1));
  simulator.setSeed (7);
  Cloud a, b;
  simulator.scan (a);
  simulator.scan (b);
  ASSERT_EQ (a.size (), b.size ());
  for (std::size_t i = 0; i < a.size (); ++i)
    if (std::isfinite (a[i].z))
      EXPECT_EQ (a[i].z, b[i].z);
  // Without noise a pixel's ray hits the floor plane y = 1 m at depth f / (v - cy) m.
  simulator.setNoiseCoefficient (0.0);
  simulator.setScene ({pcl_frontier::SceneBox{Eigen::Vector3f (-50.f, 1.f, 0.1f),
                                              Eigen::Vector3f (50.f, 2.f, 50.f)}});
  simulator.scan (a);
  const int v = 47, u = 20;
  const double expected_z = 52.5 / (v - 23.5);
  EXPECT_NEAR (a (u, v).z, expected_z, 1e-4);
  EXPECT_NEAR (a (u, v).y, 1.0, 1e-5);
  EXPECT_FALSE (std::isfinite (a (u, 0).z)); // rays above the horizon hit nothing
}

TEST (OrganizedGroundTruth, BadInput)
{
  pcl_frontier::OrganizedGroundTruth<pcl::PointXYZ> truth;
  std::vector<std::uint8_t> labels{1};
  EXPECT_FALSE (truth.labelPixels (labels)); // no cloud
  EXPECT_TRUE (labels.empty ());
  Cloud::Ptr flat (new Cloud);
  flat->push_back (pcl::PointXYZ (0.f, 0.f, 1.f));
  truth.setInputCloud (flat); // height 1: not organized
  EXPECT_FALSE (truth.labelPixels (labels));
  EXPECT_TRUE (std::isnan (truth.medianPixelSpacing ()));
  truth.setInputCloud (handMade ());
  Cloud voxels;
  std::vector<std::uint8_t> voxel_labels;
  pcl::Indices voxel_of_pixel;
  EXPECT_FALSE (truth.downsample (0.0, voxels, voxel_labels, voxel_of_pixel));
  EXPECT_TRUE (voxels.empty ());
  truth.setDepthJumpRatio (-1.0);
  EXPECT_FALSE (truth.labelPixels (labels));
}
