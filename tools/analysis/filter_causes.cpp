/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file filter_causes.cpp
 *  \brief Why each false-positive filter fails on real sensors (doc/real_scans.md, "Why the
 *  filters fail on real sensors"): on one two-view pair (two PCD files, or a simulated pair of
 *  an RGB-D camera or a spinning lidar in one scene), for the true frontiers the default
 *  detector finds (TP) and misses (FN), its false positives on physical edges and the covered
 *  points, the quartiles of what each filter tests:
 *  - n / n_disc: the neighbour count within LNR over pi (LNR / MPD)^2, the count of a flat disc
 *    sampled at MPD spacing (the count filter keeps at most 1/2 of it);
 *  - sigma_n: the square root of the covariance's smallest eigenvalue, the surface's thickness
 *    (mm), and d = |(P_t - P_m) . n|, what the plane distance filter tests against T_f (mm);
 *  - the density-relative ratio 4 sqrt(lambda_1 lambda_2) / LNR^2 (kept when <= f);
 *  - the projected score (kept when > T_p);
 *  - the hole filter's count: map points between LNR and R LNR in its outward wedge (rejected
 *    at N_h or more);
 *  then the share of each group every filter rejects (its own test at FrontierDefaults), and
 *  the share of each group on the far side of a depth jump (a point nearer the sensor just beyond
 *  its edge), and for the covered points n / n_disc and sigma_n by range, by incidence angle
 *  and by |n|_1.
 *
 *  filter_causes A.pcd B.pcd MPD [RANGE_MIN RANGE_MAX]
 *  filter_causes --rgbd FAMILY SEED [SHIFT]   (Kinect model, 640 x 480, MPD 0.0114; B SHIFT m,
 *                                              default 0.1, to the right of A)
 *  filter_causes --lidar WORLD SEED [SHIFT]   (32 rings -30.67 to 10.67 deg, 2048 columns,
 *                                              0.02 m noise, MPD 0.1, ranges 2-40 m; B SHIFT m,
 *                                              default 0.5, ahead of A)
 *  Last, the variants of doc/real_scans.md: the local-density count for phi = 0.50, 0.55, ...,
 *  0.95 and the noise-scaled plane distance for kappa = 1, 1.5, 2, 3, 4, 6, 8, or for one phi or
 *  kappa with a trailing "--phi PHI" or "--kappa KAPPA" (both may be given); and the free-space
 *  filter (FreeSpaceTest at its defaults, viewpoint A's sensor origin, rays thinned A's points):
 *  on the detector's candidates, and as a mask on the plain score of every known point (a removed
 *  point scores 0), the AUC and AP with and without it; and what the far probe finds for the TP
 *  and the edge false positives (no return, blocked, the same depth, seen empty).
 *  A trailing "--preprocess sor" or "--preprocess mls" applies a PCL step to A first (the raw
 *  scan, before the range cut and the thinning; B stays raw): pcl::StatisticalOutlierRemoval
 *  (16 neighbours, 2 standard deviations) or pcl::MovingLeastSquares (radius LNR, order 2). The
 *  "Targets" table, after the first, gives the scores' AUC and AP and, per filter, the TP kept,
 *  the edge false positives removed and the operating point's AUC.
 */
#include <pcl_frontier/common/neighbourhood_statistics.h>
#include <pcl_frontier/evaluation/two_view_study.h>
#include <pcl_frontier/evaluation/roc.h>
#include <pcl_frontier/evaluation/free_space_filter.h>
#include <pcl_frontier/filters/frontier_test.h>
#include <pcl_frontier/filters/hole_test.h>
#include <pcl_frontier/sim/depth_sensor_model.h>
#include <pcl_frontier/sim/lidar_simulator.h>
#include <pcl_frontier/sim/organized_scan_simulator.h>
#include <pcl_frontier/sim/scene_generator.h>
#include <pcl_frontier/sim/trajectory.h>
#include <pcl_frontier/sim/world_generator.h>

#include <pcl/common/eigen.h>
#include <pcl/filters/filter.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/io/pcd_io.h>
#include <pcl/surface/mls.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <unordered_map>
#include <vector>

namespace
{
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;
  using pcl_frontier::TwoViewClass;

  /** The groups of the tables, and the quantities measured per point. */
  enum Group
  {
    kTp,
    kFn,
    kFpEdge,
    kCovered,
    kGroups
  };
  const char* const kGroupNames[kGroups] = {"TP", "FN", "FP on a physical edge", "covered"};
  enum Quantity
  {
    kCountRatio,
    kThickness,
    kPlaneDistance,
    kDensityRatio,
    kProjected,
    kHoleCount,
    kQuantities
  };
  const char* const kQuantityNames[kQuantities] = {
    "n / n_disc", "sigma_n (mm)", "d (mm)", "density ratio", "projected score", "hole count"};
  enum Filter
  {
    kCount,
    kDensityRelative,
    kPlaneDistanceFilter,
    kPlaneProjection,
    kHole,
    kFilters
  };
  const char* const kFilterNames[kFilters] = {"count", "density_relative", "plane_distance",
                                              "plane_projection", "hole"};

