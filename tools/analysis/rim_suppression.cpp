/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
// The rim-suppression experiment of doc/real_scans.md (not part of the project's build; see
// CMakeLists.txt here). "Why BoundaryEstimation leads" found that the confidence ranks interior
// voxels one step inside a true rim about as high as the rim voxel. This program tests a second
// pass in the spirit of Canny's non-maximum suppression: each point i looks at the neighbours
// that lie ahead of it along its in-plane outward direction d_i (the unit vector of P_m -> P_t
// projected into the fitted plane, NeighbourhoodStatistics::tangentialOffset negated); when one
// of them has a higher confidence than c_i, point i is not the rim's maximum and is lowered.
//
// "Ahead" (A_i, among i's LNR neighbours j, offset o = p_j - p_i), with a = o . d_i:
//   step: a > f MPD and ||p_j - (p_i + MPD d_i)|| <= MPD: the voxels around the point one
//         sampling step ahead (Canny's look-up one pixel along the gradient);
//   cone: a > f MPD and a >= |o| cos 45 deg, within LNR: Canny's 8-neighbour sector (+-45 deg,
//         half the angle between two of the 8 grid directions), over the whole neighbourhood;
//   plane cone: a > f MPD and a >= |o_t| cos 45 deg, o_t the part of o in i's fitted plane: the
//         same sector measured in the plane, where d_i lies (at a crease the plane is tilted
//         between the two faces, and at some crease points the 3D angle puts no neighbour in
//         the cone; see "Creases");
//   f = 1/2: at least half a step ahead (the rounding to the next row), so that neighbours along
//         the rim (a about 0) never count; f = 1: a full step ahead, so that j ahead on the
//         surface means i lies at least one MPD inside it (the synthetic shapes' truth: a
//         frontier is closer than MPD to the open boundary).
// "Aligned": only neighbours j that face the same way, d_i . d_j > 0 (the same rim; across a
// hole or a thin strip the two rims face each other and must not suppress each other).
// With m_i = max over A_i of c_j, point i is suppressed when m_i > c_i (and, "gated", only when
// m_i >= kDefaultConfidenceThreshold = 0.5, i.e. what lies ahead is itself a frontier at the
// confidence's default threshold, so that interior points, whose directions are noise, keep
// their order):
//   subtract: c' = c_i - (m_i - c_i)    (lowered by its deficit to the maximum ahead)
//   ratio:    c' = c_i * c_i / m_i      (scaled by its fraction of the maximum ahead)
//   below:    c' = c_i - (max c - min c + 1): every suppressed point ranks below every
//             non-suppressed one, in its old order (strict non-maximum suppression)
// and the complement, from the same A_i but without the confidences (suppression lowers the
// inner members of frontier bands thicker than one voxel, which the truth counts as frontiers;
// see "Who suppresses whom"):
//   empty above: c' = c_i + (max c - min c + 1) when A_i is empty (nothing ahead: the point
//             faces unobserved space), so every such point ranks above every other;
//   empty +1: c' = c_i + 1 when A_i is empty (1: the confidence of an ideal straight edge).
// Every constant comes from the sampling or is an existing analytic default: MPD the step
// between voxels, 1/2 the rounding to the next row, 45 deg, 0 for the alignment, 0.5. The
// primary variant is step, f = 1/2, subtract; every combination of region, f, action, gating
// and alignment is reported.
//
// The rule: a variant is adopted only if it raises the AP on both Kinect
// frames and on every sim:4..8, and lowers neither the AUC by more than 0.0001 (on any data)
// nor the AP on any synthetic shape. The program checks it per variant.
//
// It prints AUC and AP of the confidence and of each variant on the synthetic shapes (as
// `pcl_frontier_eval --organized shapes`: MPD 0.1 m, LNR 0.35 m, 5 seeds pooled, noise 0 and
// 0.01 m), on simulated scans sim:SEED and on PCD files, with PCL's BoundaryEstimation sweep
// (OrganizedStudy's default 62 angles) on the scans.
#include "analysis_common.h"

