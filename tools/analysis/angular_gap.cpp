/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
// The angular-gap experiment of doc/real_scans.md ("Angular gap", not part of the project's
// build; see CMakeLists.txt here). "Why BoundaryEstimation leads" found that PCL's continuous
// test, the largest angular gap between the neighbours projected onto the tangent plane, does
// not depend on how the neighbours are spaced (oblique surfaces, line-shaped neighbourhoods),
// which is where the confidence loses. This program adds a fourth part from the same LNR
// neighbourhood:
//
//   angular_gap: the largest angle between consecutive directions of the neighbours' offsets
//   o = P_j - P_t projected into OUR fitted plane (NeighbourhoodStatistics::normal after
//   fitPlane()), the wrap-around included, divided by pi. Neighbours whose projected offset is
//   ~0 (at most 1e-6 of the largest projected offset in the neighbourhood: the test point
//   itself, duplicates, a neighbour straight along the normal) have no direction and are
//   skipped; with fewer than 2 usable neighbours the value is 2 (the full circle / pi).
//   An ideal straight open edge (half disc) gives 1, a 90 deg corner 1.5, a densely sampled
//   interior a small value (2 pi / N / pi for N evenly spread neighbours).
//
// Variants, fixed before any run (doc/real_scans.md, "Angular gap"), with p, m, a the
// confidence's parts, c = (p + m + a) / 3 the confidence, g = angular_gap, and the rim bonus
// kRimBonus = 1 where openAhead() (the confidence_rim test):
//   (a) (p + m + a + g) / 4 + bonus
//   (b) (c + g) / 2 + bonus
//   (c) g + bonus
//   (d) min (c, g) + bonus
// The rule: adopt the first-listed variant that, on the development data (the Kinect frames,
// sim:4 to sim:8, and the 8 synthetic shape sets), raises the AP over confidence_rim on every
// scan, lowers the AUC by at most 0.0001 on no data set, and lowers the AP on no shape set.
// The program checks it per variant on the scans given before --held-out, then reports every
// score on the scans given after it (which take no part in the decision).
//
// Usage: angular_gap DEV_SCAN ... --held-out SCAN ...   (a PCD file or sim:SEED)
#include <pcl_frontier/features/frontier_confidence.h>
#include <pcl_frontier/common/neighbour_order.h>
#include <pcl_frontier/common/neighbourhood_statistics.h>
#include <pcl_frontier/sim/organized_scan_simulator.h>
#include <pcl_frontier/evaluation/organized_study.h>
#include <pcl_frontier/evaluation/roc.h>
#include <pcl_frontier/sim/shape_generator.h>

