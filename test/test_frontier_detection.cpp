/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "test_helpers.h"

#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/features/mean_vector_estimation.h>
#include <pcl_frontier/sim/shape_generator.h>

#include <pcl/common/io.h>
#include <pcl/filters/voxel_grid.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

using pcl_frontier::FrontierDetection;
using Cloud = pcl::PointCloud<pcl::PointXYZ>;

namespace
{
  pcl_frontier::LabelledCloud
  plane (std::uint32_t seed = 1)
  {
    pcl_frontier::ShapeGenerator generator;
    generator.setSeed (seed);
    return (generator.generate (pcl_frontier::Shape::Plane));
  }

  FrontierDetection<pcl::PointXYZ>
  detectorFor (const Cloud::ConstPtr& cloud)
  {
    FrontierDetection<pcl::PointXYZ> detector (true);
    detector.setInputCloud (cloud);
    return (detector);
  }
} // namespace

TEST (FrontierDetection, AgreesWithTheFeatureThreshold)
{
  const auto shape = plane ();
  pcl_frontier::MeanVectorEstimation<pcl::PointXYZ> mve;
  mve.setInputCloud (shape.cloud);
  mve.setRadiusSearch (0.35);
  pcl::PointCloud<pcl_frontier::FrontierScore> scores;
  mve.compute (scores);

  auto detector = detectorFor (shape.cloud);
  pcl::Indices frontiers;
  detector.filter (frontiers);
  pcl::Indices expected;
  for (std::size_t i = 0; i < scores.size (); ++i)
    if (scores[i].score > 0.22)
      expected.push_back (static_cast<int> (i));
  EXPECT_EQ (frontiers, expected);
  ASSERT_EQ (detector.getScores ().size (), shape.cloud->size ());
  EXPECT_TRUE (pcl_frontier_test::identical (detector.getScores (), scores));
}

TEST (FrontierDetection, FindsTheBorderOfAPlane)
{
  const auto shape = plane ();
  auto detector = detectorFor (shape.cloud);
  pcl::Indices frontiers;
  detector.filter (frontiers);
  std::size_t true_positive = 0, positives = 0;
  for (const auto f : shape.frontier)
    positives += f;
  for (const auto index : frontiers)
  {
    true_positive += shape.frontier[index];
    // A detection never lies deep inside: the score of a point farther than LNR from the border
    // is only sampling noise, well below T on a Poisson-disk sample.
    const auto& p = (*shape.cloud)[index];
    const double to_border = std::min ({p.x, 3.0f - p.x, p.y, 3.0f - p.y});
    EXPECT_LT (to_border, 0.35) << "detection at " << p;
  }
  EXPECT_GT (static_cast<double> (true_positive) / positives, 0.9);
}

TEST (FrontierDetection, NegativeAndRemovedIndicesPartitionTheInput)
{
  const auto shape = plane ();
  Cloud::Ptr cloud (new Cloud (*shape.cloud));
  const float nan = std::numeric_limits<float>::quiet_NaN ();
  (*cloud)[5] = pcl::PointXYZ (nan, nan, nan);
  cloud->is_dense = false;

  auto detector = detectorFor (cloud);
  pcl::Indices frontiers, interior;
  detector.filter (frontiers);
  const pcl::Indices removed_positive = *detector.getRemovedIndices ();
  detector.setNegative (true);
  detector.filter (interior);
  const pcl::Indices removed_negative = *detector.getRemovedIndices ();

  std::set<int> all (frontiers.begin (), frontiers.end ());
  for (const auto i : interior)
    EXPECT_TRUE (all.insert (i).second) << "index " << i << " in both";
  // Every finite point is either a frontier or not; the NaN point is neither.
  EXPECT_EQ (all.size (), cloud->size () - 1);
  EXPECT_EQ (all.count (5), 0u);
  EXPECT_EQ (removed_positive.size () + frontiers.size (), cloud->size ());
  EXPECT_EQ (removed_negative.size () + interior.size (), cloud->size ());
  EXPECT_TRUE (std::is_sorted (frontiers.begin (), frontiers.end ()));
  EXPECT_TRUE (std::is_sorted (interior.begin (), interior.end ()));
}

