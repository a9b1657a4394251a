/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file hole_study.cpp
 *  \brief The study behind doc/underground.md's hole rules: one standard run of a world (map
 *  only), then per frontier candidate of the plain score the features a hole rule may read,
 *  the chains' labels and the ground truth, as CSV files for an offline choice.
 *
 *  hole_study WORLD SEED OUT_PREFIX   writes OUT_PREFIX_candidates.csv, _truth.csv, _openings.csv
 */
#include <pcl_frontier/evaluation/exploration_simulation.h>
#include <pcl_frontier/filters/filter_chain.h>
#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/sim/trajectory.h>
#include <pcl_frontier/sim/world_generator.h>

#include <pcl/search/kdtree.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <cstdio>
#include <chrono>
#include <fstream>
#include <string>
#include <vector>

namespace
{
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;

  /** Per map point, 1 when the filter chain \a names (plain score: "none") with \a thresholds
    * keeps it as a frontier of the final map. */
  std::vector<std::uint8_t>
  chainLabels (const Cloud::ConstPtr& map, const std::string& names,
               const pcl_frontier::FilterChainThresholds& thresholds = {})
  {
    std::vector<pcl_frontier::FrontierFilter<pcl::PointXYZ>::Ptr> filters;
    pcl_frontier::makeFalsePositiveFilters<pcl::PointXYZ> (pcl_frontier::splitFilterChain (names),
                                                           filters, thresholds);
    pcl_frontier::FrontierDetection<pcl::PointXYZ> detector;
    detector.setMinPointDistance (0.1);
    detector.setRadiusSearch (0.35);
    detector.setThreshold (0.22);
    detector.setNumberOfThreads (2);
    detector.setFalsePositiveFilters (filters);
    detector.setInputCloud (map);
    pcl::Indices found;
    const auto start = std::chrono::steady_clock::now ();
    detector.filter (found);
    const double ms =
      std::chrono::duration<double, std::milli> (std::chrono::steady_clock::now () - start)
        .count ();
    std::printf ("%s (R %g LNR, N_h %u, phi %g): %zu frontiers, %.0f ms on the whole map\n",
                 names.c_str (), thresholds.hole_reach, thresholds.hole_min_points,
                 thresholds.hole_neighbour_fraction, found.size (), ms);
    std::vector<std::uint8_t> label (map->size (), 0);
    for (const auto i : found)
      label[i] = 1;
    return (label);
  }

  constexpr double kLnr = 0.35;
  /** Shell edges in LNR of the cone counts. */
  const double kShells[] = {1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 6.0};
  constexpr int kBins = 6;
  /** Cone configurations: half-angle alpha and elevation limit beta, degrees. */
  const double kCones[][2] = {{30.0, 10.0}, {30.0, 90.0}, {45.0, 20.0}};
  constexpr int kConeCount = 3;

