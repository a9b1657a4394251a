/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/mapping/scan_registration.h>

#include <pcl/console/print.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/registration/gicp.h>
#include <pcl/registration/icp.h>
#include <pcl/registration/ndt.h>

#include <algorithm>
#include <cmath>

namespace pcl_frontier
{
  namespace
  {
    /** \a cloud thinned by a pcl::VoxelGrid of \a leaf metres. */
    ScanRegistration::Cloud::Ptr
    thin (const ScanRegistration::Cloud::Ptr& cloud, double leaf)
    {
      ScanRegistration::Cloud::Ptr out (new ScanRegistration::Cloud);
      pcl::VoxelGrid<pcl::PointXYZ> grid;
      const auto l = static_cast<float> (leaf);
      grid.setLeafSize (l, l, l);
      grid.setInputCloud (cloud);
      grid.filter (*out);
      return (out);
    }

    /** A PCL registration that also says how many iterations its last align() ran: PCL 1.13
      * reports convergence when the iteration cap stops it, too. */
    template <typename Registration>
    struct Counted : Registration
    {
        int
        iterations () const
        {
          return (this->nr_iterations_);
        }
    };

    bool
    positiveFinite (double value, const char* name, const char* unit)
    {
      if (value > 0.0 && std::isfinite (value))
        return (true);
      PCL_ERROR ("[pcl_frontier::ScanRegistration] Invalid %s %g %s: it must be positive and "
                 "finite; unchanged.\n",
                 name, value, unit);
      return (false);
    }
  } // namespace

  void
  ScanRegistration::setMaximumIterations (int iterations)
  {
    if (iterations < 1)
    {
      PCL_ERROR ("[pcl_frontier::ScanRegistration] Invalid maximum iterations %d: it must be "
                 ">= 1; unchanged.\n",
                 iterations);
      return;
    }
    max_iterations_ = iterations;
  }

  void
  ScanRegistration::setMaxCorrespondenceDistance (double distance)
  {
    if (positiveFinite (distance, "correspondence distance", "m"))
      max_correspondence_distance_ = distance;
  }

  void
  ScanRegistration::setMaxTranslation (double metres)
  {
    if (positiveFinite (metres, "translation bound", "m"))
      max_translation_ = metres;
  }

  void
  ScanRegistration::setMaxRotation (double degrees)
  {
    if (positiveFinite (degrees, "rotation bound", "deg"))
      max_rotation_deg_ = degrees;
  }

  void
  ScanRegistration::setSourceLeaf (double leaf)
  {
    if (positiveFinite (leaf, "scan leaf", "m"))
      source_leaf_ = leaf;
  }

  void
  ScanRegistration::setTargetLeaf (double leaf)
  {
    if (positiveFinite (leaf, "map leaf", "m"))
      target_leaf_ = leaf;
  }

  void
  ScanRegistration::setMinPoints (std::size_t points)
  {
    if (points < 3)
    {
      PCL_ERROR ("[pcl_frontier::ScanRegistration] Invalid minimum of %zu points: it must be "
                 ">= 3; unchanged.\n",
                 points);
      return;
    }
    min_points_ = points;
  }

  void
  ScanRegistration::reset ()
  {
    correction_ = Eigen::Affine3f::Identity ();
    accepted_ = 0;
    rejected_ = 0;
  }

  bool
  ScanRegistration::runRegistration (const Cloud::Ptr& source, const Cloud::Ptr& target,
                                     const Eigen::Matrix4f& guess, Eigen::Matrix4f& aligned,
                                     RegistrationResult& result) const
  {
    Cloud output;
    // Converged: stopped by its own step criterion before the iteration cap.
    auto run = [&] (auto& registration, double epsilon)
    {
      registration.setInputSource (source);
      registration.setInputTarget (target);
      registration.setMaximumIterations (max_iterations_);
      registration.setMaxCorrespondenceDistance (max_correspondence_distance_);
      registration.setTransformationEpsilon (epsilon);
      registration.align (output, guess);
      aligned = registration.getFinalTransformation ();
      result.fitness = registration.getFitnessScore (max_correspondence_distance_);
      result.iterations = registration.iterations ();
      return (registration.hasConverged () && result.iterations < max_iterations_);
    };
    // A step below 0.1 mm ends the iterations (ICP's epsilon is a squared distance).
    switch (method_)
    {
      case RegistrationMethod::Ndt:
      {
        Counted<pcl::NormalDistributionsTransform<pcl::PointXYZ, pcl::PointXYZ> > ndt;
        ndt.setResolution (static_cast<float> (4.0 * target_leaf_));
        ndt.setStepSize (0.1);
        return (run (ndt, 1e-4));
      }
      case RegistrationMethod::Icp:
      {
        Counted<pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> > icp;
        return (run (icp, 1e-8));
      }
      case RegistrationMethod::GeneralizedIcp:
      default:
      {
        Counted<pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> > gicp;
        return (run (gicp, 1e-4));
      }
    }
  }

  void
  ScanRegistration::alignPoints (const Cloud::Ptr& source, const Cloud::Ptr& near,
                                 RegistrationResult& result)
  {
    const Cloud::Ptr thinned_source = thin (source, source_leaf_);
    const Cloud::Ptr target = near->empty () ? near : thin (near, target_leaf_);
    result.source_points = thinned_source->size ();
    result.target_points = target->size ();
    if (thinned_source->size () < min_points_ || target->size () < min_points_)
      return;
    result.attempted = true;
    Eigen::Matrix4f aligned = result.initial_pose.matrix ();
    result.converged =
      runRegistration (thinned_source, target, result.initial_pose.matrix (), aligned, result) &&
      aligned.allFinite ();
    if (result.converged)
    {
      // The move from the initial pose, in the map frame.
      const Eigen::Affine3f moved (aligned * result.initial_pose.inverse ().matrix ());
      const Eigen::Vector3f sensor = result.initial_pose.translation ();
      result.translation = static_cast<double> ((moved * sensor - sensor).norm ());
      const float cos_angle = std::clamp (0.5f * (moved.linear ().trace () - 1.0f), -1.0f, 1.0f);
      result.rotation_deg = static_cast<double> (std::acos (cos_angle)) * 180.0 / M_PI;
    }
    result.accepted = result.converged && result.translation <= max_translation_ &&
                      result.rotation_deg <= max_rotation_deg_;
    if (!result.accepted)
    {
      ++rejected_;
      return;
    }
    ++accepted_;
    result.pose = Eigen::Affine3f (aligned);
    correction_ = result.pose * result.odometry_pose.inverse ();
  }
} // namespace pcl_frontier
