/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file see_through_removal.h
 *  \brief The see-through removal of PointCloudMap: its parameters, the spherical range image of
 *  a scan it tests map points against, and the record of the points one insert removed.
 */
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/types.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace pcl_frontier
{
  /** \brief The parameters of PointCloudMap's see-through removal (setSeeThroughRemoval).
    *
    * A map point is seen through by a scan when, in the sensor frame, its range is shorter than
    * every return of its bin of the scan's spherical range image and of the 8 bins around it by
    * more than the clearance MPD + 3 range_noise + margin. After min_scans such scans it is
    * removed; a scan with a return within the clearance of it in range (the point seen again)
    * sets its count back to zero. A point whose own bin has no return (outside the
    * sensor's field of view, a ray with no return, a bin between beams) learns nothing.
    * \ingroup mapping
    */
  struct SeeThroughParameters
  {
      /** \brief The angular size of a range-image bin, in radians, in azimuth and elevation
        * (default 0.0175, about 1 degree; positive). It should be at least the angle between two
        * returns of the filtered scan, so that the bins around a point hold returns. */
      double angular_resolution = 0.0175;
      /** \brief The sensor's range noise (standard deviation), in metres (default 0.02;
        * >= 0). */
      double range_noise = 0.02;
      /** \brief The margin beyond MPD + 3 range_noise, in metres (default 0.1; >= 0). */
      double margin = 0.1;
      /** \brief The number of scans that must see a point through, with no scan seeing it in
        * between, before it is removed (default 3; 1 to 255). */
      unsigned int min_scans = 3;
  };

  /** \brief The points one PointCloudMap::insert (scan, sensor_pose) removed: the map was
    * compacted, the points after a removed one moved down and kept their order.
    *
    * An index i of the map before the removal is newIndex (i) after it (-1 when i was removed);
    * points inserted by the same insert come after all of them. IncrementalFrontiers::update
    * (removal) and any other per-point array of the caller follow it.
    * \ingroup mapping
    */
  template <typename PointT>
  struct MapRemoval
  {
      /** \brief The map's size before the removal. */
      std::size_t size_before = 0;
      /** \brief The removed points' indices in the map before the removal, ascending. */
      pcl::Indices removed;
      /** \brief The removed points, in the order of removed. */
      pcl::PointCloud<PointT> points;

      /** \brief Whether nothing was removed. */
      inline bool
      empty () const
      {
        return (removed.empty ());
      }

      /** \brief The index after the removal of index \a old (of the map before it); -1 when it
        * was removed or is out of range. */
      inline pcl::index_t
      newIndex (pcl::index_t old) const
      {
        if (old < 0 || static_cast<std::size_t> (old) >= size_before)
          return (-1);
        const auto it = std::lower_bound (removed.begin (), removed.end (), old);
        if (it != removed.end () && *it == old)
          return (-1);
        return (old - static_cast<pcl::index_t> (it - removed.begin ()));
      }

      /** \brief Compact \a values, one per point of the map before the removal (its size is
        * size_before), to one per remaining point, in order. */
      template <typename Container>
      void
      compact (Container& values) const
      {
        if (removed.empty ())
          return;
        std::size_t write = static_cast<std::size_t> (removed.front ());
        std::size_t next = 0;
        for (std::size_t i = write; i < size_before && i < values.size (); ++i)
        {
          if (next < removed.size () && static_cast<std::size_t> (removed[next]) == i)
          {
            ++next;
            continue;
          }
          values[write++] = values[i];
        }
        values.resize (write);
      }
  };

  /** \brief A spherical range image of one scan in the sensor frame: per bin of
    * angular_resolution in azimuth and elevation, the range of the nearest return.
    * \ingroup mapping
    */
  class PCL_EXPORTS SphericalRangeImage
  {
    public:
      /** \brief Build the image of the returns (x, y, z) of a scan in the sensor frame, with
        * bins of \a angular_resolution radians (positive). Non-finite returns and returns at
        * the sensor are skipped. */
      void
      build (const std::vector<float>& xyz, double angular_resolution);

      /** \brief What the image says of a point at (x, y, z) in the sensor frame, with the
        * clearance \a clearance in metres. */
      enum class Evidence : std::uint8_t
      {
        Unknown,     ///< no return in its bin, or it lies behind the returns
        Seen,        ///< a return within the clearance of it in range
        SeenThrough, ///< nearer than every return of its bin and the 8 around it by the clearance
      };

      /** \brief The evidence of the point (x, y, z) (sensor frame). */
      Evidence
      classify (double x, double y, double z, double clearance) const;

      /** \brief The largest range of a return, in metres (0 for an empty image). */
      inline double
      maxRange () const
      {
        return (max_range_);
      }

    private:
      /** \brief The bin of direction (x, y, z); false for the origin. */
      bool
      binOf (double x, double y, double z, int& azimuth, int& elevation) const;

      double inverse_resolution_ = 0.0;
      int azimuth_bins_ = 0;
      int elevation_bins_ = 0;
      double max_range_ = 0.0;
      /** \brief The nearest return's range per bin (azimuth fastest); +inf when empty. */
      std::vector<float> nearest_;
  };
} // namespace pcl_frontier