  /** What one point of A gives. */
  struct PointMeasure
  {
      int group = -1;
      double value[kQuantities] = {};
      bool rejected[kFilters] = {};
      bool occluded = false;
      double range = 0.0, incidence_deg = 0.0, grid_factor = 1.0;
  };

  /** The q-quantile (nearest rank) of \a values, sorted in place; NaN when empty. */
  double
  quantile (std::vector<double>& values, double q)
  {
    if (values.empty ())
      return (std::nan (""));
    std::sort (values.begin (), values.end ());
    const auto k = static_cast<std::size_t> (q * static_cast<double> (values.size () - 1) + 0.5);
    return (values[k]);
  }

  /** "q1 / median / q3" of \a values. */
  std::string
  quartiles (std::vector<double> values)
  {
    char text[96];
    const double q1 = quantile (values, 0.25), q2 = quantile (values, 0.5),
                 q3 = quantile (values, 0.75);
    const bool big = q3 >= 10.0;
    std::snprintf (text, sizeof (text), big ? "%.1f / %.1f / %.1f" : "%.3f / %.3f / %.3f", q1, q2,
                   q3);
    return (text);
  }

  int
  groupOf (TwoViewClass truth, bool said)
  {
    if (truth == TwoViewClass::Frontier)
      return (said ? kTp : kFn);
    if (truth == TwoViewClass::PhysicalEdge && said)
      return (kFpEdge);
    if (truth == TwoViewClass::Covered)
      return (kCovered);
    return (-1);
  }

  /** Map points between LNR and R LNR in the hole test's outward wedge (HoleTest's geometry at
    * FrontierDefaults, counted to the end); 0 when P_t = P_m. */
  int
  holeCount (const Cloud& cloud, pcl::search::KdTree<pcl::PointXYZ>& tree, int index,
             const pcl_frontier::NeighbourhoodStatistics& stats, double radius)
  {
    using D = pcl_frontier::FrontierDefaults;
    const double offset = stats.mean_offset.norm ();
    if (!(offset > 0.0))
      return (0);
    const Eigen::Vector3d normal = stats.normal;
    Eigen::Vector3d outward = -stats.mean_offset / offset;
    outward -= outward.dot (normal) * normal;
    if (!(outward.norm () > 0.0))
      return (0);
    outward.normalize ();
    const double sin_elevation = std::sin (D::hole_elevation * M_PI / 180.0);
    const double cos_angle = std::cos (D::hole_cone_angle * M_PI / 180.0);
    pcl::Indices nn;
    std::vector<float> sqr;
    tree.radiusSearch (cloud[index], D::hole_reach * radius, nn, sqr);
    const Eigen::Vector3d origin = cloud[index].getVector3fMap ().cast<double> ();
    int count = 0;
    for (const auto j : nn)
    {
      Eigen::Vector3d v = cloud[j].getVector3fMap ().cast<double> () - origin;
      const double s = v.squaredNorm ();
      if (!(s >= radius * radius))
        continue;
      const double height = v.dot (normal);
      if (std::abs (height) > sin_elevation * std::sqrt (s))
        continue;
      v -= height * normal;
      count += v.dot (outward) >= cos_angle * v.norm ();
    }
    return (count);
  }

  /** Whether, seen from \a origin, a map point at least 2 LNR nearer than the candidate lies
    * within an angle 0.3 LNR / |Q| of the direction of Q = P_t + LNR u, u the outward direction
    * in the fitted plane: the candidate is the far side of a depth jump, its surface hidden
    * beyond it by something in front. \a directions holds the map's unit directions from
    * \a origin. */
  bool
  occludedBeyond (const Cloud& cloud, pcl::search::KdTree<pcl::PointXYZ>& directions, int index,
                  const pcl_frontier::NeighbourhoodStatistics& stats, double radius,
                  const Eigen::Vector3f& origin)
  {
    Eigen::Vector3d outward = -stats.mean_offset;
    outward -= outward.dot (stats.normal) * stats.normal;
    if (!(outward.norm () > 0.0))
      return (false);
    const Eigen::Vector3d p = (cloud[index].getVector3fMap () - origin).cast<double> ();
    const Eigen::Vector3d q = p + radius * outward.normalized ();
    pcl::PointXYZ query;
    query.getVector3fMap () = q.normalized ().cast<float> ();
    pcl::Indices nn;
    std::vector<float> sqr;
    directions.radiusSearch (query, 0.3 * radius / q.norm (), nn, sqr);
    for (const auto j : nn)
      if ((cloud[j].getVector3fMap () - origin).norm () < p.norm () - 2.0 * radius)
        return (true);
    return (false);
  }

