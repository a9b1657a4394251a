/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file test_bad_input.cpp
 *  \brief The bad-input battery: every frontier class on empty, degenerate, non-finite and
 *  badly parameterised input gives a PCL_ERROR that names the class and the value, and an empty
 *  or NaN-marked result, never a crash or an escaping exception.
 */
#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/features/mean_vector_estimation.h>
#include <pcl_frontier/filters/neighbour_count_filter.h>
#include <pcl_frontier/filters/plane_distance_filter.h>
#include <pcl_frontier/filters/plane_projection_filter.h>
#include <pcl_frontier/sim/shape_generator.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace pcl_frontier;
using Point = pcl::PointXYZ;
using Cloud = pcl::PointCloud<Point>;

namespace
{
  const float kNaN = std::numeric_limits<float>::quiet_NaN ();
  const float kInf = std::numeric_limits<float>::infinity ();

  Cloud::Ptr
  planeCloud ()
  {
    ShapeGenerator generator;
    return (generator.generate (Shape::Plane).cloud);
  }

  /** What a call printed on stderr (PCL's console). */
  template <typename F>
  std::string
  stderrOf (F&& f)
  {
    testing::internal::CaptureStderr ();
    f ();
    return (testing::internal::GetCapturedStderr ());
  }
} // namespace

// The four FrontierFilter classes share the battery.
template <typename FilterT>
class FrontierFilterBadInput : public testing::Test
{
};
using FilterTypes = testing::Types<FrontierDetection<Point>, NeighbourCountFilter<Point>,
                                   PlaneDistanceFilter<Point>, PlaneProjectionFilter<Point> >;
TYPED_TEST_SUITE (FrontierFilterBadInput, FilterTypes);

TYPED_TEST (FrontierFilterBadInput, ParameterErrorsNameTheClassAndTheValue)
{
  struct Case
  {
      double mpd, lnr, t;
      const char* value; // as printed
  };
  const Case cases[] = {{0.1, 0.05, 0.22, "0.05"},   // LNR < MPD
                        {0.1, -0.35, 0.22, "-0.35"}, // LNR <= 0
                        {-0.1, 0.35, 0.22, "-0.1"},  // MPD <= 0
                        {0.1, 0.35, 0.0, "T = 0"},   // T <= 0
                        {0.1, 0.35, 1.0, "T = 1"},   // T >= 1
                        {0.1, 0.35, 1.7, "1.7"}};
  for (const Case& c : cases)
  {
    TypeParam filter;
    filter.setInputCloud (planeCloud ());
    filter.setMinPointDistance (c.mpd);
    filter.setRadiusSearch (c.lnr);
    filter.setThreshold (c.t);
    pcl::Indices indices{0, 1};
    const std::string message = stderrOf (
      [&]
      {
        filter.filter (indices);
      });
    EXPECT_TRUE (indices.empty ());
    EXPECT_NE (message.find (filter.getClassName ()), std::string::npos) << message;
    EXPECT_NE (message.find (c.value), std::string::npos) << message;
    EXPECT_EQ (std::count (message.begin (), message.end (), '\n'), 1) << message;
  }
}

TYPED_TEST (FrontierFilterBadInput, DegenerateCloudsGiveEmptyResults)
{
  auto run = [] (const Cloud::Ptr& cloud)
  {
    TypeParam filter (true);
    filter.setInputCloud (cloud);
    pcl::Indices indices{0};
    filter.filter (indices);
    return (indices);
  };
  EXPECT_TRUE (run (Cloud::Ptr (new Cloud)).empty ());
  Cloud::Ptr one (new Cloud);
  one->push_back (Point (1, 2, 3));
  EXPECT_TRUE (run (one).empty ());
  Cloud::Ptr copies (new Cloud);
  copies->resize (1000, Point (4, 5, 6));
  EXPECT_TRUE (run (copies).empty ());
  Cloud::Ptr nan (new Cloud);
  nan->resize (50, Point (kNaN, kNaN, kNaN));
  nan->is_dense = false;
  EXPECT_TRUE (run (nan).empty ());
  Cloud::Ptr mixed (new Cloud);
  for (int i = 0; i < 50; ++i)
    mixed->push_back (i % 2 ? Point (kNaN, 0, 0) : Point (kInf, -kInf, 0));
  mixed->is_dense = false;
  EXPECT_TRUE (run (mixed).empty ());
}

TYPED_TEST (FrontierFilterBadInput, NonFinitePointsAreNeverFrontiersInEitherMode)
{
  Cloud::Ptr cloud (new Cloud (*planeCloud ()));
  for (std::size_t i = 0; i < cloud->size (); i += 10)
    (*cloud)[i] = i % 20 ? Point (kNaN, kNaN, kNaN) : Point (kInf, 0, 0);
  cloud->is_dense = false;
  for (const bool negative : {false, true})
  {
    TypeParam filter (true);
    filter.setInputCloud (cloud);
    filter.setNegative (negative);
    pcl::Indices indices;
    filter.filter (indices);
    EXPECT_FALSE (indices.empty ());
    for (const auto i : indices)
      EXPECT_TRUE (pcl::isXYZFinite ((*cloud)[i])) << i;
    EXPECT_EQ (indices.size () + filter.getRemovedIndices ()->size (), cloud->size ());
    EXPECT_FALSE (filter.getScores ().is_dense);
    EXPECT_TRUE (std::isnan (filter.getScores ()[0].score));
  }
}

