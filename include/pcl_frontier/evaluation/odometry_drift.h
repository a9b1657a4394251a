/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file odometry_drift.h
 *  \brief OdometryDrift: the random walk by which a simulated robot's believed pose drifts from
 *  its true pose as it drives (part of the pcl_frontier::sim library).
 */
#pragma once

#include <Eigen/Geometry>

#include <cstdint>
#include <memory>

namespace pcl_frontier
{
  namespace sim_detail
  {
    class Random;
  } // namespace sim_detail

  /** \brief OdometryDrift holds the error of a robot's odometry, true pose = error () * believed
    * pose, as a random walk in the distance driven: every advance by d metres moves it by an
    * independent Gaussian translation of standard deviation sigma_t sqrt(d) on each axis and a
    * yaw of standard deviation sigma_r sqrt(d) about the robot's true position. The walk is the
    * same for a seed whatever the platform (mt19937). AutonomousExploration and the simulated ROS
    * robot (pcl_frontier_sim_robot) share it.
    * \code
    * pcl_frontier::OdometryDrift drift (seed, 0.01, 0.1);   // 1 cm and 0.1 deg per sqrt metre
    * drift.advance (step, drift.error () * believed_position);
    * const Eigen::Affine3f truth = drift.error () * believed_pose;
    * \endcode
    * \ingroup evaluation
    * \beyondmethod{the project's own}
    */
  class OdometryDrift
  {
    public:
      /** \brief No drift until advanced: seed \a seed, \a sigma_t metres and \a sigma_r_deg
        * degrees (yaw) per square root of a metre driven (0 and 0: no drift at all). */
      OdometryDrift (std::uint32_t seed, double sigma_t, double sigma_r_deg);

      /** \brief Copies the walk's state: both continue alike. */
      OdometryDrift (const OdometryDrift& other);

      /** \brief Copies the walk's state. */
      OdometryDrift&
      operator= (const OdometryDrift& other);

      ~OdometryDrift ();

      /** \brief Drive \a metres more with the robot truly at \a true_position before the step:
        * adds one step of the walk (nothing when both sigmas are 0 or \a metres is not > 0). */
      void
      advance (double metres, const Eigen::Vector3f& true_position);

      /** \brief The error so far: true pose = error () * believed pose (identity at the start). */
      inline const Eigen::Affine3f&
      error () const
      {
        return (error_);
      }

    private:
      std::unique_ptr<sim_detail::Random> random_;
      double sigma_t_, sigma_r_;
      Eigen::Affine3f error_ = Eigen::Affine3f::Identity ();
  };
} // namespace pcl_frontier
