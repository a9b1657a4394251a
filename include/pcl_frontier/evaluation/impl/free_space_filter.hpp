/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_frontier/evaluation/free_space_filter.h>

#include <pcl/common/point_tests.h>
#include <pcl/console/print.h>

#include <algorithm>
#include <cmath>
#include <vector>

template <typename PointT>
void
pcl_frontier::FreeSpaceTest<PointT>::setViewpoint (const Eigen::Vector3f& viewpoint)
{
  viewpoint_ = viewpoint;
  has_viewpoint_ = true;
}

template <typename PointT>
void
pcl_frontier::FreeSpaceTest<PointT>::clearViewpoint ()
{
  has_viewpoint_ = false;
}

template <typename PointT>
bool
pcl_frontier::FreeSpaceTest<PointT>::hasViewpoint () const
{
  return (has_viewpoint_);
}

template <typename PointT>
Eigen::Vector3f
pcl_frontier::FreeSpaceTest<PointT>::getViewpoint () const
{
  return (viewpoint_);
}

template <typename PointT>
void
pcl_frontier::FreeSpaceTest<PointT>::setScanCloud (const typename PointCloud::ConstPtr& scan)
{
  scan_ = scan;
}

template <typename PointT>
typename pcl_frontier::FreeSpaceTest<PointT>::PointCloud::ConstPtr
pcl_frontier::FreeSpaceTest<PointT>::getScanCloud () const
{
  return (scan_);
}

template <typename PointT>
void
pcl_frontier::FreeSpaceTest<PointT>::setAngularResolution (double radians)
{
  resolution_ = radians;
}

template <typename PointT>
double
pcl_frontier::FreeSpaceTest<PointT>::getAngularResolution () const
{
  return (resolution_);
}

template <typename PointT>
bool
pcl_frontier::FreeSpaceTest<PointT>::needsCovariance () const
{
  return (true);
}

template <typename PointT>
bool
pcl_frontier::FreeSpaceTest<PointT>::ImageKey::operator== (const ImageKey& other) const
{
  return (scan == other.scan && size == other.size && origin == other.origin &&
          resolution == other.resolution && min_point_distance == other.min_point_distance &&
          has_origin == other.has_origin);
}

template <typename PointT>
std::uint64_t
pcl_frontier::FreeSpaceTest<PointT>::RangeImage::bin (const Eigen::Vector3d& v) const
{
  const double azimuth = std::atan2 (v.y (), v.x ()) + M_PI; // [0, 2 pi]
  const double elevation = std::asin (std::clamp (v.z () / v.norm (), -1.0, 1.0)) + M_PI_2;
  const auto column = static_cast<std::uint64_t> (azimuth / resolution) % columns;
  const auto row = static_cast<std::uint64_t> (elevation / resolution);
  return (row * columns + column);
}

template <typename PointT>
std::shared_ptr<const typename pcl_frontier::FreeSpaceTest<PointT>::RangeImage>
pcl_frontier::FreeSpaceTest<PointT>::buildRangeImage (const PointCloud& scan, const ImageKey& key)
{
  auto image = std::make_shared<RangeImage> ();
  image->origin = key.origin;
  if (!key.has_origin)
  {
    PCL_ERROR ("[pcl_frontier::FreeSpaceTest] No finite viewpoint (setViewpoint or the scan's "
               "sensor_origin_): the free-space test keeps every candidate.\n");
    return (image);
  }
  std::vector<double> ranges;
  ranges.reserve (scan.size ());
  for (const auto& point : scan)
  {
    const double range = (point.getVector3fMap ().template cast<double> () - key.origin).norm ();
    if (pcl::isFinite (point) && range > 0.0 && std::isfinite (range))
      ranges.push_back (range);
  }
  double resolution = key.resolution;
  if (!ranges.empty () && resolution == 0.0)
  {
    std::vector<double> sorted = ranges;
    const auto middle = sorted.begin () + sorted.size () / 2;
    std::nth_element (sorted.begin (), middle, sorted.end ());
    resolution = key.min_point_distance / *middle;
  }
  if (ranges.empty () || !(resolution > 0.0) || !std::isfinite (resolution))
  {
    PCL_ERROR ("[pcl_frontier::FreeSpaceTest] The scan has no finite point away from the "
               "viewpoint: the free-space test keeps every candidate.\n");
    return (image);
  }
  image->resolution = resolution;
  image->columns = static_cast<std::uint64_t> (std::ceil (2.0 * M_PI / resolution));
  image->valid = true;
  image->ranges.reserve (ranges.size ());
  for (const auto& point : scan)
  {
    const Eigen::Vector3d v = point.getVector3fMap ().template cast<double> () - key.origin;
    const double range = v.norm ();
    if (!pcl::isFinite (point) || !(range > 0.0) || !std::isfinite (range))
      continue;
    float& stored = image->ranges[image->bin (v)];
    stored = std::max (stored, static_cast<float> (range));
  }
  return (image);
}

