/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/filters/filter_chain.h>
#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/filters/hole_filter.h>
#include <pcl_frontier/filters/neighbour_count_filter.h>
#include <pcl_frontier/mapping/incremental_frontiers.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace pcl_frontier;
using Point = pcl::PointXYZ;
using Cloud = pcl::PointCloud<Point>;

namespace
{
  constexpr double kMpd = 0.1;
  constexpr double kLnr = 0.35;

  /** A square wall z = 0 of side 4 m centred on the origin, on a 0.125 m grid (a VoxelGrid map
    * at MPD 0.1 m is about that sparse) jittered by up to 1 cm (seeded), without the points
    * within \a hole_radius of the origin or outside [y_min, y_max]. */
  Cloud::Ptr
  wallWithHole (double hole_radius, double y_min = -2.0, double y_max = 2.0)
  {
    Cloud::Ptr cloud (new Cloud);
    std::mt19937 random (7);
    std::uniform_real_distribution<float> jitter (-0.01f, 0.01f);
    for (int i = -16; i <= 16; ++i)
      for (int j = -16; j <= 16; ++j)
      {
        const double x = 0.125 * i, y = 0.125 * j;
        if (std::hypot (x, y) < hole_radius || y < y_min - 1e-9 || y > y_max + 1e-9)
          continue;
        cloud->push_back (Point (static_cast<float> (x) + jitter (random),
                                 static_cast<float> (y) + jitter (random), jitter (random)));
      }
    return (cloud);
  }

  /** A tube of radius 1.5 m along x from 0 to 3 m, open at both ends, points 0.125 m apart. */
  Cloud::Ptr
  tube ()
  {
    Cloud::Ptr cloud (new Cloud);
    const int around = static_cast<int> (std::round (2.0 * M_PI * 1.5 / 0.125));
    for (int i = 0; i <= 24; ++i)
      for (int k = 0; k < around; ++k)
      {
        const double phi = 2.0 * M_PI * k / around;
        cloud->push_back (Point (static_cast<float> (0.125 * i),
                                 static_cast<float> (1.5 * std::cos (phi)),
                                 static_cast<float> (1.5 * std::sin (phi))));
      }
    return (cloud);
  }

  /** The rule under test: R = 3 LNR, alpha = 30 degrees, a wedge of beta = 20 degrees about the
    * plane, N_h = 2 (the analytic cases below hold for any beta and N_h; 1.05 m reach), and no
    * neighbour limit (phi = 0), which NeighbourFractionRejectsExactlyTheDenseCandidates tests. */
  HoleFilter<Point>::Ptr
  makeHole (double fraction = 0.0)
  {
    auto hole = pcl::make_shared<HoleFilter<Point> > ();
    hole->setReach (3.0);
    hole->setConeAngle (30.0);
    hole->setElevationLimit (20.0);
    hole->setMinHolePoints (2);
    hole->setNeighbourFraction (fraction);
    hole->setWarnOnUnfitData (false);
    return (hole);
  }

  /** Frontiers of \a cloud with the neighbour-count filter, and the hole filter (neighbour
    * fraction \a fraction) when \a hole. */
  pcl::Indices
  detect (const Cloud::ConstPtr& cloud, bool hole, unsigned int threads = 1, double fraction = 0.0)
  {
    FrontierDetection<Point> detector;
    detector.setMinPointDistance (kMpd);
    detector.setRadiusSearch (kLnr);
    detector.setNumberOfThreads (threads);
    detector.setWarnOnUnfitData (false);
    detector.addFalsePositiveFilter (pcl::make_shared<NeighbourCountFilter<Point> > ());
    if (hole)
      detector.addFalsePositiveFilter (makeHole (fraction));
    detector.setInputCloud (cloud);
    pcl::Indices frontiers;
    detector.filter (frontiers);
    return (frontiers);
  }

  /** Whether \a p lies within \a band of the wall's outer border. */
  bool
  onOuterBorder (const Point& p, double band)
  {
    return (std::max (std::abs (p.x), std::abs (p.y)) > 2.0 - band);
  }
} // namespace

// A hole of 0.6 m diameter (under R = 3 LNR) has map on its far side: every rim point the count
// chain reports is removed; the wall's outer border (the open end of a surface) keeps all its
// frontiers.
TEST (HoleFilter, RejectsTheRimOfASmallHoleAndKeepsTheOpenBorder)
{
  const Cloud::ConstPtr cloud = wallWithHole (0.3);
  const pcl::Indices plain = detect (cloud, false);
  const pcl::Indices filtered = detect (cloud, true);
  std::size_t rim = 0, border = 0;
  for (const auto i : plain)
  {
    const Point& p = (*cloud)[i];
    if (std::hypot (p.x, p.y) < 0.3 + kLnr)
      ++rim;
    if (onOuterBorder (p, kLnr))
      ++border;
  }
  ASSERT_GT (rim, 0u) << "the count chain must see the hole's rim for the test to mean anything";
  ASSERT_GT (border, 0u);
  std::size_t kept_rim = 0, kept_border = 0;
  for (const auto i : filtered)
  {
    const Point& p = (*cloud)[i];
    if (std::hypot (p.x, p.y) < 0.3 + kLnr)
      ++kept_rim;
    if (onOuterBorder (p, kLnr))
      ++kept_border;
  }
  EXPECT_EQ (kept_rim, 0u);
  EXPECT_EQ (kept_border, border);
}

