/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/evaluation/free_space_filter.h>
#include <pcl_frontier/filters/frontier_detection.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace
{
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;

  /** An axis-aligned rectangle: the plane axis = value, the other two coordinates in ranges. */
  struct Rectangle
  {
      int axis;
      double value;
      double min_u, max_u, min_v, max_v; // the next two axes, in order (axis + 1, axis + 2)
  };

  /** The range along the unit ray d from the origin to \a r, or infinity. */
  double
  hit (const Rectangle& r, const Eigen::Vector3d& d)
  {
    if (std::abs (d[r.axis]) < 1e-12)
      return (std::numeric_limits<double>::infinity ());
    const double t = r.value / d[r.axis];
    const Eigen::Vector3d p = t * d;
    const double u = p[(r.axis + 1) % 3], v = p[(r.axis + 2) % 3];
    if (t > 0.0 && u >= r.min_u && u <= r.max_u && v >= r.min_v && v <= r.max_v)
      return (t);
    return (std::numeric_limits<double>::infinity ());
  }

  /** The nearest range along d among \a scene (infinity: no return). */
  double
  castRay (const std::vector<Rectangle>& scene, const Eigen::Vector3d& d)
  {
    double best = std::numeric_limits<double>::infinity ();
    for (const auto& r : scene)
      best = std::min (best, hit (r, d));
    return (best);
  }

  Eigen::Vector3d
  direction (double azimuth, double elevation)
  {
    return (Eigen::Vector3d (std::cos (elevation) * std::cos (azimuth),
                             std::cos (elevation) * std::sin (azimuth), std::sin (elevation)));
  }

  /** A scan from the origin: one return per ray of an azimuth x elevation grid of step \a step
    * (radians), the nearest hit of \a scene; rays without a hit give no point. */
  Cloud::Ptr
  scan (const std::vector<Rectangle>& scene, double az0, double az1, double el0, double el1,
        double step)
  {
    Cloud::Ptr cloud (new Cloud);
    for (double el = el0; el <= el1; el += step)
      for (double az = az0; az <= az1; az += step)
      {
        const Eigen::Vector3d d = direction (az, el);
        const double t = castRay (scene, d);
        if (std::isfinite (t))
          cloud->push_back (pcl::PointXYZ (static_cast<float> (t * d.x ()),
                                           static_cast<float> (t * d.y ()),
                                           static_cast<float> (t * d.z ())));
      }
    cloud->sensor_origin_ = Eigen::Vector4f (0.0f, 0.0f, 0.0f, 1.0f);
    return (cloud);
  }

  /** The detector's frontiers on \a cloud, with \a filter chained (null: none). */
  pcl::Indices
  detect (const Cloud::ConstPtr& cloud, double mpd,
          const pcl_frontier::FrontierFilter<pcl::PointXYZ>::Ptr& filter, unsigned threads = 1)
  {
    pcl_frontier::FrontierDetection<pcl::PointXYZ> fd;
    fd.setInputCloud (cloud);
    fd.setMinPointDistance (mpd);
    fd.setRadiusSearch (3.5 * mpd);
    fd.setNumberOfThreads (threads);
    fd.setWarnOnUnfitData (false);
    if (filter)
      fd.addFalsePositiveFilter (filter);
    pcl::Indices out;
    fd.filter (out);
    return (out);
  }

  bool
  contains (const pcl::Indices& sorted, pcl::index_t i)
  {
    return (std::binary_search (sorted.begin (), sorted.end (), i));
  }

  // A 0.6 m plate at x = 2 in front of a wall at x = 3, MPD 0.015 (the wall's ray spacing).
  constexpr double kPlateMpd = 0.015;

  Cloud::Ptr
  plateScene ()
  {
    const std::vector<Rectangle> scene = {{0, 2.0, -0.3, 0.3, -0.3, 0.3},
                                          {0, 3.0, -1.0, 1.0, -1.0, 1.0}};
    return (scan (scene, -0.3, 0.3, -0.3, 0.3, 0.004));
  }

  // A floor at z = -1 seen from 1 m above it, a box (front face at x = 1.2, top at z = -0.7)
  // casting a shadow on it; MPD 0.03 (the floor's spacing along the range at its far end).
  constexpr double kFloorMpd = 0.03;

  std::vector<Rectangle>
  floorBoxScene ()
  {
    return (std::vector<Rectangle>{{2, -1.0, 0.5, 2.5, -1.5, 1.5},
                                   {0, 1.2, -0.3, 0.3, -1.0, -0.7},
                                   {2, -0.7, 1.2, 1.5, -0.3, 0.3}});
  }
} // namespace

