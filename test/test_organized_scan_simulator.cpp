/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file test_organized_scan_simulator.cpp
 *  \brief OrganizedScanSimulator's sensor models: the default is the original code path, the
 *  structured-light depths sit on the analytic disparity levels, noise grows as the model says
 *  (the noise floor in quadrature with the disparity noise, on its own random stream),
 *  flying pixels only at depth jumps, no return outside the range and incidence limits.
 */
#include <pcl_frontier/sim/organized_scan_simulator.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>

namespace
{
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;
  using pcl_frontier::DepthSensorModel;
  using pcl_frontier::OrganizedScanSimulator;
  using pcl_frontier::SceneBox;

  /** The simulator's scan before sensor models existed, kept here as the reference. */
  Cloud
  originalScan (const std::vector<SceneBox>& boxes, std::uint32_t w, std::uint32_t h, double f,
                double max_depth, double k, std::uint32_t seed)
  {
    Cloud cloud (w, h);
    std::mt19937 random (seed);
    std::normal_distribution<float> gauss (0.0f, 1.0f);
    const float nan = std::numeric_limits<float>::quiet_NaN ();
    const double cx = 0.5 * (w - 1.0), cy = 0.5 * (h - 1.0);
    for (std::uint32_t v = 0; v < h; ++v)
      for (std::uint32_t u = 0; u < w; ++u)
      {
        const Eigen::Vector3f d (static_cast<float> ((u - cx) / f),
                                 static_cast<float> ((v - cy) / f), 1.0f);
        float t = std::numeric_limits<float>::infinity ();
        for (const auto& box : boxes)
        {
          float t_near = 0.0f, t_far = std::numeric_limits<float>::infinity ();
          bool miss = false;
          for (int a = 0; a < 3 && !miss; ++a)
          {
            if (d[a] == 0.0f)
            {
              miss = box.min_pt[a] > 0.0f || box.max_pt[a] < 0.0f;
              continue;
            }
            float t0 = box.min_pt[a] / d[a], t1 = box.max_pt[a] / d[a];
            if (t0 > t1)
              std::swap (t0, t1);
            t_near = std::max (t_near, t0);
            t_far = std::min (t_far, t1);
            miss = t_near > t_far;
          }
          if (!miss && t_near > 0.0f)
            t = std::min (t, t_near);
        }
        const float noise = gauss (random);
        pcl::PointXYZ& p = cloud (u, v);
        if (!(t <= static_cast<float> (max_depth)))
          p.x = p.y = p.z = nan;
        else
          p.getVector3fMap () = d * (t + static_cast<float> (k) * t * t * noise);
      }
    return (cloud);
  }

  /** A structured-light model with every effect off; tests switch on the one they check. */
  DepthSensorModel
  bareStructuredLight ()
  {
    DepthSensorModel model = DepthSensorModel::kinect ();
    model.min_depth = 0.0;
    model.max_depth = 20.0;
    model.max_incidence_deg = 90.0;
    model.min_albedo = 0.0;
    model.dropout_probability = 0.0;
    model.disparity_step = 0.0;
    model.disparity_noise = 0.0;
    model.noise_floor = 0.0;
    model.depth_resolution = 0.0;
    model.flying_probability = 0.0;
    model.projector_shadow = false;
    model.margin_left = model.margin_right = model.margin_top = model.margin_bottom = 0.0;
    return (model);
  }

  /** A wall facing the camera at depth \a z, wider than the view. */
  std::vector<SceneBox>
  wall (float z)
  {
    return (std::vector<SceneBox>{
      SceneBox{Eigen::Vector3f (-50.f, -50.f, z), Eigen::Vector3f (50.f, 50.f, z + 0.1f)}});
  }

  Cloud
  scanOf (const std::vector<SceneBox>& boxes, const DepthSensorModel& model, std::uint32_t w,
          std::uint32_t h, double f, std::uint32_t seed = 1)
  {
    OrganizedScanSimulator simulator;
    simulator.setImageSize (w, h);
    simulator.setFocalLength (f);
    simulator.setSensorModel (model);
    simulator.setScene (boxes);
    simulator.setSeed (seed);
    Cloud cloud;
    simulator.scan (cloud);
    return (cloud);
  }