#include <pcl/io/pcd_io.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace
{
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;

  /** The angular gap of one neighbourhood (see the head of this file), in units of pi. */
  double
  angularGap (const Cloud& surface, const pcl::Indices& nn_indices, const pcl::PointXYZ& query,
              const pcl_frontier::NeighbourhoodStatistics& stats)
  {
    const Eigen::Vector3d& n = stats.normal;
    if (!stats.plane_fitted || !(n.squaredNorm () > 0.0))
      return (2.0);
    const Eigen::Vector3d u = n.unitOrthogonal (), v = n.cross (u);
    const Eigen::Vector3d origin (query.x, query.y, query.z);
    std::vector<std::pair<double, double>> directions; // (angle, projected length)
    directions.reserve (nn_indices.size ());
    double longest = 0.0;
    for (const auto index : nn_indices)
    {
      const pcl::PointXYZ& p = surface[index];
      if (!pcl::isXYZFinite (p))
        continue;
      const Eigen::Vector3d o = Eigen::Vector3d (p.x, p.y, p.z) - origin;
      const double x = o.dot (u), y = o.dot (v);
      const double length = std::hypot (x, y);
      longest = std::max (longest, length);
      directions.emplace_back (std::atan2 (y, x), length);
    }
    std::vector<double> angles;
    angles.reserve (directions.size ());
    for (const auto& d : directions)
      if (d.second > 1e-6 * longest)
        angles.push_back (d.first);
    if (angles.size () < 2)
      return (2.0);
    std::sort (angles.begin (), angles.end ());
    double largest = 2.0 * M_PI - (angles.back () - angles.front ());
    for (std::size_t k = 1; k < angles.size (); ++k)
      largest = std::max (largest, angles[k] - angles[k - 1]);
    return (largest / M_PI);
  }

  /** The angular gap of every point, from the same neighbourhoods as computeNeighbourhoodScores
    * (KdTree radius search, canonical order, statistics with the covariance, plane fitted). */
  std::vector<double>
  angularGaps (const Cloud::ConstPtr& cloud, double lnr)
  {
    std::vector<double> gap (cloud->size (), std::numeric_limits<double>::quiet_NaN ());
    pcl::search::KdTree<pcl::PointXYZ> tree (false);
    tree.setInputCloud (cloud);
    pcl::Indices nn;
    std::vector<float> d2;
    for (std::size_t i = 0; i < cloud->size (); ++i)
    {
      const pcl::PointXYZ& p = (*cloud)[i];
      if (!pcl::isXYZFinite (p) || tree.radiusSearch (p, lnr, nn, d2) <= 0)
        continue;
      pcl_frontier::orderNeighbours (*cloud, nn, true);
      pcl_frontier::NeighbourhoodStatistics stats;
      pcl_frontier::computeNeighbourhoodStatistics (*cloud, nn, p, true, stats);
      stats.fitPlane ();
      gap[i] = angularGap (*cloud, nn, p, stats);
    }
    return (gap);
  }

  const char* const kVariantNames[] = {"(a) (p+m+a+g)/4 + rim", "(b) (c+g)/2 + rim",
                                       "(c) g + rim", "(d) min(c,g) + rim"};
  constexpr int kVariants = 4;

  /** The scores of one data set: confidence, confidence_rim, the four variants, g alone. */
  struct Scores
  {
    std::vector<float> confidence, rim, variant[kVariants], gap;
    std::vector<std::uint8_t> truth;
    /** Points where the library's NeighbourhoodScores::confidence_gap (added after the run, as
      * the adopted variant (a)) differs from (a) computed here; and those where its
      * angular_gap differs from angularGap() here. */
    std::size_t library_differs = 0, library_gap_differs = 0;

    void
    append (const std::vector<pcl_frontier::NeighbourhoodScores>& s,
            const std::vector<double>& g, const std::vector<std::uint8_t>& labels)
    {
      for (std::size_t i = 0; i < s.size (); ++i)
      {
        const pcl_frontier::FrontierConfidenceParts& q = s[i].parts;
        const double c = (q.projected + q.missing_area + q.anisotropy) / 3.0;
        const bool finite = std::isfinite (s[i].confidence);
        const double nan = std::numeric_limits<double>::quiet_NaN ();
        const double values[kVariants] = {(q.projected + q.missing_area + q.anisotropy + g[i]) / 4.0,
                                          (c + g[i]) / 2.0, g[i], std::min (c, g[i])};
        confidence.push_back (s[i].confidence);
        rim.push_back (s[i].confidence_rim);
        for (int k = 0; k < kVariants; ++k)
          variant[k].push_back (static_cast<float> (
              finite ? pcl_frontier::rimConfidence (values[k], s[i].open_ahead) : nan));
        gap.push_back (static_cast<float> (finite ? g[i] : nan));
        const float a = variant[0].back (), library = s[i].confidence_gap;
        library_differs += !(a == library || (std::isnan (a) && std::isnan (library)));
        library_gap_differs += finite && !(s[i].angular_gap == g[i]);
        truth.push_back (labels[i]);
      }
    }
  };

  struct Result
  {
    std::string name;
    bool shape = false, held_out = false;
    pcl_frontier::RocCurve confidence, rim, variant[kVariants], gap;
    std::string peer = "-";
    std::size_t points = 0, positives = 0, library_differs = 0, library_gap_differs = 0;
  };

  Result
  evaluate (const std::string& name, bool shape, bool held_out, const Scores& s,
            const std::string& peer)
  {
    Result r;
    r.name = name;
    r.shape = shape;
    r.held_out = held_out;
    r.peer = peer;
    r.points = s.truth.size ();
    r.positives = static_cast<std::size_t> (std::count (s.truth.begin (), s.truth.end (), 1));
    r.library_differs = s.library_differs;
    r.library_gap_differs = s.library_gap_differs;
    r.confidence = pcl_frontier::computeRoc (s.confidence, s.truth);
    r.rim = pcl_frontier::computeRoc (s.rim, s.truth);
    for (int k = 0; k < kVariants; ++k)
      r.variant[k] = pcl_frontier::computeRoc (s.variant[k], s.truth);
    r.gap = pcl_frontier::computeRoc (s.gap, s.truth);
    std::fprintf (stderr, "%s done\n", name.c_str ());
    return (r);
  }

  std::string
  pair (const pcl_frontier::RocCurve& c)
  {
    char text[64];
    std::snprintf (text, sizeof (text), "%.5f / %.5f", c.auc, c.average_precision);
    return (text);
  }

  void
  table (const std::vector<Result>& results, bool held_out, int adopted)
  {
    std::printf ("| data | points / frontiers | confidence | confidence_rim");
    for (int k = 0; k < kVariants; ++k)
      std::printf (" | %s%s", kVariantNames[k], k == adopted ? " (adopted)" : "");
    std::printf (" | g alone | pcl_boundary |\n|---|---|---|---");
    for (int k = 0; k < kVariants; ++k)
      std::printf ("|---");
    std::printf ("|---|---|\n");
    for (const Result& r : results)
      if (r.held_out == held_out)
      {
        std::printf ("| %s | %zu / %zu | %s | %s", r.name.c_str (), r.points, r.positives,
                     pair (r.confidence).c_str (), pair (r.rim).c_str ());
        for (int k = 0; k < kVariants; ++k)
          std::printf (" | %s", pair (r.variant[k]).c_str ());
        std::printf (" | %s | %s |\n", pair (r.gap).c_str (), r.peer.c_str ());
      }
  }
} // namespace

