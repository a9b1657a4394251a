/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/evaluation/odometry_drift.h>

#include "../sim/sim_random.h"

#include <cmath>

namespace pcl_frontier
{
  OdometryDrift::OdometryDrift (std::uint32_t seed, double sigma_t, double sigma_r_deg)
    : random_ (new sim_detail::Random (seed)), sigma_t_ (sigma_t),
      sigma_r_ (sigma_r_deg * M_PI / 180.0)
  {
  }

  OdometryDrift::OdometryDrift (const OdometryDrift& other)
    : random_ (new sim_detail::Random (*other.random_)), sigma_t_ (other.sigma_t_),
      sigma_r_ (other.sigma_r_), error_ (other.error_)
  {
  }

  OdometryDrift&
  OdometryDrift::operator= (const OdometryDrift& other)
  {
    if (this != &other)
    {
      *random_ = *other.random_;
      sigma_t_ = other.sigma_t_;
      sigma_r_ = other.sigma_r_;
      error_ = other.error_;
    }
    return (*this);
  }

  OdometryDrift::~OdometryDrift () = default;

  void
  OdometryDrift::advance (double metres, const Eigen::Vector3f& true_position)
  {
    if ((sigma_t_ <= 0.0 && sigma_r_ <= 0.0) || !(metres > 0.0))
      return;
    const double s = std::sqrt (metres);
    Eigen::Vector3f t;
    for (int k = 0; k < 3; ++k)
      t[k] = static_cast<float> (sigma_t_ * s * random_->normal ());
    const auto yaw = static_cast<float> (sigma_r_ * s * random_->normal ());
    Eigen::Affine3f step = Eigen::Affine3f::Identity ();
    step.translate (true_position + t);
    step.rotate (Eigen::AngleAxisf (yaw, Eigen::Vector3f::UnitZ ()));
    step.translate (-true_position);
    error_ = step * error_;
  }
} // namespace pcl_frontier
