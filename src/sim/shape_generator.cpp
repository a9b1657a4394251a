/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/sim/shape_generator.h>

#include <pcl_frontier/sim/dart_sampler.h>
#include <pcl_frontier/common/parse.h>

#include "sim/sim_random.h"

#include <pcl/console/print.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <random>

namespace pcl_frontier
{
  namespace
  {
    constexpr double kInf = std::numeric_limits<double>::infinity ();

    using sim_detail::Random;

    struct Sample
    {
        Eigen::Vector3d position;
        double open_distance;      ///< along the surface to the nearest open edge
        double geometric_distance; ///< along the surface to the nearest geometric edge
    };

    /** A surface piece with an area-uniform sampler. */
    struct Patch
    {
        virtual ~Patch () = default;
        virtual double
        area () const = 0;
        virtual Sample
        sample (Random& random) const = 0;
    };

    enum class Side
    {
      Open,
      Geometric
    };

    /** A rectangle [0, a] x [0, b] in arc-length coordinates, mapped isometrically into 3D (a
      * flat rectangle or a developed cylinder piece), with each side open or geometric. */
    struct RectanglePatch : Patch
    {
        double a, b;
        std::function<Eigen::Vector3d (double, double)> map;
        Side u0, u1, v0, v1; // sides u = 0, u = a, v = 0, v = b

        RectanglePatch (double a_, double b_, std::function<Eigen::Vector3d (double, double)> map_,
                        Side u0_, Side u1_, Side v0_, Side v1_)
          : a (a_), b (b_), map (std::move (map_)), u0 (u0_), u1 (u1_), v0 (v0_), v1 (v1_)
        {
        }

        double
        area () const override
        {
          return (a * b);
        }

        Sample
        sample (Random& random) const override
        {
          const double u = random.uniform (0.0, a), v = random.uniform (0.0, b);
          Sample s{map (u, v), kInf, kInf};
          const std::pair<Side, double> sides[] = {{u0, u}, {u1, a - u}, {v0, v}, {v1, b - v}};
          for (const auto& side : sides)
          {
            double& d = side.first == Side::Open ? s.open_distance : s.geometric_distance;
            d = std::min (d, side.second);
          }
          return (s);
        }
    };

    /** Sphere of radius r above z = h: its rim circle at z = h is open. */
    struct SphereCapPatch : Patch
    {
        double r, h;

        SphereCapPatch (double r_, double h_) : r (r_), h (h_)
        {
        }

        double
        area () const override
        {
          return (2.0 * M_PI * r * (r - h));
        }

        Sample
        sample (Random& random) const override
        {
          // Archimedes: z is uniform on a sphere.
          const double z = random.uniform (h, r), phi = random.uniform (0.0, 2.0 * M_PI);
          const double rho = std::sqrt (std::max (0.0, r * r - z * z));
          const double geodesic_to_rim = r * (std::acos (h / r) - std::acos (z / r));
          return (Sample{Eigen::Vector3d (rho * std::cos (phi), rho * std::sin (phi), z),
                         geodesic_to_rim, kInf});
        }
    };

    /** An open-topped cube of side 2 m without its +x wall: floor and three walls. */
    void
    addCubePatches (std::vector<std::unique_ptr<Patch> >& patches)
    {
      const Side O = Side::Open, G = Side::Geometric;
      const double s = 2.0;
      // floor z = 0: x = 0 meets the -x wall, x = s borders the missing +x wall.
      patches.emplace_back (new RectanglePatch (
        s, s,
        [] (double u, double v)
        {
          return Eigen::Vector3d (u, v, 0.0);
        },
        G, O, G, G));
      // wall x = 0 (u = y, v = z): the top is missing.
      patches.emplace_back (new RectanglePatch (
        s, s,
        [] (double u, double v)
        {
          return Eigen::Vector3d (0.0, u, v);
        },
        G, G, G, O));
      // walls y = 0 and y = s (u = x, v = z): +x and top missing.
      patches.emplace_back (new RectanglePatch (
        s, s,
        [] (double u, double v)
        {
          return Eigen::Vector3d (u, 0.0, v);
        },
        G, O, G, O));
      patches.emplace_back (new RectanglePatch (
        s, s,
        [s] (double u, double v)
        {
          return Eigen::Vector3d (u, s, v);
        },
        G, O, G, O));
    }

