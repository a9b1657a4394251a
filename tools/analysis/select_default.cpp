/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file select_default.cpp
 *  \brief The run that chooses the default on real maps (doc/real_scans.md, "Choosing the
 *  default on real maps"): every candidate (plain, projected and confidence score, each alone and
 *  after each false-positive filter at its defaults, a point the filter removes scoring 0) on
 *  every scene, leave one scene out, and the adoption test against BoundaryEstimation and the
 *  plain score. Prints markdown tables.
 *
 *  select_default [--threads N] DATA_DIR SIM_SCAN ...
 *
 *  DATA_DIR holds hdl32_scan_a/b.pcd (the street, two-view truth both ways, MPD 0.1 m, ranges
 *  2-40 m) and kinect_frame_a/b.pcd (organized truth, MPD twice the median pixel spacing);
 *  each SIM_SCAN (as pcl_frontier_eval --organized takes it, sim:FAMILY:SEED[:SENSOR]) is one
 *  more scene.
 */
#include <pcl_frontier/evaluation/organized_study.h>
#include <pcl_frontier/evaluation/roc.h>
#include <pcl_frontier/evaluation/two_view_study.h>
#include <pcl_frontier/filters/density_relative_count_filter.h>
#include <pcl_frontier/filters/hole_filter.h>
#include <pcl_frontier/filters/neighbour_count_filter.h>
#include <pcl_frontier/filters/plane_distance_filter.h>
#include <pcl_frontier/filters/plane_projection_filter.h>
#include <pcl_frontier/sim/scene_generator.h>

#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <tuple>
#include <vector>

namespace
{
  using Point = pcl::PointXYZ;
  using Cloud = pcl::PointCloud<Point>;
  using FilterPtr = pcl_frontier::FrontierFilter<Point>::Ptr;

  const char* const kScores[] = {"plain", "projected", "confidence"};
  const char* const kChains[] = {
    "none", "count", "density_relative", "plane_distance", "plane_projection", "hole"};
  constexpr std::size_t kNrScores = 3, kNrChains = 6, kNrCandidates = kNrScores * kNrChains;

  /** Candidate c: score c / kNrChains after chain c % kNrChains; none first, so that a lower
    * index within a score is the simpler chain. */
  std::string
  candidateName (std::size_t c)
  {
    const std::size_t chain = c % kNrChains;
    return (std::string (kScores[c / kNrChains]) + (chain == 0 ? "" : " + ") +
            (chain == 0 ? "" : kChains[chain]));
  }

  /** One map of a scene: the judged points' truth and every candidate's score on them. */
  struct MapData
  {
      std::string name;
      std::size_t points = 0, judged = 0, positives = 0;
      std::vector<std::uint8_t> truth;
      std::array<std::vector<float>, kNrCandidates> scores;
      std::array<double, kNrCandidates> auc{}, ap{};
      double boundary_auc = 0.0, boundary_ap = 0.0;
      /** Points where the chain's mask disagrees with the study's own detector labels. */
      std::size_t mask_mismatches = 0;
  };

  /** One scene: its maps, and the means over them. */
  struct Scene
  {
      std::string name;
      std::vector<MapData> maps;
      std::array<double, kNrCandidates> auc{}, ap{};
      double boundary_auc = 0.0, boundary_ap = 0.0;
  };

  FilterPtr
  makeFilter (std::size_t chain)
  {
    switch (chain)
    {
      case 1:
        return (pcl::make_shared<pcl_frontier::NeighbourCountFilter<Point>> ());
      case 2:
        return (pcl::make_shared<pcl_frontier::DensityRelativeCountFilter<Point>> ());
      case 3:
        return (pcl::make_shared<pcl_frontier::PlaneDistanceFilter<Point>> ());
      case 4:
        return (pcl::make_shared<pcl_frontier::PlaneProjectionFilter<Point>> ());
      default:
        return (pcl::make_shared<pcl_frontier::HoleFilter<Point>> ());
    }
  }

