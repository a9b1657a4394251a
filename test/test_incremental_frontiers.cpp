/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/mapping/incremental_frontiers.h>
#include <pcl_frontier/filters/neighbour_count_filter.h>
#include <pcl_frontier/filters/plane_distance_filter.h>
#include <pcl_frontier/filters/plane_projection_filter.h>
#include <pcl_frontier/mapping/point_cloud_map.h>

#include <pcl/search/kdtree.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

namespace
{
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;

  /** A scan in the sensor frame: the part of a tunnel wall (half cylinder of radius 2 m over a
    * floor, along x) within 3 m of the sensor, sampled densely with noise. */
  Cloud
  tunnelScan (float sensor_x, unsigned seed)
  {
    std::mt19937 rng (seed);
    std::uniform_real_distribution<float> along (-3.0f, 3.0f);
    std::uniform_real_distribution<float> angle (0.0f, static_cast<float> (M_PI));
    std::uniform_real_distribution<float> across (-2.0f, 2.0f);
    std::normal_distribution<float> noise (0.0f, 0.005f);
    Cloud scan;
    for (int i = 0; i < 2500; ++i)
    {
      const float x = along (rng);
      if (i % 3 == 0)
        scan.push_back (pcl::PointXYZ (x, across (rng), noise (rng))); // floor
      else
      {
        const float a = angle (rng);
        scan.push_back (
          pcl::PointXYZ (x, 2.0f * std::cos (a) + noise (rng), 2.0f * std::sin (a) + noise (rng)));
      }
    }
    (void)sensor_x;
    return (scan);
  }

  pcl_frontier::FrontierDetection<pcl::PointXYZ>::Ptr
  makeDetector (int filter)
  {
    auto fd = pcl::make_shared<pcl_frontier::FrontierDetection<pcl::PointXYZ> > ();
    if (filter == 1)
      fd->addFalsePositiveFilter (
        pcl::make_shared<pcl_frontier::NeighbourCountFilter<pcl::PointXYZ> > ());
    if (filter == 2)
      fd->addFalsePositiveFilter (
        pcl::make_shared<pcl_frontier::PlaneDistanceFilter<pcl::PointXYZ> > ());
    if (filter == 3)
      fd->addFalsePositiveFilter (
        pcl::make_shared<pcl_frontier::PlaneProjectionFilter<pcl::PointXYZ> > ());
    return (fd);
  }
} // namespace

TEST (IncrementalFrontiers, IdenticalToFullRecomputeAfterEveryInsertForEveryFilter)
{
  for (int filter = 0; filter < 4; ++filter)
  {
    pcl_frontier::PointCloudMap<pcl::PointXYZ> map;
    pcl_frontier::IncrementalFrontiers<pcl::PointXYZ> incremental;
    incremental.setDetector (makeDetector (filter));
    incremental.getDetector ()->setNumberOfThreads (2);
    incremental.setInputCloud (map.getCloud ());
    std::vector<std::uint8_t> previous;
    std::size_t total_changes = 0;
    for (unsigned step = 0; step < 6; ++step)
    {
      // The sensor drives along the tunnel; every scan overlaps the previous one.
      Eigen::Affine3f pose = Eigen::Affine3f::Identity ();
      pose.translate (Eigen::Vector3f (1.5f * step, 0.0f, 0.0f));
      pose.rotate (Eigen::AngleAxisf (0.05f * step, Eigen::Vector3f::UnitX ()));
      const pcl::Indices added = map.insert (tunnelScan (1.5f * step, 100 + step), pose);
      ASSERT_FALSE (added.empty ());
      const auto changes = incremental.update ();

      // Reference: a full FrontierDetection over the whole map with PCL's KdTreeFLANN.
      auto reference = makeDetector (filter);
      reference->setInputCloud (map.getCloud ());
      reference->setSearchMethod (pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ> > ());
      pcl::Indices expected;
      reference->filter (expected);
      ASSERT_EQ (incremental.getScores ().size (), map.size ());
      EXPECT_EQ (incremental.getFrontiers (), expected) << "filter " << filter << " step " << step;
      const auto& scores = incremental.getScores ();
      const auto& expected_scores = reference->getScores ();
      ASSERT_EQ (scores.size (), expected_scores.size ());
      std::size_t different = 0;
      for (std::size_t i = 0; i < scores.size (); ++i)
        different += std::memcmp (&scores[i], &expected_scores[i], sizeof (scores[i])) != 0;
      EXPECT_EQ (different, 0u) << "filter " << filter << " step " << step;

      // The reported changes are exactly the label differences, and only rescored points
      // changed; the new points were all rescored.
      std::vector<std::uint8_t> labels = incremental.getLabels ();
      pcl::Indices became, stopped;
      for (std::size_t i = 0; i < labels.size (); ++i)
      {
        const std::uint8_t before = i < previous.size () ? previous[i] : 0;
        if (labels[i] && !before)
          became.push_back (static_cast<pcl::index_t> (i));
        if (!labels[i] && before)
          stopped.push_back (static_cast<pcl::index_t> (i));
      }
      EXPECT_EQ (changes.became_frontier, became);
      EXPECT_EQ (changes.stopped_frontier, stopped);
      for (const auto index : added)
        EXPECT_TRUE (
          std::binary_search (changes.rescored.begin (), changes.rescored.end (), index));
      if (step > 0)
        EXPECT_LT (changes.rescored.size (), map.size ()); // not a full recompute
      total_changes += became.size () + stopped.size ();
      previous = labels;
    }
    EXPECT_GT (total_changes, 0u);
    EXPECT_GT (incremental.memoryBytes (), 0u);
  }
}

TEST (IncrementalFrontiers, ParameterChangeRecomputesAndErrorsGiveNoChanges)
{
  pcl_frontier::PointCloudMap<pcl::PointXYZ> map;
  map.insert (tunnelScan (0.0f, 7));
  pcl_frontier::IncrementalFrontiers<pcl::PointXYZ> incremental;
  EXPECT_TRUE (incremental.update ().rescored.empty ()); // no cloud: error, nothing
  incremental.setInputCloud (map.getCloud ());
  EXPECT_EQ (incremental.update ().rescored.size (), map.size ());
  EXPECT_TRUE (incremental.update ().rescored.empty ()); // nothing appended

  incremental.getDetector ()->setRadiusSearch (0.3);
  const auto changes = incremental.update ();
  EXPECT_EQ (changes.rescored.size (), map.size ());
  pcl_frontier::FrontierDetection<pcl::PointXYZ> reference;
  reference.setInputCloud (map.getCloud ());
  reference.setRadiusSearch (0.3);
  pcl::Indices expected;
  reference.filter (expected);
  EXPECT_EQ (incremental.getFrontiers (), expected);

  incremental.getDetector ()->setThreshold (1.5); // invalid
  EXPECT_TRUE (incremental.update ().rescored.empty ());
}