    /** A half-cylinder tunnel of length 4 m and radius 1.5 m, open at both ends, on a floor. */
    void
    addTunnelPatches (std::vector<std::unique_ptr<Patch> >& patches)
    {
      const Side O = Side::Open, G = Side::Geometric;
      const double length = 4.0, radius = 1.5;
      // floor: u = x, v = y + radius; ends open, sides meet the wall.
      patches.emplace_back (new RectanglePatch (
        length, 2.0 * radius,
        [radius] (double u, double v)
        {
          return Eigen::Vector3d (u, v - radius, 0.0);
        },
        O, O, G, G));
      // wall: u = x, v = radius * theta, theta in [0, pi].
      patches.emplace_back (new RectanglePatch (
        length, M_PI * radius,
        [radius] (double u, double v)
        {
          const double theta = v / radius;
          return Eigen::Vector3d (u, radius * std::cos (theta), radius * std::sin (theta));
        },
        O, O, G, G));
    }

    std::vector<std::unique_ptr<Patch> >
    makePatches (Shape shape)
    {
      std::vector<std::unique_ptr<Patch> > patches;
      const Side O = Side::Open;
      switch (shape)
      {
        case Shape::Plane:
        {
          const double s = 3.0;
          patches.emplace_back (new RectanglePatch (
            s, s,
            [] (double u, double v)
            {
              return Eigen::Vector3d (u, v, 0.0);
            },
            O, O, O, O));
          break;
        }
        case Shape::Cube:
          addCubePatches (patches);
          break;
        case Shape::Sphere:
        {
          patches.emplace_back (new SphereCapPatch (1.5, -0.75));
          break;
        }
        case Shape::Tunnel:
          addTunnelPatches (patches);
          break;
      }
      return (patches);
    }
  } // namespace

  namespace
  {
    constexpr parse::EnumName<Shape> kShapeNames[] = {{Shape::Plane, "plane"},
                                                      {Shape::Cube, "cube"},
                                                      {Shape::Sphere, "sphere"},
                                                      {Shape::Tunnel, "tunnel"}};
  } // namespace

  std::string
  shapeName (Shape shape)
  {
    return (parse::enumName (kShapeNames, shape, "unknown"));
  }

  bool
  parseShape (const std::string& name, Shape& shape)
  {
    return (parse::enumFromName (kShapeNames, name, shape));
  }

  std::vector<Shape>
  allShapes ()
  {
    return (std::vector<Shape>{Shape::Plane, Shape::Cube, Shape::Sphere, Shape::Tunnel});
  }

  LabelledCloud
  ShapeGenerator::generate (Shape shape) const
  {
    LabelledCloud result;
    result.cloud.reset (new pcl::PointCloud<pcl::PointXYZ>);
    const double mpd = min_point_distance_;
    if (!(mpd > 0.0) || !std::isfinite (mpd) || !(noise_sigma_ >= 0.0) ||
        !std::isfinite (noise_sigma_) || !(darts_per_area_ > 0.0))
    {
      PCL_ERROR ("[pcl_frontier::ShapeGenerator::generate] Invalid parameters: MPD = %g m (must "
                 "be positive), noise = %g m (must be >= 0), darts per area = %g (must be "
                 "positive).\n",
                 mpd, noise_sigma_, darts_per_area_);
      return (result);
    }

    const auto patches = makePatches (shape);
    std::vector<double> cumulative_area;
    double total_area = 0.0;
    for (const auto& patch : patches)
      cumulative_area.push_back (total_area += patch->area ());

    Random random (seed_);
    DartSampler sampler (mpd);
    const auto darts = static_cast<std::size_t> (darts_per_area_ * total_area / (mpd * mpd));
    for (std::size_t dart = 0; dart < darts; ++dart)
    {
      const double pick = random.uniform (0.0, total_area);
      const auto which = static_cast<std::size_t> (
        std::lower_bound (cumulative_area.begin (), cumulative_area.end (), pick) -
        cumulative_area.begin ());
      const Sample s = patches[std::min (which, patches.size () - 1)]->sample (random);
      if (!sampler.add (s.position))
        continue;
      result.frontier.push_back (s.open_distance < mpd ? 1 : 0);
      result.geometric_edge.push_back (s.geometric_distance < mpd ? 1 : 0);
    }

    const std::vector<Eigen::Vector3d>& points = sampler.getPoints ();
    result.cloud->reserve (points.size ());
    for (const auto& p : points)
    {
      Eigen::Vector3d q = p;
      if (noise_sigma_ > 0.0)
        q += noise_sigma_ * Eigen::Vector3d (random.normal (), random.normal (), random.normal ());
      result.cloud->push_back (pcl::PointXYZ (
        static_cast<float> (q.x ()), static_cast<float> (q.y ()), static_cast<float> (q.z ())));
    }
    return (result);
  }
} // namespace pcl_frontier