#include <pcl_frontier/common/neighbourhood_statistics.h>
#include <pcl_frontier/evaluation/organized_study.h>
#include <pcl_frontier/features/frontier_confidence.h>
#include <pcl_frontier/filters/frontier_decision.h>

#include <pcl/search/kdtree.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace
{
  using analysis::Cloud;

  enum class Action
  {
    Subtract,
    Ratio,
    Below,
    EmptyAbove,
    EmptyPlusOne
  };

  /** The regions "ahead". */
  enum class Region
  {
    Step,
    Cone,
    PlaneCone
  };

  struct Variant
  {
      double f; // ahead by more than f MPD
      Region region;
      Action action;
      bool gated;   // only when m_i >= 0.5
      bool aligned; // only neighbours with d_i . d_j > 0

      std::string
      name () const
      {
        static const char* const actions[] = {"subtract", "ratio", "below", "empty above",
                                              "empty +1"};
        static const char* const regions[] = {"step", "cone", "plane cone"};
        return (std::string (regions[static_cast<int> (region)]) + (f < 1.0 ? " 1/2 " : " 1 ") +
                actions[static_cast<int> (action)] + (gated ? " gated" : "") +
                (aligned ? " aligned" : ""));
      }
  };

  std::vector<Variant>
  variants ()
  {
    std::vector<Variant> v;
    const Region regions[] = {Region::Step, Region::Cone, Region::PlaneCone};
    for (const Region region : regions)
      for (const double f : {0.5, 1.0})
        for (const bool aligned : {false, true})
          for (const bool gated : {false, true})
            for (const Action a : {Action::Subtract, Action::Ratio, Action::Below})
              if (!(gated && a == Action::Below))
                v.push_back ({f, region, a, gated, aligned});
    for (const Region region : regions)
      for (const double f : {0.5, 1.0})
        for (const Action a : {Action::EmptyAbove, Action::EmptyPlusOne})
          v.push_back ({f, region, a, false, false});
    return (v);
  }

  using Maxima = std::array<double, 12>;

  /** For each point: the largest confidence ahead, per (f, region, aligned): index
    * 6 * (f == 1) + 2 * region + aligned. */
  void
  maxAhead (const Cloud::ConstPtr& cloud, const std::vector<float>& confidence, double mpd,
            double lnr, std::vector<Maxima>& ahead_max, std::vector<int>& primary_arg)
  {
    const std::size_t n = cloud->size ();
    Maxima none;
    none.fill (-INFINITY);
    ahead_max.assign (n, none);
    primary_arg.assign (n, -1); // the j of the primary variant's maximum (step, f = 1/2)
    pcl::search::KdTree<pcl::PointXYZ> tree (false);
    tree.setInputCloud (cloud);
    const double cos45 = std::sqrt (0.5);
    pcl::Indices nn;
    std::vector<float> d2;
    // Pass 1: the in-plane outward direction of every point (zero where undefined).
    std::vector<Eigen::Vector3d> direction (n, Eigen::Vector3d::Zero ()),
      normal (n, Eigen::Vector3d::Zero ());
    for (std::size_t i = 0; i < n; ++i)
    {
      const pcl::PointXYZ& p = (*cloud)[i];
      if (!std::isfinite (confidence[i]) || tree.radiusSearch (p, lnr, nn, d2) <= 0)
        continue;
      pcl_frontier::NeighbourhoodStatistics stats;
      pcl_frontier::computeNeighbourhoodStatistics (*cloud, nn, p, true, stats);
      stats.fitPlane ();
      const Eigen::Vector3d t = stats.tangentialOffset ();
      const double length = t.norm ();
      if (length > 0.0 && std::isfinite (length))
      {
        direction[i] = -t / length;
        normal[i] = stats.normal;
      }
    }
    // Pass 2: the maxima ahead.
    for (std::size_t i = 0; i < n; ++i)
    {
      const pcl::PointXYZ& p = (*cloud)[i];
      const Eigen::Vector3d& d = direction[i];
      if (d.isZero () || tree.radiusSearch (p, lnr, nn, d2) <= 0)
      {
        ahead_max[i].fill (std::numeric_limits<double>::quiet_NaN ()); // neither empty nor not
        continue;
      }
      const Eigen::Vector3d pi = p.getVector3fMap ().cast<double> ();
      const Eigen::Vector3d step = pi + mpd * d;
      for (const auto j : nn)
      {
        const double cj = confidence[j];
        if (!std::isfinite (cj))
          continue;
        const Eigen::Vector3d pj = (*cloud)[j].getVector3fMap ().cast<double> ();
        const Eigen::Vector3d o = pj - pi;
        const double along = o.dot (d);
        const Eigen::Vector3d in_plane = o - o.dot (normal[i]) * normal[i];
        const bool in_region[3] = {(pj - step).norm () <= mpd, along >= cos45 * o.norm (),
                                   along >= cos45 * in_plane.norm ()};
        const bool aligned = d.dot (direction[j]) > 0.0;
        for (int k = 0; k < 2; ++k)
        {
          if (!(along > (k == 0 ? 0.5 : 1.0) * mpd))
            continue;
          for (int region = 0; region < 3; ++region)
          {
            if (!in_region[region])
              continue;
            double* m = &ahead_max[i][6 * k + 2 * region];
            if (k == 0 && region == 0 && cj > m[0])
              primary_arg[i] = static_cast<int> (j);
            m[0] = std::max (m[0], cj);
            if (aligned)
              m[1] = std::max (m[1], cj);
          }
        }
      }
    }
  }

  std::vector<float>
  apply (const Variant& v, const std::vector<float>& confidence,
         const std::vector<Maxima>& ahead_max, std::size_t& suppressed)
  {
    float lo = INFINITY, hi = -INFINITY;
    for (const float c : confidence)
      if (std::isfinite (c))
      {
        lo = std::min (lo, c);
        hi = std::max (hi, c);
      }
    const double below = static_cast<double> (hi) - lo + 1.0;
    const int k = 6 * (v.f < 1.0 ? 0 : 1) + 2 * static_cast<int> (v.region) + (v.aligned ? 1 : 0);
    std::vector<float> out (confidence.size ());
    suppressed = 0;
    for (std::size_t i = 0; i < confidence.size (); ++i)
    {
      const double c = confidence[i], m = ahead_max[i][k];
      double r = c;
      if (v.action == Action::EmptyAbove || v.action == Action::EmptyPlusOne)
      {
        // Nothing ahead: the point faces unobserved space. Counted as "suppressed" here are the
        // points raised.
        const bool empty = std::isfinite (c) && m == -INFINITY;
        suppressed += empty;
        if (empty)
          r = c + (v.action == Action::EmptyAbove ? below : 1.0);
        out[i] = static_cast<float> (r);
        continue;
      }
      const bool s =
        std::isfinite (c) && m > c && (!v.gated || m >= pcl_frontier::kDefaultConfidenceThreshold);
      suppressed += s;
      if (s)
        r = v.action == Action::Subtract ? 2.0 * c - m
            : v.action == Action::Ratio  ? c * c / m
                                         : c - below;
      out[i] = static_cast<float> (r);
    }
    return (out);
  }

  struct DataResult
  {
      std::string name;
      bool shape = false;
      pcl_frontier::RocCurve base;
      std::string peer = "-";
      std::vector<pcl_frontier::RocCurve> variant;
      std::vector<double> suppressed_fraction;
      std::size_t points = 0, positives = 0;
      /** Points the primary variant suppresses, by [truth of i][truth of the j ahead]. */
      std::size_t primary[2][2] = {{0, 0}, {0, 0}};
  };

  void
  evaluate (const std::string& name, bool shape, const std::vector<float>& confidence,
            const std::vector<std::uint8_t>& truth, const std::vector<Maxima>& ahead_max,
            const std::vector<int>& primary_arg, const std::string& peer,
            std::vector<DataResult>& results)
  {
    DataResult r;
    r.points = confidence.size ();
    for (std::size_t i = 0; i < confidence.size (); ++i)
    {
      r.positives += truth[i];
      if (std::isfinite (confidence[i]) && ahead_max[i][0] > confidence[i])
        ++r.primary[truth[i] != 0][truth[primary_arg[i]] != 0];
    }
    r.name = name;
    r.shape = shape;
    r.peer = peer;
    r.base = pcl_frontier::computeRoc (confidence, truth);
    for (const Variant& v : variants ())
    {
      std::size_t suppressed = 0;
      r.variant.push_back (
        pcl_frontier::computeRoc (apply (v, confidence, ahead_max, suppressed), truth));
      r.suppressed_fraction.push_back (static_cast<double> (suppressed) / confidence.size ());
    }
    std::fprintf (stderr, "%s done\n", name.c_str ());
    results.push_back (r);
  }
} // namespace

