/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/evaluation/exploration_simulation.h>
#include <pcl_frontier/common/thread_count.h>
#include <pcl_frontier/filters/neighbour_count_filter.h>
#include <pcl_frontier/filters/hole_filter.h>
#include <pcl_frontier/filters/plane_projection_filter.h>

#include <pcl/common/transforms.h>
#include <pcl/console/print.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <condition_variable>
#include <functional>
#include <limits>
#include <mutex>
#include <thread>
#include <unordered_set>

namespace pcl_frontier
{
  namespace
  {
    using Clock = std::chrono::steady_clock;

    double
    millisecondsSince (Clock::time_point& start)
    {
      const Clock::time_point now = Clock::now ();
      const double ms = std::chrono::duration<double, std::milli> (now - start).count ();
      start = now;
      return (ms);
    }

    /** Process CPU time (all threads) since \a start, in ms; resets \a start. On a shared
      * machine it follows the work, where the wall time follows the load. */
    double
    cpuMillisecondsSince (std::clock_t& start)
    {
      const std::clock_t now = std::clock ();
      const double ms = 1000.0 * static_cast<double> (now - start) / CLOCKS_PER_SEC;
      start = now;
      return (ms);
    }

    std::int64_t
    packCell (int x, int y, int z)
    {
      return ((static_cast<std::int64_t> (x & 0x1FFFFF) << 42) |
              (static_cast<std::int64_t> (y & 0x1FFFFF) << 21) |
              static_cast<std::int64_t> (z & 0x1FFFFF));
    }

    void
    unpackCell (std::int64_t key, int& x, int& y, int& z)
    {
      auto field = [] (std::int64_t v)
      {
        const int f = static_cast<int> (v & 0x1FFFFF);
        return (f >= 0x100000 ? f - 0x200000 : f);
      };
      x = field (key >> 42);
      y = field (key >> 21);
      z = field (key);
    }

    /** The cells within \a ring cells (Chebyshev) of \a cells. */
    std::unordered_set<std::int64_t>
    dilate (const std::vector<std::int64_t>& cells, int ring)
    {
      std::unordered_set<std::int64_t> out;
      out.reserve (cells.size () * (2 * ring + 1) * (2 * ring + 1) * 2);
      for (const auto key : cells)
      {
        int x, y, z;
        unpackCell (key, x, y, z);
        for (int dx = -ring; dx <= ring; ++dx)
          for (int dy = -ring; dy <= ring; ++dy)
            for (int dz = -ring; dz <= ring; ++dz)
              out.insert (packCell (x + dx, y + dy, z + dz));
      }
      return (out);
    }

    /** Whether the search of \a p serves the hole filter and see-through removal (the
      * cell_hash one); a PCL_ERROR when not. */
    bool
    searchSuits (const ExplorationParameters& p)
    {
      if (!(p.hole_filter || p.see_through) || p.search == ExplorationSearch::CellHash)
        return (true);
      PCL_ERROR ("[pcl_frontier::ExplorationSimulation::setWorld] The %s needs the cell_hash "
                 "search: the kd-tree update %s.\n",
                 p.hole_filter ? "hole filter" : "see-through removal",
                 p.hole_filter ? "rescores within LNR only" : "does not follow removed points");
      return (false);
    }

    /** Empty \a map and set it up as \a p says. */
    void
    resetMap (PointCloudMap<pcl::PointXYZ>& map, const ExplorationParameters& p)
    {
      map.clear ();
      map.setMinPointDistance (p.min_point_distance);
      map.setNumberOfThreads (p.threads);
      map.setScanRegistration (p.register_scans);
      map.getRegistration ().setMethod (p.registration_method);
      map.setSeeThroughRemoval (p.see_through);
    }

    template <typename Filter>
    void
    configure (FrontierDetection<pcl::PointXYZ>& detector, const ExplorationParameters& p,
               const typename Filter::Ptr& filter)
    {
      detector.setMinPointDistance (p.min_point_distance);
      detector.setRadiusSearch (p.radius);
      detector.setThreshold (p.threshold);
      detector.setNumberOfThreads (p.threads);
      detector.setFalsePositiveFilters ({filter});
      if (p.hole_filter)
        detector.addFalsePositiveFilter (pcl::make_shared<HoleFilter<pcl::PointXYZ> > ());
    }
  } // namespace