  /** The measures of every point of the study's map that falls in a group. */
  std::vector<PointMeasure>
  measure (const pcl_frontier::TwoViewStudyResult& result, const Eigen::Vector3f& origin)
  {
    const Cloud& map = *result.map;
    pcl::search::KdTree<pcl::PointXYZ>::Ptr tree (new pcl::search::KdTree<pcl::PointXYZ> (false));
    tree->setInputCloud (result.map);
    pcl_frontier::FrontierParameters params;
    params.min_point_distance = result.min_point_distance;
    params.radius = result.radius;
    const pcl_frontier::NeighbourCountTest count;
    const pcl_frontier::DensityRelativeCountTest density;
    const pcl_frontier::PlaneDistanceTest plane;
    const pcl_frontier::PlaneProjectionTest projection;
    const pcl_frontier::HoleTest<pcl::PointXYZ> hole;
    const double r = result.radius / result.min_point_distance, disc = M_PI * r * r;
    Cloud::Ptr unit (new Cloud);
    for (const auto& point : map)
    {
      pcl::PointXYZ u;
      u.getVector3fMap () = (point.getVector3fMap () - origin).normalized ();
      unit->push_back (u);
    }
    pcl::search::KdTree<pcl::PointXYZ> directions (false);
    directions.setInputCloud (unit);
    std::vector<PointMeasure> out;
    pcl::Indices nn;
    std::vector<float> sqr;
    for (std::size_t i = 0; i < map.size (); ++i)
    {
      PointMeasure m;
      m.group = groupOf (result.classes[i], result.labels.front ().labels[i] != 0);
      if (m.group < 0)
        continue;
      tree->radiusSearch (map[i], result.radius, nn, sqr);
      pcl_frontier::NeighbourhoodStatistics stats;
      pcl_frontier::computeNeighbourhoodStatistics (map, nn, map[i], true, stats);
      stats.fitPlane ();
      m.value[kCountRatio] = stats.neighbours / disc;
      m.value[kThickness] = 1000.0 * std::sqrt (std::max (stats.normal_variance, 0.0));
      m.value[kPlaneDistance] = 1000.0 * stats.planeDistance ();
      m.value[kDensityRatio] =
        pcl_frontier::DensityRelativeCountTest::countRatio (stats, result.radius);
      m.value[kProjected] = stats.projectedScore (result.radius);
      m.value[kHoleCount] = holeCount (map, *tree, static_cast<int> (i), stats, result.radius);
      m.rejected[kCount] = !count.accept (stats, params);
      m.rejected[kDensityRelative] = !density.accept (stats, params);
      m.rejected[kPlaneDistanceFilter] = !plane.accept (stats, params);
      m.rejected[kPlaneProjection] = !projection.accept (stats, params);
      m.rejected[kHole] =
        !hole.acceptOnMap (map, *tree, static_cast<pcl::index_t> (i), stats, params);
      const Eigen::Vector3d ray = (map[i].getVector3fMap () - origin).cast<double> ();
      m.range = ray.norm ();
      m.incidence_deg =
        std::acos (std::min (1.0, std::abs (ray.normalized ().dot (stats.normal)))) * 180.0 / M_PI;
      m.grid_factor = stats.normal.cwiseAbs ().sum ();
      m.occluded =
        occludedBeyond (map, directions, static_cast<int> (i), stats, result.radius, origin);
      out.push_back (m);
    }
    return (out);
  }

  /** The quartile table, the rejection table and the covered points by range and incidence. */
  void
  printTables (const std::vector<PointMeasure>& measures)
  {
    std::printf ("| group | points |");
    for (const char* name : kQuantityNames)
      std::printf (" %s |", name);
    std::printf ("\n|---|---:|---|---|---|---|---|---|\n");
    for (int g = 0; g < kGroups; ++g)
    {
      std::vector<double> values[kQuantities];
      for (const auto& m : measures)
        if (m.group == g)
          for (int q = 0; q < kQuantities; ++q)
            values[q].push_back (m.value[q]);
      std::printf ("| %s | %zu |", kGroupNames[g], values[0].size ());
      for (int q = 0; q < kQuantities; ++q)
        std::printf (" %s |", quartiles (values[q]).c_str ());
      std::printf ("\n");
    }
    std::printf ("\nShare rejected by each filter's test at its defaults:\n\n| group |");
    for (const char* name : kFilterNames)
      std::printf (" %s |", name);
    std::printf ("\n|---|---:|---:|---:|---:|---:|\n");
    for (int g = 0; g < kGroups; ++g)
    {
      std::size_t points = 0, rejected[kFilters] = {};
      for (const auto& m : measures)
        if (m.group == g)
        {
          ++points;
          for (int f = 0; f < kFilters; ++f)
            rejected[f] += m.rejected[f];
        }
      std::printf ("| %s |", kGroupNames[g]);
      for (int f = 0; f < kFilters; ++f)
        std::printf (" %.1f %% |", 100.0 * rejected[f] / std::max<std::size_t> (1, points));
      std::printf ("\n");
    }
  }

