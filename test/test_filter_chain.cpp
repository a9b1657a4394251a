/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/exploration/explorer_parameters.h>
#include <pcl_frontier/filters/density_relative_count_filter.h>
#include <pcl_frontier/filters/filter_chain.h>
#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/mapping/point_cloud_map.h>
#include <pcl_frontier/sim/shape_generator.h>

#include <gtest/gtest.h>

using namespace pcl_frontier;
using Point = pcl::PointXYZ;
using FilterPtr = FrontierFilter<Point>::Ptr;

TEST (FilterChain, SplitsOnCommasInOrder)
{
  EXPECT_EQ (splitFilterChain ("count,plane_distance"),
             (std::vector<std::string>{"count", "plane_distance"}));
  EXPECT_EQ (splitFilterChain ("none"), (std::vector<std::string>{"none"}));
  EXPECT_TRUE (splitFilterChain ("").empty ());
  // An empty name between two commas is kept, so that it is reported as unknown.
  EXPECT_EQ (splitFilterChain ("count,,plane_distance"),
             (std::vector<std::string>{"count", "", "plane_distance"}));
}

TEST (FilterChain, BuildsEachNamedFilterWithItsThreshold)
{
  FilterChainThresholds thresholds;
  thresholds.count_threshold = 17.0;
  thresholds.plane_distance_threshold = 0.03;
  thresholds.projected_threshold = 0.25;
  std::vector<FilterPtr> filters;
  ASSERT_EQ (makeFalsePositiveFilters<Point> (
               {"plane_projection", "none", "count", "plane_distance"}, filters, thresholds),
             "");
  ASSERT_EQ (filters.size (), 3u);
  const auto projection = dynamic_cast<PlaneProjectionFilter<Point>*> (filters[0].get ());
  const auto count = dynamic_cast<NeighbourCountFilter<Point>*> (filters[1].get ());
  const auto distance = dynamic_cast<PlaneDistanceFilter<Point>*> (filters[2].get ());
  ASSERT_TRUE (projection && count && distance);
  EXPECT_EQ (projection->getProjectedThreshold (), 0.25);
  EXPECT_EQ (count->getCountThreshold (), 17.0);
  EXPECT_EQ (distance->getPlaneDistanceThreshold (), 0.03);
}

TEST (FilterChain, DefaultThresholdsAreTheFiltersOwn)
{
  std::vector<FilterPtr> filters;
  ASSERT_EQ (
    makeFalsePositiveFilters<Point> ({"count", "plane_distance", "plane_projection"}, filters), "");
  ASSERT_EQ (filters.size (), 3u);
  EXPECT_EQ (dynamic_cast<NeighbourCountFilter<Point>&> (*filters[0]).getCountThreshold (),
             NeighbourCountFilter<Point> ().getCountThreshold ());
  EXPECT_EQ (dynamic_cast<PlaneDistanceFilter<Point>&> (*filters[1]).getPlaneDistanceThreshold (),
             PlaneDistanceFilter<Point> ().getPlaneDistanceThreshold ());
  EXPECT_EQ (dynamic_cast<PlaneProjectionFilter<Point>&> (*filters[2]).getProjectedThreshold (),
             PlaneProjectionFilter<Point> ().getProjectedThreshold ());
}