  /** One candidate's feature row. */
  std::string
  features (const Cloud& map, pcl::search::KdTree<pcl::PointXYZ>& tree, int index,
            const std::vector<Eigen::Vector3d>& origins)
  {
    const Eigen::Vector3d p = map[index].getVector3fMap ().cast<double> ();
    pcl::Indices nn;
    std::vector<float> d2;
    tree.radiusSearch (map[index], kShells[kBins] * kLnr, nn, d2);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero ();
    Eigen::Matrix3d outer = Eigen::Matrix3d::Zero ();
    int n = 0;
    for (std::size_t k = 0; k < nn.size (); ++k)
      if (d2[k] <= kLnr * kLnr)
      {
        const Eigen::Vector3d q = map[nn[k]].getVector3fMap ().cast<double> () - p;
        sum += q;
        outer += q * q.transpose ();
        ++n;
      }
    const Eigen::Vector3d mean = sum / n;
    const Eigen::Matrix3d cov = outer / n - mean * mean.transpose ();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver (cov);
    const Eigen::Vector3d normal = solver.eigenvectors ().col (0);
    Eigen::Vector3d u = -mean;
    const double score = u.norm () / kLnr;
    u -= u.dot (normal) * normal;
    u.normalize ();
    double best = 1e30;
    Eigen::Vector3d origin = Eigen::Vector3d::Zero ();
    for (const auto& o : origins)
      if ((o - p).squaredNorm () < best)
      {
        best = (o - p).squaredNorm ();
        origin = o;
      }
    const Eigen::Vector3d ray = (p - origin).normalized ();
    Eigen::Vector3d ray_in_plane = ray - ray.dot (normal) * normal;
    const double ray_in_plane_norm = ray_in_plane.norm ();
    const double radial = ray_in_plane_norm > 0 ? u.dot (ray_in_plane) / ray_in_plane_norm : 0.0;
    int counts[kConeCount][kBins] = {};
    double nearest[kConeCount];
    for (int c = 0; c < kConeCount; ++c)
      nearest[c] = 99.0;
    for (std::size_t k = 0; k < nn.size (); ++k)
    {
      const double r = std::sqrt (d2[k]) / kLnr;
      if (r < 1.0)
        continue;
      Eigen::Vector3d v = map[nn[k]].getVector3fMap ().cast<double> () - p;
      const double len = v.norm ();
      const double height = v.dot (normal);
      Eigen::Vector3d flat = v - height * normal;
      for (int c = 0; c < kConeCount; ++c)
      {
        const double cos_a = std::cos (kCones[c][0] * M_PI / 180.0);
        const double sin_b = std::sin (kCones[c][1] * M_PI / 180.0);
        if (kCones[c][1] < 90.0 && std::abs (height) > sin_b * len)
          continue;
        const Eigen::Vector3d w = kCones[c][1] < 90.0 ? flat : v;
        if (w.dot (u) < cos_a * w.norm ())
          continue;
        int b = 0;
        while (b + 1 < kBins && r >= kShells[b + 1])
          ++b;
        ++counts[c][b];
        nearest[c] = std::min (nearest[c], len);
      }
    }
    char buffer[512];
    int written = std::snprintf (
      buffer, sizeof (buffer), "%d,%.4f,%.4f,%.4f,%.4f,%d,%.4f,%.4f,%.4f", index, p.x (), p.y (),
      p.z (), score, n, std::sqrt (best), std::abs (ray.dot (normal)), radial);
    std::string row (buffer, written);
    for (int c = 0; c < kConeCount; ++c)
    {
      for (int b = 0; b < kBins; ++b)
        row += "," + std::to_string (counts[c][b]);
      std::snprintf (buffer, sizeof (buffer), ",%.3f", nearest[c]);
      row += buffer;
    }
    return (row);
  }
} // namespace