// A hole of 2.4 m diameter (wider than R) is an opening: its rim stays.
TEST (HoleFilter, KeepsTheRimOfAHoleWiderThanTheReach)
{
  const Cloud::ConstPtr cloud = wallWithHole (1.2);
  const pcl::Indices plain = detect (cloud, false);
  const pcl::Indices filtered = detect (cloud, true);
  std::size_t rim = 0, kept_rim = 0;
  for (const auto i : plain)
    rim += std::hypot ((*cloud)[i].x, (*cloud)[i].y) < 1.2 + kLnr;
  for (const auto i : filtered)
    kept_rim += std::hypot ((*cloud)[i].x, (*cloud)[i].y) < 1.2 + kLnr;
  ASSERT_GT (rim, 0u);
  EXPECT_EQ (kept_rim, rim);
}

// The mouths of a tube look along its axis into empty space: the filter removes none of them.
TEST (HoleFilter, KeepsATunnelMouth)
{
  const Cloud::ConstPtr cloud = tube ();
  const pcl::Indices plain = detect (cloud, false);
  ASSERT_GT (plain.size (), 0u);
  EXPECT_EQ (detect (cloud, true), plain);
}

// The filter alone (as a pcl::FilterIndices) gives the same rim decision, and the same indices
// for every thread count.
TEST (HoleFilter, SameResultForEveryThreadCount)
{
  const Cloud::ConstPtr cloud = wallWithHole (0.3);
  const pcl::Indices one = detect (cloud, true, 1);
  const pcl::Indices limited = detect (cloud, true, 1, 0.72);
  for (unsigned int threads : {2u, 3u, 4u})
  {
    EXPECT_EQ (detect (cloud, true, threads), one) << threads << " threads";
    EXPECT_EQ (detect (cloud, true, threads, 0.72), limited) << threads << " threads, phi 0.72";
  }
  const HoleFilter<Point>::Ptr alone = makeHole ();
  alone->setInputCloud (cloud);
  pcl::Indices kept;
  alone->filter (kept);
  for (const auto i : kept)
    EXPECT_GE (std::hypot ((*cloud)[i].x, (*cloud)[i].y), 0.3 + kLnr);
  for (unsigned int threads : {2u, 3u})
  {
    alone->setNumberOfThreads (threads);
    pcl::Indices again;
    alone->filter (again);
    EXPECT_EQ (again, kept) << threads << " threads";
  }
}

// On the tube the cone never fires (its mouths look into empty space), so the hole filter
// removes exactly the candidates with more than phi pi LNR^2 / (2 MPD^2) neighbours, counted
// here by brute force; some phi must keep mouth points and some reject them for the test to
// mean anything.
TEST (HoleFilter, NeighbourFractionRejectsExactlyTheDenseCandidates)
{
  const Cloud::ConstPtr cloud = tube ();
  const pcl::Indices plain = detect (cloud, false);
  ASSERT_GT (plain.size (), 0u);
  const double half_disc = M_PI * kLnr * kLnr / (2.0 * kMpd * kMpd);
  bool kept = false, rejected = false;
  for (const double fraction : {0.4, 0.6, 0.72, 1.0})
  {
    pcl::Indices expected;
    for (const auto i : plain)
    {
      std::size_t neighbours = 0;
      for (const auto& q : *cloud)
        neighbours += ((*cloud)[i].getVector3fMap () - q.getVector3fMap ()).squaredNorm () <=
                      static_cast<float> (kLnr * kLnr);
      if (neighbours <= fraction * half_disc)
        expected.push_back (i);
    }
    kept |= !expected.empty ();
    rejected |= expected.size () < plain.size ();
    FrontierDetection<Point> detector;
    detector.setMinPointDistance (kMpd);
    detector.setRadiusSearch (kLnr);
    detector.setWarnOnUnfitData (false);
    detector.addFalsePositiveFilter (pcl::make_shared<NeighbourCountFilter<Point> > ());
    auto hole = makeHole ();
    hole->setNeighbourFraction (fraction);
    detector.addFalsePositiveFilter (hole);
    detector.setInputCloud (cloud);
    pcl::Indices found;
    detector.filter (found);
    EXPECT_EQ (found, expected) << "phi " << fraction;
  }
  EXPECT_TRUE (kept && rejected) << "phi keeps or rejects every mouth point";
}