  /** The share of each group that is occluded beyond its edge (occludedBeyond). */
  void
  printOccluded (const std::vector<PointMeasure>& measures)
  {
    std::printf ("\nOccluded beyond the edge (a point 2 LNR nearer the sensor just beyond it):");
    for (int g = 0; g < kGroups; ++g)
    {
      std::size_t points = 0, occluded = 0;
      for (const auto& m : measures)
        if (m.group == g)
        {
          ++points;
          occluded += m.occluded;
        }
      std::printf (" %s %.1f %%%s", kGroupNames[g],
                   100.0 * occluded / std::max<std::size_t> (1, points),
                   g + 1 < kGroups ? "," : ".\n");
    }
  }

  /** Median n / n_disc and sigma_n of the covered points in bins of range (\a by 0), incidence
    * angle (1) or |n|_1 (2), the factor by which a plane of normal n holds more voxels of a grid
    * than one along the grid's axes. */
  void
  printBins (const std::vector<PointMeasure>& measures, const char* title, int by)
  {
    const auto keyOf = [by] (const PointMeasure& m)
    {
      return (by == 0 ? m.range : (by == 1 ? m.incidence_deg : m.grid_factor));
    };
    std::vector<double> keys;
    for (const auto& m : measures)
      if (m.group == kCovered)
        keys.push_back (keyOf (m));
    std::vector<double> edges = {0.0};
    if (by == 0)
      for (double q : {0.25, 0.5, 0.75})
        edges.push_back (quantile (keys, q));
    else if (by == 1)
      edges = {0.0, 30.0, 60.0};
    else
      edges = {1.0, 1.2, 1.4, 1.6};
    edges.push_back (1e9);
    std::printf ("\nCovered points by %s: bin, points, median n / n_disc, median sigma_n (mm)\n\n"
                 "| %s | points | n / n_disc | sigma_n (mm) |\n|---|---:|---:|---:|\n",
                 title, title);
    for (std::size_t b = 0; b + 1 < edges.size (); ++b)
    {
      std::vector<double> ratio, thickness;
      for (const auto& m : measures)
      {
        const double key = keyOf (m);
        if (m.group == kCovered && key >= edges[b] && key < edges[b + 1])
        {
          ratio.push_back (m.value[kCountRatio]);
          thickness.push_back (m.value[kThickness]);
        }
      }
      const double last[] = {keys.empty () ? 0.0 : keys.back (), 90.0, std::sqrt (3.0)};
      const double hi = edges[b + 1] > 1e8 ? last[by] : edges[b + 1];
      std::printf ("| %.1f-%.1f | %zu | %.3f | %.2f |\n", edges[b], hi, ratio.size (),
                   quantile (ratio, 0.5), quantile (thickness, 0.5));
    }
  }

  /** A simulated RGB-D pair: one SceneGenerator scene seen by the Kinect model from the origin
    * and from \a shift metres to the right (the scene moved left); \a guess maps B into A. */
  bool
  rgbdPair (const std::string& family_name, std::uint32_t seed, double shift, Cloud& a, Cloud& b,
            Eigen::Matrix4f& guess)
  {
    pcl_frontier::SceneFamily family;
    if (!pcl_frontier::parseSceneFamily (family_name, family))
      return (false);
    pcl_frontier::SceneGenerator generator;
    generator.setSeed (seed);
    pcl_frontier::OrganizedScene scene = generator.generate (family);
    pcl_frontier::OrganizedScanSimulator simulator;
    simulator.setImageSize (640, 480);
    simulator.setFocalLength (525.0);
    simulator.setSensorModel (pcl_frontier::DepthSensorModel::kinect ());
    simulator.setSeed (seed);
    simulator.setScene (scene);
    simulator.scan (a);
    // The pitch turns about x, so a shift along x in the level scene is one in the camera frame.
    for (auto& box : scene.boxes)
    {
      box.min_pt.x () -= static_cast<float> (shift);
      box.max_pt.x () -= static_cast<float> (shift);
    }
    for (auto& cylinder : scene.cylinders)
      cylinder.x -= static_cast<float> (shift);
    simulator.setScene (scene);
    simulator.setSeed (seed + 1000u);
    simulator.scan (b);
    guess = Eigen::Matrix4f::Identity ();
    guess (0, 3) = static_cast<float> (shift);
    return (!a.empty () && !b.empty ());
  }

