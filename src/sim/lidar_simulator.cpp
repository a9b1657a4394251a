/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/sim/lidar_simulator.h>
#include <pcl_frontier/common/thread_count.h>

#include "sim/sim_random.h"

#include <pcl/console/print.h>

#include <cmath>
#include <limits>
#include <vector>

namespace pcl_frontier
{
  BeamPattern
  BeamPattern::os1_64 ()
  {
    return (BeamPattern ());
  }

  BeamPattern
  BeamPattern::vlp16 ()
  {
    BeamPattern pattern;
    pattern.rings = 16;
    pattern.columns = 1800;
    pattern.min_elevation_deg = -15.0;
    pattern.max_elevation_deg = 15.0;
    pattern.max_range = 100.0;
    return (pattern);
  }

  bool
  BeamPattern::fromName (const std::string& name, BeamPattern& pattern)
  {
    if (name == "os1-64")
      pattern = os1_64 ();
    else if (name == "vlp-16")
      pattern = vlp16 ();
    else
      return (false);
    return (true);
  }

  void
  LidarSimulator::setWorld (const World& world)
  {
    bvh_.build (world);
    moving_ = world.moving;
    has_world_ = true;
    scan_count_ = 0;
  }

  bool
  LidarSimulator::checkParameters () const
  {
    const BeamPattern& p = pattern_;
    if (p.rings < 1 || p.columns < 1)
    {
      PCL_ERROR ("[pcl_frontier::LidarSimulator] Invalid beam pattern %d x %d: both counts must be "
                 "positive.\n",
                 p.rings, p.columns);
      return (false);
    }
    if (!(p.min_elevation_deg >= -90.0 && p.max_elevation_deg <= 90.0 &&
          p.min_elevation_deg <= p.max_elevation_deg))
    {
      PCL_ERROR ("[pcl_frontier::LidarSimulator] Invalid elevations [%g, %g] deg: they must lie in "
                 "[-90, 90], lowest first.\n",
                 p.min_elevation_deg, p.max_elevation_deg);
      return (false);
    }
    if (!(p.min_range >= 0.0 && p.max_range > p.min_range && std::isfinite (p.max_range)))
    {
      PCL_ERROR ("[pcl_frontier::LidarSimulator] Invalid range [%g, %g] m: it needs "
                 "0 <= min < max.\n",
                 p.min_range, p.max_range);
      return (false);
    }
    if (!(range_noise_ >= 0.0) || !std::isfinite (range_noise_))
    {
      PCL_ERROR ("[pcl_frontier::LidarSimulator] Invalid range noise %g m: it must be >= 0.\n",
                 range_noise_);
      return (false);
    }
    return (true);
  }

  bool
  LidarSimulator::scan (const Eigen::Affine3f& sensor_pose, pcl::PointCloud<pcl::PointXYZ>& cloud)
  {
    cloud.clear ();
    if (!has_world_)
    {
      PCL_ERROR ("[pcl_frontier::LidarSimulator::scan] No world set.\n");
      return (false);
    }
    if (!checkParameters ())
      return (false);
    const BeamPattern p = pattern_;
    const int beams = p.beams ();
    const std::uint64_t stream = (static_cast<std::uint64_t> (seed_) << 40) ^ (scan_count_++ << 24);
    const Eigen::Matrix3f rotation = sensor_pose.linear ();
    const Eigen::Vector3f origin = sensor_pose.translation ();
    const float min_range = static_cast<float> (p.min_range),
                max_range = static_cast<float> (p.max_range);
    const float sigma = static_cast<float> (range_noise_);
    std::vector<float> ranges (beams, std::numeric_limits<float>::quiet_NaN ());
    std::vector<Eigen::Vector3f> directions (beams);
    const double step_elevation =
      p.rings > 1 ? (p.max_elevation_deg - p.min_elevation_deg) / (p.rings - 1) : 0.0;
    const double low =
      p.rings > 1 ? p.min_elevation_deg : 0.5 * (p.min_elevation_deg + p.max_elevation_deg);
    const bool moving = !moving_.empty ();
    [[maybe_unused]] const auto threads = static_cast<int> (threadCount (threads_));
#pragma omp parallel for num_threads(threads) schedule(dynamic, 256)
    for (int b = 0; b < beams; ++b)
    {
      const int ring = b / p.columns, column = b % p.columns;
      const double elevation = (low + step_elevation * ring) * M_PI / 180.0;
      const double azimuth = 2.0 * M_PI * column / p.columns;
      const Eigen::Vector3f dir (static_cast<float> (std::cos (elevation) * std::cos (azimuth)),
                                 static_cast<float> (std::cos (elevation) * std::sin (azimuth)),
                                 static_cast<float> (std::sin (elevation)));
      directions[b] = dir;
      float distance = 0.0f;
      const Eigen::Vector3f ray = rotation * dir;
      bool hit = bvh_.intersect (origin, ray, max_range, distance);
      float nearer = 0.0f;
      if (moving && moving_.intersect (origin, ray, hit ? distance : max_range, time_, nearer))
      {
        distance = nearer;
        hit = true;
      }
      if (!hit || distance < min_range)
        continue;
      if (sigma > 0.0f)
        distance += sigma * static_cast<float> (
                              sim_detail::hashedNormal (stream + static_cast<std::uint64_t> (b)));
      if (distance > 0.0f)
        ranges[b] = distance;
    }
    std::size_t count = 0;
    for (const float r : ranges)
      count += std::isfinite (r) ? 1 : 0;
    cloud.reserve (count);
    for (int b = 0; b < beams; ++b)
      if (std::isfinite (ranges[b]))
      {
        pcl::PointXYZ point;
        point.getVector3fMap () = directions[b] * ranges[b];
        cloud.push_back (point);
      }
    cloud.width = static_cast<std::uint32_t> (cloud.size ());
    cloud.height = 1;
    cloud.is_dense = true;
    return (true);
  }
} // namespace pcl_frontier
