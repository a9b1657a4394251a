/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file bench_frontiers.cpp
 *  \brief Google Benchmark programs: points per second of the mean-vector method with PCL's
 *  KdTreeFLANN and with search::CellHash, of each false-positive filter, of PCL's
 *  NormalEstimationOMP + BoundaryEstimation on the same clouds, of PointCloudMap::insert and of
 *  IncrementalFrontiers; memory per map point; the machine's read bandwidth.
 *
 *  The clouds are a tunnel surface (half cylinder of radius 2.5 m over a 5 m floor, along x),
 *  sampled on a jittered 0.11 m grid: about 0.83 points per MPD^2 at MPD 0.1 m, 32 neighbours
 *  within LNR 0.35 m, as in the issue. Cloud size n gives a tunnel n / 1062 m long.
 *
 *  Environment: PCL_FRONTIER_BENCH_MAX_POINTS (default 2000000) caps the sizes of our classes,
 *  PCL_FRONTIER_BENCH_MAX_POINTS_SLOW (default 1000000) those of the KdTreeFLANN and PCL runs,
 *  which are 30 to 100 times slower. Sizes: 10k, 100k, 1M, 2M, 4M.
 */
#include <pcl_frontier/common/growing_array.h>
#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/mapping/incremental_frontiers.h>
#include <pcl_frontier/features/mean_vector_estimation.h>
#include <pcl_frontier/filters/neighbour_count_filter.h>
#include <pcl_frontier/filters/plane_distance_filter.h>
#include <pcl_frontier/filters/plane_projection_filter.h>
#include <pcl_frontier/mapping/point_cloud_map.h>
#include <pcl_frontier/search/cell_hash.h>
#include <pcl_frontier/search/detail/distance_test.h>
#include <pcl_frontier/search/detail/gather.h>
#include <pcl_frontier/search/simd.h>

#include <pcl/features/boundary.h>
#include <pcl/features/normal_3d_omp.h>
#include <pcl/search/kdtree.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

#include <sys/resource.h>
#ifdef __linux__
#include <sys/mman.h>
#endif

#ifdef _OPENMP
#include <omp.h>
#endif

namespace
{
  using Point = pcl::PointXYZ;
  using Cloud = pcl::PointCloud<Point>;

  constexpr double kMpd = 0.1;
  constexpr double kLnr = 0.35;
  constexpr double kSpacing = 0.11;
  constexpr double kRadius = 2.5;
  constexpr double kFloor = 5.0;

  /** Points per metre of tunnel. */
  double
  pointsPerMetre ()
  {
    return (std::floor ((M_PI * kRadius + kFloor) / kSpacing) / kSpacing);
  }

  /** The tunnel surface between x0 and x1 on a jittered grid (seeded). */
  Cloud::Ptr
  tunnel (double x0, double x1, unsigned seed, std::size_t max_points = 0)
  {
    std::mt19937 rng (seed);
    std::uniform_real_distribution<double> jitter (-0.02, 0.02);
    std::normal_distribution<double> noise (0.0, 0.003);
    const double perimeter = M_PI * kRadius + kFloor;
    const int across = static_cast<int> (std::floor (perimeter / kSpacing));
    Cloud::Ptr cloud (new Cloud);
    for (long i = 0;; ++i)
    {
      const double x_row = x0 + (i + 0.5) * kSpacing;
      if (x_row >= x1)
        break;
      for (int j = 0; j < across; ++j)
      {
        if (max_points && cloud->size () >= max_points)
          return (cloud);
        const double x = x_row + jitter (rng);
        const double s = (j + 0.5) * kSpacing + jitter (rng); // along the perimeter
        double y, z;
        if (s < kFloor)
        {
          y = s - 0.5 * kFloor;
          z = noise (rng);
        }
        else
        {
          const double a = (s - kFloor) / kRadius; // 0 .. pi over the vault
          const double r = kRadius + noise (rng);  // the vault meets the floor at y = +-2.5
          y = r * std::cos (a);
          z = r * std::sin (a);
        }
        cloud->push_back (
          Point (static_cast<float> (x), static_cast<float> (y), static_cast<float> (z)));
      }
    }
    return (cloud);
  }

  /** The benchmark cloud of n points (cached). */
  Cloud::Ptr
  cloudOfSize (std::size_t n)
  {
    static std::map<std::size_t, Cloud::Ptr> cache;
    auto& cloud = cache[n];
    if (!cloud)
      cloud = tunnel (0.0, static_cast<double> (n) / pointsPerMetre () + 1.0, 1, n);
    return (cloud);
  }

  std::size_t
  envSize (const char* name, std::size_t fallback)
  {
    const char* value = std::getenv (name);
    return (value ? static_cast<std::size_t> (std::atof (value)) : fallback);
  }