  /** A simulated lidar pair: a WorldGenerator world scanned from a pose a third along its
    * centre line and from \a shift metres ahead of it; \a guess maps B into A. */
  bool
  lidarPair (const std::string& world_name, std::uint32_t seed, double shift, Cloud& a, Cloud& b,
             Eigen::Matrix4f& guess)
  {
    pcl_frontier::WorldType type;
    if (!pcl_frontier::parseWorldType (world_name, type))
      return (false);
    pcl_frontier::WorldGenerator generator;
    generator.setSeed (seed);
    const pcl_frontier::World world = generator.generate (type);
    const auto poses = pcl_frontier::centreLineTrajectory (world.centre_line, 1.0);
    if (poses.empty ())
      return (false);
    pcl_frontier::BeamPattern pattern;
    pattern.rings = 32;
    pattern.columns = 2048;
    pattern.min_elevation_deg = -30.67;
    pattern.max_elevation_deg = 10.67;
    pattern.min_range = 1.0;
    pattern.max_range = 80.0;
    pcl_frontier::LidarSimulator lidar;
    lidar.setWorld (world);
    lidar.setBeamPattern (pattern);
    lidar.setRangeNoiseStdDev (0.02);
    lidar.setSeed (seed);
    lidar.setNumberOfThreads (2);
    const Eigen::Affine3f pose_a = poses[poses.size () / 3];
    const Eigen::Affine3f pose_b = pose_a * Eigen::Translation3f (static_cast<float> (shift), 0, 0);
    if (!lidar.scan (pose_a, a) || !lidar.scan (pose_b, b))
      return (false);
    guess = (pose_a.inverse () * pose_b).matrix ();
    return (true);
  }

  /** One rule on the default detector's candidates, a candidate kept when \a value <= each
    * threshold of \a thresholds: per threshold, the TP kept, the FP on physical edges and on
    * covered points removed, and the operating point's AUC (1 + recall - FPR) / 2, against the
    * detector without a filter. */
  void
  printRule (const pcl_frontier::TwoViewStudyResult& result, const char* title, const char* name,
             const std::vector<double>& value, const std::vector<double>& thresholds)
  {
    const auto& said = result.labels.front ().labels;
    std::size_t positives = 0, negatives = 0;
    for (const auto truth : result.classes)
    {
      positives += truth == TwoViewClass::Frontier;
      negatives += truth == TwoViewClass::Covered || truth == TwoViewClass::PhysicalEdge;
    }
    std::printf ("\n%s, on the detector's candidates:\n\n| %s | TP kept | FP on physical edges "
                 "removed | FP on covered points removed | AUC none | AUC with the filter |\n"
                 "|---:|---:|---:|---:|---:|---:|\n",
                 title, name);
    for (const double threshold : thresholds)
    {
      std::size_t tp[2] = {}, fp_edge[2] = {}, fp_covered[2] = {}; // [0] none, [1] kept
      for (std::size_t i = 0; i < said.size (); ++i)
      {
        const TwoViewClass truth = result.classes[i];
        std::size_t* group = truth == TwoViewClass::Frontier       ? tp
                             : truth == TwoViewClass::PhysicalEdge ? fp_edge
                             : truth == TwoViewClass::Covered      ? fp_covered
                                                                   : nullptr;
        if (said[i] && group != nullptr)
        {
          ++group[0];
          group[1] += value[i] <= threshold;
        }
      }
      const auto auc = [&] (int k)
      {
        const double recall = static_cast<double> (tp[k]) / std::max<std::size_t> (1, positives);
        const double fpr =
          static_cast<double> (fp_edge[k] + fp_covered[k]) / std::max<std::size_t> (1, negatives);
        return (0.5 * (1.0 + recall - fpr));
      };
      const auto share = [] (std::size_t part, std::size_t whole)
      {
        return (100.0 * static_cast<double> (part) /
                static_cast<double> (std::max<std::size_t> (1, whole)));
      };
      std::printf ("| %.2f | %.1f %% | %.1f %% | %.1f %% | %.4f | %.4f |\n", threshold,
                   share (tp[1], tp[0]), share (fp_edge[0] - fp_edge[1], fp_edge[0]),
                   share (fp_covered[0] - fp_covered[1], fp_covered[0]), auc (0), auc (1));
    }
  }

  /** The two variants of doc/real_scans.md: the local-density count (a candidate removed when
    * its LNR count exceeds phi n_ref, n_ref the largest LNR count among its LNR neighbours) for
    * each phi of \a phis, and the noise-scaled plane distance (removed when d exceeds
    * kappa sigma_cloud, sigma_cloud the root mean square sigma_n over the map) for each kappa
    * of \a kappas. */
  void
  printVariants (const pcl_frontier::TwoViewStudyResult& result, const std::vector<double>& phis,
                 const std::vector<double>& kappas)
  {
    const Cloud& map = *result.map;
    pcl::search::KdTree<pcl::PointXYZ> tree (false);
    tree.setInputCloud (result.map);
    pcl::Indices nn;
    std::vector<float> sqr;
    std::vector<std::size_t> counts (map.size ());
    std::vector<double> distance (map.size ()); // d of every point, m
    double variance = 0.0;
    for (std::size_t i = 0; i < map.size (); ++i)
    {
      counts[i] = static_cast<std::size_t> (tree.radiusSearch (map[i], result.radius, nn, sqr));
      pcl_frontier::NeighbourhoodStatistics stats;
      pcl_frontier::computeNeighbourhoodStatistics (map, nn, map[i], true, stats);
      stats.fitPlane ();
      distance[i] = stats.planeDistance ();
      variance += std::max (stats.normal_variance, 0.0);
    }
    const double sigma_cloud = std::sqrt (variance / std::max<std::size_t> (1, map.size ()));
    std::vector<double> ratio (map.size (), 0.0), relative (map.size (), 0.0);
    for (std::size_t i = 0; i < map.size (); ++i)
    {
      if (!result.labels.front ().labels[i])
        continue;
      tree.radiusSearch (map[i], result.radius, nn, sqr);
      std::size_t reference = counts[i];
      for (const auto j : nn)
        reference = std::max (reference, counts[j]);
      ratio[i] = static_cast<double> (counts[i]) / static_cast<double> (reference);
      relative[i] = distance[i] / std::max (sigma_cloud, 1e-12);
    }
    printRule (result, "Local-density count (n > phi n_ref removed)", "phi", ratio, phis);
    std::printf ("\nsigma_cloud = %.2f mm\n", 1000.0 * sigma_cloud);
    printRule (result, "Noise-scaled plane distance (d > kappa sigma_cloud removed)", "kappa",
               relative, kappas);
  }

