/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file point_cloud_map.h
 *  \brief PointCloudMap: the world-frame point-cloud map of the method (chapter 4.1.1), which
 *  keeps a minimal point distance MPD between its points.
 */
#pragma once

#include <pcl_frontier/common/cell_table.h>
#include <pcl_frontier/common/growing_array.h>
#include <pcl_frontier/filters/frontier_defaults.h>
#include <pcl_frontier/mapping/scan_registration.h>
#include <pcl_frontier/mapping/see_through_removal.h>

#include <pcl/point_cloud.h>
#include <pcl/types.h>

#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

namespace pcl_frontier
{
  /** \brief PointCloudMap accumulates scans into one world-frame cloud in which no two points are
    * closer than the minimal point distance MPD.
    *
    * insert() adds a point only when no map point lies closer than MPD to it (Euclidean distance
    * in double precision, strictly less than MPD rejects), including the points added earlier from
    * the same scan, in scan order. The test is exact: the map keeps a hash of cube cells of
    * 4 MPD (CellTable), so that the MPD ball of a point reaches at most two cells along each axis
    * (the point's own, and the next one only when the point lies in the quarter of its cell
    * beside it): 1 to 8 cells, 3.4 on average, are looked at, and no kd-tree is rebuilt per scan. Non-finite points are skipped. Without see-through
    * removal (the default) points are only ever appended, so an index into getCloud() stays
    * valid until clear(). On several threads
    * (setNumberOfThreads) the scan's points are first tested against the map as it was, in
    * parallel, then in scan order against the points the same insert added before them: the
    * same map as one pass.
    *
    * It works after pcl::VoxelGrid and feeds FrontierDetection and IncrementalFrontiers:
    * \code
    * pcl_frontier::PointCloudMap<pcl::PointXYZ> map;
    * map.setMinPointDistance (0.1);
    * const pcl::Indices added = map.insert (*scan, sensor_pose);   // scan in the sensor frame
    * pcl_frontier::FrontierDetection<pcl::PointXYZ> fd;
    * fd.setInputCloud (map.getCloud ());
    * \endcode
    *
    * With setScanRegistration (true), insert (scan, sensor_pose) first aligns the scan to the
    * map near it (ScanRegistration) and inserts it at the aligned pose; clear() forgets the
    * correction.
    *
    * With setSeeThroughRemoval (true), insert (scan, sensor_pose) first removes the map points
    * that the scan's rays pass through, clearly in front of their returns, once min_scans scans
    * have seen them through (SeeThroughParameters): the trail of a moving thing or a
    * wrong point goes, a wall stays. The map is then compacted: the points after a removed one
    * move down, in order, and getLastRemoval() says which went (MapRemoval: old -> new index);
    * IncrementalFrontiers::update (getLastRemoval ()) follows it exactly. Only the map points in
    * the box of the scan's rays are looked at (the cell table), each against a spherical range
    * image of the scan.
    *
    * Memory: the cell table (16 bytes per slot, 3/8 to 3/4 full; a 4 MPD cell of a surface
    * holds about 10 map points) and a 4-byte chain link per point, beyond the points themselves:
    * about 6 to 10 bytes per point on a surface.
    * \ingroup mapping
    * \methodsource
    */
  template <typename PointT>
  class PointCloudMap
  {
    public:
      using PointCloud = pcl::PointCloud<PointT>;
      using PointCloudPtr = typename PointCloud::Ptr;
      using PointCloudConstPtr = typename PointCloud::ConstPtr;

      /** \brief An empty map with the default MPD (FrontierDefaults::min_point_distance). */
      PointCloudMap ();

      /** \brief Set the minimal point distance MPD, in metres (default 0.1); it must be positive
        * and finite (otherwise a PCL_ERROR and the MPD is unchanged). Points already in the map are
        * kept; the new MPD applies to later inserts. */
      void
      setMinPointDistance (double mpd);

