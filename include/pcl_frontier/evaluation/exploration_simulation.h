/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file exploration_simulation.h
 *  \brief ExplorationSimulation: the method's chapter 4 chain, scan by scan, on a simulated
 *  world, with the OctoMap voxel-frontier baseline beside it (part of the pcl_frontier::sim
 *  library).
 */
#pragma once

#include <pcl_frontier/filters/frontier_defaults.h>
#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/mapping/incremental_frontiers.h>
#include <pcl_frontier/sim/lidar_simulator.h>
#include <pcl_frontier/mapping/point_cloud_map.h>
#include <pcl_frontier/evaluation/surface_ground_truth.h>
#include <pcl_frontier/evaluation/voxel_frontier_detector.h>
#include <pcl_frontier/sim/world.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/search.h>

#include <Eigen/Geometry>

#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

namespace pcl_frontier
{
  /** \brief The neighbour search of ExplorationSimulation's local frontier update. Both give
    * the same frontier labels (a test checks it). */
  enum class ExplorationSearch
  {
    /** \brief IncrementalFrontiers over a search::CellHash of the whole map, kept across scans
      * (the block-wise fast path; the default). */
    CellHash,
    /** \brief A pcl::search::KdTree (KdTreeFLANN) built each scan over the map points within
      * 2 LNR of the added points, radius searches through the virtual Search interface. */
    KdTree
  };

  /** \brief The parameters of both methods in an ExplorationSimulation. */
  struct ExplorationParameters
  {
      /** \brief Minimal point distance MPD of the point-cloud map, in metres (default
        * FrontierDefaults::min_point_distance). */
      double min_point_distance = FrontierDefaults::min_point_distance;
      /** \brief Local neighbourhood radius LNR, in metres (default FrontierDefaults::radius). */
      double radius = FrontierDefaults::radius;
      /** \brief Score threshold T (default FrontierDefaults::threshold). */
      double threshold = FrontierDefaults::threshold;
      /** \brief Leaf size of the pcl::VoxelGrid applied to each scan, in metres (default MPD,
        * FrontierDefaults::min_point_distance, so both methods see the same scan density). */
      double voxel_leaf = FrontierDefaults::min_point_distance;
      /** \brief OctoMap resolution of the voxel baseline, in metres (default MPD,
        * FrontierDefaults::min_point_distance, like for like with the point-cloud map). */
      double octomap_resolution = FrontierDefaults::min_point_distance;
      /** \brief Also run the chain with the PlaneProjectionFilter instead of the
        * NeighbourCountFilter (default false). */
      bool plane_projection = false;
      /** \brief T_p of the PlaneProjectionFilter (default
        * FrontierDefaults::projected_threshold). */
      double projected_threshold = FrontierDefaults::projected_threshold;
      /** \brief Append the HoleFilter, with its defaults, to each chain (default false); needs
        * ExplorationSearch::CellHash. */
      bool hole_filter = false;
      /** \brief OpenMP threads for ray casting and frontier detection; 0 (default) all cores. */
      unsigned int threads = 0;
      /** \brief The neighbour search of the frontier update (default ExplorationSearch::CellHash). */
      ExplorationSearch search = ExplorationSearch::CellHash;
      /** \brief Run the point-cloud chain's frontier update (default true); false keeps only
        * the map, e.g. for a voxel-frontier run that plans on the point-cloud map. */
      bool point_cloud_frontiers = true;
      /** \brief Run the OctoMap voxel baseline (default true). */
      bool voxel_baseline = true;
      /** \brief Align each scan to the map before it is inserted (PointCloudMap's
        * ScanRegistration, its defaults); both maps then take the scan at the aligned pose
        * (default false). */
      bool register_scans = false;
      /** \brief The registration of register_scans (default
        * RegistrationMethod::GeneralizedIcp). */
      RegistrationMethod registration_method = RegistrationMethod::GeneralizedIcp;
      /** \brief Remove the map points later scans see through (PointCloudMap's see-through
        * removal, its defaults); needs ExplorationSearch::CellHash (default false). */
      bool see_through = false;
      /** \brief Speed of the sensor along its true poses, in metres per second, for the scans'
        * clock: a scan's time is the distance travelled straight from pose to pose since the
        * first scan, divided by it; the world's moving objects stand where that time puts them
        * (default 1; > 0). */
      double sensor_speed = 1.0;
  };