TEST (FrontierDetection, FilterCloudAndKeepOrganized)
{
  const auto shape = plane ();
  auto detector = detectorFor (shape.cloud);
  pcl::Indices frontiers;
  detector.filter (frontiers);

  Cloud output;
  detector.filter (output);
  Cloud expected;
  pcl::copyPointCloud (*shape.cloud, frontiers, expected);
  ASSERT_EQ (output.size (), expected.size ());
  for (std::size_t i = 0; i < output.size (); ++i)
    EXPECT_EQ (output[i].getVector3fMap (), expected[i].getVector3fMap ());

  // Organized input, kept organized: non-frontiers become NaN in place.
  Cloud::Ptr organized (new Cloud (*shape.cloud));
  organized->resize (organized->size () / 10 * 10);
  organized->width = 10;
  organized->height = static_cast<std::uint32_t> (organized->size () / 10);
  auto keep = detectorFor (organized);
  keep.setKeepOrganized (true);
  Cloud kept;
  keep.filter (kept);
  pcl::Indices kept_frontiers;
  keep.filter (kept_frontiers);
  ASSERT_EQ (kept.size (), organized->size ());
  EXPECT_EQ (kept.width, organized->width);
  EXPECT_EQ (kept.height, organized->height);
  EXPECT_FALSE (kept.is_dense);
  std::set<int> is_frontier (kept_frontiers.begin (), kept_frontiers.end ());
  for (std::size_t i = 0; i < kept.size (); ++i)
    EXPECT_EQ (std::isfinite (kept[i].x), is_frontier.count (static_cast<int> (i)) == 1) << i;
}

TEST (FrontierDetection, IdenticalForEveryThreadCount)
{
  pcl_frontier::ShapeGenerator generator;
  generator.setNoiseStdDev (0.01);
  const auto cube = generator.generate (pcl_frontier::Shape::Cube);
  pcl::Indices reference;
  for (const unsigned int threads : {1u, 2u, 4u})
  {
    auto detector = detectorFor (cube.cloud);
    detector.setNumberOfThreads (threads);
    pcl::Indices frontiers;
    detector.filter (frontiers);
    if (threads == 1)
      reference = frontiers;
    else
      EXPECT_EQ (frontiers, reference) << threads << " threads";
    EXPECT_FALSE (frontiers.empty ());
  }
}

TEST (FrontierDetection, PipelineAfterVoxelGrid)
{
  // A dense scan of a 2 x 2 m patch, thinned by PCL's VoxelGrid to the map's MPD, then detected.
  Cloud::Ptr scan (new Cloud);
  std::mt19937 engine (7);
  std::uniform_real_distribution<float> u (0.0f, 2.0f);
  std::normal_distribution<float> noise (0.0f, 0.003f);
  for (int i = 0; i < 40000; ++i)
    scan->push_back (pcl::PointXYZ (u (engine), u (engine), noise (engine)));
  Cloud::Ptr map (new Cloud);
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  grid.setInputCloud (scan);
  grid.setLeafSize (0.1f, 0.1f, 0.1f);
  grid.filter (*map);
  ASSERT_GT (map->size (), 350u);

  FrontierDetection<pcl::PointXYZ> detector;
  detector.setInputCloud (map);
  detector.setMinPointDistance (0.1);
  detector.setRadiusSearch (0.35);
  pcl::Indices frontiers;
  detector.filter (frontiers);

  // The outer ring of voxels (centroids within 0.1 m of the border) is the frontier.
  std::size_t ring = 0, ring_found = 0;
  std::set<int> found (frontiers.begin (), frontiers.end ());
  for (std::size_t i = 0; i < map->size (); ++i)
  {
    const auto& p = (*map)[i];
    const double to_border = std::min ({p.x, 2.0f - p.x, p.y, 2.0f - p.y});
    if (to_border < 0.1)
    {
      ++ring;
      ring_found += found.count (static_cast<int> (i));
    }
    if (found.count (static_cast<int> (i)))
      EXPECT_LT (to_border, 0.35);
  }
  EXPECT_GT (static_cast<double> (ring_found) / ring, 0.9);
}

