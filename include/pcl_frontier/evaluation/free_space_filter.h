/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file free_space_filter.h
 *  \brief FreeSpaceTest and FreeSpaceFilter: remove a frontier candidate when the sensor saw the
 *  space just beyond it empty (a physical edge in front of a farther surface).
 */
#pragma once

#include <pcl_frontier/filters/frontier_filter.h>
#include <pcl_frontier/filters/map_frontier_test.h>

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <mutex>
#include <unordered_map>

namespace pcl_frontier
{
  /** \brief The free-space rule: a frontier is where the observed surface ends and unseen space
    * begins; at a physical edge (an object's outline against a farther background, a wall's
    * end) the space just beyond the edge, in the surface's continuation, was seen empty: the
    * sensor's rays passed there and hit something farther.
    *
    * For a candidate P_t, u is the outward direction in the plane fitted to its LNR
    * neighbourhood, -(P_m - P_t) projected on the plane and normalised. The probes are
    * q_k = P_t + s_k u at s_1 = LNR / 2 and s_2 = LNR. A probe is seen empty when the scan's
    * range image has a return in the bin of q's direction from the sensor origin o and that
    * range exceeds |q - o| + s + MPD: the ray towards q went past q by more than the probe's own
    * distance from the candidate (so the candidate's own surface, seen at a grazing angle in the
    * same bin, does not count) plus MPD. The candidate is removed when every probe is seen
    * empty; a probe whose ray is blocked nearer (an occlusion shadow), leaves the field of view
    * or has no return keeps it.
    *
    * The range image is a spherical one of the scan (azimuth and elevation about o, bins of the
    * angular resolution rho) that keeps the largest range per bin: a bin counts as seen through
    * to the farthest return any of its rays gave. rho defaults to MPD / the median range of the
    * scan's finite points from o (0: derived), the angle one MPD subtends at the median range.
    * It is built once per scan, viewpoint, rho and MPD, on the first candidate, and kept (a
    * scan changed in place, at the same address and size, is not noticed).
    *
    * The rule needs a single viewpoint: a single scan, or a map taken from one pose, in the
    * sensor's frame. The viewpoint is set by setViewpoint() or, by default, the scan cloud's
    * sensor_origin_ (a PCD file's VIEWPOINT); the scan is set by setScanCloud() or, by
    * default, the map the filter runs on. Without a finite viewpoint, or with a scan that has
    * no finite point away from it, the test prints a PCL_ERROR (once per range image) and keeps
    * every candidate: it does not filter. A negative or non-finite rho is a parameter error
    * (PCL_ERROR, and filter() gives an empty result, as for every filter's bad threshold).
    *
    * More returns only raise a bin's range, so with a fixed rho added points only remove more
    * candidates; the rule reads the scan along whole rays, beyond any radius, so in
    * IncrementalFrontiers it is exact only when the scan is fixed (setScanCloud()). Safe to call
    * concurrently.
    * \ingroup evaluation
    * \beyondmethod{the project's own: a free-space test along the sensor's rays}
    */
  template <typename PointT>
  class FreeSpaceTest : public MapFrontierTest<PointT>
  {
    public:
      using Ptr = pcl::shared_ptr<FreeSpaceTest<PointT> >;
      using ConstPtr = pcl::shared_ptr<const FreeSpaceTest<PointT> >;
      using typename MapFrontierTest<PointT>::PointCloud;
      using typename MapFrontierTest<PointT>::Search;

      /** \brief Set the sensor origin o the rays start from, in the map's frame, in metres
        * (default: the scan cloud's sensor_origin_). */
      void
      setViewpoint (const Eigen::Vector3f& viewpoint);

      /** \brief Use the scan cloud's sensor_origin_ as the viewpoint again (the default). */
      void
      clearViewpoint ();

      /** \brief Whether a viewpoint was set (false: the scan cloud's sensor_origin_ is used). */
      bool
      hasViewpoint () const;

      /** \brief Get the viewpoint set by setViewpoint() (meaningful when hasViewpoint()). */
      Eigen::Vector3f
      getViewpoint () const;

      /** \brief Set the scan whose rays are read, in the map's frame (default null: the map the
        * filter runs on); for example the un-thinned scan the map was thinned from. */
      void
      setScanCloud (const typename PointCloud::ConstPtr& scan);

      /** \brief Get the scan set by setScanCloud() (null: the map). */
      typename PointCloud::ConstPtr
      getScanCloud () const;

      /** \brief Set rho, the range image's angular bin size, in radians, >= 0 (default 0:
        * MPD / the median range of the scan from the viewpoint). */
      void
      setAngularResolution (double radians);

      /** \brief Get rho as set (0: derived from the data). */
      double
      getAngularResolution () const;

      /** \brief The plane is fitted to find the outward direction: true. */
      bool
      needsCovariance () const override;

      /** \brief Keep the candidate unless both its probes are seen empty (see the class). */
      bool
      acceptOnMap (const PointCloud& cloud, const Search& search, pcl::index_t index,
                   const NeighbourhoodStatistics& stats,
                   const FrontierParameters& params) const override;

      /** \brief rho must be finite and >= 0. */
      bool
      checkParameters (const FrontierParameters& params, const char* class_name) const override;