// Each invalid parameter gives an empty result (and a PCL_ERROR); the chain name "hole" builds
// the filter with the thresholds given.
TEST (HoleFilter, BadParametersGiveAnEmptyResult)
{
  const Cloud::ConstPtr cloud = wallWithHole (0.3);
  auto run = [&] (double reach, double angle, unsigned int points, double elevation = 90.0,
                  double fraction = 0.0)
  {
    HoleFilter<Point> filter;
    filter.setWarnOnUnfitData (false);
    filter.setNeighbourFraction (fraction);
    filter.setReach (reach);
    filter.setConeAngle (angle);
    filter.setElevationLimit (elevation);
    filter.setMinHolePoints (points);
    filter.setInputCloud (cloud);
    pcl::Indices kept;
    filter.filter (kept);
    return (kept.size ());
  };
  ASSERT_GT (run (3.0, 30.0, 2), 0u);
  EXPECT_EQ (run (1.0, 30.0, 2), 0u);
  EXPECT_EQ (run (std::nan (""), 30.0, 2), 0u);
  EXPECT_EQ (run (INFINITY, 30.0, 2), 0u);
  EXPECT_EQ (run (3.0, 0.0, 2), 0u);
  EXPECT_EQ (run (3.0, 90.0, 2), 0u);
  EXPECT_EQ (run (3.0, 30.0, 0), 0u);
  EXPECT_EQ (run (3.0, 30.0, 2, 0.0), 0u);
  EXPECT_EQ (run (3.0, 30.0, 2, 91.0), 0u);
  EXPECT_GT (run (3.0, 30.0, 2, 20.0), 0u);
  EXPECT_EQ (run (3.0, 30.0, 2, 90.0, -0.5), 0u);
  EXPECT_EQ (run (3.0, 30.0, 2, 90.0, std::nan ("")), 0u);
  EXPECT_EQ (run (3.0, 30.0, 2, 90.0, INFINITY), 0u);

  FilterChainThresholds thresholds;
  thresholds.hole_reach = 2.5;
  thresholds.hole_cone_angle = 40.0;
  thresholds.hole_elevation = 15.0;
  thresholds.hole_min_points = 3;
  thresholds.hole_neighbour_fraction = 0.5;
  std::vector<FrontierFilter<Point>::Ptr> filters;
  ASSERT_EQ (makeFalsePositiveFilters<Point> ({"count", "hole"}, filters, thresholds), "");
  ASSERT_EQ (filters.size (), 2u);
  const auto hole = std::dynamic_pointer_cast<HoleFilter<Point> > (filters[1]);
  ASSERT_TRUE (hole);
  EXPECT_EQ (hole->getReach (), 2.5);
  EXPECT_EQ (hole->getConeAngle (), 40.0);
  EXPECT_EQ (hole->getElevationLimit (), 15.0);
  EXPECT_EQ (hole->getMinHolePoints (), 3u);
  EXPECT_EQ (hole->getNeighbourFraction (), 0.5);
  EXPECT_DOUBLE_EQ (filters[1]->getReach (), 2.5 * filters[1]->getRadiusSearch ());
}

// A wall mapped stripe by stripe: the second stripe lands beyond LNR of the first one's rim but
// within R, so that rim stops being a frontier only through the reach; after every update the
// incremental labels equal detection on the whole map, without and with the neighbour limit.
TEST (HoleFilter, IncrementalUpdateEqualsWholeMapDetection)
{
  const Cloud::ConstPtr full = wallWithHole (0.0);
  for (const double fraction : {0.0, 0.72})
  {
    Cloud::Ptr map (new Cloud);
    IncrementalFrontiers<Point> incremental;
    incremental.getDetector ()->setWarnOnUnfitData (false);
    incremental.getDetector ()->setNumberOfThreads (2);
    incremental.getDetector ()->addFalsePositiveFilter (
      pcl::make_shared<NeighbourCountFilter<Point> > ());
    incremental.getDetector ()->addFalsePositiveFilter (makeHole (fraction));
    incremental.setInputCloud (map);
    // Stripes y in [-2, -1], [-0.375, 0.375] (0.625 m gap: beyond LNR, within R), then the rest.
    const std::vector<std::pair<double, double> > stripes{
      {-2.0, -1.0}, {-0.375, 0.375}, {-0.875, -0.5}, {0.5, 2.0}};
    bool stopped_through_reach = false;
    for (const auto& stripe : stripes)
    {
      const std::size_t before = map->size ();
      for (const auto& p : *full)
        if (p.y >= stripe.first - 0.05f && p.y <= stripe.second + 0.05f)
          map->push_back (p);
      map->width = static_cast<std::uint32_t> (map->size ());
      map->height = 1;
      const auto changes = incremental.update ();
      for (const auto i : changes.stopped_frontier)
      {
        bool within_lnr = false;
        for (std::size_t k = before; k < map->size (); ++k)
          within_lnr |= ((*map)[k].getVector3fMap () - (*map)[i].getVector3fMap ()).norm () < kLnr;
        stopped_through_reach |= !within_lnr;
      }
      EXPECT_EQ (incremental.getFrontiers (), detect (map, true, 2, fraction))
        << map->size () << " points, phi " << fraction;
    }
    EXPECT_TRUE (stopped_through_reach)
      << "no frontier was rejected from beyond LNR, phi " << fraction;
  }
}