  /** 1 where \a chain's filter keeps the point if it were a candidate: the filter alone on
    * every point of \a map, with the detector's MPD, LNR and (default) search, its decision set
    * to the confidence with a threshold below every value, so that every point with a
    * neighbourhood is a candidate and only the filter's test decides. */
  std::vector<std::uint8_t>
  keptByFilter (const Cloud::ConstPtr& map, std::size_t chain, double mpd, double lnr,
                unsigned int threads)
  {
    std::vector<std::uint8_t> kept (map->size (), 1);
    if (chain == 0)
      return (kept);
    const FilterPtr filter = makeFilter (chain);
    filter->setInputCloud (map);
    filter->setMinPointDistance (mpd);
    filter->setRadiusSearch (lnr);
    filter->setDecision (pcl_frontier::FrontierDecision::Confidence,
                         std::numeric_limits<double>::lowest ());
    filter->setNumberOfThreads (threads);
    filter->setWarnOnUnfitData (false);
    pcl::Indices indices;
    filter->filter (indices);
    std::fill (kept.begin (), kept.end (), 0);
    for (const auto index : indices)
      kept[index] = 1;
    return (kept);
  }

  /** Every candidate's scores on the judged points of a map (\a judged[i] nonzero), the
    * filters run on the whole map, their ROC and average precision. */
  void
  fillCandidates (const Cloud::ConstPtr& map,
                  const std::vector<pcl_frontier::NeighbourhoodScores>& base,
                  const std::vector<std::uint8_t>& judged, double mpd, double lnr,
                  unsigned int threads, MapData& out,
                  std::array<std::vector<std::uint8_t>, kNrChains>& kept)
  {
    out.points = map->size ();
    for (std::size_t chain = 0; chain < kNrChains; ++chain)
      kept[chain] = keptByFilter (map, chain, mpd, lnr, threads);
    for (std::size_t c = 0; c < kNrCandidates; ++c)
      out.scores[c].clear ();
    for (std::size_t i = 0; i < map->size (); ++i)
    {
      if (!judged[i])
        continue;
      const float values[kNrScores] = {base[i].score, base[i].projected_score, base[i].confidence};
      for (std::size_t c = 0; c < kNrCandidates; ++c)
        out.scores[c].push_back (kept[c % kNrChains][i] ? values[c / kNrChains] : 0.0f);
    }
    out.judged = out.truth.size ();
    out.positives = static_cast<std::size_t> (std::count (out.truth.begin (), out.truth.end (), 1));
    for (std::size_t c = 0; c < kNrCandidates; ++c)
    {
      const pcl_frontier::RocCurve roc = pcl_frontier::computeRoc (out.scores[c], out.truth);
      out.auc[c] = roc.auc;
      out.ap[c] = roc.average_precision;
    }
  }

  /** Points where \a chain's mask, with plain > T, differs from a study's own detector labels
    * with that chain (\a labels, one per point). */
  std::size_t
  maskMismatches (const std::vector<pcl_frontier::NeighbourhoodScores>& base,
                  const std::vector<std::uint8_t>& kept, const std::vector<std::uint8_t>& labels)
  {
    std::size_t mismatches = 0;
    for (std::size_t i = 0; i < base.size (); ++i)
    {
      const bool candidate =
        static_cast<double> (base[i].score) > pcl_frontier::FrontierDefaults::threshold;
      mismatches += (candidate && kept[i] != 0) != (labels[i] != 0);
    }
    return (mismatches);
  }

  /** The two-view map A with truth from B (the study's command in doc/real_scans.md). */
  bool
  twoViewMap (const std::string& a_file, const std::string& b_file, const std::string& name,
              unsigned int threads, MapData& out)
  {
    Cloud::Ptr a (new Cloud), b (new Cloud);
    if (pcl::io::loadPCDFile (a_file, *a) < 0 || pcl::io::loadPCDFile (b_file, *b) < 0)
      return (false);
    pcl_frontier::TwoViewStudy study;
    study.setMinPointDistance (0.1);
    study.setRangeLimits (2.0, 40.0);
    study.setNumberOfThreads (threads);
    pcl_frontier::TwoViewStudyResult result;
    if (!study.compute (a, b, result))
      return (false);
    out.name = name;
    std::vector<std::uint8_t> judged (result.map->size (), 0);
    for (std::size_t i = 0; i < result.map->size (); ++i)
    {
      judged[i] = result.classes[i] != pcl_frontier::TwoViewClass::Unknown;
      if (judged[i])
        out.truth.push_back (result.classes[i] == pcl_frontier::TwoViewClass::Frontier);
    }
    std::array<std::vector<std::uint8_t>, kNrChains> kept;
    fillCandidates (result.map, result.scores, judged, result.min_point_distance, result.radius,
                    threads, out, kept);
    out.boundary_auc = result.rocs.back ().roc.auc;
    out.boundary_ap = result.rocs.back ().roc.average_precision;
    // The chain's mask against the study's own detector (plain > T, then the filter).
    for (std::size_t chain = 0; chain < kNrChains; ++chain)
      out.mask_mismatches +=
        maskMismatches (result.scores, kept[chain], result.labels[chain].labels);
    if (std::abs (out.auc[0] - result.rocs.front ().roc.auc) > 1e-12)
      ++out.mask_mismatches;
    return (true);
  }

