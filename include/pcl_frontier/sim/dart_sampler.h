/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file dart_sampler.h
 *  \brief Poisson-disk sampling by dart throwing: the minimal-point-distance test of
 *  ShapeGenerator and of the tests' hand-built maps.
 */
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace pcl_frontier
{
  /** \brief The kept points of a dart-throwing process: a dart is kept when no kept point lies
    * closer than the minimal point distance MPD, so no two kept points are closer than MPD.
    * The test looks at the 27 MPD-sized cells around the dart. Where the darts come from is
    * the caller's: throw them uniformly over a surface for a Poisson-disk sample of it.
    * \ingroup sim
    * \beyondmethod{based on dart throwing (Poisson-disk sampling)}
    */
  class DartSampler
  {
    public:
      /** \param[in] min_point_distance MPD, m (positive): no two kept points are closer */
      explicit DartSampler (double min_point_distance) : mpd_ (min_point_distance)
      {
      }

      /** \brief True when no kept point lies closer than MPD to \a p. */
      bool
      isFree (const Eigen::Vector3d& p) const
      {
        const Eigen::Vector3i c = cellOf (p);
        const double limit = mpd_ * mpd_;
        for (int dx = -1; dx <= 1; ++dx)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dz = -1; dz <= 1; ++dz)
            {
              const auto it = cells_.find (key (c + Eigen::Vector3i (dx, dy, dz)));
              if (it == cells_.end ())
                continue;
              for (const auto index : it->second)
                if ((points_[index] - p).squaredNorm () < limit)
                  return (false);
            }
        return (true);
      }

      /** \brief Keep the dart \a p when isFree (p); true when it was kept. */
      bool
      add (const Eigen::Vector3d& p)
      {
        if (!isFree (p))
          return (false);
        cells_[key (cellOf (p))].push_back (points_.size ());
        points_.push_back (p);
        return (true);
      }

      /** \brief The kept points, in the order they were kept. */
      const std::vector<Eigen::Vector3d>&
      getPoints () const
      {
        return (points_);
      }

    private:
      Eigen::Vector3i
      cellOf (const Eigen::Vector3d& p) const
      {
        return (Eigen::Vector3i (static_cast<int> (std::floor (p.x () / mpd_)),
                                 static_cast<int> (std::floor (p.y () / mpd_)),
                                 static_cast<int> (std::floor (p.z () / mpd_))));
      }

      /** 21 bits per cell coordinate; cells far apart may share a key, which costs only a
        * distance test more. */
      static std::int64_t
      key (const Eigen::Vector3i& c)
      {
        return ((static_cast<std::int64_t> (c.x ()) & 0x1fffff) |
                ((static_cast<std::int64_t> (c.y ()) & 0x1fffff) << 21) |
                ((static_cast<std::int64_t> (c.z ()) & 0x1fffff) << 42));
      }

      double mpd_;
      std::vector<Eigen::Vector3d> points_;
      std::unordered_map<std::int64_t, std::vector<std::size_t> > cells_;
  };
} // namespace pcl_frontier
