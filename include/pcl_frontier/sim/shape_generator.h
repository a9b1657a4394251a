/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file shape_generator.h
 *  \brief ShapeGenerator: incomplete synthetic shapes sampled at a minimal point distance, with
 *  a ground-truth frontier label on every point (part of the pcl_frontier::sim library).
 */
#pragma once

#include <pcl_frontier/filters/frontier_defaults.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdint>
#include <string>
#include <vector>

namespace pcl_frontier
{
  /** \brief The incomplete shapes of the method's chapter 3. */
  enum class Shape
  {
    /** 3 x 3 m square in z = 0; its whole border is open (unobserved beyond). */
    Plane,
    /** 2 m open box: floor and three walls (-x, -y, +y); top and +x wall missing. The rims
      * towards the missing faces are open; the box's own edges (floor-wall, wall-wall) are
      * geometric edges. */
    Cube,
    /** Sphere of radius 1.5 m centred at the origin, observed above z = -0.75 m: a cap whose
      * rim circle is open. */
    Sphere,
    /** Tunnel 4 m long along x: a half cylinder of radius 1.5 m over a 3 m wide floor, open at
      * both ends; the creases where the wall meets the floor are geometric edges. */
    Tunnel
  };

  /** \brief Lower-case name of a shape: plane, cube, sphere, tunnel. */
  std::string
  shapeName (Shape shape);

  /** \brief Parse a lower-case shape name; false when it names no shape. */
  bool
  parseShape (const std::string& name, Shape& shape);

  /** \brief All shapes, in the order of the method's tables. */
  std::vector<Shape>
  allShapes ();

  /** \brief A sampled shape with its ground truth, one entry per point. */
  struct LabelledCloud
  {
      /** \brief The points. */
      pcl::PointCloud<pcl::PointXYZ>::Ptr cloud;
      /** \brief 1 where the point is a true frontier: closer than MPD (measured along the surface,
        * before noise) to an open edge of the shape. */
      std::vector<std::uint8_t> frontier;
      /** \brief 1 where the point is closer than MPD to a geometric edge of the shape (an edge
        * of the object itself: not a frontier, but where the plain score fires). */
      std::vector<std::uint8_t> geometric_edge;
  };

  /** \brief ShapeGenerator samples an incomplete Shape with random points that respect a
    * minimal point distance MPD (dart throwing, a Poisson-disk process: no two points closer
    * than MPD, in 3D), optionally perturbed by isotropic Gaussian noise, and labels every point
    * with its ground truth. The same seed gives the same cloud.
    *
    * Dart throwing saturates at a density of about 0.7 / MPD^2 (random sequential adsorption
    * of discs of diameter MPD), lower than the 1 / MPD^2 that the method's eq. 3.2 assumes.
    * \ingroup sim
    * \methodsource
    */
  class ShapeGenerator
  {
    public:
      /** \brief Set the minimal point distance MPD, in metres (default 0.1). */
      inline void
      setMinPointDistance (double min_point_distance)
      {
        min_point_distance_ = min_point_distance;
      }

      /** \brief Get MPD, in metres. */
      inline double
      getMinPointDistance () const
      {
        return (min_point_distance_);
      }

      /** \brief Set the standard deviation of the Gaussian noise added to each coordinate, in
        * metres (default 0: none). */
      inline void
      setNoiseStdDev (double sigma)
      {
        noise_sigma_ = sigma;
      }

      /** \brief Get the noise standard deviation, in metres. */
      inline double
      getNoiseStdDev () const
      {
        return (noise_sigma_);
      }

      /** \brief Set the random seed (default 1). */
      inline void
      setSeed (std::uint32_t seed)
      {
        seed_ = seed;
      }

      /** \brief Get the random seed. */
      inline std::uint32_t
      getSeed () const
      {
        return (seed_);
      }

      /** \brief Set the number of darts thrown per MPD^2 of surface area (default 30); more
        * darts come closer to saturation. */
      inline void
      setDartsPerArea (double darts)
      {
        darts_per_area_ = darts;
      }

      /** \brief Sample \a shape. Returns an empty cloud (and prints a PCL_ERROR) when MPD or
        * the noise is invalid. */
      LabelledCloud
      generate (Shape shape) const;

    private:
      double min_point_distance_ = FrontierDefaults::min_point_distance;
      double noise_sigma_ = 0.0;
      double darts_per_area_ = 30.0;
      std::uint32_t seed_ = 1;
  };
} // namespace pcl_frontier