  /** An organized scan (a PCD file or a simulated scan spec) with its own truth. */
  bool
  organizedMap (const std::string& scan, unsigned int threads, MapData& out)
  {
    Cloud::Ptr cloud (new Cloud);
    const bool simulated = scan.rfind ("sim:", 0) == 0;
    if (simulated ? !pcl_frontier::simulateScanSpec (scan, *cloud)
                  : pcl::io::loadPCDFile (scan, *cloud) < 0)
      return (false);
    pcl_frontier::OrganizedStudy study;
    study.setNumberOfThreads (threads);
    pcl_frontier::OrganizedStudyResult result;
    if (!study.compute (cloud, result))
      return (false);
    out.name = scan.substr (scan.find_last_of ('/') + 1);
    out.truth = result.truth;
    std::vector<pcl_frontier::NeighbourhoodScores> base (result.scores.begin (),
                                                         result.scores.end ());
    const std::vector<std::uint8_t> judged (result.voxels->size (), 1);
    std::array<std::vector<std::uint8_t>, kNrChains> kept;
    fillCandidates (result.voxels, base, judged, result.min_point_distance, result.radius, threads,
                    out, kept);
    out.boundary_auc = result.rocs.back ().roc.auc;
    out.boundary_ap = result.rocs.back ().roc.average_precision;
    // Its first five detectors are plain > T with no filter, count, density_relative,
    // plane_distance and plane_projection.
    for (std::size_t chain = 0; chain < 5; ++chain)
      out.mask_mismatches += maskMismatches (base, kept[chain], result.labels[chain].labels);
    if (std::abs (out.auc[0] - result.rocs.front ().roc.auc) > 1e-12)
      ++out.mask_mismatches;
    return (true);
  }

  void
  averageScene (Scene& scene)
  {
    const double n = static_cast<double> (scene.maps.size ());
    for (const MapData& map : scene.maps)
    {
      for (std::size_t c = 0; c < kNrCandidates; ++c)
      {
        scene.auc[c] += map.auc[c] / n;
        scene.ap[c] += map.ap[c] / n;
      }
      scene.boundary_auc += map.boundary_auc / n;
      scene.boundary_ap += map.boundary_ap / n;
    }
  }

  /** The threshold of candidate \a c with the best mean Youden's J over \a scenes (each scene
    * the mean of its maps' J), "score > threshold" positive, midway between adjacent distinct
    * scores; the highest threshold on ties. Returns (threshold, mean J). */
  std::pair<double, double>
  bestThreshold (const std::vector<const Scene*>& scenes, std::size_t c)
  {
    struct Entry
    {
        float score;
        std::uint32_t map;
        std::uint8_t positive;
    };
    std::vector<Entry> entries;
    std::vector<double> weight_p, weight_n;
    for (const Scene* scene : scenes)
      for (const MapData& map : scene->maps)
      {
        const auto m = static_cast<std::uint32_t> (weight_p.size ());
        const double w = 1.0 / (scenes.size () * scene->maps.size ());
        weight_p.push_back (w / map.positives);
        weight_n.push_back (w / (map.judged - map.positives));
        for (std::size_t i = 0; i < map.truth.size (); ++i)
          if (std::isfinite (map.scores[c][i]))
            entries.push_back ({map.scores[c][i], m, map.truth[i]});
      }
    std::sort (entries.begin (), entries.end (),
               [] (const Entry& x, const Entry& y)
               {
                 return (std::tie (y.score, x.map, x.positive) <
                         std::tie (x.score, y.map, y.positive));
               });
    std::vector<std::size_t> tp (weight_p.size (), 0), fp (weight_p.size (), 0);
    double best_j = 0.0, best_threshold = entries.empty () ? 0.0 : entries.front ().score + 1.0;
    for (std::size_t i = 0; i < entries.size ();)
    {
      const float s = entries[i].score;
      for (; i < entries.size () && entries[i].score == s; ++i)
        ++(entries[i].positive ? tp : fp)[entries[i].map];
      double j = 0.0;
      for (std::size_t m = 0; m < tp.size (); ++m)
        j += tp[m] * weight_p[m] - fp[m] * weight_n[m];
      if (j > best_j)
      {
        best_j = j;
        const double next = i < entries.size () ? entries[i].score : s - 1.0;
        best_threshold = 0.5 * (static_cast<double> (s) + next);
      }
    }
    return {best_threshold, best_j};
  }