  /** A thread that runs one job at a time for the caller, which waits for it. */
  struct ExplorationSimulation::BaselineThread
  {
      BaselineThread ()
        : thread_ (
            [this]
            {
              loop ();
            })
      {
      }

      ~BaselineThread ()
      {
        {
          std::lock_guard<std::mutex> lock (mutex_);
          stop_ = true;
        }
        signal_.notify_all ();
        thread_.join ();
      }

      /** Run \a job on the thread and return when it is done. */
      void
      run (const std::function<void ()>& job)
      {
        std::unique_lock<std::mutex> lock (mutex_);
        job_ = &job;
        signal_.notify_all ();
        signal_.wait (lock,
                      [this]
                      {
                        return (job_ == nullptr);
                      });
      }

    private:
      void
      loop ()
      {
        std::unique_lock<std::mutex> lock (mutex_);
        while (true)
        {
          signal_.wait (lock,
                        [this]
                        {
                          return (stop_ || job_ != nullptr);
                        });
          if (stop_)
            return;
          (*job_) ();
          job_ = nullptr;
          signal_.notify_all ();
        }
      }

      std::mutex mutex_;
      std::condition_variable signal_;
      const std::function<void ()>* job_ = nullptr;
      bool stop_ = false;
      std::thread thread_;
  };

  ExplorationSimulation::ExplorationSimulation () : baseline_thread_ (new BaselineThread)
  {
  }

  ExplorationSimulation::CellKey
  ExplorationSimulation::cellKey (const pcl::PointXYZ& p) const
  {
    const double inv = 1.0 / parameters_.radius;
    return (packCell (static_cast<int> (std::floor (p.x * inv)),
                      static_cast<int> (std::floor (p.y * inv)),
                      static_cast<int> (std::floor (p.z * inv))));
  }

  bool
  ExplorationSimulation::setWorld (const World& world)
  {
    has_world_ = false;
    const ExplorationParameters& p = parameters_;
    const std::pair<const char*, double> positive[] = {
      {"minimal point distance MPD", p.min_point_distance},
      {"LNR radius", p.radius},
      {"voxel filter leaf", p.voxel_leaf},
      {"OctoMap resolution", p.octomap_resolution},
      {"sensor speed (m/s)", p.sensor_speed}};
    for (const auto& value : positive)
      if (!(value.second > 0.0) || !std::isfinite (value.second))
      {
        PCL_ERROR ("[pcl_frontier::ExplorationSimulation::setWorld] Invalid %s %g m: it must be "
                   "positive.\n",
                   value.first, value.second);
        return (false);
      }
    if (!(p.radius > p.min_point_distance))
    {
      PCL_ERROR ("[pcl_frontier::ExplorationSimulation::setWorld] Invalid LNR radius %g m: it must "
                 "exceed MPD = %g m.\n",
                 p.radius, p.min_point_distance);
      return (false);
    }
    if (!(p.threshold > 0.0 && p.threshold < 1.0) ||
        !(p.projected_threshold > 0.0 && p.projected_threshold < 1.0))
    {
      PCL_ERROR (
        "[pcl_frontier::ExplorationSimulation::setWorld] Invalid threshold T = %g or T_p = "
        "%g: both must lie in (0, 1).\n",
        p.threshold, p.projected_threshold);
      return (false);
    }
    if (!searchSuits (p))
      return (false);
    if (world.empty ())
    {
      PCL_ERROR ("[pcl_frontier::ExplorationSimulation::setWorld] The world has no triangle.\n");
      return (false);
    }
    if (!ground_truth_.setWorld (world))
      return (false);
    lidar_.setWorld (world);
    lidar_.setNumberOfThreads (p.threads);
    resetMap (map_, p);
    voxels_.setResolution (p.octomap_resolution);
    cells_.clear ();
    if (p.search == ExplorationSearch::CellHash)
    {
      auto count = pcl::make_shared<FrontierDetection<pcl::PointXYZ> > ();
      configure<NeighbourCountFilter<pcl::PointXYZ> > (
        *count, p, pcl::make_shared<NeighbourCountFilter<pcl::PointXYZ> > ());
      count_frontiers_.setDetector (count);
      count_frontiers_.setInputCloud (map_.getCloud ());
      if (p.plane_projection)
      {
        auto filter = pcl::make_shared<PlaneProjectionFilter<pcl::PointXYZ> > ();
        filter->setProjectedThreshold (p.projected_threshold);
        auto projected = pcl::make_shared<FrontierDetection<pcl::PointXYZ> > ();
        configure<PlaneProjectionFilter<pcl::PointXYZ> > (*projected, p, filter);
        plane_projection_frontiers_.setDetector (projected);
        plane_projection_frontiers_.setInputCloud (map_.getCloud ());
      }
    }
    frontier_.clear ();
    plane_projection_frontier_.clear ();
    last_scan_.reset ();
    last_added_.clear ();
    last_mapper_pose_ = Eigen::Affine3f::Identity ();
    surface_search_.reset ();
    removed_near_surface_ = 0;
    travelled_ = last_scan_time_ = 0.0;
    scans_ = 0;
    has_world_ = true;
    return (true);
  }