int
main (int argc, char** argv)
{
  std::vector<Result> results;
  for (const double noise : {0.0, 0.01})
    for (const pcl_frontier::Shape shape : pcl_frontier::allShapes ())
    {
      Scores pooled;
      for (unsigned int seed = 1; seed <= 5; ++seed)
      {
        pcl_frontier::ShapeGenerator generator;
        generator.setMinPointDistance (0.1);
        generator.setNoiseStdDev (noise);
        generator.setSeed (seed);
        const pcl_frontier::LabelledCloud labelled = generator.generate (shape);
        std::vector<pcl_frontier::NeighbourhoodScores> scores;
        pcl_frontier::computeNeighbourhoodScores<pcl::PointXYZ> (labelled.cloud, 0.35, 0.1, 0,
                                                                 scores);
        pooled.append (scores, angularGaps (labelled.cloud, 0.35), labelled.frontier);
      }
      results.push_back (evaluate (pcl_frontier::shapeName (shape) +
                                       (noise > 0.0 ? " (noise 0.01 m)" : ""),
                                   true, false, pooled, "-"));
    }
  bool held_out = false;
  for (int a = 1; a < argc; ++a)
  {
    const std::string name = argv[a];
    if (name == "--held-out")
    {
      held_out = true;
      continue;
    }
    Cloud::Ptr scan (new Cloud);
    if (name.rfind ("sim:", 0) == 0)
    {
      // The same simulated scan as pcl_frontier_eval --organized sim:SEED.
      const auto seed = static_cast<std::uint32_t> (std::stoul (name.substr (4)));
      pcl_frontier::OrganizedScanSimulator simulator;
      simulator.setImageSize (640, 480);
      simulator.setFocalLength (525.0);
      simulator.setSeed (seed);
      simulator.setScene (pcl_frontier::OrganizedScanSimulator::tableScene (seed));
      simulator.scan (*scan);
    }
    else if (pcl::io::loadPCDFile (name, *scan) < 0)
      return (1);
    pcl_frontier::OrganizedStudy study;
    pcl_frontier::OrganizedStudyResult result;
    if (!study.compute (scan, result))
      return (1);
    Scores s;
    s.append (result.scores, angularGaps (result.voxels, result.radius), result.truth);
    std::string short_name = name.substr (name.find_last_of ('/') + 1);
    if (short_name.size () > 4 && short_name.substr (short_name.size () - 4) == ".pcd")
      short_name.resize (short_name.size () - 4);
    results.push_back (evaluate (short_name, false, held_out, s,
                                 pair (result.rocs.back ().roc)));
  }

  // The rule, per variant, on the development data only.
  std::printf ("## The rule per variant (development data)\n\nAgainst confidence_rim: the "
               "largest AUC fall over all development data (rule: at most 0.0001), the largest "
               "AP fall over the 8 shape sets (rule: none, i.e. at most 0), the AP change on "
               "each development scan (rule: a rise on every one).\n\n| variant | largest AUC "
               "fall | largest AP fall on shapes");
  for (const Result& r : results)
    if (!r.shape && !r.held_out)
      std::printf (" | AP change %s", r.name.c_str ());
  std::printf (" | passes |\n|---|---|---");
  for (const Result& r : results)
    if (!r.shape && !r.held_out)
      std::printf ("|---");
  std::printf ("|---|\n");
  int adopted = -1;
  for (int k = 0; k < kVariants; ++k)
  {
    double auc_fall = -INFINITY, shape_ap_fall = -INFINITY;
    bool scans_rise = true;
    std::string changes;
    for (const Result& r : results)
    {
      if (r.held_out)
        continue;
      auc_fall = std::max (auc_fall, r.rim.auc - r.variant[k].auc);
      if (r.shape)
        shape_ap_fall = std::max (shape_ap_fall,
                                  r.rim.average_precision - r.variant[k].average_precision);
      else
      {
        scans_rise = scans_rise && r.variant[k].average_precision > r.rim.average_precision;
        char text[32];
        std::snprintf (text, sizeof (text), " | %+.5f",
                       r.variant[k].average_precision - r.rim.average_precision);
        changes += text;
      }
    }
    const bool passes = scans_rise && auc_fall <= 0.0001 && shape_ap_fall <= 0.0;
    if (passes && adopted < 0)
      adopted = k;
    std::printf ("| %s | %+.5f | %+.5f%s | %s |\n", kVariantNames[k], auc_fall, shape_ap_fall,
                 changes.c_str (), passes ? "yes" : "no");
  }
  std::printf ("\nAdopted by the rule: %s\n", adopted < 0 ? "none" : kVariantNames[adopted]);
  std::printf ("\n## AUC / AP on the development data\n\n");
  table (results, false, adopted);
  std::printf ("\n## AUC / AP on the held-out scans\n\n");
  table (results, true, adopted);
  std::size_t points = 0, differs = 0, gap_differs = 0;
  for (const Result& r : results)
  {
    points += r.points;
    differs += r.library_differs;
    gap_differs += r.library_gap_differs;
  }
  std::printf ("\nThe library's computeNeighbourhoodScores (added after the run): "
               "confidence_gap differs from (a) here on %zu and angular_gap from g here on %zu "
               "of the %zu points above.\n", differs, gap_differs, points);
  return (0);
}