  /** The candidate with the highest mean AUC over \a scenes, then the higher mean AP, then the
    * lower index (the simpler chain). */
  std::size_t
  choose (const std::vector<const Scene*>& scenes, double& mean_auc, double& mean_ap)
  {
    std::size_t best = 0;
    double best_auc = -1.0, best_ap = -1.0;
    for (std::size_t c = 0; c < kNrCandidates; ++c)
    {
      double auc = 0.0, ap = 0.0;
      for (const Scene* scene : scenes)
      {
        auc += scene->auc[c] / scenes.size ();
        ap += scene->ap[c] / scenes.size ();
      }
      if (auc > best_auc || (auc == best_auc && ap > best_ap))
      {
        best = c;
        best_auc = auc;
        best_ap = ap;
      }
    }
    mean_auc = best_auc;
    mean_ap = best_ap;
    return (best);
  }

  void
  printMaps (const std::vector<Scene>& scenes)
  {
    std::printf ("## Maps\n\n| scene | map | points | judged | frontiers | BoundaryEstimation "
                 "AUC / AP | chain mask mismatches |\n|---|---|---:|---:|---:|---|---:|\n");
    for (const Scene& scene : scenes)
      for (const MapData& map : scene.maps)
        std::printf ("| %s | %s | %zu | %zu | %zu | %.4f / %.4f | %zu |\n", scene.name.c_str (),
                     map.name.c_str (), map.points, map.judged, map.positives, map.boundary_auc,
                     map.boundary_ap, map.mask_mismatches);
    std::printf ("\n## Every candidate per map, AUC / AP\n\n| candidate |");
    for (const Scene& scene : scenes)
      for (const MapData& map : scene.maps)
        std::printf (" %s |", map.name.c_str ());
    std::printf ("\n|---|");
    for (const Scene& scene : scenes)
      for (std::size_t m = 0; m < scene.maps.size (); ++m)
        std::printf ("---|");
    std::printf ("\n");
    for (std::size_t c = 0; c <= kNrCandidates; ++c)
    {
      std::printf ("| %s |", c < kNrCandidates ? candidateName (c).c_str () : "pcl_boundary");
      for (const Scene& scene : scenes)
        for (const MapData& map : scene.maps)
          std::printf (" %.4f / %.4f |", c < kNrCandidates ? map.auc[c] : map.boundary_auc,
                       c < kNrCandidates ? map.ap[c] : map.boundary_ap);
      std::printf ("\n");
    }
  }

  void
  printScenes (const std::vector<Scene>& scenes)
  {
    std::printf ("\n## Every candidate per scene (mean over its maps), AUC / AP\n\n| candidate |");
    for (const Scene& scene : scenes)
      std::printf (" %s |", scene.name.c_str ());
    std::printf ("\n|---|");
    for (std::size_t s = 0; s < scenes.size (); ++s)
      std::printf ("---|");
    std::printf ("\n");
    for (std::size_t c = 0; c <= kNrCandidates; ++c)
    {
      std::printf ("| %s |", c < kNrCandidates ? candidateName (c).c_str () : "pcl_boundary");
      for (const Scene& scene : scenes)
        std::printf (" %.4f / %.4f |", c < kNrCandidates ? scene.auc[c] : scene.boundary_auc,
                     c < kNrCandidates ? scene.ap[c] : scene.boundary_ap);
      std::printf ("\n");
    }
  }