  /** \brief What one scan did and cost; times in milliseconds. */
  struct ScanRecord
  {
      std::size_t scan = 0;            ///< index, from 0
      std::size_t beams = 0;           ///< beams cast
      std::size_t scan_points = 0;     ///< beams that returned
      std::size_t filtered_points = 0; ///< after pcl::VoxelGrid
      std::size_t added_points = 0;    ///< added to the point-cloud map
      std::size_t rescored_points = 0; ///< map points whose frontier test was redone
      std::size_t map_points = 0;      ///< map size after the scan
      std::size_t point_cloud_frontiers = 0;
      std::size_t plane_projection_frontiers = 0;
      std::size_t voxel_frontiers = 0;
      double raycast_ms = 0.0;      ///< lidar simulation (not part of either method)
      double ground_truth_ms = 0.0; ///< marking observed surface (not part of either method)
      double voxel_filter_ms = 0.0; ///< pcl::VoxelGrid, shared by both methods
      double mapper_ms = 0.0; ///< PointCloudMap::insert (and the kd-tree path's LNR cell index)
      double frontier_ms =
        0.0; ///< frontier update with the neighbour-count filter (search included)
      double plane_projection_ms = 0.0;     ///< the same with the plane-projection filter
      double frontier_cpu_ms = 0.0;         ///< CPU time of frontier_ms, all threads (std::clock)
      double plane_projection_cpu_ms = 0.0; ///< CPU time of plane_projection_ms, all threads
      double octomap_insert_ms = 0.0;       ///< OctoMap ray casting
      double voxel_frontier_ms = 0.0;       ///< voxel frontier update
      double mapper_cpu_ms = 0.0;           ///< CPU time of mapper_ms, all threads (std::clock)
      double voxel_cpu_ms = 0.0;            ///< CPU time of OctoMap insert + voxel frontier update
      /** \brief The scan's alignment to the map (attempted false without register_scans); its
        * pose is the one both maps took the scan at. */
      RegistrationResult registration;
      /** \brief Map points the scan's see-through removal took out (0 without see_through). */
      std::size_t removed_points = 0;
      /** \brief Of those, the ones within 2 MPD of the true surface (static surface taken). */
      std::size_t removed_near_surface = 0;
  };

  /** \brief ExplorationSimulation runs the chain of the method's chapter 4 on a World, one
    * sensor pose at a time:
    *
    *   lidar scan -> pcl::VoxelGrid -> PointCloudMap::insert (MPD) -> FrontierDetection with the
    *   NeighbourCountFilter, and beside it VoxelFrontierDetector (OctoMap) on the same filtered
    *   scan, while SurfaceGroundTruth records what the raw scan observed.
    *
    * The frontier update is local and exact: after each insert only the map points within LNR of
    * an added point can change their score, so only they are tested again. By default
    * (ExplorationSearch::CellHash) one IncrementalFrontiers per chain (neighbour count, and plane
    * projection when enabled) keeps a search::CellHash of the whole map and rescores those points
    * through its block-wise path; with ExplorationSearch::KdTree a kd-tree is built each scan over
    * the map points within 2 LNR of the added points instead. Either way the result equals
    * FrontierDetection on the whole map (detectOnWholeMap(), detectOnWholeMapWithPlaneProjection()),
    * at a cost that follows the scan, not the map.
    * \ingroup evaluation
    * \methodsource
    */
  class ExplorationSimulation
  {
    public:
      using Cloud = pcl::PointCloud<pcl::PointXYZ>;

      ExplorationSimulation ();

      /** \brief Set both methods' parameters (defaults: ExplorationParameters). Call before
        * setWorld(). */
      inline void
      setParameters (const ExplorationParameters& parameters)
      {
        parameters_ = parameters;
      }

      /** \brief Get both methods' parameters. */
      inline const ExplorationParameters&
      getParameters () const
      {
        return (parameters_);
      }