  /** The free-space filter at its defaults (viewpoint \a origin, rays the map's points): on the
    * detector's candidates as printRule prints a rule, and as a mask on the plain score of every
    * known point (a point the test removes scores 0): AUC and AP of the plain and the masked
    * score. */
  void
  printFreeSpace (const pcl_frontier::TwoViewStudyResult& result, const Eigen::Vector3f& origin)
  {
    const Cloud& map = *result.map;
    pcl::search::KdTree<pcl::PointXYZ> tree (false);
    tree.setInputCloud (result.map);
    pcl_frontier::FrontierParameters params;
    params.min_point_distance = result.min_point_distance;
    params.radius = result.radius;
    pcl_frontier::FreeSpaceTest<pcl::PointXYZ> test;
    test.setViewpoint (origin);
    pcl::Indices nn;
    std::vector<float> sqr;
    std::vector<double> removed (map.size (), 0.0);
    std::vector<float> plain, masked;
    std::vector<std::uint8_t> truth;
    for (std::size_t i = 0; i < map.size (); ++i)
    {
      if (result.classes[i] == TwoViewClass::Unknown)
        continue;
      tree.radiusSearch (map[i], result.radius, nn, sqr);
      pcl_frontier::NeighbourhoodStatistics stats;
      pcl_frontier::computeNeighbourhoodStatistics (map, nn, map[i], true, stats);
      removed[i] =
        test.acceptOnMap (map, tree, static_cast<pcl::index_t> (i), stats, params) ? 0.0 : 1.0;
      const float score = result.scores[i].score;
      plain.push_back (score);
      masked.push_back (removed[i] > 0.5 ? 0.0f : score);
      truth.push_back (result.classes[i] == TwoViewClass::Frontier);
    }
    printRule (result, "Free-space filter (removed = 1)", "removed >", removed, {0.5});
    const pcl_frontier::RocCurve before = pcl_frontier::computeRoc (plain, truth),
                                 after = pcl_frontier::computeRoc (masked, truth);
    std::printf ("\nPlain score masked by the free-space test (%zu known points, %.1f %% "
                 "removed): AUC %.4f -> %.4f, AP %.4f -> %.4f\n",
                 truth.size (),
                 100.0 * std::count (masked.begin (), masked.end (), 0.0f) /
                   std::max<std::size_t> (1, masked.size ()),
                 before.auc, after.auc, before.average_precision, after.average_precision);
  }