  /** Leave one scene out, the all-scene choice and the adoption verdict. */
  void
  printFolds (const std::vector<Scene>& scenes)
  {
    std::printf ("\n## Leave one scene out\n\n| left out | choice | threshold (mean J, training) "
                 "| training mean AUC / AP | held-out AUC / AP | BoundaryEstimation AUC / AP | "
                 "plain AUC / AP | pass |\n|---|---|---|---|---|---|---|---|\n");
    std::vector<std::string> failing;
    for (std::size_t left = 0; left < scenes.size (); ++left)
    {
      std::vector<const Scene*> training;
      for (std::size_t s = 0; s < scenes.size (); ++s)
        if (s != left)
          training.push_back (&scenes[s]);
      double mean_auc = 0.0, mean_ap = 0.0;
      const std::size_t c = choose (training, mean_auc, mean_ap);
      const auto threshold = bestThreshold (training, c);
      const Scene& out = scenes[left];
      const bool pass = out.auc[c] >= out.boundary_auc + 0.02 &&
                        out.ap[c] >= out.boundary_ap + 0.05 && out.auc[c] >= out.auc[0] &&
                        out.ap[c] >= out.ap[0];
      if (!pass)
        failing.push_back (out.name);
      std::printf ("| %s | %s | %.4f (%.4f) | %.4f / %.4f | %.4f / %.4f | %.4f / %.4f | %.4f / "
                   "%.4f | %s |\n",
                   out.name.c_str (), candidateName (c).c_str (), threshold.first, threshold.second,
                   mean_auc, mean_ap, out.auc[c], out.ap[c], out.boundary_auc, out.boundary_ap,
                   out.auc[0], out.ap[0], pass ? "yes" : "no");
    }
    std::vector<const Scene*> all;
    for (const Scene& scene : scenes)
      all.push_back (&scene);
    double mean_auc = 0.0, mean_ap = 0.0;
    const std::size_t c = choose (all, mean_auc, mean_ap);
    const auto threshold = bestThreshold (all, c);
    std::printf ("\nAll-scene choice: %s, mean AUC %.4f, mean AP %.4f, threshold %.4f (mean J "
                 "%.4f).\n",
                 candidateName (c).c_str (), mean_auc, mean_ap, threshold.first, threshold.second);
    if (failing.empty ())
      std::printf ("Verdict: adopted (every fold passes).\n");
    else
    {
      std::printf ("Verdict: not adopted; the default stays the plain score with no filter. "
                   "Failing folds:");
      for (std::size_t i = 0; i < failing.size (); ++i)
        std::printf ("%s %s", i ? "," : "", failing[i].c_str ());
      std::printf (".\n");
    }
  }
} // namespace

int
main (int argc, char** argv)
{
  unsigned int threads = 0;
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--threads" && i + 1 < argc)
      threads = static_cast<unsigned int> (std::atoi (argv[++i]));
    else
      args.push_back (arg);
  }
  if (args.empty ())
  {
    std::fprintf (stderr, "usage: %s [--threads N] DATA_DIR SIM_SCAN ...\n", argv[0]);
    return (1);
  }
  pcl::console::setVerbosityLevel (pcl::console::L_ERROR);
  const auto start = std::chrono::steady_clock::now ();
  const std::string dir = args[0] + "/";
  std::vector<Scene> scenes (2);
  scenes[0].name = "HDL street";
  scenes[0].maps.resize (2);
  scenes[1].name = "Kinect scene";
  scenes[1].maps.resize (2);
  bool ok = twoViewMap (dir + "hdl32_scan_a.pcd", dir + "hdl32_scan_b.pcd", "HDL a (truth b)",
                        threads, scenes[0].maps[0]) &&
            twoViewMap (dir + "hdl32_scan_b.pcd", dir + "hdl32_scan_a.pcd", "HDL b (truth a)",
                        threads, scenes[0].maps[1]) &&
            organizedMap (dir + "kinect_frame_a.pcd", threads, scenes[1].maps[0]) &&
            organizedMap (dir + "kinect_frame_b.pcd", threads, scenes[1].maps[1]);
  for (std::size_t i = 1; ok && i < args.size (); ++i)
  {
    scenes.emplace_back ();
    scenes.back ().name = args[i];
    scenes.back ().maps.resize (1);
    ok = organizedMap (args[i], threads, scenes.back ().maps[0]);
  }
  if (!ok)
  {
    std::fprintf (stderr, "select_default: a scene failed (see the error above).\n");
    return (1);
  }
  for (Scene& scene : scenes)
    averageScene (scene);
  printMaps (scenes);
  printScenes (scenes);
  printFolds (scenes);
  const double seconds =
    std::chrono::duration<double> (std::chrono::steady_clock::now () - start).count ();
  std::fprintf (stderr, "select_default: %.0f s\n", seconds);
  return (0);
}
