/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
// The cap experiment of doc/real_scans.md (not part of the project's build; see CMakeLists.txt
// here). The confidence is the mean of three parts, each 1 on a straight open edge
// (frontier_confidence.h); a line of samples on a grazing surface drives the two covariance
// parts to 2.12 and 1.39, so it outranks every straight edge. This program prints the AUC and AP
// of the confidence as it is and of two capped variants, on the synthetic shapes of
// `pcl_frontier_eval --organized shapes` (5 seeds pooled, without and with noise 0.01 m) and on
// the simulated organized scans given as seeds (the same as `--organized sim:SEED`):
//   uncapped:          (projected + missing_area + anisotropy) / 3      (the current definition)
//   all capped:        (min(projected, 1) + min(missing_area, 1) + min(anisotropy, 1)) / 3
//   covariance capped: (projected + min(missing_area, 1) + min(anisotropy, 1)) / 3
//   capped at max(1, projected): (projected + min(missing_area, c) + min(anisotropy, c)) / 3 with
//                      c = max(1, projected): a line's midpoint has a mean vector of 0, a corner
//                      (less than half the disc seen) one longer than a half disc's
// Nothing is fitted: 1 is each part's analytic straight-edge value.
#include "analysis_common.h"

#include <pcl_frontier/evaluation/organized_study.h>
#include <pcl_frontier/features/frontier_confidence.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
  using pcl_frontier::FrontierConfidenceParts;

  void
  report (const std::string& what, const std::vector<FrontierConfidenceParts>& parts,
          const std::vector<std::uint8_t>& truth)
  {
    std::vector<float> variant[4];
    for (const FrontierConfidenceParts& p : parts)
    {
      const double area = std::min (p.missing_area, 1.0), spread = std::min (p.anisotropy, 1.0);
      variant[0].push_back (
        static_cast<float> ((p.projected + p.missing_area + p.anisotropy) / 3.0));
      variant[1].push_back (
        static_cast<float> ((std::min (p.projected, 1.0) + area + spread) / 3.0));
      variant[2].push_back (static_cast<float> ((p.projected + area + spread) / 3.0));
      const double c = std::max (1.0, p.projected);
      variant[3].push_back (static_cast<float> (
        (p.projected + std::min (p.missing_area, c) + std::min (p.anisotropy, c)) / 3.0));
    }
    std::printf ("| %s", what.c_str ());
    for (const auto& score : variant)
      std::printf (" | %s", analysis::aucAp (pcl_frontier::computeRoc (score, truth)).c_str ());
    std::printf (" |\n");
  }
} // namespace

int
main (int argc, char** argv)
{
  std::printf ("| data | uncapped AUC / AP | all capped | covariance capped | capped at "
               "max(1, projected) |\n|---|---|---|---|---|\n");
  for (const double noise : {0.0, 0.01})
    for (const pcl_frontier::Shape shape : pcl_frontier::allShapes ())
    {
      std::vector<FrontierConfidenceParts> parts;
      std::vector<std::uint8_t> truth;
      for (unsigned int seed = 1; seed <= analysis::kShapeSeeds; ++seed)
      {
        const pcl_frontier::LabelledCloud labelled = analysis::shapeCloud (shape, noise, seed);
        std::vector<pcl_frontier::NeighbourhoodScores> scores;
        pcl_frontier::computeNeighbourhoodScores<pcl::PointXYZ> (labelled.cloud,
                                                                 analysis::kShapeLnr, 0, scores);
        for (std::size_t i = 0; i < scores.size (); ++i)
        {
          parts.push_back (scores[i].parts);
          truth.push_back (labelled.frontier[i]);
        }
      }
      report (analysis::shapeSetName (shape, noise), parts, truth);
    }
  for (int a = 1; a < argc; ++a)
  {
    analysis::Cloud::Ptr scan;
    pcl_frontier::OrganizedStudyResult result;
    if (!analysis::studyScan (std::string ("sim:") + argv[a], scan, result, false))
      return (1);
    std::vector<FrontierConfidenceParts> parts;
    for (const auto& s : result.scores)
      parts.push_back (s.parts);
    report (std::string ("sim:") + argv[a], parts, result.truth);
  }
  return (0);
}