      /** \brief Get the minimal point distance MPD, in metres. */
      inline double
      getMinPointDistance () const
      {
        return (min_point_distance_);
      }

      /** \brief Set the number of OpenMP threads of insert(); 0 (the default) uses all cores.
        * (1 without OpenMP.) An insert uses at most one thread per kMinPointsPerThread (32768)
        * scan points (threadCountForWork): a lidar scan after a VoxelGrid runs on one. The map is the same for every thread count: the points are tested against the map as
        * it was in parallel, then against the points added before them in scan order. */
      void
      setNumberOfThreads (unsigned int nr_threads = 0);

      /** \brief The number of OpenMP threads of insert(). */
      inline unsigned int
      getNumberOfThreads () const
      {
        return (threads_);
      }

      /** \brief Align each scan of insert (scan, sensor_pose) to the map before inserting it
        * (ScanRegistration, configured through getRegistration()): \a sensor_pose is then the
        * odometry pose, and the scan goes in at the aligned pose, or, when the alignment is
        * rejected, at the odometry pose moved by the correction found so far (default false: an
        * alignment costs more than the frontier update of a scan). */
      inline void
      setScanRegistration (bool enable)
      {
        register_scans_ = enable;
      }

      /** \brief Whether scans are aligned before they are inserted. */
      inline bool
      getScanRegistration () const
      {
        return (register_scans_);
      }

      /** \brief The registration: its parameters, the correction and the counts. */
      inline ScanRegistration&
      getRegistration ()
      {
        return (registration_);
      }

      /** \brief The registration (see getRegistration ()). */
      inline const ScanRegistration&
      getRegistration () const
      {
        return (registration_);
      }

      /** \brief What the alignment of the last insert (scan, sensor_pose) did (attempted false
        * without setScanRegistration (true)). */
      inline const RegistrationResult&
      getLastRegistration () const
      {
        return (last_registration_);
      }

      /** \brief Remove the map points that later scans see through, in insert (scan,
        * sensor_pose), before the scan's points go in (default false: it changes indices, which
        * every per-point array of the caller then follows through getLastRemoval(), and costs a
        * range image and a test of the map points within the scan's reach per scan, plus a
        * compaction of the map when points go). */
      inline void
      setSeeThroughRemoval (bool enable)
      {
        see_through_ = enable;
      }

      /** \brief Whether see-through removal is on. */
      inline bool
      getSeeThroughRemoval () const
      {
        return (see_through_);
      }

      /** \brief Set the parameters of the see-through removal (see SeeThroughParameters for the
        * units and defaults); invalid ones give a PCL_ERROR and keep the current ones. */
      void
      setSeeThroughParameters (const SeeThroughParameters& parameters);

      /** \brief The parameters of the see-through removal. */
      inline const SeeThroughParameters&
      getSeeThroughParameters () const
      {
        return (see_through_parameters_);
      }

      /** \brief The points the last insert (scan, sensor_pose) removed (empty without
        * see-through removal). */
      inline const MapRemoval<PointT>&
      getLastRemoval () const
      {
        return (last_removal_);
      }

      /** \brief The number of points removed since clear(). */
      inline std::size_t
      getRemovedCount () const
      {
        return (removed_count_);
      }

      /** \brief Transform \a scan (sensor frame) by \a sensor_pose into the world frame (as
        * pcl::transformPointCloud, with normals rotated for point types that have them) and insert
        * it; with setScanRegistration (true) the scan is aligned to the map first, with
        * setSeeThroughRemoval (true) the points it sees through are removed then.
        * \return the indices into getCloud() of the points that were added, in scan order */
      pcl::Indices
      insert (const PointCloud& scan, const Eigen::Affine3f& sensor_pose);

      /** \brief Insert points that are already in the world frame.
        * \return the indices into getCloud() of the points that were added, in input order */
      pcl::Indices
      insert (const PointCloud& world_points);

      /** \brief The map, in the world frame (the same cloud object for the life of the map; it
        * grows with every insert, and shrinks by the points see-through removal takes). */
      inline PointCloudConstPtr
      getCloud () const
      {
        return (cloud_);
      }