  void
  setRate (benchmark::State& state, std::size_t points)
  {
    state.counters["points_per_s"] = benchmark::Counter (
      static_cast<double> (points), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["points"] = static_cast<double> (points);
  }

  enum class Filter
  {
    None,
    NeighbourCount,
    PlaneDistance,
    PlaneProjection
  };

  const char*
  filterName (Filter filter)
  {
    switch (filter)
    {
      case Filter::None:
        return ("none");
      case Filter::NeighbourCount:
        return ("neighbour_count");
      case Filter::PlaneDistance:
        return ("plane_distance");
      case Filter::PlaneProjection:
        return ("plane_projection");
    }
    return ("");
  }

  pcl_frontier::FrontierFilter<Point>::Ptr
  makeFilter (Filter filter)
  {
    switch (filter)
    {
      case Filter::NeighbourCount:
        return (pcl::make_shared<pcl_frontier::NeighbourCountFilter<Point> > ());
      case Filter::PlaneDistance:
        return (pcl::make_shared<pcl_frontier::PlaneDistanceFilter<Point> > ());
      case Filter::PlaneProjection:
        return (pcl::make_shared<pcl_frontier::PlaneProjectionFilter<Point> > ());
      default:
        return (pcl_frontier::FrontierFilter<Point>::Ptr ());
    }
  }

  /** The CellHash cell size of the block-wise path (what IncrementalFrontiers and the CLI use). */
  constexpr double kBlockCell = pcl_frontier::search::kBlockCellSizeInRadii * kLnr;

  pcl::search::Search<Point>::Ptr
  makeSearch (bool cell_hash, const Cloud::Ptr& cloud, double cell = kBlockCell)
  {
    pcl::search::Search<Point>::Ptr search;
    if (cell_hash)
      search.reset (new pcl_frontier::search::CellHash<Point> (cell));
    else
      search.reset (new pcl::search::KdTree<Point> (false));
    search->setInputCloud (cloud);
    return (search);
  }

  /** BM_Detection with CellHash's block-wise loop held to SSE2 (search/simd.h), to show what the
    * AVX2 kernel adds where the processor has it. */
  void
  BM_DetectionSse2 (benchmark::State& state, Filter filter);

  /** Building the search over the map. */
  void
  BM_SearchBuild (benchmark::State& state, bool cell_hash)
  {
    const auto cloud = cloudOfSize (static_cast<std::size_t> (state.range (0)));
    for (auto _ : state)
      benchmark::DoNotOptimize (makeSearch (cell_hash, cloud));
    setRate (state, cloud->size ());
  }

  /** Minor page faults of the process so far (the first writes to pages of fresh memory). */
  long
  minorPageFaults ()
  {
    rusage usage{};
    getrusage (RUSAGE_SELF, &usage);
    return (usage.ru_minflt);
  }

  /** MeanVectorEstimation over the whole map with a prebuilt search (point-by-point
    * radiusSearch, so a CellHash of one-LNR cells). */
  void
  BM_MeanVector (benchmark::State& state, bool cell_hash)
  {
    const auto cloud = cloudOfSize (static_cast<std::size_t> (state.range (0)));
    const auto search = makeSearch (cell_hash, cloud, kLnr);
    pcl_frontier::MeanVectorEstimation<Point> mve (static_cast<unsigned> (state.range (1)));
    mve.setInputCloud (cloud);
    mve.setRadiusSearch (kLnr);
    mve.setSearchMethod (search);
    pcl::PointCloud<pcl_frontier::FrontierScore> scores;
    mve.compute (scores); // warm-up: the output's first writes (see BM_Detection)
    for (auto _ : state)
      mve.compute (scores);
    setRate (state, cloud->size ());
  }

  /** FrontierDetection (filter = None: plain score; otherwise with that one false-positive
    * filter in the chain) over the whole map with a prebuilt search. */
  void
  BM_Detection (benchmark::State& state, bool cell_hash, Filter filter, double cell = kBlockCell)
  {
    const auto cloud = cloudOfSize (static_cast<std::size_t> (state.range (0)));
    const auto search = makeSearch (cell_hash, cloud, cell);
    pcl_frontier::FrontierDetection<Point> fd;
    fd.setInputCloud (cloud);
    fd.setMinPointDistance (kMpd);
    fd.setRadiusSearch (kLnr);
    fd.setNumberOfThreads (static_cast<unsigned> (state.range (1)));
    fd.setSearchMethod (search);
    if (filter != Filter::None)
      fd.addFalsePositiveFilter (makeFilter (filter));
    pcl::Indices frontiers;
    // Warm-up, not timed: the first call writes the detector's score array (20 bytes per point)
    // for the first time, a page fault per 4 KiB (BM_FirstTouch); the timed calls are the
    // steady state of a detector run again and again, as a robot runs it.
    const auto start = std::chrono::steady_clock::now ();
    fd.filter (frontiers);
    state.counters["first_call_ms"] =
      std::chrono::duration<double, std::milli> (std::chrono::steady_clock::now () - start)
        .count ();
    const long faults_before = minorPageFaults ();
    for (auto _ : state)
      fd.filter (frontiers);
    state.counters["page_faults_per_call"] =
      static_cast<double> (minorPageFaults () - faults_before) /
      static_cast<double> (state.iterations ());
    setRate (state, cloud->size ());
    state.counters["frontiers"] = static_cast<double> (frontiers.size ());
  }

  void
  BM_DetectionSse2 (benchmark::State& state, Filter filter)
  {
    const pcl_frontier::search::SimdLevel level = pcl_frontier::search::getSimdLevel ();
    pcl_frontier::search::setSimdLevel (pcl_frontier::search::SimdLevel::sse2);
    BM_Detection (state, true, filter);
    pcl_frontier::search::setSimdLevel (level);
  }

  /** Writes \a bytes of fresh memory in 2 MiB pages and frees it again, returning the time of
    * the write in ms. Under a hypervisor that reclaims the guest's free memory (virtio-balloon
    * free page reporting: freed memory idle for about 2 s goes back to the host), fresh memory
    * costs a host fault per page on its first write; just after this call the kernel's free
    * pages are backed again, so a first call that follows pays only the guest's own cost. */
  double
  writeAndFreeHugePages (std::size_t bytes)
  {
    const auto start = std::chrono::steady_clock::now ();
#ifdef __linux__
    const std::size_t huge = std::size_t (2) << 20;
    void* mapping =
      mmap (nullptr, bytes + huge, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (mapping == MAP_FAILED)
      return (0.0);
    const auto begin = (reinterpret_cast<std::uintptr_t> (mapping) + huge - 1) & ~(huge - 1);
    pcl_frontier::adviseHugePages (reinterpret_cast<void*> (begin), bytes);
    std::memset (reinterpret_cast<void*> (begin), 1, bytes);
    benchmark::ClobberMemory ();
    munmap (mapping, bytes + huge);
#else
    (void)bytes;
#endif
    return (std::chrono::duration<double, std::milli> (std::chrono::steady_clock::now () - start)
              .count ());
  }

  /** Wall milliseconds of an OpenMP loop of KdTreeFLANN radius searches (LNR) over every point
    * of \a cloud on \a threads threads, the tree built beforehand (not timed): the reference of
    * the default-construction rows, run in the same process as they are. */
  double
  kdtreeLoopMs (const Cloud::Ptr& cloud, int threads)
  {
    pcl::search::KdTree<Point> tree (false);
    tree.setInputCloud (cloud);
    const auto size = static_cast<std::ptrdiff_t> (cloud->size ());
    pcl::Indices nn;
    std::vector<float> d;
    std::size_t found = 0;
    const auto start = std::chrono::steady_clock::now ();
#pragma omp parallel for num_threads(threads) schedule(dynamic, 256) firstprivate(nn, d) \
  reduction(+ : found)
    for (std::ptrdiff_t i = 0; i < size; ++i)
      found += static_cast<std::size_t> (tree.radiusSearch ((*cloud)[i], kLnr, nn, d));
    benchmark::DoNotOptimize (found);
    return (std::chrono::duration<double, std::milli> (std::chrono::steady_clock::now () - start)
              .count ());
  }

  /** What a user meets: a fresh FrontierDetection with the neighbour-count filter, constructed
    * as in the README (no search set), its first filter() call (the CellHash built inside it)
    * and a repeated call, wall clock; or (mean_vector) a fresh MeanVectorEstimation's first and
    * repeated compute(). Each iteration is a fresh object; the iteration time is the first call.
    * Beside them, the KdTreeFLANN loop of kdtreeLoopMs() in the same run, and the ratios. With
    * \a backed, the first call follows writeAndFreeHugePages (512 MiB), not timed: the first call
    * on a machine whose free memory costs only the guest kernel's page faults. */
  void
  BM_DefaultConstruction (benchmark::State& state, bool mean_vector, bool backed = false)
  {
    const auto cloud = cloudOfSize (static_cast<std::size_t> (state.range (0)));
    const auto threads = static_cast<unsigned> (state.range (1));
    double first_ms = 0.0, repeat_ms = 0.0, loop_ms = 0.0;
    const auto ms = [] (std::chrono::steady_clock::time_point since)
    {
      return (std::chrono::duration<double, std::milli> (std::chrono::steady_clock::now () - since)
                .count ());
    };
    std::size_t result = 0;
    for (auto _ : state)
    {
      loop_ms += kdtreeLoopMs (cloud, static_cast<int> (threads));
      double first = 0.0;
      if (mean_vector)
      {
        if (backed)
          writeAndFreeHugePages (std::size_t (512) << 20);
        // The first call as a user makes it: construction and setters included.
        auto start = std::chrono::steady_clock::now ();
        pcl_frontier::MeanVectorEstimation<Point> mve (threads);
        mve.setInputCloud (cloud);
        mve.setRadiusSearch (kLnr);
        pcl::PointCloud<pcl_frontier::FrontierScore> scores;
        mve.compute (scores);
        first = ms (start);
        start = std::chrono::steady_clock::now ();
        mve.compute (scores);
        repeat_ms += ms (start);
        result = scores.size ();
      }
      else
      {
        if (backed)
          writeAndFreeHugePages (std::size_t (512) << 20);
        // setInputCloud prefaults the whole-cloud indices: it is part of the first call.
        auto start = std::chrono::steady_clock::now ();
        pcl_frontier::FrontierDetection<Point> fd;
        fd.setInputCloud (cloud);
        fd.setMinPointDistance (kMpd);
        fd.setRadiusSearch (kLnr);
        fd.setThreshold (0.22);
        fd.setNumberOfThreads (threads);
        fd.addFalsePositiveFilter (makeFilter (Filter::NeighbourCount));
        pcl::Indices frontiers;
        fd.filter (frontiers);
        first = ms (start);
        start = std::chrono::steady_clock::now ();
        fd.filter (frontiers);
        repeat_ms += ms (start);
        result = frontiers.size ();
      }
      first_ms += first;
      state.SetIterationTime (first / 1000.0);
    }
    const auto iterations = static_cast<double> (state.iterations ());
    state.counters["first_call_ms"] = first_ms / iterations;
    state.counters["repeat_call_ms"] = repeat_ms / iterations;
    state.counters["kdtree_loop_ms"] = loop_ms / iterations;
    state.counters["first_call_x_loop"] = loop_ms / first_ms;
    state.counters["repeat_call_x_loop"] = loop_ms / repeat_ms;
    state.counters[mean_vector ? "scores" : "frontiers"] = static_cast<double> (result);
    setRate (state, cloud->size ());
  }

  /** PCL's boundary pipeline on the same cloud: NormalEstimationOMP then BoundaryEstimation,
    * radius LNR, with a prebuilt KdTreeFLANN (BoundaryEstimation has no OpenMP). */
  void
  BM_PclBoundary (benchmark::State& state)
  {
    const auto cloud = cloudOfSize (static_cast<std::size_t> (state.range (0)));
    const auto search = makeSearch (false, cloud);
    pcl::NormalEstimationOMP<Point, pcl::Normal> ne (static_cast<unsigned> (state.range (1)));
    ne.setInputCloud (cloud);
    ne.setRadiusSearch (kLnr);
    ne.setSearchMethod (search);
    pcl::PointCloud<pcl::Normal>::Ptr normals (new pcl::PointCloud<pcl::Normal>);
    pcl::BoundaryEstimation<Point, pcl::Normal, pcl::Boundary> be;
    be.setInputCloud (cloud);
    be.setRadiusSearch (kLnr);
    be.setSearchMethod (search);
    pcl::PointCloud<pcl::Boundary> boundary;
    ne.compute (*normals); // warm-up, as for ours (BM_Detection)
    be.setInputNormals (normals);
    be.compute (boundary);
    for (auto _ : state)
    {
      ne.compute (*normals);
      be.setInputNormals (normals);
      be.compute (boundary);
    }
    setRate (state, cloud->size ());
  }

  /** PointCloudMap::insert of the map in 30 k point scans (already in the world frame). */
  void
  BM_MapInsert (benchmark::State& state)
  {
    const auto cloud = cloudOfSize (static_cast<std::size_t> (state.range (0)));
    std::vector<Cloud> scans;
    for (std::size_t begin = 0; begin < cloud->size (); begin += 30000)
    {
      Cloud scan;
      for (std::size_t i = begin; i < std::min (cloud->size (), begin + 30000); ++i)
        scan.push_back ((*cloud)[i]);
      scans.push_back (scan);
    }
    std::size_t added = 0;
    for (auto _ : state)
    {
      pcl_frontier::PointCloudMap<Point> map;
      map.setMinPointDistance (kMpd);
      map.setNumberOfThreads (static_cast<unsigned> (state.range (1)));
      for (const auto& scan : scans)
        map.insert (scan);
      added = map.size ();
    }
    setRate (state, cloud->size ());
    state.counters["added"] = static_cast<double> (added);
  }

  /** What a first write to a page of fresh memory costs: 64 MiB allocated, one byte written per
    * 4 KiB page, the time per page. (A std::vector that grows copies itself into such memory.) */
  void
  BM_FirstTouch (benchmark::State& state)
  {
    const std::size_t bytes = std::size_t (64) << 20, page = 4096;
    for (auto _ : state)
    {
      state.PauseTiming ();
      std::unique_ptr<char[]> memory (new char[bytes]);
      state.ResumeTiming ();
      for (std::size_t i = 0; i < bytes; i += page)
        memory[i] = 1;
      benchmark::DoNotOptimize (memory.get ());
      benchmark::ClobberMemory ();
      state.PauseTiming ();
      memory.reset ();
      state.ResumeTiming ();
    }
    // Millions of pages per iteration as a rate, inverted: microseconds per page.
    state.counters["us_per_page"] = benchmark::Counter (
      static_cast<double> (bytes / page) / 1e6,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  }

  /** What fresh memory costs by the MiB in 2 MiB pages, written just after the same amount was
    * freed (pause 0 s) or after the freed memory sat idle for state.range (0) seconds (long
    * enough for a hypervisor's free page reporting to take it back). */
  void
  BM_FreshHugePages (benchmark::State& state)
  {
    const std::size_t mib = 128;
    double write_ms = 0.0;
    for (auto _ : state)
    {
      writeAndFreeHugePages (mib << 20);
      std::this_thread::sleep_for (std::chrono::seconds (state.range (0)));
      const double ms = writeAndFreeHugePages (mib << 20);
      write_ms += ms;
      state.SetIterationTime (ms / 1000.0);
    }
    state.counters["ms_per_MiB"] =
      write_ms / static_cast<double> (state.iterations ()) / static_cast<double> (mib);
  }

  /** The cell sizes a user may give a CellHash, from MPD to 4 LNR, against the default (no size:
    * the cells sized from the radius), in one process: per iteration each size in turn (the
    * order rotated), a fresh CellHash and FrontierDetection with the neighbour-count filter, the
    * first call (setInputCloud, which builds a sized index, included) and a repeated call, wall
    * clock. Counters: per size the median first and repeated call in ms and their ratio to the
    * default's. */
  void
  BM_CellSizeSweep (benchmark::State& state)
  {
    const auto cloud = cloudOfSize (static_cast<std::size_t> (state.range (0)));
    const auto threads = static_cast<unsigned> (state.range (1));
    const std::vector<std::pair<std::string, double> > sizes = {
      {"default", 0.0},   {"mpd", kMpd},      {"1lnr", kLnr},
      {"2lnr", 2 * kLnr}, {"3lnr", 3 * kLnr}, {"4lnr", 4 * kLnr}};
    std::vector<std::vector<double> > first (sizes.size ()), repeated (sizes.size ());
    const auto ms = [] (std::chrono::steady_clock::time_point since)
    {
      return (std::chrono::duration<double, std::milli> (std::chrono::steady_clock::now () - since)
                .count ());
    };
    std::size_t turn = 0;
    for (auto _ : state)
    {
      double total = 0.0;
      for (std::size_t k = 0; k < sizes.size (); ++k)
      {
        const std::size_t s = (k + turn) % sizes.size ();
        auto start = std::chrono::steady_clock::now ();
        auto search = pcl::make_shared<pcl_frontier::search::CellHash<Point> > (sizes[s].second);
        search->setInputCloud (cloud);
        pcl_frontier::FrontierDetection<Point> fd;
        fd.setInputCloud (cloud);
        fd.setMinPointDistance (kMpd);
        fd.setRadiusSearch (kLnr);
        fd.setNumberOfThreads (threads);
        fd.setSearchMethod (search);
        fd.addFalsePositiveFilter (makeFilter (Filter::NeighbourCount));
        pcl::Indices frontiers;
        fd.filter (frontiers);
        first[s].push_back (ms (start));
        start = std::chrono::steady_clock::now ();
        fd.filter (frontiers);
        repeated[s].push_back (ms (start));
        total += first[s].back () + repeated[s].back ();
      }
      ++turn;
      state.SetIterationTime (total / 1000.0);
    }
    const auto median = [] (std::vector<double> v)
    {
      std::sort (v.begin (), v.end ());
      return (v[v.size () / 2]);
    };
    const double first_default = median (first[0]), repeated_default = median (repeated[0]);
    for (std::size_t s = 0; s < sizes.size (); ++s)
    {
      state.counters["first_ms_" + sizes[s].first] = median (first[s]);
      state.counters["repeated_ms_" + sizes[s].first] = median (repeated[s]);
      state.counters["first_ratio_" + sizes[s].first] = median (first[s]) / first_default;
      state.counters["repeated_ratio_" + sizes[s].first] = median (repeated[s]) / repeated_default;
    }
  }

  /** A 30 k point scan merged into a map of n points and its frontiers refreshed (map insert +
    * IncrementalFrontiers::update with the neighbour-count filter). The robot drives on: each
    * iteration's scan covers 28 m of tunnel, half of it already mapped. */
  void
  BM_IncrementalUpdate (benchmark::State& state)
  {
    const auto n = static_cast<std::size_t> (state.range (0));
    // The map: the tunnel through PointCloudMap (which drops the grid points closer than MPD),
    // metre by metre until it holds n points.
    pcl_frontier::PointCloudMap<Point> map;
    map.setMinPointDistance (kMpd);
    map.setNumberOfThreads (static_cast<unsigned> (state.range (1)));
    double length = 0.0;
    while (map.size () < n)
    {
      map.insert (*tunnel (length, length + 10.0, 1 + static_cast<unsigned> (length)));
      length += 10.0;
    }
    pcl_frontier::IncrementalFrontiers<Point> frontiers;
    frontiers.getDetector ()->setNumberOfThreads (static_cast<unsigned> (state.range (1)));
    frontiers.getDetector ()->addFalsePositiveFilter (makeFilter (Filter::NeighbourCount));
    frontiers.setInputCloud (map.getCloud ());
    frontiers.update ();
    const std::size_t map_points = map.size ();
    std::vector<Cloud::Ptr> scans;
    for (unsigned k = 0; k < 64; ++k)
      scans.push_back (tunnel (length - 14.0 + 14.0 * k, length + 14.0 + 14.0 * k, 1000 + k));
    std::size_t k = 0, rescored = 0, added = 0, scan_points = 0;
    const long faults_before = minorPageFaults ();
    std::vector<double> wall_ms; // per scan: the spread of the amortised growth
    for (auto _ : state)
    {
      const auto start = std::chrono::steady_clock::now ();
      const auto& scan = *scans[k++ % scans.size ()];
      added += map.insert (scan).size ();
      rescored += frontiers.update ().rescored.size ();
      scan_points += scan.size ();
      wall_ms.push_back (
        std::chrono::duration<double, std::milli> (std::chrono::steady_clock::now () - start)
          .count ());
    }
    const long faults = minorPageFaults () - faults_before;
    std::sort (wall_ms.begin (), wall_ms.end ());
    state.counters["scan_ms_median"] = wall_ms[wall_ms.size () / 2];
    state.counters["scan_ms_max"] = wall_ms.back ();
    const auto iterations = static_cast<double> (state.iterations ());
    state.counters["page_faults_per_scan"] = static_cast<double> (faults) / iterations;
    state.counters["map_points"] = static_cast<double> (map_points);
    state.counters["scan_points"] = static_cast<double> (scan_points) / iterations;
    state.counters["added_per_scan"] = static_cast<double> (added) / iterations;
    state.counters["rescored_per_scan"] = static_cast<double> (rescored) / iterations;
    // Memory after the map has grown scan by scan (the growth path of the CellHash).
    const auto size = static_cast<double> (map.size ());
    state.counters["bytes_per_point"] =
      static_cast<double> (map.overheadBytes () + frontiers.memoryBytes ()) / size;
    state.counters["map_bytes_per_point"] = static_cast<double> (map.overheadBytes ()) / size;
    state.counters["cell_hash_bytes_per_point"] =
      static_cast<double> (frontiers.getSearch ()->memoryBytes ()) / size;
  }

  /** Memory per map point of PointCloudMap + IncrementalFrontiers (with its CellHash), beyond
    * the points themselves; and the mean number of candidates a CellHash query scans. */
  void
  BM_Memory (benchmark::State& state)
  {
    const auto n = static_cast<std::size_t> (state.range (0));
    const auto cloud = cloudOfSize (n);
    std::size_t map_bytes = 0, incremental_bytes = 0, points = 0;
    for (auto _ : state)
    {
      pcl_frontier::PointCloudMap<Point> map;
      map.setMinPointDistance (kMpd);
      map.insert (*cloud);
      pcl_frontier::IncrementalFrontiers<Point> frontiers;
      frontiers.setInputCloud (map.getCloud ());
      frontiers.update ();
      map_bytes = map.overheadBytes ();
      incremental_bytes = frontiers.memoryBytes ();
      points = map.size ();
      state.counters["cell_hash_bytes_per_point"] =
        static_cast<double> (frontiers.getSearch ()->memoryBytes ()) / static_cast<double> (points);
    }
    state.counters["map_points"] = static_cast<double> (points);
    state.counters["point_bytes"] = static_cast<double> (sizeof (Point));
    state.counters["map_bytes_per_point"] =
      static_cast<double> (map_bytes) / static_cast<double> (points);
    state.counters["incremental_bytes_per_point"] =
      static_cast<double> (incremental_bytes) / static_cast<double> (points);
    state.counters["total_bytes_per_point"] =
      static_cast<double> (map_bytes + incremental_bytes) / static_cast<double> (points);

    // Per query, for cells of one LNR and of kBlockCell (the block path's): the points of the 27
    // cells around its cell; those of them within LNR of the bounding box of its cell's points
    // (what the block path keeps); the neighbours themselves; and the queries of its block.
    const auto blockStatistics = [&cloud, &state] (double cell, const std::string& suffix)
    {
      using Key = std::tuple<std::int64_t, std::int64_t, std::int64_t>;
      std::map<Key, std::vector<std::size_t> > members;
      const auto key_of = [&cloud, cell] (std::size_t i)
      {
        const Point& p = (*cloud)[i];
        return (Key{static_cast<std::int64_t> (std::floor (p.x / cell)),
                    static_cast<std::int64_t> (std::floor (p.y / cell)),
                    static_cast<std::int64_t> (std::floor (p.z / cell))});
      };
      for (std::size_t i = 0; i < cloud->size (); ++i)
        members[key_of (i)].push_back (i);
      double candidates = 0.0, reachable = 0.0, neighbours = 0.0, block_queries = 0.0;
      const std::size_t sample = std::min<std::size_t> (cloud->size (), 20000);
      for (std::size_t s = 0; s < sample; ++s)
      {
        const std::size_t i = s * (cloud->size () / sample);
        const Key k = key_of (i);
        block_queries += static_cast<double> (members[k].size ());
        double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
        for (const auto j : members[k])
        {
          const double v[3] = {(*cloud)[j].x, (*cloud)[j].y, (*cloud)[j].z};
          for (int a = 0; a < 3; ++a)
          {
            lo[a] = std::min (lo[a], v[a]);
            hi[a] = std::max (hi[a], v[a]);
          }
        }
        for (int dx = -1; dx <= 1; ++dx)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dz = -1; dz <= 1; ++dz)
            {
              const auto it =
                members.find ({std::get<0> (k) + dx, std::get<1> (k) + dy, std::get<2> (k) + dz});
              if (it == members.end ())
                continue;
              candidates += static_cast<double> (it->second.size ());
              for (const auto j : it->second)
              {
                const double v[3] = {(*cloud)[j].x, (*cloud)[j].y, (*cloud)[j].z};
                const double q[3] = {(*cloud)[i].x, (*cloud)[i].y, (*cloud)[i].z};
                double box = 0.0, query = 0.0;
                for (int a = 0; a < 3; ++a)
                {
                  const double g = std::max ({lo[a] - v[a], v[a] - hi[a], 0.0});
                  box += g * g;
                  query += (v[a] - q[a]) * (v[a] - q[a]);
                }
                reachable += box <= kLnr * kLnr ? 1.0 : 0.0;
                neighbours += query < kLnr * kLnr ? 1.0 : 0.0;
              }
            }
      }
      const double n = static_cast<double> (sample);
      state.counters["reachable_per_query" + suffix] = reachable / n;
      state.counters["neighbours_per_query" + suffix] = neighbours / n;
      state.counters["candidates_per_query" + suffix] = candidates / n;
      state.counters["queries_per_block" + suffix] = block_queries / n;
    };
    blockStatistics (kLnr, "_lnr_cells");
    blockStatistics (kBlockCell, "");
  }

  /** The peak of the block path's distance kernel (the mean's fused test and sums, AVX2 where
    * the processor has it): one block of 152 candidates in the cache, a 1.4 m cube of the
    * tunnel's density, scanned for 36 queries inside it again and again, one thread. The rate
    * is candidate tests per second. */
  void
  BM_KernelPeak (benchmark::State& state)
  {
    std::mt19937 rng (5);
    std::uniform_real_distribution<float> u (0.0f, 1.4f);
    constexpr std::size_t kCandidates = 152, kQueries = 36;
    pcl_frontier::search::detail::CandidateBuffer buffer;
    buffer.reserve (kCandidates);
    for (std::size_t k = 0; k < kCandidates; ++k)
    {
      buffer.x[k] = 1000.0f + u (rng);
      buffer.y[k] = u (rng);
      buffer.z[k] = u (rng);
      buffer.index[k] = static_cast<std::uint32_t> (k);
    }
    buffer.finish (kCandidates, true);
    const auto block = buffer.view (kCandidates, true, 255);
    const auto level = pcl_frontier::search::getSimdLevel ();
    const float sqr_radius = static_cast<float> (kLnr * kLnr);
    std::size_t found = 0;
    for (auto _ : state)
      for (std::size_t q = 0; q < kQueries; ++q)
      {
        double sums[3];
        found += pcl_frontier::search::detail::sumWithinRadius (
          block, block.x[q], block.y[q], block.z[q], sqr_radius, level, sums);
        benchmark::DoNotOptimize (sums);
      }
    benchmark::DoNotOptimize (found);
    state.counters["tests_per_s"] = benchmark::Counter (
      static_cast<double> (block.padded * kQueries), benchmark::Counter::kIsIterationInvariantRate);
  }

  /** Read bandwidth of main memory: a sum over 256 MiB on the given threads. */
  void
  BM_ReadBandwidth (benchmark::State& state)
  {
    const std::size_t n = std::size_t (64) << 20;
    std::vector<float> data (n, 1.0f);
    const int threads = static_cast<int> (state.range (0));
    for (auto _ : state)
    {
      double total = 0.0;
#pragma omp parallel for num_threads(threads) reduction(+ : total) schedule(static)
      for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t> (n); i += 4)
        total += static_cast<double> (data[i] + data[i + 1] + data[i + 2] + data[i + 3]);
      benchmark::DoNotOptimize (total);
    }
    state.counters["bytes_per_s"] = benchmark::Counter (
      static_cast<double> (n * sizeof (float)), benchmark::Counter::kIsIterationInvariantRate);
  }
} // namespace

int
main (int argc, char** argv)
{
  const std::size_t max_fast = envSize ("PCL_FRONTIER_BENCH_MAX_POINTS", 2000000);
  const std::size_t max_slow = envSize ("PCL_FRONTIER_BENCH_MAX_POINTS_SLOW", 1000000);
  const std::vector<std::int64_t> sizes = {10000, 100000, 1000000, 2000000, 4000000};
  const std::vector<std::int64_t> threads = {1, 2};

  auto add =
    [&] (const std::string& name, std::size_t max_points, auto&& function, bool with_threads)
  {
    for (const auto n : sizes)
    {
      if (static_cast<std::size_t> (n) > max_points)
        continue;
      for (const auto t : threads)
      {
        if (!with_threads && t != 1)
          continue;
        benchmark::RegisterBenchmark (name.c_str (), function)
          ->Args ({n, t})
          ->ArgNames ({"points", "threads"})
          ->UseRealTime ()
          ->MeasureProcessCPUTime ()
          ->Unit (benchmark::kMillisecond)
          ->MinTime (0.3);
      }
    }
  };

  add (
    "SearchBuild/kdtree", max_slow,
    [] (benchmark::State& s)
    {
      BM_SearchBuild (s, false);
    },
    false);
  add (
    "SearchBuild/cell_hash", max_fast,
    [] (benchmark::State& s)
    {
      BM_SearchBuild (s, true);
    },
    false);
  add (
    "MeanVectorEstimation/kdtree", max_slow,
    [] (benchmark::State& s)
    {
      BM_MeanVector (s, false);
    },
    true);
  add (
    "MeanVectorEstimation/cell_hash", max_fast,
    [] (benchmark::State& s)
    {
      BM_MeanVector (s, true);
    },
    true);
  for (const auto filter :
       {Filter::None, Filter::NeighbourCount, Filter::PlaneDistance, Filter::PlaneProjection})
  {
    const std::string suffix = filterName (filter);
    add (
      "FrontierDetection/kdtree/" + suffix, max_slow,
      [filter] (benchmark::State& s)
      {
        BM_Detection (s, false, filter);
      },
      true);
    add (
      "FrontierDetection/cell_hash/" + suffix, max_fast,
      [filter] (benchmark::State& s)
      {
        BM_Detection (s, true, filter);
      },
      true);
    if (filter == Filter::None || filter == Filter::NeighbourCount)
      add (
        "FrontierDetection/cell_hash_sse2/" + suffix, max_fast,
        [filter] (benchmark::State& s)
        {
          BM_DetectionSse2 (s, filter);
        },
        true);
    if (filter == Filter::NeighbourCount)
      add (
        "FrontierDetection/cell_hash_lnr_cells/" + suffix, max_fast,
        [filter] (benchmark::State& s)
        {
          BM_Detection (s, true, filter, kLnr);
        },
        true);
    // The ends of the range of cell sizes a user may pick, MPD and 4 LNR: the block path then
    // uses its own grid of 2 LNR (built in the first call, first_call_ms).
    if (filter == Filter::NeighbourCount)
      for (const double cell : {kMpd, 4.0 * kLnr})
        add (
          "FrontierDetection/cell_hash_cells_" + std::to_string (cell).substr (0, 3) + "m/" +
            suffix,
          max_fast,
          [filter, cell] (benchmark::State& s)
          {
            BM_Detection (s, true, filter, cell);
          },
          true);
  }
  // The 2 M point rows at 1 thread too: the ratios to the loop should hold on one core.
  for (const bool backed : {false, true})
    for (const bool mean_vector : {false, true})
      for (const auto n : sizes)
        for (const int threads : {2, 1})
        {
          if (static_cast<std::size_t> (n) > std::min (max_fast, max_slow * 2) ||
              (backed && n != 2000000) || (threads == 1 && (backed || n != 2000000)))
            continue;
          const std::string name =
            std::string (mean_vector ? "Default/MeanVectorEstimation"
                                     : "Default/FrontierDetection/neighbour_count") +
            (backed ? "/free_memory_backed" : "");
          benchmark::RegisterBenchmark (name.c_str (),
                                        [mean_vector, backed] (benchmark::State& s)
                                        {
                                          BM_DefaultConstruction (s, mean_vector, backed);
                                        })
            ->Args ({n, threads})
            ->ArgNames ({"points", "threads"})
            ->UseManualTime ()
            ->Unit (benchmark::kMillisecond)
            ->Iterations (n >= 1000000 ? 3 : 10);
        }
  add (
    "PclBoundary/normal_estimation_omp+boundary_estimation", max_slow,
    [] (benchmark::State& s)
    {
      BM_PclBoundary (s);
    },
    true);
  add (
    "PointCloudMap/insert", max_fast,
    [] (benchmark::State& s)
    {
      BM_MapInsert (s);
    },
    true);

  benchmark::RegisterBenchmark ("CellSize/FrontierDetection/neighbour_count", BM_CellSizeSweep)
    ->Args ({static_cast<std::int64_t> (std::min<std::size_t> (max_fast, 2000000)), 2})
    ->ArgNames ({"points", "threads"})
    ->UseManualTime ()
    ->Unit (benchmark::kMillisecond)
    ->Iterations (5);
  for (const auto t : threads)
    benchmark::RegisterBenchmark ("IncrementalFrontiers/update_30k_scan", BM_IncrementalUpdate)
      ->Args ({static_cast<std::int64_t> (std::min<std::size_t> (max_fast, 1000000)), t})
      ->ArgNames ({"map_points", "threads"})
      ->UseRealTime ()
      ->MeasureProcessCPUTime ()
      ->Unit (benchmark::kMillisecond)
      ->Iterations (20);
  benchmark::RegisterBenchmark ("Memory/map+cell_hash+incremental", BM_Memory)
    ->Args ({static_cast<std::int64_t> (std::min<std::size_t> (max_fast, 1000000))})
    ->ArgNames ({"points"})
    ->UseRealTime ()
    ->Unit (benchmark::kMillisecond)
    ->Iterations (1);
  benchmark::RegisterBenchmark ("Memory/first_touch_4KiB_page", BM_FirstTouch)
    ->UseRealTime ()
    ->Unit (benchmark::kMillisecond)
    ->Iterations (10);
  benchmark::RegisterBenchmark ("Memory/fresh_2MiB_pages", BM_FreshHugePages)
    ->Arg (0)
    ->Arg (3)
    ->ArgNames ({"idle_s"})
    ->UseManualTime ()
    ->Unit (benchmark::kMillisecond)
    ->Iterations (3);
  benchmark::RegisterBenchmark ("KernelPeak/sum_within_radius_152_candidates", BM_KernelPeak)
    ->UseRealTime ()
    ->Unit (benchmark::kMicrosecond);
  for (const auto t : threads)
    benchmark::RegisterBenchmark ("ReadBandwidth/sum_256MiB", BM_ReadBandwidth)
      ->Args ({t})
      ->ArgNames ({"threads"})
      ->UseRealTime ()
      ->Unit (benchmark::kMillisecond);

  benchmark::Initialize (&argc, argv);
  if (benchmark::ReportUnrecognizedArguments (argc, argv))
    return (1);
  benchmark::RunSpecifiedBenchmarks ();
  benchmark::Shutdown ();
  return (0);
}
