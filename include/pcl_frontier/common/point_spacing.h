/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file point_spacing.h
 *  \brief estimatePointSpacing(): a cloud's point spacing and neighbour count from a sample, and
 *  describeDataFit(): whether they and LNR / MPD fit the mean-vector method.
 */
#pragma once

#include <pcl/common/point_tests.h>
#include <pcl/point_cloud.h>
#include <pcl/search/search.h>
#include <pcl/types.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace pcl_frontier
{
  /** \brief A cloud's point spacing and neighbour count, measured on a sample of its points. */
  struct PointSpacing
  {
      /** \brief Median over the sampled points of the distance to the nearest other point, in
        * metres; +inf when the median sampled point has no other point within the radius. */
      double spacing = std::numeric_limits<double>::infinity ();
      /** \brief Median over the sampled points of the number of points within the radius (the
        * point itself included). */
      double neighbours = 0.0;
      /** \brief The radius of the neighbour count, in metres. */
      double radius = 0.0;
      /** \brief Number of finite points sampled (0: nothing was measured). */
      std::size_t samples = 0;
  };

  /** \brief Estimate the point spacing of \a cloud from \a samples of its points (of \a indices
    * when not null), evenly spread over the index range: for each, one radius search of
    * \a radius in \a search (which must search \a cloud) gives the distance to its nearest other
    * point and its neighbour count; the medians are returned (the lower middle of an even
    * count). The sample and the searches are serial and fixed by the cloud alone: the same cloud
    * gives the same estimate for any thread count. Non-finite points are not sampled.
    *
    * On a regular grid of spacing s with \a radius above s, the spacing is s. */
  template <typename PointT>
  PointSpacing
  estimatePointSpacing (const pcl::PointCloud<PointT>& cloud,
                        const pcl::search::Search<PointT>& search, double radius,
                        const pcl::Indices* indices = nullptr, std::size_t samples = 256)
  {
    PointSpacing result;
    result.radius = radius;
    const std::size_t n = indices ? indices->size () : cloud.size ();
    if (n == 0 || samples == 0 || !(radius > 0.0))
      return (result);
    const std::size_t count = std::min (samples, n);
    std::vector<double> spacings, neighbours;
    spacings.reserve (count);
    neighbours.reserve (count);
    pcl::Indices nn_indices;
    std::vector<float> nn_sqr_distances;
    for (std::size_t k = 0; k < count; ++k)
    {
      const std::size_t slot = k * n / count;
      const auto index = indices ? (*indices)[slot] : static_cast<pcl::index_t> (slot);
      const PointT& query = cloud[index];
      if (!pcl::isXYZFinite (query))
        continue;
      search.radiusSearch (query, radius, nn_indices, nn_sqr_distances);
      double nearest = std::numeric_limits<double>::infinity ();
      for (std::size_t j = 0; j < nn_indices.size (); ++j)
        if (nn_indices[j] != index)
          nearest = std::min (nearest, static_cast<double> (nn_sqr_distances[j]));
      spacings.push_back (std::sqrt (nearest));
      neighbours.push_back (static_cast<double> (nn_indices.size ()));
    }
    result.samples = spacings.size ();
    if (spacings.empty ())
      return (result);
    const auto median = [] (std::vector<double>& values)
    {
      const auto middle = values.begin () + static_cast<std::ptrdiff_t> ((values.size () - 1) / 2);
      std::nth_element (values.begin (), middle, values.end ());
      return (*middle);
    };
    result.spacing = median (spacings);
    result.neighbours = median (neighbours);
    return (result);
  }

  /** \brief How a front end names the two fixes in describeDataFit()'s text. */
  struct DataFitFixes
  {
      /** \brief The thinning fix, before " at LEAF m" (e.g. "-voxel" or "pcl::VoxelGrid"). */
      std::string voxel = "pcl::VoxelGrid";
      /** \brief What the thinning then means for the results (may be empty). */
      std::string voxel_note;
      /** \brief The MPD setting (e.g. "-mpd" or "setMinPointDistance"). */
      std::string mpd = "setMinPointDistance";
      /** \brief The LNR setting (e.g. "-radius" or "setRadiusSearch"). */
      std::string radius = "setRadiusSearch";
  };

  /** \brief The range of LNR / MPD in which the method's scores mean what they should. */
  constexpr double kMinRadiusRatio = 1.5;
  constexpr double kMaxRadiusRatio = 4.0;
  /** \brief A cloud whose median neighbour count within LNR exceeds this many times the count MPD
    * predicts (pi LNR^2 / MPD^2, a surface sampled every MPD) is far denser than the map the
    * method expects. */
  constexpr double kCrowdedNeighbourFactor = 4.0;

  /** \brief A warning, one paragraph without a trailing newline, when the data or the parameters
    * do not fit the method, or an empty string when they do: LNR / MPD outside kMinRadiusRatio
    * to kMaxRadiusRatio, or a measured \a spacing closer than MPD / 2, or a median neighbour
    * count above kCrowdedNeighbourFactor times what MPD predicts. The text gives the measured
    * values and the fixes, named as in \a fixes. */
  inline std::string
  describeDataFit (const PointSpacing& spacing, double mpd, double lnr,
                   const DataFitFixes& fixes = DataFitFixes ())
  {
    char text[1024];
    std::string warning;
    const double ratio = lnr / mpd;
    if (!(ratio >= kMinRadiusRatio && ratio <= kMaxRadiusRatio))
    {
      std::snprintf (text, sizeof (text),
                     "LNR / MPD = %g (LNR %g m, MPD %g m) lies outside the method's range of "
                     "about %g to %g, where a score measures how one-sided a neighbourhood is: "
                     "set %s between %g and %g m for MPD %g m (or %s between %g and %g m for "
                     "LNR %g m).",
                     ratio, lnr, mpd, kMinRadiusRatio, kMaxRadiusRatio, fixes.radius.c_str (),
                     kMinRadiusRatio * mpd, kMaxRadiusRatio * mpd, mpd, fixes.mpd.c_str (),
                     lnr / kMaxRadiusRatio, lnr / kMinRadiusRatio, lnr);
      warning = text;
    }
    const double predicted = M_PI * lnr * lnr / (mpd * mpd);
    const bool close = spacing.samples > 0 && spacing.spacing < 0.5 * mpd;
    const bool crowded =
      spacing.samples > 0 && spacing.neighbours > kCrowdedNeighbourFactor * predicted;
    if (close || crowded)
    {
      const double s = spacing.spacing;
      const bool finite = std::isfinite (s) && s > 0.0;
      std::snprintf (text, sizeof (text),
                     "%sThe cloud is far denser than MPD %g m: its median point spacing is %.3g m "
                     "and its median neighbour count within LNR %g m is %g, where MPD predicts "
                     "about %.0f (%zu points sampled). The method needs a map thinned to MPD; "
                     "on this one its frontiers are meaningless and the run is slow. Either thin "
                     "it with %s at %g m%s, or scale the parameters to the data",
                     warning.empty () ? "" : " ", mpd, s, lnr, spacing.neighbours, predicted,
                     spacing.samples, fixes.voxel.c_str (), mpd, fixes.voxel_note.c_str ());
      warning += text;
      if (finite)
      {
        const bool in_range = ratio >= kMinRadiusRatio && ratio <= kMaxRadiusRatio;
        std::snprintf (text, sizeof (text), " (%s %.3g, %s %.3g: LNR / MPD %g).",
                       fixes.mpd.c_str (), s, fixes.radius.c_str (), s * (in_range ? ratio : 3.5),
                       in_range ? ratio : 3.5);
        warning += text;
      }
      else
        warning += " (MPD the spacing, LNR 3.5 times it).";
    }
    return (warning);
  }
} // namespace pcl_frontier
