/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file junction_map.h
 *  \brief Test maps for FrontierClustering: a T-junction of three round tunnel branches, each
 *  cut open a few metres from the junction, and a closed box; both sampled by dart throwing
 *  with DartSampler (a Poisson-disk process: no two points closer than MPD), as ShapeGenerator
 *  does.
 */
#pragma once

#include <pcl_frontier/sim/dart_sampler.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <vector>

namespace junction_map
{
  /** A branch of the junction: a solid round tube of the junction's radius around the ray
    * s * axis, s in [0, length], from the junction centre (the origin). Its end at s = length is
    * open: the map ends there. */
  struct Branch
  {
      Eigen::Vector3d axis;
      double length;

      /** The centre of the open end (the branch mouth). */
      Eigen::Vector3d
      mouth () const
      {
        return (length * axis);
      }
  };

  struct Junction
  {
      pcl::PointCloud<pcl::PointXYZ>::Ptr cloud;
      std::vector<Branch> branches;
      double radius = 1.5;
  };

  /** Darts uniform over a surface, kept by DartSampler: a Poisson-disk sample at MPD. */
  class DartThrower
  {
    public:
      DartThrower (double mpd, std::uint32_t seed) : mpd_ (mpd), sampler_ (mpd), engine_ (seed)
      {
      }

      double
      uniform (double low, double high)
      {
        return (low + (high - low) * ((static_cast<double> (engine_ ()) + 0.5) / 4294967296.0));
      }

      /** Throw \a darts_per_area darts per MPD^2 of \a area at \a sample (), keeping those that
        * \a keep accepts and that respect MPD. */
      void
      throwDarts (double area, const std::function<Eigen::Vector3d ()>& sample,
                  const std::function<bool (const Eigen::Vector3d&)>& keep,
                  double darts_per_area = 30.0)
      {
        const auto darts = static_cast<std::size_t> (darts_per_area * area / (mpd_ * mpd_));
        for (std::size_t i = 0; i < darts; ++i)
        {
          const Eigen::Vector3d p = sample ();
          if (keep (p))
            sampler_.add (p);
        }
      }

      pcl::PointCloud<pcl::PointXYZ>::Ptr
      cloud () const
      {
        pcl::PointCloud<pcl::PointXYZ>::Ptr out (new pcl::PointCloud<pcl::PointXYZ>);
        for (const auto& p : sampler_.getPoints ())
          out->push_back (pcl::PointXYZ (static_cast<float> (p.x ()), static_cast<float> (p.y ()),
                                         static_cast<float> (p.z ())));
        return (out);
      }

    private:
      double mpd_;
      pcl_frontier::DartSampler sampler_;
      std::mt19937 engine_;
  };

  /** A T-junction at the origin: a straight tunnel along x (branches +x, 4 m, and -x, 4.5 m)
    * and a side branch along +y (3.5 m), round tubes of radius 1.5 m with horizontal axes in
    * z = 0. The map is the surface of the union of the three solid tubes: each tube's wall where
    * it is not inside another tube, so the side branch opens into the straight tunnel through
    * a hole in its wall. The three far ends are open. */
  inline Junction
  makeJunction (double mpd = 0.1, std::uint32_t seed = 7)
  {
    Junction junction;
    junction.branches = {{Eigen::Vector3d::UnitX (), 4.0},
                         {Eigen::Vector3d::UnitY (), 3.5},
                         {-Eigen::Vector3d::UnitX (), 4.5}};
    const double r = junction.radius;
    const auto& branches = junction.branches;
    auto inside = [&] (const Eigen::Vector3d& p, std::size_t j)
    {
      const double s = p.dot (branches[j].axis);
      const double radial = (p - s * branches[j].axis).norm ();
      return (s >= 0.0 && s <= branches[j].length && radial < r - 1e-9);
    };
    DartThrower thrower (mpd, seed);
    for (std::size_t i = 0; i < branches.size (); ++i)
    {
      const Eigen::Vector3d a = branches[i].axis;
      const Eigen::Vector3d n = Eigen::Vector3d::UnitZ ().cross (a);
      const double length = branches[i].length;
      thrower.throwDarts (
        2.0 * M_PI * r * length,
        [&] ()
        {
          const double s = thrower.uniform (0.0, length);
          const double theta = thrower.uniform (0.0, 2.0 * M_PI);
          return (Eigen::Vector3d (
            s * a + r * (std::cos (theta) * n + std::sin (theta) * Eigen::Vector3d::UnitZ ())));
        },
        [&] (const Eigen::Vector3d& p)
        {
          for (std::size_t j = 0; j < branches.size (); ++j)
            if (j != i && inside (p, j))
              return (false);
          return (true);
        });
    }
    junction.cloud = thrower.cloud ();
    return (junction);
  }

  /** The six faces of a closed box [0, size.x] x [0, size.y] x [0, size.z]: no opening. */
  inline pcl::PointCloud<pcl::PointXYZ>::Ptr
  makeClosedBox (const Eigen::Vector3d& size, double mpd = 0.1, std::uint32_t seed = 11)
  {
    DartThrower thrower (mpd, seed);
    for (int axis = 0; axis < 3; ++axis)
      for (int side = 0; side < 2; ++side)
      {
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        thrower.throwDarts (
          size[u] * size[v],
          [&] ()
          {
            Eigen::Vector3d p;
            p[axis] = side * size[axis];
            p[u] = thrower.uniform (0.0, size[u]);
            p[v] = thrower.uniform (0.0, size[v]);
            return (p);
          },
          [] (const Eigen::Vector3d&)
          {
            return (true);
          });
      }
    return (thrower.cloud ());
  }
} // namespace junction_map
