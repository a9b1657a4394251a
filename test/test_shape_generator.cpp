/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/sim/shape_generator.h>

#include <pcl/search/kdtree.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace pcl_frontier;

namespace
{
  /** Smallest distance between two distinct points of the cloud. */
  double
  minimalDistance (const pcl::PointCloud<pcl::PointXYZ>::Ptr& cloud)
  {
    pcl::search::KdTree<pcl::PointXYZ> tree;
    tree.setInputCloud (cloud);
    double smallest = std::numeric_limits<double>::infinity ();
    pcl::Indices nn (2);
    std::vector<float> d (2);
    for (std::size_t i = 0; i < cloud->size (); ++i)
      if (tree.nearestKSearch ((*cloud)[i], 2, nn, d) == 2)
        smallest = std::min (smallest, std::sqrt (static_cast<double> (d[1])));
    return (smallest);
  }

  /** Surface area of each shape, from its definition in shape_generator.h. */
  double
  area (Shape shape)
  {
    switch (shape)
    {
      case Shape::Plane:
        return (9.0);
      case Shape::Cube:
        return (4 * 4.0);
      case Shape::Sphere:
        return (2 * M_PI * 1.5 * (1.5 + 0.75));
      case Shape::Tunnel:
        return (4.0 * 3.0 + 4.0 * M_PI * 1.5);
    }
    return (0.0);
  }
} // namespace

TEST (ShapeGenerator, RespectsTheMinimalPointDistance)
{
  for (const Shape shape : allShapes ())
    for (const double mpd : {0.1, 0.05})
    {
      ShapeGenerator generator;
      generator.setMinPointDistance (mpd);
      const LabelledCloud c = generator.generate (shape);
      ASSERT_GT (c.cloud->size (), 100u) << shapeName (shape);
      // float storage rounds coordinates by about 1e-7 m.
      EXPECT_GE (minimalDistance (c.cloud), mpd - 1e-6) << shapeName (shape) << " at " << mpd;
      // Dart throwing fills the surface towards the random sequential adsorption limit of
      // about 0.70 points per MPD^2, and a square grid (1 / MPD^2) is never reached.
      const double density = c.cloud->size () * mpd * mpd / area (shape);
      EXPECT_GT (density, 0.55) << shapeName (shape);
      EXPECT_LT (density, 0.75) << shapeName (shape);
    }
}

TEST (ShapeGenerator, LabelsTheOpenEdge)
{
  ShapeGenerator generator;
  const double mpd = generator.getMinPointDistance ();
  // Plane [0, 3]^2: a point is a true frontier exactly when it is within MPD of the border.
  const LabelledCloud plane = generator.generate (Shape::Plane);
  for (std::size_t i = 0; i < plane.cloud->size (); ++i)
  {
    const auto& p = (*plane.cloud)[i];
    const double to_border = std::min ({p.x, 3.0f - p.x, p.y, 3.0f - p.y});
    EXPECT_EQ (plane.frontier[i] == 1, to_border < mpd) << p;
    EXPECT_EQ (plane.geometric_edge[i], 0);
  }
  // Sphere cap above z = -0.75: the rim is open, the geodesic distance to it decides.
  const LabelledCloud sphere = generator.generate (Shape::Sphere);
  for (std::size_t i = 0; i < sphere.cloud->size (); ++i)
  {
    const auto& p = (*sphere.cloud)[i];
    EXPECT_NEAR (p.getVector3fMap ().norm (), 1.5, 1e-5);
    const double geodesic = 1.5 * (std::acos (-0.75 / 1.5) - std::acos (p.z / 1.5));
    if (std::abs (geodesic - mpd) > 1e-4)
      EXPECT_EQ (sphere.frontier[i] == 1, geodesic < mpd);
  }
  // Tunnel: the ends x = 0 and x = 4 are open, the wall-floor creases are geometric.
  const LabelledCloud tunnel = generator.generate (Shape::Tunnel);
  std::size_t creases = 0;
  for (std::size_t i = 0; i < tunnel.cloud->size (); ++i)
  {
    const auto& p = (*tunnel.cloud)[i];
    EXPECT_EQ (tunnel.frontier[i] == 1, p.x < mpd || p.x > 4.0 - mpd) << p;
    creases += tunnel.geometric_edge[i];
    if (tunnel.geometric_edge[i])
      EXPECT_LT (std::abs (std::abs (p.y) - 1.5), mpd + 1e-5);
  }
  EXPECT_GT (creases, 50u);
}

TEST (ShapeGenerator, SameSeedSameCloud)
{
  ShapeGenerator a, b;
  a.setNoiseStdDev (0.01);
  b.setNoiseStdDev (0.01);
  b.setSeed (2);
  const auto first = a.generate (Shape::Cube), again = a.generate (Shape::Cube);
  const auto other = b.generate (Shape::Cube);
  ASSERT_EQ (first.cloud->size (), again.cloud->size ());
  for (std::size_t i = 0; i < first.cloud->size (); ++i)
    EXPECT_EQ (first.cloud->at (i).getVector3fMap (), again.cloud->at (i).getVector3fMap ());
  EXPECT_EQ (first.frontier, again.frontier);
  EXPECT_NE (first.cloud->front ().getVector3fMap (), other.cloud->front ().getVector3fMap ());
}

TEST (ShapeGenerator, NoiseHasTheRequestedSpread)
{
  ShapeGenerator generator;
  generator.setNoiseStdDev (0.02);
  const LabelledCloud plane = generator.generate (Shape::Plane);
  double sum = 0.0, sum2 = 0.0;
  for (const auto& p : *plane.cloud)
  {
    sum += p.z;
    sum2 += p.z * p.z;
  }
  const double n = static_cast<double> (plane.cloud->size ());
  const double sigma = std::sqrt (sum2 / n - (sum / n) * (sum / n));
  // The sample standard deviation of n normal variates has a relative error of 1 / sqrt(2n).
  EXPECT_NEAR (sigma, 0.02, 4 * 0.02 / std::sqrt (2 * n));
}

TEST (ShapeGenerator, InvalidParametersGiveAnEmptyCloud)
{
  ShapeGenerator generator;
  generator.setMinPointDistance (0.0);
  EXPECT_TRUE (generator.generate (Shape::Plane).cloud->empty ());
  generator.setMinPointDistance (0.1);
  generator.setNoiseStdDev (-1.0);
  EXPECT_TRUE (generator.generate (Shape::Plane).cloud->empty ());
}

TEST (ShapeGenerator, NamesRoundTrip)
{
  for (const Shape shape : allShapes ())
  {
    Shape parsed;
    ASSERT_TRUE (parseShape (shapeName (shape), parsed));
    EXPECT_EQ (parsed, shape);
  }
  Shape unused;
  EXPECT_FALSE (parseShape ("torus", unused));
}
