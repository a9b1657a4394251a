/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_frontier/evaluation/organized_ground_truth.h>

#include <pcl/common/point_tests.h>
#include <pcl/console/print.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/kdtree/kdtree_flann.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

template <typename PointT>
bool
pcl_frontier::OrganizedGroundTruth<PointT>::checkInput (const char* method) const
{
  if (!input_)
  {
    PCL_ERROR ("[pcl_frontier::OrganizedGroundTruth::%s] No input cloud given.\n", method);
    return (false);
  }
  if (input_->height <= 1 ||
      static_cast<std::size_t> (input_->width) * input_->height != input_->size ())
  {
    PCL_ERROR ("[pcl_frontier::OrganizedGroundTruth::%s] The input cloud is not organized "
               "(width %u, height %u, %zu points).\n",
               method, input_->width, input_->height, input_->size ());
    return (false);
  }
  if (!(depth_jump_ratio_ > 0.0) || !std::isfinite (depth_jump_ratio_))
  {
    PCL_ERROR ("[pcl_frontier::OrganizedGroundTruth::%s] Invalid depth jump ratio %g: it must be "
               "positive and finite.\n",
               method, depth_jump_ratio_);
    return (false);
  }
  return (true);
}

template <typename PointT>
double
pcl_frontier::OrganizedGroundTruth<PointT>::depth (const PointT& point) const
{
  if (depth_measure_ == OrganizedDepth::Z)
    return (static_cast<double> (point.z));
  return (point.getVector3fMap ().template cast<double> ().norm ());
}

template <typename PointT>
bool
pcl_frontier::OrganizedGroundTruth<PointT>::labelPixels (std::vector<std::uint8_t>& labels) const
{
  labels.clear ();
  if (!checkInput ("labelPixels"))
    return (false);
  const PointCloud& cloud = *input_;
  const int width = static_cast<int> (cloud.width);
  const int height = static_cast<int> (cloud.height);
  labels.assign (cloud.size (), kPixelNoReturn);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u)
    {
      const PointT& point = cloud (u, v);
      if (!pcl::isXYZFinite (point))
        continue;
      const double own = depth (point);
      bool frontier = false;
      for (int dv = -1; dv <= 1 && !frontier; ++dv)
        for (int du = -1; du <= 1 && !frontier; ++du)
        {
          if (du == 0 && dv == 0)
            continue;
          const int nu = u + du, nv = v + dv;
          if (nu < 0 || nv < 0 || nu >= width || nv >= height)
          {
            frontier = true;
            continue;
          }
          const PointT& neighbour = cloud (nu, nv);
          if (!pcl::isXYZFinite (neighbour) ||
              std::abs (depth (neighbour) - own) > depth_jump_ratio_ * std::abs (own))
            frontier = true;
        }
      labels[static_cast<std::size_t> (v) * width + u] = frontier ? kPixelFrontier : kPixelInterior;
    }
  return (true);
}

template <typename PointT>
double
pcl_frontier::OrganizedGroundTruth<PointT>::medianPixelSpacing () const
{
  if (!checkInput ("medianPixelSpacing"))
    return (std::numeric_limits<double>::quiet_NaN ());
  const PointCloud& cloud = *input_;
  const int width = static_cast<int> (cloud.width);
  const int height = static_cast<int> (cloud.height);
  std::vector<double> spacings;
  spacings.reserve (2 * cloud.size ());
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u)
    {
      const PointT& point = cloud (u, v);
      if (!pcl::isXYZFinite (point))
        continue;
      const double own = depth (point);
      for (const auto& step : {std::make_pair (1, 0), std::make_pair (0, 1)})
      {
        const int nu = u + step.first, nv = v + step.second;
        if (nu >= width || nv >= height)
          continue;
        const PointT& neighbour = cloud (nu, nv);
        if (!pcl::isXYZFinite (neighbour) ||
            std::abs (depth (neighbour) - own) > depth_jump_ratio_ * std::abs (own))
          continue;
        spacings.push_back (
          (point.getVector3fMap () - neighbour.getVector3fMap ()).template cast<double> ().norm ());
      }
    }
  if (spacings.empty ())
  {
    PCL_ERROR ("[pcl_frontier::OrganizedGroundTruth::medianPixelSpacing] The scan has no two "
               "adjacent valid pixels.\n");
    return (std::numeric_limits<double>::quiet_NaN ());
  }
  const auto middle = spacings.begin () + spacings.size () / 2;
  std::nth_element (spacings.begin (), middle, spacings.end ());
  return (*middle);
}