  bool
  same (float a, float b)
  {
    return ((std::isnan (a) && std::isnan (b)) || a == b);
  }

  /** The standard deviation of the depths of \a scan, a wall at depth \a z. */
  double
  depthStdDev (const Cloud& scan, float z)
  {
    double sum = 0.0, sum2 = 0.0;
    for (const auto& p : scan)
    {
      sum += p.z - z;
      sum2 += (p.z - z) * (p.z - z);
    }
    const double n = static_cast<double> (scan.size ());
    return (std::sqrt (sum2 / n - (sum / n) * (sum / n)));
  }
} // namespace

TEST (OrganizedScanSimulator, DefaultModelIsTheOriginalCodePath)
{
  for (const std::uint32_t seed : {1u, 5u})
  {
    const auto boxes = OrganizedScanSimulator::tableScene (seed);
    OrganizedScanSimulator simulator;
    simulator.setImageSize (160, 120);
    simulator.setFocalLength (131.25);
    simulator.setScene (boxes);
    simulator.setSeed (seed);
    Cloud scan;
    simulator.scan (scan);
    const Cloud reference = originalScan (boxes, 160, 120, 131.25, 6.0, 0.0003, seed);
    ASSERT_EQ (scan.size (), reference.size ());
    for (std::size_t i = 0; i < scan.size (); ++i)
      ASSERT_TRUE (same (scan[i].x, reference[i].x) && same (scan[i].y, reference[i].y) &&
                   same (scan[i].z, reference[i].z))
        << "pixel " << i;
  }
}

TEST (OrganizedScanSimulator, DepthsSitOnConsecutiveDisparityLevels)
{
  // A floor h = 1 m below the camera seen at depths 1 to 4.5 m: rows z^2 / (f h) apart in depth
  // are closer than the levels z^2 step / fb (fb / (f step h) = 0.66 < 1), so every level is hit.
  DepthSensorModel model = bareStructuredLight ();
  model.disparity_step = 0.125;
  const double fb = model.disparity_focal * model.baseline;
  const Cloud scan =
    scanOf ({SceneBox{Eigen::Vector3f (-50.f, 1.0f, 0.1f), Eigen::Vector3f (50.f, 2.0f, 50.f)}},
            model, 8, 1100, 525.0);
  std::set<double> depths;
  for (const auto& p : scan)
    if (std::isfinite (p.z) && p.z > 1.0f && p.z < 4.5f)
    {
      // z = fb / (k step): k an integer.
      const double k = fb / (p.z * model.disparity_step);
      EXPECT_NEAR (k, std::round (k), 2e-3 * k) << "depth " << p.z;
      depths.insert (std::round (k));
    }
  ASSERT_GT (depths.size (), 100u);
  EXPECT_EQ (static_cast<double> (depths.size ()), *depths.rbegin () - *depths.begin () + 1.0);
  // The step at depth z is z^2 step / fb, to first order in the step.
  for (const double z : {1.0, 2.0, 3.0, 4.0})
  {
    const double k = std::floor (fb / (z * model.disparity_step));
    const double step = fb / (k * model.disparity_step) - fb / ((k + 1) * model.disparity_step);
    EXPECT_NEAR (step, z * z * model.disparity_step / fb, 0.01 * step) << "at " << z << " m";
  }
}

