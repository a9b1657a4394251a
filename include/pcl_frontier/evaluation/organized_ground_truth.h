/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file organized_ground_truth.h
 *  \brief OrganizedGroundTruth: the frontier ground truth that an organized depth scan carries by
 *  itself, per pixel and after downsampling with pcl::VoxelGrid (part of the pcl_frontier::sim
 *  library).
 */
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/types.h>

#include <cstdint>
#include <vector>

namespace pcl_frontier
{
  /** \brief What "depth" means for the occlusion test of OrganizedGroundTruth. */
  enum class OrganizedDepth
  {
    /** The z coordinate: a camera-frame depth image (Kinect, pinhole simulation). */
    Z,
    /** The distance from the origin: a range image (a lidar's rows of beams). */
    Range
  };

  /** \brief Pixel classes of OrganizedGroundTruth::labelPixels. */
  enum OrganizedPixelLabel : std::uint8_t
  {
    /** A valid pixel whose 8 neighbours are all valid and within the depth jump. */
    kPixelInterior = 0,
    /** A valid pixel at a frontier: a neighbour has no return, lies outside the image, or
      * differs in depth by more than the depth jump ratio times the pixel's own depth. */
    kPixelFrontier = 1,
    /** No return (a non-finite point). */
    kPixelNoReturn = 2
  };

  /** \brief OrganizedGroundTruth labels the pixels of an organized scan (width x height, row
    * major, NaN where the sensor got no return) with the ground truth the scan carries by itself:
    * a valid pixel is a true frontier when one of its 8 neighbours has no return, lies outside
    * the image, or differs in depth by more than 5 % (setDepthJumpRatio) of the pixel's own depth
    * (an occlusion: the surface behind it was never seen). Both sides of a depth jump are
    * frontiers: the occluding rim and the start of its shadow.
    *
    * downsample() reduces the scan with pcl::VoxelGrid at MPD (one centroid per occupied voxel)
    * and labels a voxel a true frontier when any of its pixels is.
    *
    * Bad input (no cloud, a cloud that is not organized, a ratio <= 0) prints a PCL_ERROR naming
    * the class and the value, and gives an empty result.
    * \ingroup evaluation
    * \beyondmethod{the project's own}
    */
  template <typename PointT>
  class OrganizedGroundTruth
  {
    public:
      using PointCloud = pcl::PointCloud<PointT>;
      using PointCloudConstPtr = typename PointCloud::ConstPtr;

      /** \brief Set the organized scan (height > 1, width x height points). */
      inline void
      setInputCloud (const PointCloudConstPtr& cloud)
      {
        input_ = cloud;
      }

      /** \brief Get the organized scan. */
      inline PointCloudConstPtr
      getInputCloud () const
      {
        return (input_);
      }

      /** \brief Set the depth jump ratio: neighbours whose depths differ by more than this
        * fraction of the pixel's own depth are an occlusion (dimensionless, default 0.05). */
      inline void
      setDepthJumpRatio (double ratio)
      {
        depth_jump_ratio_ = ratio;
      }

      /** \brief Get the depth jump ratio. */
      inline double
      getDepthJumpRatio () const
      {
        return (depth_jump_ratio_);
      }

      /** \brief Set what depth means: OrganizedDepth::Z (default) or OrganizedDepth::Range. */
      inline void
      setDepthMeasure (OrganizedDepth measure)
      {
        depth_measure_ = measure;
      }

      /** \brief Get what depth means. */
      inline OrganizedDepth
      getDepthMeasure () const
      {
        return (depth_measure_);
      }

      /** \brief Label every pixel (OrganizedPixelLabel), in the cloud's order; empty and false
        * on bad input. */
      bool
      labelPixels (std::vector<std::uint8_t>& labels) const;

      /** \brief The median 3D distance between horizontally or vertically adjacent valid pixels
        * that are not an occlusion (in metres): the scan's own resolution, from which the study
        * derives MPD. NaN (and a PCL_ERROR) on bad input or when no such pair exists. */
      double
      medianPixelSpacing () const;

      /** \brief Downsample the valid pixels with pcl::VoxelGrid at leaf size \a mpd (metres) and
        * carry the ground truth over.
        * \param[in] mpd the leaf size (MPD), in metres
        * \param[out] voxels the centroids, in pcl::VoxelGrid's order
        * \param[out] voxel_labels 1 where any pixel of the voxel is a frontier, else 0
        * \param[out] voxel_of_pixel for every pixel the index of its voxel, -1 for no return
        * \return false (outputs empty) on bad input or mpd <= 0
        */
      bool
      downsample (double mpd, PointCloud& voxels, std::vector<std::uint8_t>& voxel_labels,
                  pcl::Indices& voxel_of_pixel) const;

    protected:
      /** \brief Whether the input is set and organized; PCL_ERROR otherwise. */
      bool
      checkInput (const char* method) const;

      /** \brief The depth of a point in the chosen measure. */
      double
      depth (const PointT& point) const;

      /** \brief The organized scan. */
      PointCloudConstPtr input_;
      /** \brief Depth jump ratio (default 0.05). */
      double depth_jump_ratio_ = 0.05;
      /** \brief Depth measure (default Z). */
      OrganizedDepth depth_measure_ = OrganizedDepth::Z;
  };
} // namespace pcl_frontier

#ifdef PCL_NO_PRECOMPILE
#include <pcl_frontier/evaluation/impl/organized_ground_truth.hpp>
#endif