  /** Why the free-space test keeps what it keeps: for each group, the share of candidates whose
    * far probe (s = LNR) finds no return in its bin, a return nearer than |q - o| - MPD
    * (blocked), one within |q - o| +- (s + MPD) (the same depth) or farther (seen empty), in a
    * range image of \a scan built as FreeSpaceTest builds its own (bins of MPD / median range
    * about \a origin, largest range per bin); \a rays names the scan. */
  void
  printProbeOutcomes (const pcl_frontier::TwoViewStudyResult& result, const Cloud& scan,
                      const Eigen::Vector3f& origin, const char* rays)
  {
    const Cloud& map = *result.map;
    const Eigen::Vector3d o = origin.cast<double> ();
    std::vector<double> ranges;
    Cloud finite;
    for (const auto& p : scan)
      if (pcl::isXYZFinite (p) && (p.getVector3fMap ().cast<double> () - o).norm () > 0.0)
      {
        finite.push_back (p);
        ranges.push_back ((p.getVector3fMap ().cast<double> () - o).norm ());
      }
    std::vector<double> sorted = ranges;
    const double rho = result.min_point_distance / quantile (sorted, 0.5);
    const auto columns = static_cast<std::uint64_t> (std::ceil (2.0 * M_PI / rho));
    const auto bin = [&] (const Eigen::Vector3d& v)
    {
      const double az = std::atan2 (v.y (), v.x ()) + M_PI;
      const double el = std::asin (std::clamp (v.z () / v.norm (), -1.0, 1.0)) + M_PI_2;
      return (static_cast<std::uint64_t> (el / rho) * columns +
              static_cast<std::uint64_t> (az / rho) % columns);
    };
    std::unordered_map<std::uint64_t, double> image;
    for (std::size_t i = 0; i < finite.size (); ++i)
    {
      double& r = image[bin (finite[i].getVector3fMap ().cast<double> () - o)];
      r = std::max (r, ranges[i]);
    }
    pcl::search::KdTree<pcl::PointXYZ> tree (false);
    tree.setInputCloud (result.map);
    pcl::Indices nn;
    std::vector<float> sqr;
    const double s = result.radius, mpd = result.min_point_distance;
    std::size_t count[kGroups][4] = {};
    for (std::size_t i = 0; i < map.size (); ++i)
    {
      const int g = groupOf (result.classes[i], result.labels.front ().labels[i] != 0);
      if (g != kTp && g != kFpEdge)
        continue;
      tree.radiusSearch (map[i], result.radius, nn, sqr);
      pcl_frontier::NeighbourhoodStatistics stats;
      pcl_frontier::computeNeighbourhoodStatistics (map, nn, map[i], true, stats);
      stats.fitPlane ();
      const Eigen::Vector3d u = -stats.tangentialOffset ().normalized ();
      const Eigen::Vector3d v = map[i].getVector3fMap ().cast<double> () + s * u - o;
      const auto found = image.find (bin (v));
      const double d = v.norm ();
      const int k = found == image.end ()          ? 0
                    : found->second < d - mpd      ? 1
                    : found->second <= d + s + mpd ? 2
                                                   : 3;
      ++count[g][k];
    }
    std::printf (
      "\nThe far probe (s = LNR), rays of %s, rho = %.5f rad:\n\n| group | no return | blocked | "
      "same depth | seen empty |\n|---|---:|---:|---:|---:|\n",
      rays, rho);
    for (const int g : {static_cast<int> (kTp), static_cast<int> (kFpEdge)})
    {
      const double n = static_cast<double> (
        std::max<std::size_t> (1, count[g][0] + count[g][1] + count[g][2] + count[g][3]));
      std::printf ("| %s | %.1f %% | %.1f %% | %.1f %% | %.1f %% |\n", kGroupNames[g],
                   100.0 * count[g][0] / n, 100.0 * count[g][1] / n, 100.0 * count[g][2] / n,
                   100.0 * count[g][3] / n);
    }
  }

  /** Applies the PCL step \a step (sor or mls) to \a cloud in place, keeping its sensor pose;
    * false for an unknown step. */
  bool
  preprocess (const std::string& step, double lnr, Cloud& cloud)
  {
    const Cloud::Ptr input (new Cloud);
    std::vector<int> finite;
    pcl::removeNaNFromPointCloud (cloud, *input, finite);
    Cloud output;
    if (step == "sor")
    {
      pcl::StatisticalOutlierRemoval<pcl::PointXYZ> sor;
      sor.setInputCloud (input);
      sor.setMeanK (16);
      sor.setStddevMulThresh (2.0);
      sor.filter (output);
    }
    else if (step == "mls")
    {
      pcl::MovingLeastSquares<pcl::PointXYZ, pcl::PointXYZ> mls;
      mls.setInputCloud (input);
      mls.setSearchRadius (lnr);
      mls.setPolynomialOrder (2);
      mls.setNumberOfThreads (2);
      mls.process (output);
    }
    else
    {
      std::fprintf (stderr, "filter_causes: unknown --preprocess step '%s' (sor or mls)\n",
                    step.c_str ());
      return (false);
    }
    std::printf ("--preprocess %s: %zu of %zu finite points of A kept\n", step.c_str (),
                 output.size (), input->size ());
    output.sensor_origin_ = cloud.sensor_origin_;
    output.sensor_orientation_ = cloud.sensor_orientation_;
    cloud = std::move (output);
    return (true);
  }

  /** The target table: the scores' AUC and AP, then per filter the detector's TP kept, edge FP
    * removed and covered FP removed against the detector without a filter, and the operating
    * point's AUC of each. */
  void
  printTargets (const pcl_frontier::TwoViewStudyResult& result)
  {
    std::printf ("\nTargets: scores, AUC / AP over the known points:");
    for (const auto& score : result.rocs)
      std::printf (" %s %.4f / %.4f;", score.name.c_str (), score.roc.auc,
                   score.roc.average_precision);
    std::printf ("\n\n| filter | TP kept | FP on physical edges removed | FP on covered points "
                 "removed | operating-point AUC |\n|---|---:|---:|---:|---:|\n");
    const auto count = [&] (const std::vector<std::uint8_t>& labels, TwoViewClass truth)
    {
      std::size_t n = 0;
      for (std::size_t i = 0; i < labels.size (); ++i)
        n += labels[i] != 0 && result.classes[i] == truth;
      return (static_cast<double> (n));
    };
    const auto& none = result.labels.front ().labels;
    const double tp = count (none, TwoViewClass::Frontier),
                 edge = count (none, TwoViewClass::PhysicalEdge),
                 covered = count (none, TwoViewClass::Covered);
    for (const auto& chain : result.labels)
      std::printf (
        "| %s | %.1f %% | %.1f %% | %.1f %% | %.4f |\n", chain.name.c_str (),
        100.0 * count (chain.labels, TwoViewClass::Frontier) / std::max (1.0, tp),
        100.0 * (1.0 - count (chain.labels, TwoViewClass::PhysicalEdge) / std::max (1.0, edge)),
        100.0 * (1.0 - count (chain.labels, TwoViewClass::Covered) / std::max (1.0, covered)),
        chain.auc);
  }
} // namespace