TEST (OrganizedScanSimulator, StructuredLightNoiseGrowsWithDepthSquared)
{
  DepthSensorModel model = bareStructuredLight ();
  model.disparity_noise = 0.3;
  const double fb = model.disparity_focal * model.baseline;
  std::vector<double> log_z, log_sigma;
  for (const float z : {1.0f, 2.0f, 3.0f, 4.0f})
  {
    const Cloud scan = scanOf (wall (z), model, 80, 60, 65.625, 3);
    const double sigma = depthStdDev (scan, z);
    // First order: sigma_z = z^2 sigma_d / fb; 4800 samples estimate it within 3 %.
    EXPECT_NEAR (sigma, z * z * model.disparity_noise / fb, 0.06 * sigma) << "at " << z << " m";
    log_z.push_back (std::log (z));
    log_sigma.push_back (std::log (sigma));
  }
  const double mz = (log_z[0] + log_z[1] + log_z[2] + log_z[3]) / 4.0;
  const double ms = (log_sigma[0] + log_sigma[1] + log_sigma[2] + log_sigma[3]) / 4.0;
  double num = 0.0, den = 0.0;
  for (int i = 0; i < 4; ++i)
  {
    num += (log_z[i] - mz) * (log_sigma[i] - ms);
    den += (log_z[i] - mz) * (log_z[i] - mz);
  }
  EXPECT_NEAR (num / den, 2.0, 0.1); // the exponent of sigma ~ z^p
}

TEST (OrganizedScanSimulator, NoiseFloorAddsInQuadrature)
{
  DepthSensorModel model = bareStructuredLight ();
  model.disparity_noise = 0.1;
  model.noise_floor = 0.002;
  const double fb = model.disparity_focal * model.baseline;
  for (const float z : {0.5f, 1.0f, 2.0f})
  {
    const Cloud scan = scanOf (wall (z), model, 100, 100, 80.0, 4);
    const double sigma = depthStdDev (scan, z);
    const double disparity_part = z * z * model.disparity_noise / fb;
    // 10^4 samples estimate a standard deviation within 0.7 % (one sigma); 3 % is > 4 sigma.
    EXPECT_NEAR (
      sigma, std::sqrt (model.noise_floor * model.noise_floor + disparity_part * disparity_part),
      0.03 * sigma)
      << "at " << z << " m";
  }
}

TEST (OrganizedScanSimulator, NoiseFloorLeavesTheOtherDrawsAlone)
{
  // Without disparity noise and rounding the floor is the only difference, pixel by pixel.
  DepthSensorModel model = bareStructuredLight ();
  model.disparity_noise = 0.05;
  model.dropout_probability = 0.2;
  const Cloud without = scanOf (wall (1.5f), model, 40, 30, 32.0, 5);
  model.noise_floor = 0.001;
  const Cloud with = scanOf (wall (1.5f), model, 40, 30, 32.0, 5);
  ASSERT_EQ (with.size (), without.size ());
  double sum2 = 0.0;
  std::size_t valid = 0;
  for (std::size_t i = 0; i < with.size (); ++i)
  {
    ASSERT_EQ (std::isfinite (with[i].z), std::isfinite (without[i].z)) << "pixel " << i;
    if (!std::isfinite (with[i].z))
      continue;
    sum2 += (with[i].z - without[i].z) * (with[i].z - without[i].z);
    ++valid;
  }
  ASSERT_GT (valid, 800u); // 1200 pixels, 20 % dropout
  // The differences are the floor's draws alone: RMS 1 mm, within 15 % over > 800 pixels.
  EXPECT_NEAR (std::sqrt (sum2 / valid), model.noise_floor, 0.15 * model.noise_floor);
}

TEST (OrganizedScanSimulator, TimeOfFlightNoiseIsConstantPlusLinear)
{
  DepthSensorModel model = DepthSensorModel::timeOfFlight ();
  model.dropout_probability = 0.0;
  model.max_depth = 20.0;
  for (const float z : {1.0f, 5.0f})
  {
    const Cloud scan = scanOf (wall (z), model, 80, 60, 65.625, 2);
    double sum2 = 0.0;
    for (const auto& p : scan)
      sum2 += (p.z - z) * (p.z - z);
    const double sigma = std::sqrt (sum2 / scan.size ());
    EXPECT_NEAR (sigma, model.noise_constant + model.noise_linear * z, 0.06 * sigma);
  }
}