  bool
  ExplorationSimulation::step (const Eigen::Affine3f& sensor_pose, ScanRecord& record)
  {
    return (step (sensor_pose, sensor_pose, record));
  }

  bool
  ExplorationSimulation::step (const Eigen::Affine3f& sensor_pose,
                               const Eigen::Affine3f& mapper_pose, ScanRecord& record)
  {
    record = ScanRecord ();
    if (!has_world_)
    {
      PCL_ERROR ("[pcl_frontier::ExplorationSimulation::step] No world set.\n");
      return (false);
    }
    const ExplorationParameters& p = parameters_;
    record.scan = scans_++;
    record.beams = static_cast<std::size_t> (lidar_.getBeamPattern ().beams ());
    if (record.scan > 0)
      travelled_ +=
        static_cast<double> ((sensor_pose.translation () - last_sensor_position_).norm ());
    last_sensor_position_ = sensor_pose.translation ();
    last_scan_time_ = travelled_ / p.sensor_speed;
    lidar_.setTime (last_scan_time_);
    Clock::time_point clock = Clock::now ();

    Cloud::Ptr raw (new Cloud);
    if (!lidar_.scan (sensor_pose, *raw))
      return (false);
    record.scan_points = raw->size ();
    record.raycast_ms = millisecondsSince (clock);
    last_scan_ = raw;

    Cloud raw_world;
    pcl::transformPointCloud (*raw, raw_world, sensor_pose);
    ground_truth_.observe (raw_world);
    record.ground_truth_ms = millisecondsSince (clock);

    Cloud::Ptr filtered (new Cloud);
    pcl::VoxelGrid<pcl::PointXYZ> grid;
    const auto leaf = static_cast<float> (p.voxel_leaf);
    grid.setLeafSize (leaf, leaf, leaf);
    grid.setInputCloud (raw);
    grid.filter (*filtered);
    record.filtered_points = filtered->size ();
    record.voxel_filter_ms = millisecondsSince (clock);

    // The point-cloud chain: map insert, then the local frontier update.
    std::clock_t cpu = std::clock ();
    std::vector<CellKey> touched;
    insertIntoMap (*filtered, mapper_pose, touched);
    if (p.register_scans)
    {
      record.registration = map_.getLastRegistration ();
      last_mapper_pose_ = record.registration.pose;
    }
    else
      last_mapper_pose_ = mapper_pose;
    const pcl::Indices& added = last_added_;
    const Cloud& map = *map_.getCloud ();
    record.added_points = added.size ();
    record.map_points = map.size ();
    record.mapper_ms = millisecondsSince (clock);
    record.mapper_cpu_ms = cpuMillisecondsSince (cpu);

    countRemoved (record);
    if ((!added.empty () || record.removed_points > 0) && p.point_cloud_frontiers)
    {
      if (p.search == ExplorationSearch::KdTree)
        updateWithKdTree (added, touched, record);
      else
        updateIncremental (record);
    }
    plane_projection_frontier_.resize (p.plane_projection ? map.size () : 0, 0);
    record.point_cloud_frontiers =
      static_cast<std::size_t> (std::count (frontier_.begin (), frontier_.end (), 1));
    record.plane_projection_frontiers = static_cast<std::size_t> (
      std::count (plane_projection_frontier_.begin (), plane_projection_frontier_.end (), 1));

    // The voxel baseline on the same filtered scan.
    if (p.voxel_baseline)
      updateVoxelBaseline (*filtered, last_mapper_pose_, record);
    return (true);
  }