// The plate's outline is a physical edge: the rays just beyond it reach the wall, so the space
// there was seen empty, and the filter removes every outline candidate.
TEST (FreeSpaceFilter, RemovesAnOutlineInFrontOfAFarWall)
{
  const Cloud::Ptr cloud = plateScene ();
  const pcl::Indices plain = detect (cloud, kPlateMpd, nullptr);
  const pcl::Indices kept =
    detect (cloud, kPlateMpd, pcl::make_shared<pcl_frontier::FreeSpaceFilter<pcl::PointXYZ> > ());
  std::size_t outline = 0;
  for (const auto i : plain)
  {
    const auto& p = (*cloud)[i];
    if (std::abs (p.x - 2.0f) > 1e-3f ||
        std::max (std::abs (p.y), std::abs (p.z)) < 0.3f - kPlateMpd)
      continue;
    ++outline;
    EXPECT_FALSE (contains (kept, i)) << p;
  }
  EXPECT_GT (outline, 200u);
  // The wall's outer border has nothing beyond it: those frontiers stay.
  std::size_t border = 0, border_kept = 0;
  for (const auto i : plain)
  {
    const auto& p = (*cloud)[i];
    if (std::abs (p.x - 3.0f) < 1e-3f && std::max (std::abs (p.y), std::abs (p.z)) > 0.85f)
    {
      ++border;
      border_kept += contains (kept, i) ? 1 : 0;
    }
  }
  EXPECT_GT (border, 50u);
  EXPECT_EQ (border_kept, border);
}

// The floor's border with the box's shadow is a frontier: the ray towards the space beyond it
// hits the box, nearer, so that space was not seen, and the filter keeps those candidates.
TEST (FreeSpaceFilter, KeepsAnOcclusionShadowsBoundary)
{
  const std::vector<Rectangle> scene = floorBoxScene ();
  const Cloud::Ptr cloud = scan (scene, -0.6, 0.6, -1.1, -0.38, 0.004);
  const pcl::Indices plain = detect (cloud, kFloorMpd, nullptr);
  const pcl::Indices kept =
    detect (cloud, kFloorMpd, pcl::make_shared<pcl_frontier::FreeSpaceFilter<pcl::PointXYZ> > ());
  // A floor point borders the shadow when a floor point within 2 MPD is hidden by the box.
  const std::vector<Rectangle> box (scene.begin () + 1, scene.end ());
  std::size_t boundary = 0, boundary_kept = 0;
  for (const auto i : plain)
  {
    const auto& p = (*cloud)[i];
    if (std::abs (p.z + 1.0f) > 1e-3f)
      continue;
    bool borders = false;
    for (int k = 0; k < 16 && !borders; ++k)
    {
      const double a = k * M_PI / 8.0;
      const Eigen::Vector3d f (p.x + 2.0 * kFloorMpd * std::cos (a),
                               p.y + 2.0 * kFloorMpd * std::sin (a), -1.0);
      borders = std::isfinite (castRay (box, f.normalized ())) && f.x () < 2.5;
    }
    if (!borders)
      continue;
    ++boundary;
    boundary_kept += contains (kept, i) ? 1 : 0;
  }
  EXPECT_GT (boundary, 30u);
  EXPECT_EQ (boundary_kept, boundary);
  // The box top's back edge is a physical edge against the floor beyond: removed.
  std::size_t top_edge = 0;
  for (const auto i : plain)
  {
    const auto& p = (*cloud)[i];
    if (std::abs (p.z + 0.7f) < 1e-3f && p.x > 1.5f - kFloorMpd && std::abs (p.y) < 0.25f)
    {
      ++top_edge;
      EXPECT_FALSE (contains (kept, i)) << p;
    }
  }
  EXPECT_GT (top_edge, 5u);
}

// A plane cut by the field of view ends where the rays end: nothing was seen beyond, and the
// filter keeps the border's frontiers.
TEST (FreeSpaceFilter, KeepsTheFieldOfViewsBorder)
{
  const std::vector<Rectangle> scene = {{2, -1.0, 0.5, 2.5, -3.0, 3.0}};
  const Cloud::Ptr cloud = scan (scene, -0.3, 0.3, -1.1, -0.38, 0.004);
  const pcl::Indices plain = detect (cloud, kFloorMpd, nullptr);
  const pcl::Indices kept =
    detect (cloud, kFloorMpd, pcl::make_shared<pcl_frontier::FreeSpaceFilter<pcl::PointXYZ> > ());
  std::size_t border = 0;
  for (const auto i : plain)
  {
    const auto& p = (*cloud)[i];
    if (std::abs (std::atan2 (p.y, p.x)) > 0.3 - 0.02)
    {
      ++border;
      EXPECT_TRUE (contains (kept, i)) << p;
    }
  }
  EXPECT_GT (border, 50u);
  EXPECT_EQ (kept, plain); // nothing lies behind the floor: nothing was seen empty
}