TEST (OrganizedScanSimulator, FlyingPixelsOnlyAtDepthJumps)
{
  // A box 1 m away in front of a wall at 3 m: without noise the only change flying pixels make
  // is at the box's outline, and each lies between its own depth and its neighbour's.
  std::vector<SceneBox> boxes = wall (3.0f);
  boxes.push_back (
    SceneBox{Eigen::Vector3f (-0.2f, -0.2f, 1.0f), Eigen::Vector3f (0.2f, 0.2f, 1.3f)});
  DepthSensorModel model = bareStructuredLight ();
  const Cloud truth = scanOf (boxes, model, 80, 60, 65.625);
  model.flying_probability = 1.0;
  const Cloud flying = scanOf (boxes, model, 80, 60, 65.625);
  std::size_t changed = 0;
  for (int v = 0; v < 60; ++v)
    for (int u = 0; u < 80; ++u)
    {
      const float z = truth (u, v).z, f = flying (u, v).z;
      ASSERT_TRUE (std::isfinite (z) && std::isfinite (f));
      if (std::abs (f - z) < 1e-5f)
        continue;
      ++changed;
      float nearest_jump = 0.0f; // the neighbour depth across a jump on f's side
      for (const auto& [du, dv] :
           {std::pair (-1, 0), std::pair (1, 0), std::pair (0, -1), std::pair (0, 1)})
        if (u + du >= 0 && u + du < 80 && v + dv >= 0 && v + dv < 60)
        {
          const float n = truth (u + du, v + dv).z;
          if (std::abs (n - z) > model.flying_jump * z && (f - z) * (n - z) > 0.0f)
            nearest_jump = n;
        }
      ASSERT_NE (nearest_jump, 0.0f) << "flying pixel (" << u << ", " << v << ") at no jump";
      EXPECT_LE (std::abs (f - z), std::abs (nearest_jump - z) + 1e-5f);
    }
  // The outline of a 0.4 m box at 1 m is about 4 * 26 pixels on each side of the jump.
  EXPECT_GT (changed, 150u);
}

TEST (OrganizedScanSimulator, NoReturnOutsideRangeIncidenceOrAlbedo)
{
  // A floor 1 m below from 0.2 m to 30 m away: depths 0.2 to 30 m, incidence up to 88 degrees.
  const std::vector<SceneBox> floor = {
    SceneBox{Eigen::Vector3f (-50.f, 1.0f, 0.2f), Eigen::Vector3f (50.f, 2.0f, 30.f)}};
  DepthSensorModel model = DepthSensorModel::kinect ();
  model.margin_left = model.margin_right = model.margin_top = model.margin_bottom = 0.0;
  model.dropout_probability = 0.0;
  model.min_depth = 1.5;
  model.max_depth = 4.0;
  model.max_incidence_deg = 70.0;
  const double f = 131.25;
  const Cloud scan = scanOf (floor, model, 40, 240, f);
  const double cy = 0.5 * (240 - 1.0), min_cos = std::cos (70.0 * M_PI / 180.0);
  std::size_t valid = 0, should = 0;
  for (int v = 0; v < 240; ++v)
    for (int u = 0; u < 40; ++u)
    {
      const double dx = (u - 0.5 * 39.0) / f, dy = (v - cy) / f;
      const double cos_incidence = dy / std::sqrt (dx * dx + dy * dy + 1.0);
      const double true_z = dy > 0.0 ? 1.0 / dy : 1e9;
      const auto& p = scan (u, v);
      if (std::isfinite (p.z))
      {
        ++valid;
        EXPECT_GE (p.z, model.min_depth);
        EXPECT_LE (p.z, model.max_depth);
        EXPECT_GE (cos_incidence, min_cos);
      }
      // Well inside every limit a pixel returns.
      if (true_z > 1.7 && true_z < 3.5 && cos_incidence > min_cos + 0.02)
        EXPECT_TRUE (std::isfinite (p.z)) << "(" << u << ", " << v << ")";
      should += true_z > 1.7 && true_z < 3.5 && cos_incidence > min_cos + 0.02;
    }
  EXPECT_GT (should, 100u);
  EXPECT_GE (valid, should);
  // A surface darker than min_albedo gives nothing.
  std::vector<SceneBox> dark = floor;
  dark[0].albedo = 0.5f * static_cast<float> (model.min_albedo);
  const Cloud none = scanOf (dark, model, 40, 240, f);
  EXPECT_TRUE (std::none_of (none.begin (), none.end (),
                             [] (const pcl::PointXYZ& p)
                             {
                               return (std::isfinite (p.z));
                             }));
}

