/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file scan_registration.h
 *  \brief ScanRegistration: aligns a scan to the map points near it (PCL's registration
 *  module) before PointCloudMap inserts it, and carries the correction of the odometry forward.
 */
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstddef>
#include <limits>

namespace pcl_frontier
{
  /** \brief The PCL registration that ScanRegistration runs. */
  enum class RegistrationMethod
  {
    /** \brief pcl::GeneralizedIterativeClosestPoint (plane to plane; the default). */
    GeneralizedIcp,
    /** \brief pcl::NormalDistributionsTransform (point to the target's voxel Gaussians). */
    Ndt,
    /** \brief pcl::IterativeClosestPoint (point to point). */
    Icp
  };

  /** \brief What one ScanRegistration::align() did. Poses map sensor coordinates to the map
    * frame. */
  struct RegistrationResult
  {
      /** \brief An alignment ran: the scan and the map near it had enough points. */
      bool attempted = false;
      /** \brief The registration converged: its step fell below 0.1 mm (and for GICP its
        * rotation below PCL's rotation epsilon) before the iteration cap. */
      bool converged = false;
      /** \brief The alignment was used: it converged within the translation and rotation
        * bounds. */
      bool accepted = false;
      /** \brief The odometry pose given to align(). */
      Eigen::Affine3f odometry_pose = Eigen::Affine3f::Identity ();
      /** \brief The odometry pose moved by the correction of the earlier scans: where the
        * alignment starts, and the pose a scan without an accepted alignment is inserted at. */
      Eigen::Affine3f initial_pose = Eigen::Affine3f::Identity ();
      /** \brief The pose to insert the scan at: the aligned pose when accepted, otherwise
        * initial_pose. */
      Eigen::Affine3f pose = Eigen::Affine3f::Identity ();
      /** \brief How far the alignment moved the sensor from initial_pose, in metres. */
      double translation = 0.0;
      /** \brief How far it turned the sensor from initial_pose, in degrees. */
      double rotation_deg = 0.0;
      /** \brief The registration's fitness score (mean squared distance of the correspondences
        * within the correspondence distance, m^2; for NDT its own score). */
      double fitness = 0.0;
      /** \brief Iterations the registration ran. */
      int iterations = 0;
      /** \brief Scan points after the registration's voxel grid, and map points near the scan
        * (after theirs). */
      std::size_t source_points = 0, target_points = 0;
  };

  /** \brief ScanRegistration aligns each scan to the map before it is inserted: starting from
    * the odometry pose moved by the correction found so far (map -> odom), one of PCL's
    * registrations (RegistrationMethod) aligns the scan, thinned by a pcl::VoxelGrid of
    * setSourceLeaf(), to the map points within the scan's bounding box at that pose, enlarged by
    * the translation bound and the correspondence distance (thinned by a grid of
    * setTargetLeaf()), in at most setMaximumIterations() iterations. An alignment that does not
    * converge, or moves the sensor by more than setMaxTranslation() or turns it by more than
    * setMaxRotation(), is rejected: the scan is inserted at the initial pose and the correction
    * stays. An accepted alignment sets the correction to aligned pose * odometry pose^-1, so that
    * the next scan starts from where this one was found, however the odometry drifts.
    *
    * A run is deterministic and single-threaded (PCL 1.13's registrations have no OpenMP):
    * the result is the same for every thread count of the map.
    * \code
    * pcl_frontier::PointCloudMap<pcl::PointXYZ> map;
    * map.setScanRegistration (true);
    * map.insert (*scan, odometry_pose);                    // aligned, then inserted
    * if (!map.getLastRegistration ().accepted) ...         // inserted at the initial pose
    * \endcode
    * \ingroup mapping
    * \beyondmethod{the method's source asks for "some form of a point matching algorithm" in
    * mapping}
    */
  class ScanRegistration
  {
    public:
      using Cloud = pcl::PointCloud<pcl::PointXYZ>;

      /** \brief Set the registration (default RegistrationMethod::GeneralizedIcp). */
      inline void
      setMethod (RegistrationMethod method)
      {
        method_ = method;
      }

      /** \brief The registration. */
      inline RegistrationMethod
      getMethod () const
      {
        return (method_);
      }

      /** \brief Set the largest number of registration iterations per scan (default 30; >= 1);
        * an alignment still moving after them has not converged and is rejected. */
      void
      setMaximumIterations (int iterations);

      /** \brief The largest number of iterations per scan. */
      inline int
      getMaximumIterations () const
      {
        return (max_iterations_);
      }

      /** \brief Set the correspondence distance of GICP and ICP, in metres (default 1; > 0); a
        * scan point farther than that from the map has no correspondence. */
      void
      setMaxCorrespondenceDistance (double distance);

      /** \brief The correspondence distance, in metres. */
      inline double
      getMaxCorrespondenceDistance () const
      {
        return (max_correspondence_distance_);
      }

      /** \brief Set the translation bound, in metres (default 0.5; > 0): an alignment that moves
        * the sensor farther from its initial pose is rejected. */
      void
      setMaxTranslation (double metres);

      /** \brief The translation bound, in metres. */
      inline double
      getMaxTranslation () const
      {
        return (max_translation_);
      }

      /** \brief Set the rotation bound, in degrees (default 5; > 0): an alignment that turns the
        * sensor more from its initial pose is rejected. */
      void
      setMaxRotation (double degrees);