namespace pcl_frontier
{
  namespace detail
  {
    /** The voxel of every valid pixel (\a valid[i] is pixel \a pixel_of_valid[i]) among the
      * centroids \a voxels that \a grid made of them, into \a voxel_of_pixel; a voxel is
      * labelled 1 when any of its pixels is a frontier. */
    template <typename PointT>
    void
    assignPixelsToVoxels (const pcl::VoxelGrid<PointT>& grid, const pcl::PointCloud<PointT>& voxels,
                          const pcl::PointCloud<PointT>& valid, const pcl::Indices& pixel_of_valid,
                          const std::vector<std::uint8_t>& pixel_labels,
                          std::vector<std::uint8_t>& voxel_labels, pcl::Indices& voxel_of_pixel)
    {
      // A voxel's centroid lies inside the voxel: its grid coordinates name the voxel.
      auto key = [] (const Eigen::Vector3i& ijk)
      {
        constexpr std::int64_t offset = std::int64_t (1) << 20;
        return (((ijk[0] + offset) << 42) | ((ijk[1] + offset) << 21) | (ijk[2] + offset));
      };
      std::unordered_map<std::int64_t, pcl::index_t> voxel_of_key;
      voxel_of_key.reserve (voxels.size ());
      for (std::size_t v = 0; v < voxels.size (); ++v)
        voxel_of_key.emplace (key (grid.getGridCoordinates (voxels[v].x, voxels[v].y, voxels[v].z)),
                              static_cast<pcl::index_t> (v));
      // Rounding may put a centroid on a voxel face: such pixels go to the nearest centroid.
      pcl::KdTreeFLANN<PointT> nearest;
      bool nearest_ready = false;
      pcl::Indices nn (1);
      std::vector<float> nn_sqr (1);
      voxel_labels.assign (voxels.size (), 0);
      for (std::size_t i = 0; i < valid.size (); ++i)
      {
        const PointT& point = valid[i];
        const auto found =
          voxel_of_key.find (key (grid.getGridCoordinates (point.x, point.y, point.z)));
        pcl::index_t voxel;
        if (found != voxel_of_key.end ())
          voxel = found->second;
        else
        {
          if (!nearest_ready)
          {
            nearest.setInputCloud (voxels.makeShared ());
            nearest_ready = true;
          }
          nearest.nearestKSearch (point, 1, nn, nn_sqr);
          voxel = nn[0];
        }
        const pcl::index_t pixel = pixel_of_valid[i];
        voxel_of_pixel[pixel] = voxel;
        if (pixel_labels[pixel] == kPixelFrontier)
          voxel_labels[voxel] = 1;
      }
    }
  } // namespace detail
} // namespace pcl_frontier

template <typename PointT>
bool
pcl_frontier::OrganizedGroundTruth<PointT>::downsample (double mpd, PointCloud& voxels,
                                                        std::vector<std::uint8_t>& voxel_labels,
                                                        pcl::Indices& voxel_of_pixel) const
{
  voxels.clear ();
  voxel_labels.clear ();
  voxel_of_pixel.clear ();
  if (!checkInput ("downsample"))
    return (false);
  if (!(mpd > 0.0) || !std::isfinite (mpd))
  {
    PCL_ERROR ("[pcl_frontier::OrganizedGroundTruth::downsample] Invalid minimal point distance "
               "MPD = %g m: it must be positive and finite.\n",
               mpd);
    return (false);
  }
  std::vector<std::uint8_t> pixel_labels;
  labelPixels (pixel_labels);

  // The valid pixels, densely.
  typename PointCloud::Ptr valid (new PointCloud);
  pcl::Indices pixel_of_valid;
  valid->reserve (input_->size ());
  for (std::size_t i = 0; i < input_->size (); ++i)
    if (pixel_labels[i] != kPixelNoReturn)
    {
      valid->push_back ((*input_)[i]);
      pixel_of_valid.push_back (static_cast<pcl::index_t> (i));
    }
  voxel_of_pixel.assign (input_->size (), -1);
  if (valid->empty ())
    return (true);

  pcl::VoxelGrid<PointT> grid;
  const float leaf = static_cast<float> (mpd);
  grid.setLeafSize (leaf, leaf, leaf);
  grid.setInputCloud (valid);
  grid.filter (voxels);

  detail::assignPixelsToVoxels (grid, voxels, *valid, pixel_of_valid, pixel_labels, voxel_labels,
                                voxel_of_pixel);
  return (true);
}

#define PCL_INSTANTIATE_OrganizedGroundTruth(T) \
  template class PCL_EXPORTS pcl_frontier::OrganizedGroundTruth<T>;
