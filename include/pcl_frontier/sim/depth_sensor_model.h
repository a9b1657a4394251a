/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file depth_sensor_model.h
 *  \brief DepthSensorModel: how OrganizedScanSimulator turns a ray's true depth into a
 *  measurement or a missing return (part of the pcl_frontier::sim library).
 */
#pragma once

#include <string>

namespace pcl_frontier
{
  /** \brief The kinds of depth sensor OrganizedScanSimulator models. */
  enum class DepthSensorType
  {
    /** White Gaussian depth noise sigma = k z^2 and a maximal range, nothing else: the
      * simulator's original model (OrganizedScanSimulator::setNoiseCoefficient gives k). */
    Ideal,
    /** Structured light or stereo (Kinect-type): depth from a quantised, noisy disparity, so
      * both the depth step and the noise grow with depth squared; flying pixels at depth jumps;
      * no return on oblique and dark surfaces, nearer than the minimal or beyond the maximal
      * range. */
    StructuredLight,
    /** Time of flight or lidar: depth noise sigma = a + b z, flying pixels at depth jumps, few
      * missing returns. */
    TimeOfFlight
  };

  /** \brief DepthSensorModel holds the parameters of one depth sensor for
    * OrganizedScanSimulator; which of them apply depends on \a type (see each member). Depths
    * are along the optical axis (z), in metres. The defaults are the Ideal model with the
    * simulator's original 6 m range; kinect() and timeOfFlight() give the two realistic
    * presets.
    */
  struct DepthSensorModel
  {
      /** \brief The kind of sensor (default Ideal). */
      DepthSensorType type = DepthSensorType::Ideal;
      /** \brief Nearest depth that returns, in metres (default 0; every model). */
      double min_depth = 0.0;
      /** \brief Farthest depth that returns, in metres (default 6; every model). */
      double max_depth = 6.0;
      /** \brief Largest angle between the ray and the surface normal that still returns, in
        * degrees (default 90: no limit; StructuredLight and TimeOfFlight). */
      double max_incidence_deg = 90.0;
      /** \brief Surfaces of a lower albedo (SceneBox::albedo, 0 to 1) give no return (default
        * 0: none missing; StructuredLight and TimeOfFlight). */
      double min_albedo = 0.0;
      /** \brief Probability that any return is missing at random, 0 to 1 (default 0;
        * StructuredLight and TimeOfFlight). */
      double dropout_probability = 0.0;
      /** \brief Focal length of the sensor's own disparity image, in pixels, independent of the
        * simulated image's size (default 575, a Kinect's IR camera; StructuredLight). */
      double disparity_focal = 575.0;
      /** \brief Baseline between projector and camera, in metres (default 0.075;
        * StructuredLight). */
      double baseline = 0.075;
      /** \brief Disparity quantisation step, in pixels (default 0.125, a Kinect's 1/8 pixel; 0:
        * none). The depth step at depth z is z^2 step / (disparity_focal baseline);
        * StructuredLight. */
      double disparity_step = 0.125;
      /** \brief Standard deviation of the Gaussian disparity noise, in pixels (default 0.015;
        * StructuredLight): depth noise z^2 sigma / (disparity_focal baseline). */
      double disparity_noise = 0.015;
      /** \brief Standard deviation of a Gaussian depth noise independent of depth, in metres
        * (default 0: none; StructuredLight). It enters the disparity before its rounding (as
        * noise_floor disparity_focal baseline / z^2 px), so depths stay on the disparity levels
        * and, to first order, sigma_z = sqrt (noise_floor^2 + (z^2 disparity_noise /
        * (disparity_focal baseline))^2). */
      double noise_floor = 0.0;
      /** \brief The measured depth is rounded to a multiple of this, in metres (default 0: not
        * rounded; StructuredLight and TimeOfFlight): a driver's integer millimetres. */
      double depth_resolution = 0.0;
      /** \brief Constant part a of the depth noise sigma = a + b z, in metres (default 0.005;
        * TimeOfFlight). */
      double noise_constant = 0.005;
      /** \brief Linear part b of the depth noise sigma = a + b z, per metre of depth, i.e.
        * dimensionless (default 0.002; TimeOfFlight). */
      double noise_linear = 0.002;
      /** \brief A pixel is at a depth jump when a 4-neighbour's true depth differs from its own
        * by more than this fraction of its own depth (default 0.05; StructuredLight and
        * TimeOfFlight). */
      double flying_jump = 0.05;
      /** \brief Probability that a pixel at a depth jump becomes a flying pixel, 0 to 1, whose
        * depth is mixed uniformly between its own and the neighbour's across the jump (default
        * 0; StructuredLight and TimeOfFlight). */
      double flying_probability = 0.0;

      /** \brief Cast a shadow from a projector \a baseline metres along -x from the camera: a
        * point the projector cannot see gives no return (default false; StructuredLight). */
      bool projector_shadow = false;
      /** \brief Share of the image's width without returns on the left, 0 to 0.5 (default 0;
        * every model but Ideal): the margin a depth image registered onto a colour camera loses. */
      double margin_left = 0.0;
      /** \brief The same on the right, share of the width (default 0). */
      double margin_right = 0.0;
      /** \brief The same at the top, share of the height (default 0). */
      double margin_top = 0.0;
      /** \brief The same at the bottom, share of the height (default 0). */
      double margin_bottom = 0.0;

      /** \brief A Kinect-type structured-light sensor: 0.5 to 6 m, 1/8 px disparity steps on a
        * 575 px focal length and a 7.5 cm baseline, disparity noise 0.042 px and a 0.4 mm noise
        * floor (both fitted to frame a's depth noise), depths in whole millimetres, projector shadows, no return beyond 80 degrees of incidence or below
        * albedo 0.08, 0.01 % random dropout, no flying pixels (the development frames show
        * none; set flying_probability for a raw stereo sensor), and the registered margins of
        * the development frames (left 1.4 %, right 5.2 %, top 3.3 %, bottom 1.7 %). */
      static DepthSensorModel
      kinect ();

      /** \brief A time-of-flight camera: 0.2 to 6 m, noise 5 mm + 0.2 % of depth, no return
        * beyond 85 degrees or below albedo 0.02, 0.01 % dropout, 50 % flying pixels at jumps, no
        * margins. */
      static DepthSensorModel
      timeOfFlight ();

      /** \brief True when every parameter is in its range (depths 0 <= min < max, angles in
        * (0, 90], probabilities in [0, 1], focal and baseline > 0, steps and noises >= 0). */
      bool
      valid () const;
  };

  /** \brief Lower-case name of a sensor type: ideal, kinect (StructuredLight), tof. */
  std::string
  depthSensorName (DepthSensorType type);

  /** \brief The preset of a sensor name (ideal: the default model, kinect, tof); false when it
    * names no sensor. */
  bool
  parseDepthSensor (const std::string& name, DepthSensorModel& model);
} // namespace pcl_frontier