int
main (int argc, char** argv)
{
  std::vector<DataResult> results;
  std::vector<std::string> crease_rows;
  for (const double noise : {0.0, 0.01})
    for (const pcl_frontier::Shape shape : pcl_frontier::allShapes ())
    {
      std::vector<float> confidence;
      std::vector<std::uint8_t> truth, geometric_edge;
      std::vector<Maxima> ahead_max;
      std::vector<int> primary_arg;
      for (unsigned int seed = 1; seed <= analysis::kShapeSeeds; ++seed)
      {
        const pcl_frontier::LabelledCloud labelled = analysis::shapeCloud (shape, noise, seed);
        std::vector<pcl_frontier::NeighbourhoodScores> scores;
        pcl_frontier::computeNeighbourhoodScores<pcl::PointXYZ> (labelled.cloud,
                                                                 analysis::kShapeLnr, 0, scores);
        std::vector<float> c;
        for (std::size_t i = 0; i < scores.size (); ++i)
        {
          c.push_back (scores[i].confidence);
          truth.push_back (labelled.frontier[i]);
          geometric_edge.push_back (labelled.geometric_edge[i]);
        }
        std::vector<Maxima> a;
        std::vector<int> arg;
        maxAhead (labelled.cloud, c, analysis::kShapeMpd, analysis::kShapeLnr, a, arg);
        for (int& j : arg) // indices into the pooled vectors
          j = j < 0 ? -1 : j + static_cast<int> (confidence.size ());
        confidence.insert (confidence.end (), c.begin (), c.end ());
        ahead_max.insert (ahead_max.end (), a.begin (), a.end ());
        primary_arg.insert (primary_arg.end (), arg.begin (), arg.end ());
      }
      // Crease points (geometric edges, not frontiers) that face "unobserved space" with the
      // sector measured in 3D (cone, f = 1/2: index 2) and in the fitted plane (index 4).
      std::size_t creases = 0, open_3d = 0, open_plane = 0;
      for (std::size_t i = 0; i < truth.size (); ++i)
        if (!truth[i] && geometric_edge[i])
        {
          ++creases;
          open_3d += ahead_max[i][2] == -INFINITY;
          open_plane += ahead_max[i][4] == -INFINITY;
        }
      const std::string set_name = analysis::shapeSetName (shape, noise);
      if (creases > 0)
        crease_rows.push_back (set_name + " | " + std::to_string (creases) + " | " +
                               std::to_string (open_3d) + " | " + std::to_string (open_plane));
      evaluate (set_name, true, confidence, truth, ahead_max, primary_arg, "-", results);
    }
  for (int a = 1; a < argc; ++a)
  {
    const std::string name = argv[a];
    Cloud::Ptr scan;
    pcl_frontier::OrganizedStudyResult result;
    if (!analysis::studyScan (name, scan, result))
      return (1);
    std::vector<float> confidence;
    for (const auto& sc : result.scores)
      confidence.push_back (sc.confidence);
    std::vector<Maxima> ahead_max;
    std::vector<int> primary_arg;
    maxAhead (result.voxels, confidence, result.min_point_distance, result.radius, ahead_max,
              primary_arg);
    evaluate (analysis::shortName (name), false, confidence, result.truth, ahead_max, primary_arg,
              analysis::aucAp (result.rocs.back ().roc), results);
  }

  const std::vector<Variant> grid = variants ();
  // The rule, per variant.
  std::printf ("## The rule per variant\n\nAUC: the largest fall over all data (rule: at most "
               "0.0001); AP on shapes: the largest fall over the 8 synthetic sets (rule: none); "
               "then the AP change on each scan (rule: a rise on every one). Suppressed: the "
               "fraction of points lowered, smallest to largest over the data.\n\n");
  std::printf ("| variant | largest AUC fall | largest AP fall on shapes");
  for (const DataResult& r : results)
    if (!r.shape)
      std::printf (" | AP change %s", r.name.c_str ());
  std::printf (" | suppressed | passes |\n|---|---|---");
  for (const DataResult& r : results)
    if (!r.shape)
      std::printf ("|---");
  std::printf ("|---|---|\n");
  for (std::size_t v = 0; v < grid.size (); ++v)
  {
    double auc_fall = 0.0, shape_ap_fall = 0.0, lo = 1.0, hi = 0.0;
    bool scans_rise = true;
    for (const DataResult& r : results)
    {
      auc_fall = std::max (auc_fall, r.base.auc - r.variant[v].auc);
      if (r.shape)
        shape_ap_fall =
          std::max (shape_ap_fall, r.base.average_precision - r.variant[v].average_precision);
      else
        scans_rise = scans_rise && r.variant[v].average_precision > r.base.average_precision;
      lo = std::min (lo, r.suppressed_fraction[v]);
      hi = std::max (hi, r.suppressed_fraction[v]);
    }
    std::printf ("| %s | %.5f | %.5f", grid[v].name ().c_str (), auc_fall, shape_ap_fall);
    for (const DataResult& r : results)
      if (!r.shape)
        std::printf (" | %+.5f", r.variant[v].average_precision - r.base.average_precision);
    const bool passes = scans_rise && auc_fall <= 0.0001 && shape_ap_fall <= 0.0;
    std::printf (" | %.2f to %.2f | %s |\n", lo, hi, passes ? "yes" : "no");
  }
  // Who suppresses whom, primary variant.
  std::printf ("\n## Who suppresses whom (primary variant: step 1/2 subtract)\n\nPoints "
               "lowered, by the truth of the point and of the neighbour ahead with the largest "
               "confidence.\n\n| data | points / frontiers | interior by interior | interior by "
               "frontier | frontier by interior | frontier by frontier (share of frontiers) "
               "|\n|---|---|---|---|---|---|\n");
  for (const DataResult& r : results)
    std::printf ("| %s | %zu / %zu | %zu | %zu | %zu | %zu (%.3f) |\n", r.name.c_str (), r.points,
                 r.positives, r.primary[0][0], r.primary[0][1], r.primary[1][0], r.primary[1][1],
                 static_cast<double> (r.primary[1][1]) / r.positives);
  std::printf ("\n## Creases facing \"unobserved space\"\n\nPoints within MPD of a geometric "
               "edge and not frontiers (5 seeds pooled) with no neighbour ahead, the sector "
               "measured in 3D (cone 1/2) and in the fitted plane (plane cone 1/2).\n\n| shape | "
               "crease points | open, cone 1/2 | open, plane cone 1/2 |\n|---|---|---|---|\n");
  for (const std::string& line : crease_rows)
    std::printf ("| %s |\n", line.c_str ());
  // Every figure: one row per variant, one column per data set.
  std::printf ("\n## AUC / AP of every variant\n\n| variant");
  for (const DataResult& r : results)
    std::printf (" | %s", r.name.c_str ());
  std::printf (" |\n|---");
  for (std::size_t k = 0; k < results.size (); ++k)
    std::printf ("|---");
  std::printf ("|\n| confidence");
  for (const DataResult& r : results)
    std::printf (" | %s", analysis::aucAp (r.base).c_str ());
  std::printf (" |\n| pcl_boundary");
  for (const DataResult& r : results)
    std::printf (" | %s", r.peer.c_str ());
  std::printf (" |\n");
  for (std::size_t v = 0; v < grid.size (); ++v)
  {
    std::printf ("| %s", grid[v].name ().c_str ());
    for (const DataResult& r : results)
      std::printf (" | %s", analysis::aucAp (r.variant[v]).c_str ());
    std::printf (" |\n");
  }
  return (0);
}