    private:
      /** \brief The scan's spherical range image about one viewpoint. */
      struct RangeImage
      {
          /** \brief Largest range per occupied bin, keyed by elevation bin * columns + azimuth
            * bin. */
          std::unordered_map<std::uint64_t, float> ranges;
          /** \brief The viewpoint, in metres. */
          Eigen::Vector3d origin = Eigen::Vector3d::Zero ();
          /** \brief Bin size, in radians. */
          double resolution = 0.0;
          /** \brief Number of azimuth bins. */
          std::uint64_t columns = 0;
          /** \brief Whether the image can be read (a finite viewpoint and a finite return). */
          bool valid = false;

          /** \brief The bin of the direction \a v (non-zero) from the origin. */
          std::uint64_t
          bin (const Eigen::Vector3d& v) const;
      };

      /** \brief What a range image was built for, to reuse it while that stays the same. */
      struct ImageKey
      {
          const PointCloud* scan = nullptr;
          std::size_t size = 0;
          Eigen::Vector3d origin = Eigen::Vector3d::Zero ();
          double resolution = 0.0;
          double min_point_distance = 0.0;
          bool has_origin = false;

          bool
          operator== (const ImageKey& other) const;
      };

      /** \brief The range image for \a scan (built on first use, under the lock). */
      std::shared_ptr<const RangeImage>
      rangeImage (const PointCloud& scan, const FrontierParameters& params) const;

      /** \brief Build the range image of \a scan about \a key's viewpoint; invalid, with a
        * PCL_ERROR, without a finite viewpoint or return. */
      static std::shared_ptr<const RangeImage>
      buildRangeImage (const PointCloud& scan, const ImageKey& key);

      /** \brief Whether the probe \a q, \a s from the candidate, is seen empty in \a image. */
      static bool
      seenEmpty (const RangeImage& image, const Eigen::Vector3d& q, double s,
                 const FrontierParameters& params);

      /** \brief The viewpoint set, when has_viewpoint_. */
      Eigen::Vector3f viewpoint_ = Eigen::Vector3f::Zero ();
      /** \brief Whether setViewpoint() set one. */
      bool has_viewpoint_ = false;
      /** \brief The scan (null: the map). */
      typename PointCloud::ConstPtr scan_;
      /** \brief rho, in radians (0: derived). */
      double resolution_ = 0.0;
      /** \brief Guards the cached image. */
      mutable std::mutex image_mutex_;
      /** \brief The cached image and what it was built for. */
      mutable std::shared_ptr<const RangeImage> image_;
      mutable ImageKey image_key_;
  };

  /** \brief FreeSpaceFilter removes the frontier candidates beyond which the sensor saw empty
    * space (physical edges in front of a farther surface) and keeps those beyond which it saw
    * nothing (occlusion shadows, the field of view's border, no return), as a
    * pcl::FilterIndices; the rule is FreeSpaceTest's. It needs a single viewpoint (a single
    * scan, or a map from one pose): by default the input cloud's sensor_origin_ and its own
    * points as the scan's rays; without a finite viewpoint it prints a PCL_ERROR and keeps every
    * candidate. Opt-in: the default chain has no filter.
    * \ingroup evaluation
    * \beyondmethod{the project's own: a free-space test along the sensor's rays}
    */
  template <typename PointT>
  class FreeSpaceFilter : public FalsePositiveFilter<PointT, FreeSpaceTest<PointT> >
  {
    public:
      using Ptr = pcl::shared_ptr<FreeSpaceFilter<PointT> >;
      using ConstPtr = pcl::shared_ptr<const FreeSpaceFilter<PointT> >;
      using PointCloud = pcl::PointCloud<PointT>;

      /** \brief Constructor.
        * \param[in] extract_removed_indices whether the removed indices are kept (default false)
        */
      explicit FreeSpaceFilter (bool extract_removed_indices = false)
        : FalsePositiveFilter<PointT, FreeSpaceTest<PointT> > (extract_removed_indices,
                                                               "FreeSpaceFilter")
      {
      }

      /** \brief Set the sensor origin, in the map's frame, in metres (default: the scan cloud's
        * sensor_origin_). */
      inline void
      setViewpoint (const Eigen::Vector3f& viewpoint)
      {
        test_->setViewpoint (viewpoint);
      }

      /** \brief Set the scan whose rays are read (default null: the input cloud). */
      inline void
      setScanCloud (const typename PointCloud::ConstPtr& scan)
      {
        test_->setScanCloud (scan);
      }

      /** \brief Set the range image's bin size rho, in radians, >= 0 (default 0: MPD / the
        * scan's median range). */
      inline void
      setAngularResolution (double radians)
      {
        test_->setAngularResolution (radians);
      }

      /** \brief Get rho as set (0: derived from the data). */
      inline double
      getAngularResolution () const
      {
        return (test_->getAngularResolution ());
      }

    protected:
      using FalsePositiveFilter<PointT, FreeSpaceTest<PointT> >::test_;
  };
} // namespace pcl_frontier

#ifdef PCL_NO_PRECOMPILE
#include <pcl_frontier/evaluation/impl/free_space_filter.hpp>
#endif