      /** \brief Number of map points. */
      inline std::size_t
      size () const
      {
        return (cloud_->size ());
      }

      /** \brief Remove every point (the cloud object stays the same). */
      void
      clear ();

      /** \brief Bytes held beyond the points themselves (cell table and chain links). */
      std::size_t
      overheadBytes () const;

    private:
      /** \brief Whether a map point of index \a lowest or above lies closer than MPD to
        * (x, y, z), whose cell is \a cell. */
      bool
      occupied (const CellCoordinates& cell, double x, double y, double z,
                std::uint32_t lowest) const;

      /** \brief The see-through removal of insert (scan, sensor_pose): count the map points
        * \a scan (sensor frame, at \a sensor_pose) sees through, remove those at the count,
        * into last_removal_. */
      void
      removeSeenThrough (const PointCloud& scan, const Eigen::Affine3f& sensor_pose);

      /** \brief Test the map points of the cells in the box [lo, hi] within the image's reach
        * against \a image (map points in the sensor frame by \a to_sensor) and count them; the
        * points at min_scans are appended to \a removed (unsorted). */
      void
      countSeenThrough (const SphericalRangeImage& image, const Eigen::Affine3d& to_sensor,
                        const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                        pcl::Indices& removed);

      /** \brief The first points (chain heads) of the cells in the box [c_lo, c_hi] whose
        * centre lies within \a reach metres of \a sensor (world frame). */
      std::vector<std::uint32_t>
      cellsInReach (const Eigen::Vector3d& sensor, double reach, const CellCoordinates& c_lo,
                    const CellCoordinates& c_hi) const;

      /** \brief Remove the points last_removal_.removed (ascending) from the cloud, the counts
        * and the cell table. */
      void
      compactRemoved ();

      /** \brief Rebuild the cell table for the current MPD. */
      void
      rebuildCells ();

      /** \brief MPD, in metres. */
      double min_point_distance_ = FrontierDefaults::min_point_distance;
      /** \brief OpenMP threads of insert(). */
      unsigned int threads_ = 1;
      /** \brief 1 / cell size; the cell is 4 MPD (enlarged by 1e-5 relative), so the MPD ball is
        * a quarter cell: a point closer than MPD to a point in the lowest (highest) quarter of a
        * cell along an axis lies in that cell or the one below (above), and to a point in the
        * middle half in that cell alone, with 1e-4 cell to spare, far beyond the rounding of the
        * products (an ulp of 2^31 cells is 5e-7 cells). */
      double inverse_cell_size_ = 0.0;
      /** \brief The map. */
      PointCloudPtr cloud_;
      /** \brief Cell -> first point of the cell. */
      CellTable cells_;
      /** \brief Point -> next point of the same cell (CellTable::kEmpty ends the chain); grown
        * in place (GrowingArray). */
      GrowingArray<std::uint32_t> next_;
      /** \brief Whether insert (scan, sensor_pose) aligns first. */
      bool register_scans_ = false;
      /** \brief The scan-to-map alignment and its correction of the odometry. */
      ScanRegistration registration_;
      /** \brief The last alignment's outcome. */
      RegistrationResult last_registration_;
      /** \brief Whether insert (scan, sensor_pose) removes seen-through points. */
      bool see_through_ = false;
      /** \brief The see-through removal's parameters. */
      SeeThroughParameters see_through_parameters_;
      /** \brief Per point: the scans that saw it through since one last saw it. */
      std::vector<std::uint8_t> see_through_counts_;
      /** \brief The last insert (scan, sensor_pose)'s removal. */
      MapRemoval<PointT> last_removal_;
      /** \brief Points removed since clear(). */
      std::size_t removed_count_ = 0;
  };
} // namespace pcl_frontier

#ifdef PCL_NO_PRECOMPILE
#include <pcl_frontier/mapping/impl/point_cloud_map.hpp>
#endif