      /** \brief The rotation bound, in degrees. */
      inline double
      getMaxRotation () const
      {
        return (max_rotation_deg_);
      }

      /** \brief Set the leaf of the pcl::VoxelGrid that thins the scan for the alignment, in
        * metres (default 0.25; > 0). The scan is inserted whole. */
      void
      setSourceLeaf (double leaf);

      /** \brief The scan's leaf, in metres. */
      inline double
      getSourceLeaf () const
      {
        return (source_leaf_);
      }

      /** \brief Set the leaf of the pcl::VoxelGrid that thins the map points near the scan, in
        * metres (default 0.25; > 0); for NDT, the size of its voxels is four times that. */
      void
      setTargetLeaf (double leaf);

      /** \brief The map's leaf, in metres. */
      inline double
      getTargetLeaf () const
      {
        return (target_leaf_);
      }

      /** \brief Set the fewest scan and map points (after thinning) an alignment needs (default
        * 50; >= 3); with fewer, nothing is aligned and the scan goes in at the initial pose. */
      void
      setMinPoints (std::size_t points);

      /** \brief The fewest points an alignment needs. */
      inline std::size_t
      getMinPoints () const
      {
        return (min_points_);
      }

      /** \brief Align \a scan (sensor frame) taken at \a odometry_pose to \a map (map frame).
        * Non-finite points of either are skipped; a non-finite pose aligns nothing. */
      template <typename PointT>
      RegistrationResult
      align (const pcl::PointCloud<PointT>& scan, const Eigen::Affine3f& odometry_pose,
             const pcl::PointCloud<PointT>& map);

      /** \brief The correction of the odometry (map -> odom): identity until an alignment is
        * accepted. */
      inline const Eigen::Affine3f&
      getCorrection () const
      {
        return (correction_);
      }

      /** \brief Alignments accepted since the last reset(). */
      inline std::size_t
      getAcceptedCount () const
      {
        return (accepted_);
      }

      /** \brief Alignments rejected (not converged or beyond a bound) since the last reset(). */
      inline std::size_t
      getRejectedCount () const
      {
        return (rejected_);
      }

      /** \brief Forget the correction and the counts (the parameters stay). */
      void
      reset ();

    private:
      /** \brief Align \a source (sensor frame, finite points) to the map points of \a near (map
        * frame) from \a result.initial_pose; fills the rest of \a result and updates the
        * correction and the counts. */
      void
      alignPoints (const Cloud::Ptr& source, const Cloud::Ptr& near, RegistrationResult& result);

      /** \brief Run the chosen registration from \a guess (its fitness and iterations into
        * \a result); false when it did not converge within the iteration cap. */
      bool
      runRegistration (const Cloud::Ptr& source, const Cloud::Ptr& target,
                       const Eigen::Matrix4f& guess, Eigen::Matrix4f& aligned,
                       RegistrationResult& result) const;

      RegistrationMethod method_ = RegistrationMethod::GeneralizedIcp;
      int max_iterations_ = 30;
      double max_correspondence_distance_ = 1.0;
      double max_translation_ = 0.5;
      double max_rotation_deg_ = 5.0;
      double source_leaf_ = 0.25;
      double target_leaf_ = 0.25;
      std::size_t min_points_ = 50;
      Eigen::Affine3f correction_ = Eigen::Affine3f::Identity ();
      std::size_t accepted_ = 0;
      std::size_t rejected_ = 0;
  };

  template <typename PointT>
  RegistrationResult
  ScanRegistration::align (const pcl::PointCloud<PointT>& scan,
                           const Eigen::Affine3f& odometry_pose, const pcl::PointCloud<PointT>& map)
  {
    RegistrationResult result;
    result.odometry_pose = odometry_pose;
    result.initial_pose = correction_ * odometry_pose;
    result.pose = result.initial_pose;
    if (!odometry_pose.matrix ().allFinite () || scan.empty () || map.empty ())
      return (result);
    Cloud::Ptr source (new Cloud);
    source->reserve (scan.size ());
    Eigen::Vector3f low = Eigen::Vector3f::Constant (std::numeric_limits<float>::max ());
    Eigen::Vector3f high = -low;
    for (const auto& p : scan)
      if (std::isfinite (p.x) && std::isfinite (p.y) && std::isfinite (p.z))
      {
        source->push_back (pcl::PointXYZ (p.x, p.y, p.z));
        const Eigen::Vector3f w = result.initial_pose * Eigen::Vector3f (p.x, p.y, p.z);
        low = low.cwiseMin (w);
        high = high.cwiseMax (w);
      }
    if (source->empty ())
      return (result);
    // The map points that an aligned scan point can correspond to.
    const auto margin = static_cast<float> (max_translation_ + max_correspondence_distance_);
    low -= Eigen::Vector3f::Constant (margin);
    high += Eigen::Vector3f::Constant (margin);
    Cloud::Ptr near (new Cloud);
    for (const auto& p : map)
      if (p.x >= low.x () && p.x <= high.x () && p.y >= low.y () && p.y <= high.y () &&
          p.z >= low.z () && p.z <= high.z ())
        near->push_back (pcl::PointXYZ (p.x, p.y, p.z));
    alignPoints (source, near, result);
    return (result);
  }
} // namespace pcl_frontier
