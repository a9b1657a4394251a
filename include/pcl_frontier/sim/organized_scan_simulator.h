/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file organized_scan_simulator.h
 *  \brief OrganizedScanSimulator: organized depth images of a scene of axis-aligned boxes, cast
 *  from a pinhole camera with Kinect-like depth noise (part of the pcl_frontier::sim library).
 */
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace pcl_frontier
{
  /** \brief An axis-aligned box of the simulated scene, in the camera frame (metres). */
  struct SceneBox
  {
      /** \brief Lowest corner. */
      Eigen::Vector3f min_pt = Eigen::Vector3f::Zero ();
      /** \brief Highest corner. */
      Eigen::Vector3f max_pt = Eigen::Vector3f::Zero ();
  };

  /** \brief OrganizedScanSimulator casts one ray per pixel of a pinhole camera at the origin
    * (camera frame as a Kinect's: x right, y down, z forward = depth) into a scene of
    * axis-aligned boxes and returns the organized cloud (width x height, NaN where a ray hits
    * nothing within the maximal range), with Gaussian depth noise of standard deviation
    * noise_coefficient * z^2 along the ray (a Kinect's noise grows with the square of depth).
    * The default k = 0.0003 / m is a fifth of a Kinect's nominal depth error: most of that error
    * is the disparity's quantisation, correlated between adjacent pixels, whereas this noise is
    * white; at the nominal value adjacent pixels would lie farther apart than the real frames'
    * 2 mm median spacing shows.
    *
    * The same seed gives the same scan. tableScene() builds a random room corner with a table and
    * objects, the kind of scene the real Kinect frames show.
    */
  class OrganizedScanSimulator
  {
    public:
      /** \brief Set the image size in pixels (default 320 x 240). */
      inline void
      setImageSize (std::uint32_t width, std::uint32_t height)
      {
        width_ = width;
        height_ = height;
      }

      /** \brief Set the focal length in pixels (default 262.5: a Kinect's 525 at half size). */
      inline void
      setFocalLength (double focal)
      {
        focal_ = focal;
      }

      /** \brief Set the maximal range along z, in metres (default 6). */
      inline void
      setMaxDepth (double depth)
      {
        max_depth_ = depth;
      }

      /** \brief Set the depth noise coefficient k of sigma = k z^2, in 1/m (default 0.0003;
        * 0 for no noise). */
      inline void
      setNoiseCoefficient (double coefficient)
      {
        noise_coefficient_ = coefficient;
      }

      /** \brief Set the random seed of the noise (default 1). */
      inline void
      setSeed (std::uint32_t seed)
      {
        seed_ = seed;
      }

      /** \brief Set the scene's boxes (camera frame, metres). */
      inline void
      setScene (const std::vector<SceneBox>& boxes)
      {
        boxes_ = boxes;
      }

      /** \brief Get the scene's boxes. */
      inline const std::vector<SceneBox>&
      getScene () const
      {
        return (boxes_);
      }

      /** \brief A random table scene: a floor 1 m below the camera, a back wall 3 to 4.5 m away
        * that ends inside the view (beyond it no return), a table 1.3 to 2.2 m away with two to
        * four boxes on it and one box on the floor; the layout depends on \a seed only. */
      static std::vector<SceneBox>
      tableScene (std::uint32_t seed);

      /** \brief Cast the scan. An empty cloud and a PCL_ERROR when a parameter is invalid
        * (a zero image size, focal length or maximal depth <= 0, negative noise). */
      void
      scan (pcl::PointCloud<pcl::PointXYZ>& cloud) const;

    private:
      std::uint32_t width_ = 320, height_ = 240;
      double focal_ = 262.5;
      double max_depth_ = 6.0;
      double noise_coefficient_ = 0.0003;
      std::uint32_t seed_ = 1;
      std::vector<SceneBox> boxes_;
  };
} // namespace pcl_frontier
