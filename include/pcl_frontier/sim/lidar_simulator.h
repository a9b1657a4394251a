/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file lidar_simulator.h
 *  \brief LidarSimulator: a spinning multi-beam lidar cast against a World through a
 *  TriangleBvh (part of the pcl_frontier::sim library).
 */
#pragma once

#include <pcl_frontier/sim/triangle_bvh.h>
#include <pcl_frontier/sim/world.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>

#include <cstdint>
#include <string>

namespace pcl_frontier
{
  /** \brief The beams of a spinning lidar: \a rings elevations spread evenly over
    * [min_elevation, max_elevation] times \a columns azimuths spread evenly over 360 degrees. */
  struct BeamPattern
  {
      /** \brief Number of beams in elevation (default 64). */
      int rings = 64;
      /** \brief Number of azimuth steps per turn (default 1024). */
      int columns = 1024;
      /** \brief Lowest beam elevation, in degrees (default -22.5). */
      double min_elevation_deg = -22.5;
      /** \brief Highest beam elevation, in degrees (default 22.5). */
      double max_elevation_deg = 22.5;
      /** \brief Shortest range that returns, in metres (default 0.3). */
      double min_range = 0.3;
      /** \brief Longest range that returns, in metres (default 30). */
      double max_range = 30.0;

      /** \brief An Ouster OS1-64 like pattern: 64 x 1024 beams over +-22.5 deg, 30 m (default). */
      static BeamPattern
      os1_64 ();

      /** \brief A Velodyne VLP-16 like pattern: 16 x 1800 beams over +-15 deg, 100 m. */
      static BeamPattern
      vlp16 ();

      /** \brief Pattern by name: "os1-64" or "vlp-16"; false when the name is unknown. */
      static bool
      fromName (const std::string& name, BeamPattern& pattern);

      /** \brief Number of beams per scan, rings x columns. */
      inline int
      beams () const
      {
        return (rings * columns);
      }
  };

  /** \brief LidarSimulator casts the beams of a BeamPattern from a sensor pose into a World and
    * returns the hits as a pcl::PointCloud in the sensor frame (x forward, z up), with Gaussian
    * noise along each beam. The world's moving objects (World::moving) are seen too, where they
    * stand at the time set by setTime(): a beam returns the nearer of the static mesh's hit and
    * theirs. Beams that hit nothing within range give no point (the cloud is
    * dense, not organized).
    *
    * The noise of beam b in the n-th scan depends only on (seed, n, b), so a scan is the same for
    * every thread count. \code
    * pcl_frontier::LidarSimulator lidar;
    * lidar.setWorld (world);                     // builds the BVH
    * pcl::PointCloud<pcl::PointXYZ> scan;
    * lidar.scan (pose, scan);                    // pose: sensor to world
    * \endcode
    * \ingroup sim
    * \beyondmethod{the project's own}
    */
  class LidarSimulator
  {
    public:
      /** \brief Set the world to scan, build its BVH, take its moving objects and restart the
        * noise streams (the next scan uses stream 0). */
      void
      setWorld (const World& world);

      /** \brief Set the beam pattern (default BeamPattern::os1_64 ()). */
      inline void
      setBeamPattern (const BeamPattern& pattern)
      {
        pattern_ = pattern;
      }

      /** \brief Get the beam pattern. */
      inline const BeamPattern&
      getBeamPattern () const
      {
        return (pattern_);
      }

      /** \brief Set the standard deviation of the Gaussian range noise, in metres (default
        * 0.02, an OS1's order of magnitude; 0 for exact ranges). */
      inline void
      setRangeNoiseStdDev (double sigma)
      {
        range_noise_ = sigma;
      }

      /** \brief Get the range noise standard deviation, in metres. */
      inline double
      getRangeNoiseStdDev () const
      {
        return (range_noise_);
      }

      /** \brief Set the noise seed (default 1). */
      inline void
      setSeed (std::uint32_t seed)
      {
        seed_ = seed;
      }

      /** \brief Set the number of OpenMP threads; 0 (the default) uses all cores. */
      inline void
      setNumberOfThreads (unsigned int threads)
      {
        threads_ = threads;
      }

      /** \brief Set the moving objects (people, doors) seen beside the static mesh (default: the
        * world's, World::moving); each beam returns the nearest of both hits. */
      inline void
      setMovingObjects (const MovingObjects& moving)
      {
        moving_ = moving;
      }

      /** \brief The moving objects. */
      inline const MovingObjects&
      getMovingObjects () const
      {
        return (moving_);
      }

      /** \brief Set the time of the next scans, in seconds: where the people stand and which
        * doors are closed (default 0). */
      inline void
      setTime (double seconds)
      {
        time_ = seconds;
      }

      /** \brief The time of the next scans, in seconds. */
      inline double
      getTime () const
      {
        return (time_);
      }

      /** \brief The BVH of the world. */
      inline const TriangleBvh&
      getBvh () const
      {
        return (bvh_);
      }

      /** \brief Check the pattern and noise: PCL_ERROR naming the value and false when one is
        * invalid (rings or columns < 1, elevations outside [-90, 90] or reversed, ranges not
        * 0 <= min < max, negative noise). */
      bool
      checkParameters () const;

      /** \brief Scan from \a sensor_pose (sensor frame to world frame) into \a cloud (sensor
        * frame). The n-th call uses noise stream n. False with an empty cloud when the
        * parameters are invalid or no world was set. */
      bool
      scan (const Eigen::Affine3f& sensor_pose, pcl::PointCloud<pcl::PointXYZ>& cloud);

      /** \brief Number of scans taken so far (the next scan's noise stream). */
      inline std::uint64_t
      getScanCount () const
      {
        return (scan_count_);
      }

    private:
      BeamPattern pattern_;
      TriangleBvh bvh_;
      MovingObjects moving_;
      double time_ = 0.0;
      bool has_world_ = false;
      double range_noise_ = 0.02;
      std::uint32_t seed_ = 1;
      unsigned int threads_ = 0;
      std::uint64_t scan_count_ = 0;
  };
} // namespace pcl_frontier