template <typename PointT>
std::shared_ptr<const typename pcl_frontier::FreeSpaceTest<PointT>::RangeImage>
pcl_frontier::FreeSpaceTest<PointT>::rangeImage (const PointCloud& cloud,
                                                 const FrontierParameters& params) const
{
  const PointCloud& scan = scan_ ? *scan_ : cloud;
  ImageKey key;
  key.scan = &scan;
  key.size = scan.size ();
  key.resolution = resolution_;
  key.min_point_distance = params.min_point_distance;
  const Eigen::Vector3f origin =
    has_viewpoint_ ? viewpoint_ : Eigen::Vector3f (scan.sensor_origin_.template head<3> ());
  key.origin = origin.cast<double> ();
  key.has_origin = key.origin.allFinite ();
  if (!key.has_origin)
    key.origin = Eigen::Vector3d::Zero (); // so that two non-finite viewpoints compare equal
  std::lock_guard<std::mutex> lock (image_mutex_);
  if (!image_ || !(image_key_ == key))
  {
    image_ = buildRangeImage (scan, key);
    image_key_ = key;
  }
  return (image_);
}

template <typename PointT>
bool
pcl_frontier::FreeSpaceTest<PointT>::seenEmpty (const RangeImage& image, const Eigen::Vector3d& q,
                                                double s, const FrontierParameters& params)
{
  const Eigen::Vector3d v = q - image.origin;
  const double distance = v.norm ();
  if (!(distance > 0.0))
    return (false);
  const auto found = image.ranges.find (image.bin (v));
  if (found == image.ranges.end ())
    return (false); // no return: not seen
  return (found->second > distance + s + params.min_point_distance);
}

template <typename PointT>
bool
pcl_frontier::FreeSpaceTest<PointT>::acceptOnMap (const PointCloud& cloud, const Search&,
                                                  pcl::index_t index,
                                                  const NeighbourhoodStatistics& stats,
                                                  const FrontierParameters& params) const
{
  const std::shared_ptr<const RangeImage> image = rangeImage (cloud, params);
  if (!image->valid)
    return (true);
  NeighbourhoodStatistics plane = stats;
  plane.fitPlane ();
  Eigen::Vector3d outward = -plane.tangentialOffset (); // P_t - P_m in the plane
  const double length = outward.norm ();
  if (!(length > 0.0) || !std::isfinite (length))
    return (true);
  outward /= length;
  const Eigen::Vector3d p = cloud[index].getVector3fMap ().template cast<double> ();
  const double steps[] = {0.5 * params.radius, params.radius};
  for (const double s : steps)
    if (!seenEmpty (*image, p + s * outward, s, params))
      return (true);
  return (false);
}

template <typename PointT>
bool
pcl_frontier::FreeSpaceTest<PointT>::checkParameters (const FrontierParameters&,
                                                      const char* class_name) const
{
  if (!(resolution_ >= 0.0) || !std::isfinite (resolution_))
  {
    PCL_ERROR ("[pcl_frontier::%s::filter] Invalid angular resolution rho = %g rad: it must be "
               "finite and >= 0 (0: derived from the data).\n",
               class_name, resolution_);
    return (false);
  }
  return (true);
}

#define PCL_INSTANTIATE_FreeSpaceTest(T) template class PCL_EXPORTS pcl_frontier::FreeSpaceTest<T>;
