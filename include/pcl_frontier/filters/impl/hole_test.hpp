/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_frontier/filters/hole_test.h>

#include <pcl/console/print.h>

#include <cmath>
#include <vector>

template <typename PointT>
bool
pcl_frontier::HoleTest<PointT>::needsCovariance () const
{
  return (elevation_ < 90.0);
}

template <typename PointT>
double
pcl_frontier::HoleTest<PointT>::reach (const FrontierParameters& params) const
{
  return (reach_in_radii_ * params.radius);
}

template <typename PointT>
bool
pcl_frontier::HoleTest<PointT>::acceptOnMap (const PointCloud& cloud, const Search& search,
                                             pcl::index_t index,
                                             const NeighbourhoodStatistics& stats,
                                             const FrontierParameters& params) const
{
  const double half_disc = M_PI * params.radius * params.radius /
                           (2.0 * params.min_point_distance * params.min_point_distance);
  if (neighbour_fraction_ > 0.0 && stats.neighbours > neighbour_fraction_ * half_disc)
    return (false);
  const double offset = stats.mean_offset.norm ();
  if (!(offset > 0.0))
    return (true);
  Eigen::Vector3d outward = -stats.mean_offset / offset; // P_t - P_m, unit
  // With an elevation limit the cone is a wedge about the fitted plane: its axis is the outward
  // direction in the plane, and a point counts when it also lies within beta of the plane.
  const bool wedge = elevation_ < 90.0;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero ();
  if (wedge)
  {
    NeighbourhoodStatistics plane = stats;
    plane.fitPlane ();
    normal = plane.normal;
    outward -= outward.dot (normal) * normal;
    const double in_plane = outward.norm ();
    if (!(in_plane > 0.0))
      return (true);
    outward /= in_plane;
  }
  const double sin_elevation = std::sin (elevation_ * M_PI / 180.0);
  const PointT& query = cloud[index];
  pcl::Indices neighbours;
  std::vector<float> sqr_distances;
  if (search.radiusSearch (query, reach (params), neighbours, sqr_distances) <= 0)
    return (true);
  const double cos_angle = std::cos (cone_angle_ * M_PI / 180.0);
  const double inner = params.radius * params.radius;
  const Eigen::Vector3d origin = query.getVector3fMap ().template cast<double> ();
  unsigned int count = 0;
  // A count, so the order of the neighbours does not matter.
  for (const auto j : neighbours)
  {
    Eigen::Vector3d v = cloud[j].getVector3fMap ().template cast<double> () - origin;
    const double sqr = v.squaredNorm ();
    if (!(sqr >= inner))
      continue;
    if (wedge)
    {
      const double height = v.dot (normal);
      if (std::abs (height) > sin_elevation * std::sqrt (sqr))
        continue;
      v -= height * normal;
    }
    if (v.dot (outward) >= cos_angle * v.norm () && ++count >= min_points_)
      return (false);
  }
  return (true);
}

template <typename PointT>
bool
pcl_frontier::HoleTest<PointT>::checkParameters (const FrontierParameters&,
                                                 const char* class_name) const
{
  if (!(reach_in_radii_ > 1.0) || !std::isfinite (reach_in_radii_))
  {
    PCL_ERROR ("[pcl_frontier::%s::filter] Invalid hole reach R = %g LNR: it must exceed 1 and "
               "be finite.\n",
               class_name, reach_in_radii_);
    return (false);
  }
  if (!(cone_angle_ > 0.0 && cone_angle_ < 90.0))
  {
    PCL_ERROR ("[pcl_frontier::%s::filter] Invalid hole cone half-angle alpha = %g degrees: it "
               "must lie in (0, 90).\n",
               class_name, cone_angle_);
    return (false);
  }
  if (!(elevation_ > 0.0 && elevation_ <= 90.0))
  {
    PCL_ERROR ("[pcl_frontier::%s::filter] Invalid hole elevation limit beta = %g degrees: it "
               "must lie in (0, 90].\n",
               class_name, elevation_);
    return (false);
  }
  if (min_points_ < 1)
  {
    PCL_ERROR ("[pcl_frontier::%s::filter] Invalid hole point count N_h = %u: it must be at "
               "least 1.\n",
               class_name, min_points_);
    return (false);
  }
  if (!(neighbour_fraction_ >= 0.0) || !std::isfinite (neighbour_fraction_))
  {
    PCL_ERROR ("[pcl_frontier::%s::filter] Invalid hole neighbour fraction phi = %g: it must be "
               "finite and >= 0 (0: no limit).\n",
               class_name, neighbour_fraction_);
    return (false);
  }
  return (true);
}

#define PCL_INSTANTIATE_HoleTest(T) template class PCL_EXPORTS pcl_frontier::HoleTest<T>;