TYPED_TEST (FrontierFilterBadInput, OrganizedCloudWithHoles)
{
  Cloud::Ptr cloud (new Cloud (*planeCloud ()));
  cloud->resize (cloud->size () / 16 * 16);
  cloud->width = 16;
  cloud->height = static_cast<std::uint32_t> (cloud->size () / 16);
  for (std::size_t i = 3; i < cloud->size (); i += 7)
    (*cloud)[i] = Point (kNaN, kNaN, kNaN);
  cloud->is_dense = false;
  for (const bool keep : {false, true})
  {
    TypeParam filter;
    filter.setInputCloud (cloud);
    filter.setKeepOrganized (keep);
    Cloud out;
    filter.filter (out);
    pcl::Indices indices;
    filter.filter (indices);
    if (keep)
    {
      EXPECT_EQ (out.width, cloud->width);
      EXPECT_EQ (out.height, cloud->height);
      std::size_t finite = 0;
      for (const auto& p : out)
        finite += pcl::isXYZFinite (p);
      EXPECT_EQ (finite, indices.size ());
    }
    else
    {
      EXPECT_EQ (out.size (), indices.size ());
      for (const auto& p : out)
        EXPECT_TRUE (pcl::isXYZFinite (p));
    }
  }
}

TYPED_TEST (FrontierFilterBadInput, IndicesOutOfRange)
{
  const auto cloud = planeCloud ();
  for (const int bad : {-1, static_cast<int> (cloud->size ()), std::numeric_limits<int>::max ()})
  {
    TypeParam filter;
    filter.setInputCloud (cloud);
    filter.setIndices (pcl::IndicesPtr (new pcl::Indices{0, bad}));
    pcl::Indices indices{0};
    const std::string message = stderrOf (
      [&]
      {
        filter.filter (indices);
      });
    EXPECT_TRUE (indices.empty ());
    EXPECT_NE (message.find (std::to_string (bad)), std::string::npos) << message;
  }
}

TEST (MeanVectorEstimationBadInput, Battery)
{
  using MVE = MeanVectorEstimation<Point>;
  pcl::PointCloud<FrontierScore> out;
  const auto cloud = planeCloud ();

  // A k-search where a radius is required, and a bad radius: named, empty.
  for (const int k : {8, 0})
  {
    MVE mve;
    mve.setInputCloud (cloud);
    mve.setKSearch (k);
    mve.setRadiusSearch (k ? 0.35 : -2.5);
    out.resize (3);
    const std::string message = stderrOf (
      [&]
      {
        mve.compute (out);
      });
    EXPECT_TRUE (out.empty ());
    EXPECT_NE (message.find ("MeanVectorEstimation"), std::string::npos);
    EXPECT_NE (message.find (k ? "k = 8" : "-2.5"), std::string::npos) << message;
  }

  // A search surface smaller than the input: every input point is scored against it; points
  // with no surface point within LNR get NaN and the output is marked.
  Cloud::Ptr small_surface (new Cloud);
  small_surface->push_back ((*cloud)[0]);
  small_surface->push_back ((*cloud)[1]);
  MVE against_small;
  against_small.setInputCloud (cloud);
  against_small.setSearchSurface (small_surface);
  against_small.setRadiusSearch (0.35);
  against_small.compute (out);
  ASSERT_EQ (out.size (), cloud->size ());
  EXPECT_FALSE (out.is_dense);
  for (std::size_t i = 0; i < cloud->size (); ++i)
  {
    const float to_surface =
      std::min (((*cloud)[i].getVector3fMap () - (*cloud)[0].getVector3fMap ()).norm (),
                ((*cloud)[i].getVector3fMap () - (*cloud)[1].getVector3fMap ()).norm ());
    if (to_surface < 0.3f)
      EXPECT_TRUE (std::isfinite (out[i].score));
    if (to_surface > 0.4f)
      EXPECT_TRUE (std::isnan (out[i].score));
  }

  // Organized input with holes: the output keeps the organization, holes are NaN.
  Cloud::Ptr organized (new Cloud (*cloud));
  organized->resize (organized->size () / 16 * 16);
  organized->width = 16;
  organized->height = static_cast<std::uint32_t> (organized->size () / 16);
  (*organized)[5] = Point (kNaN, kNaN, kNaN);
  organized->is_dense = false;
  MVE on_organized;
  on_organized.setInputCloud (organized);
  on_organized.setRadiusSearch (0.35);
  on_organized.compute (out);
  EXPECT_EQ (out.width, 16u);
  EXPECT_EQ (out.height, organized->height);
  EXPECT_TRUE (std::isnan (out[5].score));
  EXPECT_FALSE (out.is_dense);
}
