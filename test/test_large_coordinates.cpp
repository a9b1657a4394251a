/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file test_large_coordinates.cpp
 *  \brief A map 1e5 m from the origin (a mine or UTM frame) gives the frontiers and scores it
 *  gives at the origin.
 */
#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/features/mean_vector_estimation.h>
#include <pcl_frontier/filters/neighbour_count_filter.h>
#include <pcl_frontier/filters/plane_distance_filter.h>
#include <pcl_frontier/filters/plane_projection_filter.h>
#include <pcl_frontier/sim/shape_generator.h>

#include <gtest/gtest.h>

using namespace pcl_frontier;
using Point = pcl::PointXYZ;
using Cloud = pcl::PointCloud<Point>;

namespace
{
  /** The same geometry twice: \a far at offset + p in float32 (8 mm resolution at 1e5 m), and
    * \a near = far - offset, which float32 holds exactly. Both describe the same points. */
  void
  makePair (const Cloud& shape, const Eigen::Vector3d& offset, Cloud::Ptr& near, Cloud::Ptr& far)
  {
    near.reset (new Cloud);
    far.reset (new Cloud);
    for (const auto& p : shape)
      far->push_back (Point (static_cast<float> (p.x + offset.x ()),
                             static_cast<float> (p.y + offset.y ()),
                             static_cast<float> (p.z + offset.z ())));
    // From the stored floats (a separate pass, so that no compiler keeps the double sum).
    for (const auto& f : *far)
      near->push_back (Point (static_cast<float> (f.x - offset.x ()),
                              static_cast<float> (f.y - offset.y ()),
                              static_cast<float> (f.z - offset.z ())));
  }

  // Every quantity is formed from differences P_i - P_t (exact in float and double for nearby
  // points) or from double sums, so the scores agree to float rounding of the final value.
  constexpr float kScoreTolerance = 1e-5f;
} // namespace

TEST (LargeCoordinates, SameFrontiersAndScoresAtOneHundredKilometres)
{
  ShapeGenerator generator;
  generator.setNoiseStdDev (0.01);
  const auto box = generator.generate (Shape::Cube);
  for (const Eigen::Vector3d offset :
       {Eigen::Vector3d (1e5, 0, 0), Eigen::Vector3d (1e5, -1e5, 1e3)})
  {
    Cloud::Ptr near, far;
    makePair (*box.cloud, offset, near, far);
    using FilterPtr = FrontierFilter<Point>::Ptr;
    const FilterPtr filters[] = {nullptr, pcl::make_shared<NeighbourCountFilter<Point> > (),
                                 pcl::make_shared<PlaneDistanceFilter<Point> > (),
                                 pcl::make_shared<PlaneProjectionFilter<Point> > ()};
    for (const auto& filter : filters)
    {
      pcl::Indices at_origin, far_away;
      FrontierDetection<Point> a, b;
      a.setInputCloud (near);
      b.setInputCloud (far);
      a.addFalsePositiveFilter (filter);
      b.addFalsePositiveFilter (filter);
      a.filter (at_origin);
      b.filter (far_away);
      EXPECT_FALSE (at_origin.empty ());
      EXPECT_EQ (at_origin, far_away) << (filter ? filter->getClassName () : "plain");
      for (std::size_t i = 0; i < near->size (); ++i)
      {
        ASSERT_NEAR (a.getScores ()[i].score, b.getScores ()[i].score, kScoreTolerance);
        ASSERT_EQ (a.getScores ()[i].neighbours, b.getScores ()[i].neighbours);
      }
    }
    // The plane-projection score too.
    MeanVectorEstimation<Point> mn, mf;
    pcl::PointCloud<FrontierScore> sn, sf;
    for (auto* m : {&mn, &mf})
    {
      m->setRadiusSearch (0.35);
      m->setPlaneProjection (true);
    }
    mn.setInputCloud (near);
    mf.setInputCloud (far);
    mn.compute (sn);
    mf.compute (sf);
    for (std::size_t i = 0; i < sn.size (); ++i)
      ASSERT_NEAR (sn[i].score, sf[i].score, kScoreTolerance) << i;
  }
}