// The range image is built once, under a lock; the decisions are per candidate.
TEST (FreeSpaceFilter, SameOutputForEveryThreadCount)
{
  const Cloud::Ptr cloud = scan (floorBoxScene (), -0.6, 0.6, -1.1, -0.38, 0.004);
  const pcl::Indices one = detect (
    cloud, kFloorMpd, pcl::make_shared<pcl_frontier::FreeSpaceFilter<pcl::PointXYZ> > (), 1);
  const pcl::Indices two = detect (
    cloud, kFloorMpd, pcl::make_shared<pcl_frontier::FreeSpaceFilter<pcl::PointXYZ> > (), 2);
  EXPECT_EQ (one, two);
  EXPECT_LT (one.size (), detect (cloud, kFloorMpd, nullptr).size ());
}

// A separate scan replaces the map's rays: one with the plate alone has no return beyond the
// outline, which is then kept. An explicit viewpoint replaces the cloud's sensor_origin_.
TEST (FreeSpaceFilter, ReadsTheScanAndViewpointGiven)
{
  const Cloud::Ptr cloud = plateScene ();
  const pcl::Indices plain = detect (cloud, kPlateMpd, nullptr);
  const pcl::Indices filtered =
    detect (cloud, kPlateMpd, pcl::make_shared<pcl_frontier::FreeSpaceFilter<pcl::PointXYZ> > ());
  ASSERT_LT (filtered.size (), plain.size ());
  auto filter = pcl::make_shared<pcl_frontier::FreeSpaceFilter<pcl::PointXYZ> > ();
  Cloud::Ptr plate_only (new Cloud);
  for (const auto& p : *cloud)
    if (p.x < 2.5f)
      plate_only->push_back (p);
  plate_only->sensor_origin_ = cloud->sensor_origin_;
  filter->setScanCloud (plate_only);
  EXPECT_EQ (detect (cloud, kPlateMpd, filter), plain);

  Cloud::Ptr no_origin (new Cloud (*cloud));
  no_origin->sensor_origin_ = Eigen::Vector4f (std::nanf (""), 0.0f, 0.0f, 1.0f);
  filter->setScanCloud (nullptr);
  filter->setViewpoint (Eigen::Vector3f::Zero ());
  EXPECT_EQ (detect (no_origin, kPlateMpd, filter), filtered);
}

// Without a finite viewpoint the test reports it and keeps every candidate; a negative
// resolution is a parameter error (an empty result).
TEST (FreeSpaceFilter, BadInput)
{
  const Cloud::Ptr cloud = plateScene ();
  const pcl::Indices plain = detect (cloud, kPlateMpd, nullptr);
  auto filter = pcl::make_shared<pcl_frontier::FreeSpaceFilter<pcl::PointXYZ> > ();
  filter->setViewpoint (Eigen::Vector3f (std::nanf (""), 0.0f, 0.0f));
  testing::internal::CaptureStderr ();
  const pcl::Indices no_viewpoint = detect (cloud, kPlateMpd, filter);
  std::string err = testing::internal::GetCapturedStderr ();
  EXPECT_NE (err.find ("No finite viewpoint"), std::string::npos) << err;
  EXPECT_EQ (no_viewpoint, plain);

  Cloud::Ptr no_origin (new Cloud (*cloud));
  no_origin->sensor_origin_ = Eigen::Vector4f (std::nanf (""), 0.0f, 0.0f, 1.0f);
  testing::internal::CaptureStderr ();
  const pcl::Indices from_cloud = detect (
    no_origin, kPlateMpd, pcl::make_shared<pcl_frontier::FreeSpaceFilter<pcl::PointXYZ> > ());
  err = testing::internal::GetCapturedStderr ();
  EXPECT_NE (err.find ("No finite viewpoint"), std::string::npos) << err;
  EXPECT_EQ (from_cloud, plain);

  for (const double rho : {-0.01, static_cast<double> (std::nanf (""))})
  {
    auto bad = pcl::make_shared<pcl_frontier::FreeSpaceFilter<pcl::PointXYZ> > ();
    bad->setAngularResolution (rho);
    testing::internal::CaptureStderr ();
    const pcl::Indices out = detect (cloud, kPlateMpd, bad);
    err = testing::internal::GetCapturedStderr ();
    EXPECT_NE (err.find ("angular resolution"), std::string::npos) << err;
    EXPECT_TRUE (out.empty ());
  }
}