      /** \brief The lidar (beam pattern, noise, seed); configure it before the first step(). */
      inline LidarSimulator&
      getLidar ()
      {
        return (lidar_);
      }

      /** \brief The ground truth (its sampling and matching distances); configure it before
        * setWorld(). */
      inline SurfaceGroundTruth&
      getGroundTruth ()
      {
        return (ground_truth_);
      }

      /** \brief The ground truth. */
      inline const SurfaceGroundTruth&
      getGroundTruth () const
      {
        return (ground_truth_);
      }

      /** \brief Check the parameters, take \a world (BVH, ground-truth samples) and reset both
        * maps. False with a PCL_ERROR on an invalid parameter or an empty world. */
      bool
      setWorld (const World& world);

      /** \brief Scan from \a sensor_pose and update both methods; \a record says what it cost.
        * False when no world is set. The voxel baseline runs on a thread of its own (this one
        * waits for it), whose malloc arena keeps OctoMap's freed nodes apart from the point-cloud
        * chain's allocations: each method's time counts its own allocator work only. */
      bool
      step (const Eigen::Affine3f& sensor_pose, ScanRecord& record);

      /** \brief As step (sensor_pose, record), but both maps take the scan at \a mapper_pose,
        * the pose the mapper believes (e.g. with odometry drift), while the lidar scans and the
        * ground truth observes from the true \a sensor_pose. */
      bool
      step (const Eigen::Affine3f& sensor_pose, const Eigen::Affine3f& mapper_pose,
            ScanRecord& record);

      /** \brief The time of the last step()'s scan, in seconds (ExplorationParameters::
        * sensor_speed). */
      inline double
      getLastScanTime () const
      {
        return (last_scan_time_);
      }

      /** \brief The raw scan of the last step(), in the sensor frame (null before one). */
      inline Cloud::ConstPtr
      getLastScan () const
      {
        return (last_scan_);
      }

      /** \brief The pose both maps took the last step()'s scan at: the mapper pose, or with
        * register_scans the aligned one. */
      inline const Eigen::Affine3f&
      getLastMapperPose () const
      {
        return (last_mapper_pose_);
      }

      /** \brief The share of the point-cloud map's points within \a distance metres of the
        * true surface (of the nearest ground-truth sample; NaN for an empty map). */
      double
      mapSurfaceShare (double distance) const;

      /** \brief The map points see-through removal took out within 2 MPD of the true surface,
        * over the run. */
      inline std::size_t
      getRemovedNearSurface () const
      {
        return (removed_near_surface_);
      }

      /** \brief The map indices the last step() added, ascending. */
      inline const pcl::Indices&
      getLastAdded () const
      {
        return (last_added_);
      }

      /** \brief The neighbour-count chain's IncrementalFrontiers (its scores and labels);
        * maintained with ExplorationSearch::CellHash and point_cloud_frontiers only. */
      inline const IncrementalFrontiers<pcl::PointXYZ>&
      getIncrementalFrontiers () const
      {
        return (count_frontiers_);
      }

      /** \brief The plane-projection chain's IncrementalFrontiers (when enabled). */
      inline const IncrementalFrontiers<pcl::PointXYZ>&
      getPlaneProjectionIncrementalFrontiers () const
      {
        return (plane_projection_frontiers_);
      }

      /** \brief The point-cloud map. */
      inline const PointCloudMap<pcl::PointXYZ>&
      getMap () const
      {
        return (map_);
      }

      /** \brief The voxel baseline. */
      inline const VoxelFrontierDetector<pcl::PointXYZ>&
      getVoxelDetector () const
      {
        return (voxels_);
      }

      /** \brief Indices into the map of the point-cloud chain's frontiers (neighbour-count
        * filter), ascending. */
      pcl::Indices
      getFrontierIndices () const;

      /** \brief Indices of the plane-projection chain's frontiers (empty unless enabled). */
      pcl::Indices
      getPlaneProjectionFrontierIndices () const;

      /** \brief The map points at \a indices. */
      void
      getMapPoints (const pcl::Indices& indices, Cloud& cloud) const;

      /** \brief FrontierDetection with the neighbour-count filter on the whole map, from scratch
        * (what the local update must agree with). */
      pcl::Indices
      detectOnWholeMap () const;