TEST (OrganizedScanSimulator, ProjectorShadowBesideForegroundAndMargins)
{
  // A post (x -0.05 to 0.05 m, z 1 to 1.1 m) before a wall at z = 2 m, the projector at
  // x = -0.075 m: the wall points whose line to the projector crosses the post, x -0.03 to
  // 0.175 m, are unlit; the camera sees the wall beyond |x| = 0.1 m (past the post's front face),
  // so the shadow is the wall from x 0.1 to 0.175 m, right of the post.
  std::vector<SceneBox> boxes = wall (2.0f);
  boxes.push_back (
    SceneBox{Eigen::Vector3f (-0.05f, -5.f, 1.0f), Eigen::Vector3f (0.05f, 5.f, 1.1f)});
  DepthSensorModel model = bareStructuredLight ();
  model.projector_shadow = true;
  const double f = 131.25, cx = 0.5 * 159.0;
  const Cloud scan = scanOf (boxes, model, 160, 8, f);
  std::size_t shadowed = 0;
  for (int u = 0; u < 160; ++u)
  {
    const double x_wall = 2.0 * (u - cx) / f;
    if (x_wall > 0.11 && x_wall < 0.165)
    {
      EXPECT_FALSE (std::isfinite (scan (u, 4).z)) << "column " << u;
      ++shadowed;
    }
    if (x_wall < -0.11 || x_wall > 0.185 || std::abs (x_wall) < 0.09)
      EXPECT_TRUE (std::isfinite (scan (u, 4).z)) << "column " << u;
  }
  EXPECT_GE (shadowed, 2u);
  model.margin_left = 0.1;
  model.margin_bottom = 0.25;
  const Cloud margins = scanOf (wall (2.0f), model, 160, 8, f);
  for (int v = 0; v < 8; ++v)
    for (int u = 0; u < 160; ++u)
      EXPECT_EQ (std::isfinite (margins (u, v).z), u >= 16 && v < 6) << u << ", " << v;
}

TEST (OrganizedScanSimulator, SameSeedSameScan)
{
  const auto boxes = OrganizedScanSimulator::tableScene (2);
  for (const DepthSensorModel& model :
       {DepthSensorModel::kinect (), DepthSensorModel::timeOfFlight ()})
  {
    const Cloud a = scanOf (boxes, model, 96, 72, 78.75, 4),
                b = scanOf (boxes, model, 96, 72, 78.75, 4);
    const Cloud c = scanOf (boxes, model, 96, 72, 78.75, 5);
    std::size_t differ = 0;
    for (std::size_t i = 0; i < a.size (); ++i)
    {
      ASSERT_TRUE (same (a[i].z, b[i].z)) << i;
      differ += !same (a[i].z, c[i].z);
    }
    EXPECT_GT (differ, a.size () / 10); // the noise depends on the seed
  }
}

TEST (OrganizedScanSimulator, InvalidModelGivesEmptyScan)
{
  DepthSensorModel model = DepthSensorModel::kinect ();
  model.min_depth = 5.0;
  model.max_depth = 4.0;
  EXPECT_TRUE (scanOf (wall (2.0f), model, 16, 12, 13.0).empty ());
  model = DepthSensorModel::kinect ();
  model.flying_probability = 1.5;
  EXPECT_TRUE (scanOf (wall (2.0f), model, 16, 12, 13.0).empty ());
  model = DepthSensorModel::kinect ();
  model.noise_floor = -0.001;
  EXPECT_FALSE (model.valid ());
  EXPECT_TRUE (scanOf (wall (2.0f), model, 16, 12, 13.0).empty ());
  model.noise_floor = std::numeric_limits<double>::quiet_NaN ();
  EXPECT_FALSE (model.valid ());
  EXPECT_TRUE (scanOf (wall (2.0f), model, 16, 12, 13.0).empty ());
}