  double
  ExplorationSimulation::mapSurfaceShare (double distance) const
  {
    const Cloud& map = *map_.getCloud ();
    const Cloud& samples = ground_truth_.getSamples ();
    if (map.empty () || samples.empty ())
      return (std::numeric_limits<double>::quiet_NaN ());
    pcl::KdTreeFLANN<pcl::PointXYZ> tree (false);
    tree.setInputCloud (Cloud::ConstPtr (&samples, [] (const Cloud*) {}));
    const auto n = static_cast<std::ptrdiff_t> (map.size ());
    const auto sqr = static_cast<float> (distance * distance);
    std::size_t near = 0;
    [[maybe_unused]] const auto threads = static_cast<int> (threadCount (parameters_.threads));
#pragma omp parallel for num_threads(threads) schedule(static) reduction(+ : near)
    for (std::ptrdiff_t i = 0; i < n; ++i)
    {
      pcl::Indices index (1);
      std::vector<float> sqr_distance (1);
      if (tree.nearestKSearch (map[i], 1, index, sqr_distance) == 1 && sqr_distance[0] <= sqr)
        ++near;
    }
    return (static_cast<double> (near) / static_cast<double> (map.size ()));
  }

  void
  ExplorationSimulation::countRemoved (ScanRecord& record)
  {
    const auto& removed = map_.getLastRemoval ().points;
    record.removed_points = removed.size ();
    if (removed.empty ())
      return;
    if (!surface_search_)
    {
      surface_search_.reset (new pcl::search::KdTree<pcl::PointXYZ> (false));
      surface_search_->setInputCloud (
        Cloud::ConstPtr (&ground_truth_.getSamples (), [] (const Cloud*) {}));
    }
    const double near = 2.0 * parameters_.min_point_distance;
    pcl::Indices index;
    std::vector<float> sqr_distance;
    for (const auto& point : removed)
      if (surface_search_->nearestKSearch (point, 1, index, sqr_distance) == 1 &&
          sqr_distance[0] <= static_cast<float> (near * near))
        ++record.removed_near_surface;
    removed_near_surface_ += record.removed_near_surface;
  }

  void
  ExplorationSimulation::insertIntoMap (const Cloud& filtered, const Eigen::Affine3f& mapper_pose,
                                        std::vector<CellKey>& touched)
  {
    const ExplorationParameters& p = parameters_;
    last_added_ = map_.insert (filtered, mapper_pose);
    // Removed points take their labels with them (the arrays had one per point before).
    map_.getLastRemoval ().compact (frontier_);
    map_.getLastRemoval ().compact (plane_projection_frontier_);
    const pcl::Indices& added = last_added_;
    const Cloud& map = *map_.getCloud ();
    if (p.search == ExplorationSearch::KdTree)
    {
      touched.reserve (added.size ());
      for (const auto index : added)
      {
        const CellKey key = cellKey (map[index]);
        cells_[key].push_back (static_cast<int> (index));
        touched.push_back (key);
      }
      std::sort (touched.begin (), touched.end ());
      touched.erase (std::unique (touched.begin (), touched.end ()), touched.end ());
    }
    frontier_.resize (map.size (), 0);
    if (p.plane_projection)
      plane_projection_frontier_.resize (map.size (), 0);
  }