TEST (FrontierDetection, ParameterErrorsGiveEmptyResults)
{
  const auto shape = plane ();
  struct Case
  {
      double mpd, lnr, threshold;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN ();
  const Case cases[] = {{0.1, 0.0, 0.22},   {0.1, -1.0, 0.22}, {0.0, 0.35, 0.22},
                        {-0.1, 0.35, 0.22}, {0.4, 0.35, 0.22}, {0.35, 0.35, 0.22},
                        {0.1, 0.35, 0.0},   {0.1, 0.35, 1.0},  {0.1, 0.35, -0.5},
                        {0.1, nan, 0.22},   {0.1, 0.35, nan}};
  for (const Case& c : cases)
  {
    auto detector = detectorFor (shape.cloud);
    detector.setMinPointDistance (c.mpd);
    detector.setRadiusSearch (c.lnr);
    detector.setThreshold (c.threshold);
    EXPECT_FALSE (detector.checkParameters ());
    pcl::Indices indices{1, 2, 3};
    detector.filter (indices);
    EXPECT_TRUE (indices.empty ()) << c.mpd << " " << c.lnr << " " << c.threshold;
    Cloud output;
    output.resize (3);
    detector.filter (output);
    EXPECT_TRUE (output.empty ());
    EXPECT_TRUE (detector.getScores ().empty ());
  }

  FrontierDetection<pcl::PointXYZ> no_input;
  pcl::Indices indices{1, 2, 3};
  no_input.filter (indices);
  EXPECT_TRUE (indices.empty ());

  auto out_of_range = detectorFor (shape.cloud);
  out_of_range.setIndices (pcl::IndicesPtr (new pcl::Indices{0, -1}));
  out_of_range.filter (indices);
  EXPECT_TRUE (indices.empty ());
}

TEST (FrontierDetection, DegenerateCloudsDoNotCrash)
{
  pcl::Indices indices;
  Cloud::Ptr empty (new Cloud);
  auto on_empty = detectorFor (empty);
  on_empty.filter (indices);
  EXPECT_TRUE (indices.empty ());

  Cloud::Ptr one (new Cloud);
  one->push_back (pcl::PointXYZ (0.0f, 0.0f, 0.0f));
  auto on_one = detectorFor (one);
  on_one.filter (indices);
  EXPECT_TRUE (indices.empty ()); // alone, P_m = P_t: score 0

  Cloud::Ptr copies (new Cloud);
  for (int i = 0; i < 1000; ++i)
    copies->push_back (pcl::PointXYZ (5.0f, 5.0f, 5.0f));
  auto on_copies = detectorFor (copies);
  on_copies.filter (indices);
  EXPECT_TRUE (indices.empty ());

  Cloud::Ptr all_nan (new Cloud);
  const float nan = std::numeric_limits<float>::quiet_NaN ();
  for (int i = 0; i < 10; ++i)
    all_nan->push_back (pcl::PointXYZ (nan, nan, nan));
  all_nan->is_dense = false;
  auto on_nan = detectorFor (all_nan);
  on_nan.filter (indices);
  EXPECT_TRUE (indices.empty ());
  EXPECT_FALSE (on_nan.getScores ().is_dense);
}

TEST (FrontierDetection, OneDetectorOverCloudsOfChangingSizeAndIndicesEqualsFreshDetectors)
{
  // The whole cloud's indices are made before PCL's own; a smaller, a larger cloud and a set of
  // indices in turn must each give a fresh detector's result.
  const auto large = plane (1);
  Cloud::Ptr small (new Cloud);
  for (std::size_t i = 0; i < large.cloud->size (); i += 2)
    small->push_back ((*large.cloud)[i]);
  auto indices = pcl::make_shared<pcl::Indices> ();
  for (std::size_t i = 0; i < large.cloud->size (); i += 3)
    indices->push_back (static_cast<int> (i));
  const auto fresh = [&] (const Cloud::ConstPtr& cloud, const pcl::IndicesPtr& subset)
  {
    auto detector = detectorFor (cloud);
    if (subset)
      detector.setIndices (subset);
    pcl::Indices result;
    detector.filter (result);
    return (result);
  };
  auto reused = detectorFor (small);
  pcl::Indices result;
  reused.filter (result);
  EXPECT_EQ (result, fresh (small, nullptr));
  reused.setInputCloud (large.cloud);
  reused.filter (result);
  EXPECT_EQ (result, fresh (large.cloud, nullptr));
  EXPECT_EQ (reused.getScores ().size (), large.cloud->size ());
  reused.setIndices (indices);
  reused.filter (result);
  EXPECT_EQ (result, fresh (large.cloud, indices));
  EXPECT_EQ (reused.getIndices ()->size (), indices->size ());
  Cloud frontier_points;
  reused.filter (frontier_points);
  EXPECT_EQ (frontier_points.size (), result.size ());
}

TEST (FrontierDetection, ThroughTheFilterIndicesBaseEqualsTheDirectCall)
{
  // Every call path gives the same result: PCL code holds a detector as a pcl::FilterIndices
  // or a pcl::Filter, whose filter() are not virtual.
  const auto shape = plane (3);
  auto direct = detectorFor (shape.cloud);
  pcl::Indices expected;
  direct.filter (expected);
  ASSERT_FALSE (expected.empty ());
  auto held = detectorFor (shape.cloud);
  pcl::FilterIndices<pcl::PointXYZ>& base = held;
  pcl::Indices result;
  base.filter (result);
  EXPECT_EQ (result, expected);
  EXPECT_EQ (*held.getRemovedIndices (), *direct.getRemovedIndices ());
  EXPECT_TRUE (pcl_frontier_test::identical (held.getScores (), direct.getScores ()));

  Cloud expected_points, points;
  direct.filter (expected_points);
  auto held_cloud = detectorFor (shape.cloud);
  pcl::Filter<pcl::PointXYZ>& filter_base = held_cloud;
  filter_base.filter (points);
  ASSERT_EQ (points.size (), expected_points.size ());
  for (std::size_t i = 0; i < points.size (); ++i)
    EXPECT_TRUE (points[i].getVector3fMap () == expected_points[i].getVector3fMap ());
}
