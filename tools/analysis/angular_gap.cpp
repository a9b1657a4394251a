/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
// The angular-gap experiment of doc/real_scans.md ("Angular gap", not part of the project's
// build; see CMakeLists.txt here). PCL's continuous boundary test, the largest angular gap
// between the neighbours projected onto the tangent plane, does not depend on how the
// neighbours are spaced (oblique surfaces, line-shaped neighbourhoods), where the confidence
// loses. This program adds it as a fourth part, g = pcl_frontier::angularGap() in units of pi
// (ConfidenceVariantScores::angular_gap: 1 on an ideal straight open edge, 1.5 at a 90 deg corner,
// small inside a densely sampled surface), and compares four ways to combine it, with p, m, a
// the confidence's parts, c = (p + m + a) / 3 the confidence and the rim bonus kRimBonus = 1
// where openAhead() (the confidence_rim test):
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
#include "analysis_common.h"

#include <pcl_frontier/evaluation/organized_study.h>
#include <pcl_frontier/evaluation/confidence_variants.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace
{
  using analysis::Cloud;

  const char* const kVariantNames[] = {"(a) (p+m+a+g)/4 + rim", "(b) (c+g)/2 + rim", "(c) g + rim",
                                       "(d) min(c,g) + rim"};
  constexpr int kVariants = 4;

  /** The scores of one data set: confidence, confidence_rim, the four variants, g alone. */
  struct Scores
  {
      std::vector<float> confidence, rim, variant[kVariants], gap;
      std::vector<std::uint8_t> truth;

      /** Append the scores of one cloud; g is the library's ConfidenceVariantScores::angular_gap. */
      void
      append (const std::vector<pcl_frontier::ConfidenceVariantScores>& s,
              const std::vector<std::uint8_t>& labels)
      {
        for (std::size_t i = 0; i < s.size (); ++i)
        {
          const pcl_frontier::FrontierConfidenceParts& q = s[i].parts;
          const double c = (q.projected + q.missing_area + q.anisotropy) / 3.0;
          const bool finite = std::isfinite (s[i].confidence);
          const double nan = std::numeric_limits<double>::quiet_NaN ();
          const double g = s[i].angular_gap;
          const double values[kVariants] = {(q.projected + q.missing_area + q.anisotropy + g) / 4.0,
                                            (c + g) / 2.0, g, std::min (c, g)};
          confidence.push_back (s[i].confidence);
          rim.push_back (s[i].confidence_rim);
          for (int k = 0; k < kVariants; ++k)
            variant[k].push_back (static_cast<float> (
              finite ? pcl_frontier::rimConfidence (values[k], s[i].open_ahead) : nan));
          gap.push_back (static_cast<float> (finite ? g : nan));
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
      std::size_t points = 0, positives = 0;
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
    r.confidence = pcl_frontier::computeRoc (s.confidence, s.truth);
    r.rim = pcl_frontier::computeRoc (s.rim, s.truth);
    for (int k = 0; k < kVariants; ++k)
      r.variant[k] = pcl_frontier::computeRoc (s.variant[k], s.truth);
    r.gap = pcl_frontier::computeRoc (s.gap, s.truth);
    std::fprintf (stderr, "%s done\n", name.c_str ());
    return (r);
  }

  using analysis::aucAp;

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
                     aucAp (r.confidence).c_str (), aucAp (r.rim).c_str ());
        for (int k = 0; k < kVariants; ++k)
          std::printf (" | %s", aucAp (r.variant[k]).c_str ());
        std::printf (" | %s | %s |\n", aucAp (r.gap).c_str (), r.peer.c_str ());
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
      for (unsigned int seed = 1; seed <= analysis::kShapeSeeds; ++seed)
      {
        const pcl_frontier::LabelledCloud labelled = analysis::shapeCloud (shape, noise, seed);
        std::vector<pcl_frontier::ConfidenceVariantScores> scores;
        pcl_frontier::computeConfidenceVariantScores<pcl::PointXYZ> (
          labelled.cloud, analysis::kShapeLnr, analysis::kShapeMpd, 0, scores);
        pooled.append (scores, labelled.frontier);
      }
      results.push_back (
        evaluate (analysis::shapeSetName (shape, noise), true, false, pooled, "-"));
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
    Cloud::Ptr scan;
    pcl_frontier::OrganizedStudyResult result;
    if (!analysis::studyScan (name, scan, result))
      return (1);
    Scores s;
    s.append (result.scores, result.truth);
    results.push_back (
      evaluate (analysis::shortName (name), false, held_out, s, aucAp (result.rocs.back ().roc)));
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
        shape_ap_fall =
          std::max (shape_ap_fall, r.rim.average_precision - r.variant[k].average_precision);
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
  return (0);
}