  void
  ExplorationSimulation::updateVoxelBaseline (const Cloud& filtered,
                                              const Eigen::Affine3f& mapper_pose,
                                              ScanRecord& record)
  {
    // On a thread of its own that this one waits for: glibc gives that thread its own malloc
    // arena, so the many small nodes OctoMap frees are tidied by OctoMap's own later
    // allocations, never by the point-cloud chain's. The caller waits, so the process CPU time
    // over the job is the job's own.
    baseline_thread_->run (
      [&]
      {
        Cloud filtered_world;
        pcl::transformPointCloud (filtered, filtered_world, mapper_pose);
        Clock::time_point start = Clock::now ();
        std::clock_t voxel_cpu = std::clock ();
        voxels_.insertScan (filtered_world, Eigen::Vector3f (mapper_pose.translation ()));
        record.octomap_insert_ms = millisecondsSince (start);
        voxels_.updateFrontiers ();
        record.voxel_frontier_ms = millisecondsSince (start);
        record.voxel_cpu_ms = cpuMillisecondsSince (voxel_cpu);
        record.voxel_frontiers = voxels_.size ();
      });
  }

  void
  ExplorationSimulation::updateIncremental (ScanRecord& record)
  {
    const ExplorationParameters& p = parameters_;
    Clock::time_point clock = Clock::now ();
    std::clock_t cpu = std::clock ();
    const auto changes = count_frontiers_.update (map_.getLastRemoval ());
    const std::vector<std::uint8_t>& labels = count_frontiers_.getLabels ();
    for (const auto i : changes.rescored)
      frontier_[i] = labels[i];
    record.rescored_points = changes.rescored.size ();
    record.frontier_ms = millisecondsSince (clock);
    record.frontier_cpu_ms = cpuMillisecondsSince (cpu);
    if (p.plane_projection)
    {
      const auto projected = plane_projection_frontiers_.update (map_.getLastRemoval ());
      const std::vector<std::uint8_t>& projected_labels = plane_projection_frontiers_.getLabels ();
      for (const auto i : projected.rescored)
        plane_projection_frontier_[i] = projected_labels[i];
      record.plane_projection_ms = millisecondsSince (clock);
      record.plane_projection_cpu_ms = cpuMillisecondsSince (cpu);
    }
  }

  void
  ExplorationSimulation::gatherSurface (const std::vector<CellKey>& touched, Cloud& local,
                                        std::vector<int>& origin) const
  {
    const Cloud& map = *map_.getCloud ();
    const std::unordered_set<CellKey> surface = dilate (touched, 2);
    std::vector<CellKey> surface_sorted (surface.begin (), surface.end ());
    std::sort (surface_sorted.begin (), surface_sorted.end ());
    for (const auto key : surface_sorted)
    {
      const auto it = cells_.find (key);
      if (it == cells_.end ())
        continue;
      for (const int index : it->second)
      {
        local.push_back (map[index]);
        origin.push_back (index);
      }
    }
  }

  pcl::IndicesPtr
  ExplorationSimulation::nearAdded (const pcl::Indices& added,
                                    const pcl::search::Search<pcl::PointXYZ>& tree,
                                    std::size_t local_size) const
  {
    const ExplorationParameters& p = parameters_;
    const Cloud& map = *map_.getCloud ();
    std::vector<pcl::Indices> near (added.size ());
    const auto n_added = static_cast<std::ptrdiff_t> (added.size ());
    [[maybe_unused]] const auto threads = static_cast<int> (threadCount (p.threads));
#pragma omp parallel for num_threads(threads) schedule(dynamic, 256)
    for (std::ptrdiff_t i = 0; i < n_added; ++i)
    {
      std::vector<float> distances;
      tree.radiusSearch (map[added[i]], p.radius, near[i], distances);
    }
    std::vector<std::uint8_t> mark (local_size, 0);
    for (const auto& list : near)
      for (const auto j : list)
        mark[j] = 1;
    pcl::IndicesPtr rescored (new pcl::Indices);
    for (std::size_t j = 0; j < mark.size (); ++j)
      if (mark[j])
        rescored->push_back (static_cast<int> (j));
    return (rescored);
  }