int
main (int argc, char** argv)
{
  if (argc != 4)
  {
    std::fprintf (stderr, "usage: %s WORLD SEED OUT_PREFIX\n", argv[0]);
    return (1);
  }
  const std::uint32_t seed = static_cast<std::uint32_t> (std::stoul (argv[2]));
  pcl_frontier::WorldType type;
  if (!pcl_frontier::parseWorldType (argv[1], type))
    return (1);
  pcl_frontier::WorldGenerator generator;
  generator.setSeed (seed);
  const pcl_frontier::World world = generator.generate (type);
  const auto poses = pcl_frontier::centreLineTrajectory (world.centre_line, 1.5);
  pcl_frontier::ExplorationParameters parameters;
  parameters.threads = 2;
  parameters.voxel_baseline = false;
  parameters.point_cloud_frontiers = false;
  pcl_frontier::ExplorationSimulation simulation;
  simulation.setParameters (parameters);
  simulation.getLidar ().setRangeNoiseStdDev (0.02);
  simulation.getLidar ().setSeed (seed);
  simulation.getGroundTruth ().setSeed (seed);
  if (!simulation.setWorld (world))
    return (1);
  std::vector<Eigen::Vector3d> origins;
  for (const auto& pose : poses)
  {
    pcl_frontier::ScanRecord record;
    simulation.step (pose, record);
    origins.push_back (pose.translation ().cast<double> ());
  }
  const Cloud::ConstPtr map = simulation.getMap ().getCloud ();
  const auto plain = chainLabels (map, "none");
  const auto count = chainLabels (map, "count");
  const auto projection = chainLabels (map, "plane_projection");
  // The hole rule with its defaults, and the two settings of doc/underground.md's second study.
  pcl_frontier::FilterChainThresholds rule, precision;
  rule.hole_reach = 2.0;
  rule.hole_cone_angle = 45.0;
  rule.hole_elevation = 20.0;
  rule.hole_min_points = 8;
  rule.hole_neighbour_fraction = 0.72;
  precision = rule;
  precision.hole_reach = 3.0;
  precision.hole_min_points = 12;
  precision.hole_neighbour_fraction = 0.6;
  const std::vector<std::pair<std::string, std::vector<std::uint8_t> > > chains{
    {"count", count},
    {"projection", projection},
    {"count_hole", chainLabels (map, "count,hole")},
    {"projection_hole", chainLabels (map, "plane_projection,hole")},
    {"count_rule", chainLabels (map, "count,hole", rule)},
    {"projection_rule", chainLabels (map, "plane_projection,hole", rule)},
    {"count_precision", chainLabels (map, "count,hole", precision)},
    {"projection_precision", chainLabels (map, "plane_projection,hole", precision)}};
  pcl::search::KdTree<pcl::PointXYZ> tree;
  tree.setInputCloud (map);
  std::vector<int> candidates;
  for (std::size_t i = 0; i < map->size (); ++i)
    if (plain[i] && (count[i] || projection[i]))
      candidates.push_back (static_cast<int> (i));
  std::vector<std::string> rows (candidates.size ());
#pragma omp parallel for num_threads(2) schedule(dynamic, 64)
  for (std::ptrdiff_t k = 0; k < static_cast<std::ptrdiff_t> (candidates.size ()); ++k)
  {
    const int i = candidates[k];
    rows[k] = features (*map, tree, i, origins);
    for (const auto& chain : chains)
      rows[k] += chain.second[i] ? ",1" : ",0";
  }
  const std::string prefix = argv[3];
  std::ofstream out (prefix + "_candidates.csv");
  out << "index,x,y,z,score,n,range,incidence,radial";
  for (int c = 0; c < kConeCount; ++c)
  {
    for (int b = 0; b < kBins; ++b)
      out << ",c" << c << "b" << b;
    out << ",c" << c << "near";
  }
  for (const auto& chain : chains)
    out << "," << chain.first;
  out << "\n";
  for (const auto& row : rows)
    out << row << "\n";
  std::vector<pcl_frontier::Opening> openings;
  std::vector<std::uint8_t> truth;
  simulation.getGroundTruth ().computeOpenings (openings, truth);
  const auto& samples = simulation.getGroundTruth ().getSamples ();
  std::ofstream t (prefix + "_truth.csv");
  for (std::size_t i = 0; i < truth.size (); ++i)
    if (truth[i])
      t << samples[i].x << "," << samples[i].y << "," << samples[i].z << "\n";
  std::ofstream o (prefix + "_openings.csv");
  for (std::size_t k = 0; k < openings.size (); ++k)
    for (const int i : openings[k].samples)
      o << k << "," << samples[i].x << "," << samples[i].y << "," << samples[i].z << "\n";
  std::ofstream origins_out (prefix + "_origins.csv");
  for (const auto& origin : origins)
    origins_out << origin.x () << "," << origin.y () << "," << origin.z () << "\n";
  std::printf ("%s seed %u: %zu map points, %zu candidates, %zu openings\n", argv[1], seed,
               map->size (), candidates.size (), openings.size ());
  return (0);
}