int
main (int argc, char** argv)
{
  std::vector<double> phis, kappas;
  std::string step;
  while (argc > 2 && (std::strcmp (argv[argc - 2], "--phi") == 0 ||
                      std::strcmp (argv[argc - 2], "--kappa") == 0 ||
                      std::strcmp (argv[argc - 2], "--preprocess") == 0))
  {
    if (argv[argc - 2][2] == 'p' && argv[argc - 2][3] == 'r')
      step = argv[argc - 1];
    else
      (argv[argc - 2][2] == 'p' ? phis : kappas).push_back (std::atof (argv[argc - 1]));
    argc -= 2;
  }
  if (phis.empty ())
    for (int k = 10; k <= 19; ++k)
      phis.push_back (0.05 * k);
  if (kappas.empty ())
    kappas = {1.0, 1.5, 2.0, 3.0, 4.0, 6.0, 8.0};
  if (argc < 4)
  {
    std::fprintf (stderr,
                  "usage: %s A.pcd B.pcd MPD [RANGE_MIN RANGE_MAX]\n"
                  "       %s --rgbd FAMILY SEED [SHIFT]\n       %s --lidar WORLD SEED [SHIFT]\n",
                  argv[0], argv[0], argv[0]);
    return (1);
  }
  Cloud::Ptr a (new Cloud), b (new Cloud);
  double mpd = 0.0;
  pcl_frontier::TwoViewStudy study;
  study.setNumberOfThreads (2);
  study.setBoundaryAngles ({M_PI / 2.0});
  const bool rgbd = std::strcmp (argv[1], "--rgbd") == 0,
             lidar = std::strcmp (argv[1], "--lidar") == 0;
  if (rgbd || lidar)
  {
    const auto seed = static_cast<std::uint32_t> (std::strtoul (argv[3], nullptr, 10));
    const double shift = argc > 4 ? std::atof (argv[4]) : (rgbd ? 0.1 : 0.5);
    Eigen::Matrix4f guess;
    if (!(rgbd ? rgbdPair (argv[2], seed, shift, *a, *b, guess)
               : lidarPair (argv[2], seed, shift, *a, *b, guess)))
      return (1);
    study.setInitialGuess (guess);
    mpd = rgbd ? 0.0114 : 0.1;
    if (lidar)
      study.setRangeLimits (2.0, 40.0);
  }
  else
  {
    if (pcl::io::loadPCDFile (argv[1], *a) < 0 || pcl::io::loadPCDFile (argv[2], *b) < 0)
      return (1);
    mpd = std::atof (argv[3]);
    if (argc > 5)
      study.setRangeLimits (std::atof (argv[4]), std::atof (argv[5]));
  }
  study.setMinPointDistance (mpd);
  const double lnr = mpd * pcl_frontier::FrontierDefaults::radius /
                     pcl_frontier::FrontierDefaults::min_point_distance;
  if (!step.empty () && !preprocess (step, lnr, *a))
    return (1);
  pcl_frontier::TwoViewStudyResult result;
  if (!study.compute (a, b, result))
    return (1);
  const auto& r = result.registration;
  std::printf ("MPD %.4f m, LNR %.4f m, n_disc %.1f; fitness %.3f, RMSE %.4f m; %zu points\n\n",
               result.min_point_distance, result.radius,
               M_PI * std::pow (result.radius / result.min_point_distance, 2.0), r.fitness, r.rmse,
               result.map->size ());
  const std::vector<PointMeasure> measures = measure (result, a->sensor_origin_.head<3> ());
  printTables (measures);
  printTargets (result);
  printOccluded (measures);
  printBins (measures, "range (m)", 0);
  printBins (measures, "incidence (deg)", 1);
  printBins (measures, "|n|_1", 2);
  printVariants (result, phis, kappas);
  printFreeSpace (result, a->sensor_origin_.head<3> ());
  printProbeOutcomes (result, *result.map, a->sensor_origin_.head<3> (), "thinned A");
  printProbeOutcomes (result, *a, a->sensor_origin_.head<3> (), "un-thinned A");
  return (0);
}