  void
  ExplorationSimulation::updateWithKdTree (const pcl::Indices& added,
                                           const std::vector<CellKey>& touched, ScanRecord& record)
  {
    const ExplorationParameters& p = parameters_;
    const Cloud& map = *map_.getCloud ();
    Clock::time_point clock = Clock::now ();
    std::clock_t cpu = std::clock ();
    Cloud::Ptr local (new Cloud);
    std::vector<int> origin;
    gatherSurface (touched, *local, origin);
    pcl::search::KdTree<pcl::PointXYZ>::Ptr tree (new pcl::search::KdTree<pcl::PointXYZ> (false));
    tree->setInputCloud (local);
    const pcl::IndicesPtr rescored = nearAdded (added, *tree, local->size ());
    const double search_ms = millisecondsSince (clock);
    const double search_cpu_ms = cpuMillisecondsSince (cpu);

    FrontierDetection<pcl::PointXYZ> detector;
    configure<NeighbourCountFilter<pcl::PointXYZ> > (
      detector, p, pcl::make_shared<NeighbourCountFilter<pcl::PointXYZ> > ());
    detector.setInputCloud (local);
    detector.setIndices (rescored);
    detector.setSearchMethod (tree);
    pcl::Indices found;
    detector.filter (found);
    for (const auto i : *rescored)
      frontier_[origin[i]] = 0;
    for (const auto i : found)
      frontier_[origin[i]] = 1;
    record.rescored_points = rescored->size ();
    record.frontier_ms = search_ms + millisecondsSince (clock);
    record.frontier_cpu_ms = search_cpu_ms + cpuMillisecondsSince (cpu);

    if (p.plane_projection)
    {
      plane_projection_frontier_.resize (map.size (), 0);
      auto filter = pcl::make_shared<PlaneProjectionFilter<pcl::PointXYZ> > ();
      filter->setProjectedThreshold (p.projected_threshold);
      FrontierDetection<pcl::PointXYZ> projected;
      configure<PlaneProjectionFilter<pcl::PointXYZ> > (projected, p, filter);
      projected.setInputCloud (local);
      projected.setIndices (rescored);
      projected.setSearchMethod (tree);
      projected.filter (found);
      for (const auto i : *rescored)
        plane_projection_frontier_[origin[i]] = 0;
      for (const auto i : found)
        plane_projection_frontier_[origin[i]] = 1;
      record.plane_projection_ms = search_ms + millisecondsSince (clock);
      record.plane_projection_cpu_ms = search_cpu_ms + cpuMillisecondsSince (cpu);
    }
  }

  pcl::Indices
  ExplorationSimulation::getFrontierIndices () const
  {
    pcl::Indices indices;
    for (std::size_t i = 0; i < frontier_.size (); ++i)
      if (frontier_[i])
        indices.push_back (static_cast<int> (i));
    return (indices);
  }

  pcl::Indices
  ExplorationSimulation::getPlaneProjectionFrontierIndices () const
  {
    pcl::Indices indices;
    for (std::size_t i = 0; i < plane_projection_frontier_.size (); ++i)
      if (plane_projection_frontier_[i])
        indices.push_back (static_cast<int> (i));
    return (indices);
  }

  void
  ExplorationSimulation::getMapPoints (const pcl::Indices& indices, Cloud& cloud) const
  {
    const Cloud& map = *map_.getCloud ();
    cloud.clear ();
    cloud.reserve (indices.size ());
    for (const auto i : indices)
      cloud.push_back (map[i]);
    cloud.width = static_cast<std::uint32_t> (cloud.size ());
    cloud.height = 1;
    cloud.is_dense = true;
  }

  pcl::Indices
  ExplorationSimulation::detectOnWholeMap () const
  {
    pcl::Indices found;
    if (map_.size () == 0)
      return (found);
    FrontierDetection<pcl::PointXYZ> detector;
    configure<NeighbourCountFilter<pcl::PointXYZ> > (
      detector, parameters_, pcl::make_shared<NeighbourCountFilter<pcl::PointXYZ> > ());
    detector.setInputCloud (map_.getCloud ());
    detector.filter (found);
    return (found);
  }

  pcl::Indices
  ExplorationSimulation::detectOnWholeMapWithPlaneProjection () const
  {
    pcl::Indices found;
    if (map_.size () == 0)
      return (found);
    auto filter = pcl::make_shared<PlaneProjectionFilter<pcl::PointXYZ> > ();
    filter->setProjectedThreshold (parameters_.projected_threshold);
    FrontierDetection<pcl::PointXYZ> detector;
    configure<PlaneProjectionFilter<pcl::PointXYZ> > (detector, parameters_, filter);
    detector.setInputCloud (map_.getCloud ());
    detector.filter (found);
    return (found);
  }
} // namespace pcl_frontier
