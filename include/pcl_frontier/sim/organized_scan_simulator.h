/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file organized_scan_simulator.h
 *  \brief OrganizedScanSimulator: organized depth images of a scene of axis-aligned boxes and
 *  vertical cylinders, cast from a pinhole camera through a DepthSensorModel (part of the
 *  pcl_frontier::sim library).
 */
#pragma once

#include <pcl_frontier/sim/depth_sensor_model.h>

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
      /** \brief Diffuse reflectance, 0 (black) to 1 (white) (default 0.5); below the sensor's
        * DepthSensorModel::min_albedo no return. */
      float albedo = 0.5f;
  };

  /** \brief A solid cylinder of the simulated scene with a vertical axis (along y, which points
    * down in the camera frame), in metres. */
  struct SceneCylinder
  {
      /** \brief x of the axis. */
      float x = 0.0f;
      /** \brief z of the axis. */
      float z = 0.0f;
      /** \brief Radius (> 0). */
      float radius = 0.0f;
      /** \brief Top of the cylinder (smaller y). */
      float y_min = 0.0f;
      /** \brief Bottom of the cylinder (larger y). */
      float y_max = 0.0f;
      /** \brief Diffuse reflectance, 0 to 1 (default 0.5), as SceneBox::albedo. */
      float albedo = 0.5f;
  };

  /** \brief What OrganizedScanSimulator casts against: boxes and vertical cylinders. */
  struct OrganizedScene
  {
      /** \brief Axis-aligned boxes. */
      std::vector<SceneBox> boxes;
      /** \brief Vertical cylinders. */
      std::vector<SceneCylinder> cylinders;
      /** \brief The camera looks down by this angle, in degrees (default 0: along +z); the scene
        * is given level (y down) and the scan comes out in the camera's own frame. */
      float camera_pitch_deg = 0.0f;
  };

  /** \brief OrganizedScanSimulator casts one ray per pixel of a pinhole camera at the origin
    * (camera frame as a Kinect's: x right, y down, z forward = depth) into a scene of
    * axis-aligned boxes and vertical cylinders and returns the organized cloud (width x height,
    * NaN where there is no return). What a return is depends on the DepthSensorModel
    * (setSensorModel). The default, DepthSensorType::Ideal, is the simulator's original model:
    * NaN only where a ray hits nothing within the maximal range, and Gaussian depth noise of
    * standard deviation noise_coefficient * z^2 along the ray (a Kinect's noise grows with the
    * square of depth).
    * The default k = 0.0003 / m is a fifth of a Kinect's nominal depth error: most of that error
    * is the disparity's quantisation, correlated between adjacent pixels, whereas this noise is
    * white; at the nominal value adjacent pixels would lie farther apart than the real frames'
    * 2 mm median spacing shows.
    *
    * The StructuredLight and TimeOfFlight models add quantisation, flying pixels and missing
    * returns; their random draws are hashed from the seed and the pixel, so the same seed gives
    * the same scan, and one effect switched off leaves the others' draws unchanged.
    *
    * The same seed gives the same scan. tableScene() builds a random room corner with a table and
    * objects, the kind of scene the real Kinect frames show.
    * \ingroup sim
    * \beyondmethod{the project's own}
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

      /** \brief Set the maximal range along z, in metres (default 6); the same as the sensor
        * model's DepthSensorModel::max_depth. */
      inline void
      setMaxDepth (double depth)
      {
        model_.max_depth = depth;
      }

      /** \brief Set the depth sensor model (default: DepthSensorType::Ideal, range 6 m). */
      inline void
      setSensorModel (const DepthSensorModel& model)
      {
        model_ = model;
      }

      /** \brief Get the depth sensor model. */
      inline const DepthSensorModel&
      getSensorModel () const
      {
        return (model_);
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

      /** \brief Set the scene to these boxes and no cylinder (camera frame, metres). */
      inline void
      setScene (const std::vector<SceneBox>& boxes)
      {
        scene_.boxes = boxes;
        scene_.cylinders.clear ();
      }

      /** \brief Set the scene (camera frame, metres), e.g. from SceneGenerator. */
      inline void
      setScene (const OrganizedScene& scene)
      {
        scene_ = scene;
      }

      /** \brief Get the scene's boxes. */
      inline const std::vector<SceneBox>&
      getScene () const
      {
        return (scene_.boxes);
      }

      /** \brief Get the scene's cylinders. */
      inline const std::vector<SceneCylinder>&
      getCylinders () const
      {
        return (scene_.cylinders);
      }

      /** \brief A random table scene: a floor 1 m below the camera, a back wall 3 to 4.5 m away
        * that ends inside the view (beyond it no return), a table 1.3 to 2.2 m away with two to
        * four boxes on it and one box on the floor; the layout depends on \a seed only. */
      static std::vector<SceneBox>
      tableScene (std::uint32_t seed);

      /** \brief Cast the scan. An empty cloud and a PCL_ERROR when a parameter is invalid
        * (a zero image size, focal length or maximal depth <= 0, negative noise, a sensor model
        * that is not DepthSensorModel::valid). */
      void
      scan (pcl::PointCloud<pcl::PointXYZ>& cloud) const;

    private:
      /** The original model: a return wherever a ray hits within the range, white z^2 noise. */
      void
      scanIdeal (pcl::PointCloud<pcl::PointXYZ>& cloud) const;

      /** The StructuredLight and TimeOfFlight models. */
      void
      scanSensor (pcl::PointCloud<pcl::PointXYZ>& cloud) const;

      /** The measured depth of a true depth \a z at pixel \a pixel; NaN for no return. */
      float
      measure (float z, std::uint64_t pixel) const;

      std::uint32_t width_ = 320, height_ = 240;
      double focal_ = 262.5;
      double noise_coefficient_ = 0.0003;
      std::uint32_t seed_ = 1;
      DepthSensorModel model_;
      OrganizedScene scene_;
  };
} // namespace pcl_frontier