TEST (FilterChain, EveryDefaultIsFrontierDefaults)
{
  // The classes a user constructs and the structs the front ends fill start from the one source.
  const FrontierDetection<Point> detection;
  EXPECT_EQ (detection.getMinPointDistance (), FrontierDefaults::min_point_distance);
  EXPECT_EQ (detection.getRadiusSearch (), FrontierDefaults::radius);
  EXPECT_EQ (detection.getThreshold (), FrontierDefaults::threshold);
  EXPECT_EQ (detection.getDecision (), FrontierDefaults::decision);
  EXPECT_EQ (detection.getConfidenceThreshold (), FrontierDefaults::confidence_threshold);
  EXPECT_EQ (NeighbourCountFilter<Point> ().getCountThreshold (),
             FrontierDefaults::count_threshold);
  EXPECT_EQ (PlaneDistanceFilter<Point> ().getPlaneDistanceThreshold (),
             FrontierDefaults::plane_distance_threshold);
  EXPECT_EQ (PlaneProjectionFilter<Point> ().getProjectedThreshold (),
             FrontierDefaults::projected_threshold);
  EXPECT_EQ (DensityRelativeCountFilter<Point> ().getCountFraction (),
             FrontierDefaults::count_fraction);
  const HoleFilter<Point> hole;
  EXPECT_EQ (hole.getReach (), FrontierDefaults::hole_reach);
  EXPECT_EQ (hole.getConeAngle (), FrontierDefaults::hole_cone_angle);
  EXPECT_EQ (hole.getElevationLimit (), FrontierDefaults::hole_elevation);
  EXPECT_EQ (hole.getMinHolePoints (), FrontierDefaults::hole_min_points);
  EXPECT_EQ (hole.getNeighbourFraction (), FrontierDefaults::hole_neighbour_fraction);
  EXPECT_EQ (PointCloudMap<Point> ().getMinPointDistance (), FrontierDefaults::min_point_distance);
  const ExplorerParameters explorer;
  EXPECT_EQ (explorer.min_point_distance, FrontierDefaults::min_point_distance);
  EXPECT_EQ (explorer.radius, FrontierDefaults::radius);
  EXPECT_EQ (explorer.threshold, FrontierDefaults::threshold);
  EXPECT_EQ (explorer.filter, FrontierDefaults::filter_chain);
  // The default chain is the plain score: it builds no filter.
  std::vector<FilterPtr> filters;
  ASSERT_EQ (
    makeFalsePositiveFilters<Point> (splitFilterChain (FrontierDefaults::filter_chain), filters),
    "");
  EXPECT_TRUE (filters.empty ());
  EXPECT_EQ (FrontierDefaults::decision, FrontierDecision::PlainScore);
}

TEST (FilterChain, AnUnknownNameIsNamedAndBuildsNothing)
{
  std::vector<FilterPtr> filters;
  EXPECT_EQ (makeFalsePositiveFilters<Point> ({"count", "edge"}, filters),
             "unknown filter 'edge' (none, count, plane_distance, plane_projection, hole)");
  EXPECT_TRUE (filters.empty ());
  EXPECT_EQ (makeFalsePositiveFilters<Point> ({""}, filters),
             "unknown filter '' (none, count, plane_distance, plane_projection, hole)");
}

TEST (FilterChain, DetectsAsTheSameFiltersBuiltByHand)
{
  ShapeGenerator generator;
  generator.setSeed (3);
  const auto box = generator.generate (Shape::Cube);

  FrontierDetection<Point> by_name;
  std::vector<FilterPtr> filters;
  FilterChainThresholds thresholds;
  thresholds.projected_threshold = 0.18;
  ASSERT_EQ (makeFalsePositiveFilters<Point> (splitFilterChain ("count,plane_projection"), filters,
                                              thresholds),
             "");
  by_name.setFalsePositiveFilters (filters);
  by_name.setInputCloud (box.cloud);
  pcl::Indices named;
  by_name.filter (named);

  FrontierDetection<Point> by_hand;
  by_hand.addFalsePositiveFilter (pcl::make_shared<NeighbourCountFilter<Point> > ());
  auto projection = pcl::make_shared<PlaneProjectionFilter<Point> > ();
  projection->setProjectedThreshold (0.18);
  by_hand.addFalsePositiveFilter (projection);
  by_hand.setInputCloud (box.cloud);
  pcl::Indices manual;
  by_hand.filter (manual);

  ASSERT_FALSE (manual.empty ());
  EXPECT_EQ (named, manual);

  // The chain changes the result: without it, the box's own edges are frontiers too.
  FrontierDetection<Point> plain;
  plain.setInputCloud (box.cloud);
  pcl::Indices all;
  plain.filter (all);
  EXPECT_GT (all.size (), manual.size ());
}
