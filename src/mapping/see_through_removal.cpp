/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/mapping/see_through_removal.h>

#include <cmath>
#include <limits>

namespace pcl_frontier
{
  void
  SphericalRangeImage::build (const std::vector<float>& xyz, double angular_resolution)
  {
    inverse_resolution_ = 1.0 / angular_resolution;
    azimuth_bins_ = static_cast<int> (std::ceil (2.0 * M_PI * inverse_resolution_));
    elevation_bins_ = static_cast<int> (std::ceil (M_PI * inverse_resolution_)) + 1;
    nearest_.assign (static_cast<std::size_t> (azimuth_bins_) * elevation_bins_,
                     std::numeric_limits<float>::infinity ());
    max_range_ = 0.0;
    for (std::size_t k = 0; k + 2 < xyz.size (); k += 3)
    {
      const double x = xyz[k], y = xyz[k + 1], z = xyz[k + 2];
      int a = 0, e = 0;
      if (!std::isfinite (x) || !std::isfinite (y) || !std::isfinite (z) || !binOf (x, y, z, a, e))
        continue;
      const double range = std::sqrt (x * x + y * y + z * z);
      float& nearest = nearest_[static_cast<std::size_t> (e) * azimuth_bins_ + a];
      nearest = std::min (nearest, static_cast<float> (range));
      max_range_ = std::max (max_range_, range);
    }
  }

  bool
  SphericalRangeImage::binOf (double x, double y, double z, int& azimuth, int& elevation) const
  {
    const double horizontal = std::sqrt (x * x + y * y);
    if (!(horizontal > 0.0 || z != 0.0))
      return (false);
    // Azimuth in [0, 2 pi), elevation in [0, pi] from straight down.
    double phi = std::atan2 (y, x);
    if (phi < 0.0)
      phi += 2.0 * M_PI;
    const double theta = std::atan2 (z, horizontal) + 0.5 * M_PI;
    azimuth = std::min (static_cast<int> (phi * inverse_resolution_), azimuth_bins_ - 1);
    elevation = std::min (static_cast<int> (theta * inverse_resolution_), elevation_bins_ - 1);
    return (true);
  }

  SphericalRangeImage::Evidence
  SphericalRangeImage::classify (double x, double y, double z, double clearance) const
  {
    int a = 0, e = 0;
    if (nearest_.empty () || !binOf (x, y, z, a, e))
      return (Evidence::Unknown);
    const float own = nearest_[static_cast<std::size_t> (e) * azimuth_bins_ + a];
    if (!std::isfinite (own))
      return (Evidence::Unknown);
    const double range = std::sqrt (x * x + y * y + z * z);
    if (range > static_cast<double> (own) + clearance)
      return (Evidence::Unknown); // behind the surface the scan saw: occluded
    // The nearest return of the bin and its 8 neighbours (azimuth wraps around; empty bins
    // say nothing), so that a wall seen at a grazing angle or an edge is not taken as free.
    float nearest = own;
    for (int de = -1; de <= 1; ++de)
    {
      const int ee = e + de;
      if (ee < 0 || ee >= elevation_bins_)
        continue;
      for (int da = -1; da <= 1; ++da)
      {
        const int aa = (a + da + azimuth_bins_) % azimuth_bins_;
        nearest = std::min (nearest, nearest_[static_cast<std::size_t> (ee) * azimuth_bins_ + aa]);
      }
    }
    return (range < static_cast<double> (nearest) - clearance ? Evidence::SeenThrough
                                                              : Evidence::Seen);
  }
} // namespace pcl_frontier