      /** \brief FrontierDetection with the plane-projection filter on the whole map, from
        * scratch (what the plane-projection chain's local update must agree with). */
      pcl::Indices
      detectOnWholeMapWithPlaneProjection () const;

    private:
      using CellKey = std::int64_t;

      CellKey
      cellKey (const pcl::PointXYZ& p) const;

      /** \brief The last insert's see-through removal into \a record: the points removed, and
        * those within 2 MPD of the true surface. */
      void
      countRemoved (ScanRecord& record);

      /** \brief Insert the filtered scan into the map at \a mapper_pose; for
        * ExplorationSearch::KdTree file the added points in cells_ and give the sorted cells they
        * touched. Grows the frontier labels to the map. */
      void
      insertIntoMap (const pcl::PointCloud<pcl::PointXYZ>& filtered,
                     const Eigen::Affine3f& mapper_pose, std::vector<CellKey>& touched);

      /** \brief The voxel baseline's insert and frontier update on the filtered scan, on the
        * baseline's own thread. */
      void
      updateVoxelBaseline (const pcl::PointCloud<pcl::PointXYZ>& filtered,
                           const Eigen::Affine3f& mapper_pose, ScanRecord& record);

      /** \brief ExplorationSearch::CellHash: both chains' IncrementalFrontiers::update(). */
      void
      updateIncremental (ScanRecord& record);

      /** \brief ExplorationSearch::KdTree: build the kd-tree over the map points of cells_
        * within 2 cells of \a touched (the sorted cells of \a added) and rescore the points
        * within LNR of \a added. */
      void
      updateWithKdTree (const pcl::Indices& added, const std::vector<std::int64_t>& touched,
                        ScanRecord& record);

      /** \brief The search surface: the map points within 2 LNR cells of \a touched (every
        * neighbour of a point within LNR of an added point is among them), with their map
        * indices in \a origin. */
      void
      gatherSurface (const std::vector<CellKey>& touched, pcl::PointCloud<pcl::PointXYZ>& local,
                     std::vector<int>& origin) const;

      /** \brief The points of the search surface (\a local_size points in \a tree) to test
        * again: exactly those within LNR of a point of \a added. */
      pcl::IndicesPtr
      nearAdded (const pcl::Indices& added, const pcl::search::Search<pcl::PointXYZ>& tree,
                 std::size_t local_size) const;

      ExplorationParameters parameters_;
      LidarSimulator lidar_;
      SurfaceGroundTruth ground_truth_;
      PointCloudMap<pcl::PointXYZ> map_;
      VoxelFrontierDetector<pcl::PointXYZ> voxels_;
      bool has_world_ = false;
      std::size_t scans_ = 0;
      Cloud::ConstPtr last_scan_;
      pcl::Indices last_added_;
      Eigen::Affine3f last_mapper_pose_ = Eigen::Affine3f::Identity ();
      /** The true surface's samples, indexed on the first removal of a run. */
      pcl::search::Search<pcl::PointXYZ>::Ptr surface_search_;
      std::size_t removed_near_surface_ = 0;
      /** The scans' clock: true sensor distance travelled, last true position, last time. */
      double travelled_ = 0.0;
      Eigen::Vector3f last_sensor_position_ = Eigen::Vector3f::Zero ();
      double last_scan_time_ = 0.0;
      /** IncrementalFrontiers of the neighbour-count chain and of the plane-projection chain
        * (ExplorationSearch::CellHash). */
      IncrementalFrontiers<pcl::PointXYZ> count_frontiers_;
      IncrementalFrontiers<pcl::PointXYZ> plane_projection_frontiers_;
      /** LNR-sized cell -> map indices in it (ExplorationSearch::KdTree). */
      std::unordered_map<CellKey, std::vector<int> > cells_;
      std::vector<std::uint8_t> frontier_;
      std::vector<std::uint8_t> plane_projection_frontier_;
      /** The thread that runs the voxel baseline (its own malloc arena), shared by copies. */
      struct BaselineThread;
      std::shared_ptr<BaselineThread> baseline_thread_;
  };
} // namespace pcl_frontier
