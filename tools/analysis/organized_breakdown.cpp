/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
// The analysis behind "Why BoundaryEstimation leads" in doc/real_scans.md (not part of the
// project's build; see CMakeLists.txt here). On one organized scan, with OrganizedStudy's voxels,
// truth and scores, it compares the project's rankings with PCL's BoundaryEstimation test as a
// continuous score: the largest angular gap between the neighbours projected on the tangent
// plane of NormalEstimationOMP's normal, the quantity isBoundaryPoint thresholds. It prints
// markdown: the kinds of frontier voxels, AUC and AP of every ranking, what each ranking puts in
// its top P (P = number of true frontiers) and top P / 10, and where they differ.
#include "analysis_common.h"

#include <pcl_frontier/evaluation/organized_study.h>

#include <pcl/features/boundary.h>
#include <pcl/features/normal_3d_omp.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numeric>
#include <string>
#include <vector>

namespace
{
  using analysis::Cloud;

  enum Kind
  {
    kBorder = 1,
    kNoReturn = 2,
    kNearSide = 4,
    kFarSide = 8
  };

  double
  median (std::vector<double> v)
  {
    if (v.empty ())
      return (std::nan (""));
    std::nth_element (v.begin (), v.begin () + v.size () / 2, v.end ());
    return (v[v.size () / 2]);
  }

  /** The top k voxels of a score (stable order on ties, NaN last). */
  std::vector<char>
  top (const std::vector<float>& score, std::size_t k)
  {
    std::vector<std::size_t> order (score.size ());
    std::iota (order.begin (), order.end (), 0);
    auto value = [&] (std::size_t i)
    {
      return std::isnan (score[i]) ? -INFINITY : score[i];
    };
    std::stable_sort (order.begin (), order.end (),
                      [&] (std::size_t a, std::size_t b)
                      {
                        return value (a) > value (b);
                      });
    std::vector<char> in (score.size (), 0);
    for (std::size_t t = 0; t < k && t < order.size (); ++t)
      in[order[t]] = 1;
    return (in);
  }

  /** Why each voxel is a frontier: the pixel rule of OrganizedGroundTruth, split by reason
    * (a bit set of Kind per voxel). */
  std::vector<int>
  frontierKinds (const Cloud& scan, const pcl_frontier::OrganizedStudyResult& result)
  {
    std::vector<int> kind (result.voxels->size (), 0);
    const int width = static_cast<int> (scan.width), height = static_cast<int> (scan.height);
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x)
      {
        const pcl::index_t v = result.voxel_of_pixel[y * width + x];
        const pcl::PointXYZ& p = scan (x, y);
        if (v < 0 || !std::isfinite (p.z))
          continue;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
          {
            if (dx == 0 && dy == 0)
              continue;
            const int xx = x + dx, yy = y + dy;
            if (xx < 0 || yy < 0 || xx >= width || yy >= height)
              kind[v] |= kBorder;
            else if (!std::isfinite (scan (xx, yy).z))
              kind[v] |= kNoReturn;
            else if (scan (xx, yy).z - p.z > 0.05 * p.z)
              kind[v] |= kNearSide; // the neighbour lies behind: p is on the occluding rim
            else if (p.z - scan (xx, yy).z > 0.05 * p.z)
              kind[v] |= kFarSide; // the neighbour lies in front: p starts the shadow
          }
      }
    return (kind);
  }

  /** PCL's normals as the study computes them, and per voxel the largest angular gap
    * (isBoundaryPoint's quantity), the neighbour count and |n . viewing ray|. */
  void
  boundaryView (const pcl_frontier::OrganizedStudyResult& result, std::vector<float>& gap,
                std::vector<double>& count, std::vector<double>& incidence)
  {
    const Cloud& voxels = *result.voxels;
    const std::size_t n = voxels.size ();
    const double lnr = result.radius;
    pcl::search::KdTree<pcl::PointXYZ>::Ptr tree (new pcl::search::KdTree<pcl::PointXYZ> (false));
    tree->setInputCloud (result.voxels);
    pcl::PointCloud<pcl::Normal> normals;
    pcl::NormalEstimationOMP<pcl::PointXYZ, pcl::Normal> estimation;
    estimation.setInputCloud (result.voxels);
    estimation.setSearchMethod (tree);
    estimation.setRadiusSearch (lnr);
    estimation.compute (normals);
    pcl::BoundaryEstimation<pcl::PointXYZ, pcl::Normal, pcl::Boundary> boundary;
    gap.assign (n, 0.0f);
    count.assign (n, 0.0);
    incidence.assign (n, std::nan (""));
    for (std::size_t i = 0; i < n; ++i)
    {
      pcl::Indices nn;
      std::vector<float> sqr;
      count[i] = tree->radiusSearch (voxels[i], lnr, nn, sqr);
      const pcl::Normal& normal = normals[i];
      if (!std::isfinite (normal.normal_x))
        continue;
      const Eigen::Vector3f ray = voxels[i].getVector3fMap ().normalized ();
      incidence[i] = std::abs (normal.getNormalVector3fMap ().dot (ray));
      Eigen::Vector4f u, v;
      boundary.getCoordinateSystemOnPlane (normal, u, v);
      std::vector<float> angles;
      for (const auto j : nn)
      {
        Eigen::Vector4f delta = voxels[j].getVector4fMap () - voxels[i].getVector4fMap ();
        delta[3] = 0.0f;
        if (delta.isZero ())
          continue;
        angles.push_back (std::atan2 (v.dot (delta), u.dot (delta)));
      }
      if (angles.empty ())
        continue;
      std::sort (angles.begin (), angles.end ());
      float largest = 2.0f * static_cast<float> (M_PI) - angles.back () + angles.front ();
      for (std::size_t k = 1; k < angles.size (); ++k)
        largest = std::max (largest, angles[k] - angles[k - 1]);
      gap[i] = largest;
    }
  }

  /** Distance of every interior voxel to the nearest true frontier voxel (0 on frontiers). */
  std::vector<double>
  distanceToFrontier (const pcl_frontier::OrganizedStudyResult& result)
  {
    const Cloud& voxels = *result.voxels;
    Cloud::Ptr frontier (new Cloud);
    for (std::size_t i = 0; i < voxels.size (); ++i)
      if (result.truth[i])
        frontier->push_back (voxels[i]);
    pcl::search::KdTree<pcl::PointXYZ> frontier_tree;
    frontier_tree.setInputCloud (frontier);
    std::vector<double> distance (voxels.size (), 0.0);
    for (std::size_t i = 0; i < voxels.size (); ++i)
      if (!result.truth[i])
      {
        pcl::Indices k;
        std::vector<float> sqr;
        frontier_tree.nearestKSearch (voxels[i], 1, k, sqr);
        distance[i] = std::sqrt (sqr[0]);
      }
    return (distance);
  }
} // namespace

int
main (int argc, char** argv)
{
  if (argc != 2)
  {
    std::fprintf (stderr, "usage: organized_breakdown SCAN.pcd|sim:SEED\n");
    return (1);
  }
  const std::string scan_name = argv[1];
  Cloud::Ptr scan;
  pcl_frontier::OrganizedStudyResult result;
  if (!analysis::studyScan (scan_name, scan, result, false))
    return (1);
  const Cloud& voxels = *result.voxels;
  const std::size_t n = voxels.size ();
  const double mpd = result.min_point_distance, lnr = result.radius;

  const std::vector<int> kind = frontierKinds (*scan, result);
  std::size_t positives = 0, disagree = 0, kinds[16] = {0};
  for (std::size_t i = 0; i < n; ++i)
  {
    positives += result.truth[i];
    disagree += (kind[i] != 0) != (result.truth[i] != 0);
    if (result.truth[i])
      ++kinds[kind[i]];
  }

  std::vector<float> gap;
  std::vector<double> count, incidence;
  boundaryView (result, gap, count, incidence);
  const std::vector<double> distance = distanceToFrontier (result);

  std::vector<float> confidence (n), projected (n), plain (n), clamped (n);
  for (std::size_t i = 0; i < n; ++i)
  {
    const auto& s = result.scores[i];
    confidence[i] = s.confidence;
    projected[i] = s.projected_score;
    plain[i] = s.score;
    // An experiment: each part capped at its straight-edge value 1 (an analytic bound).
    clamped[i] = std::isfinite (s.confidence)
                   ? static_cast<float> ((std::min (s.parts.projected, 1.0) +
                                          std::min (s.parts.missing_area, 1.0) +
                                          std::min (s.parts.anisotropy, 1.0)) /
                                         3.0)
                   : s.confidence;
  }

  std::printf ("# %s\n\n%zu voxels, %zu true frontiers (MPD %.4f m, LNR %.4f m); voxels whose "
               "reason disagrees with the truth: %zu.\n\n",
               scan_name.c_str (), n, positives, mpd, lnr, disagree);
  std::printf ("Frontier voxels by reason: no return only %zu, near side only %zu, far side only "
               "%zu, image border only %zu, several %zu.\n\n",
               kinds[kNoReturn], kinds[kNearSide], kinds[kFarSide], kinds[kBorder],
               positives - kinds[kNoReturn] - kinds[kNearSide] - kinds[kFarSide] - kinds[kBorder]);

  struct Ranking
  {
      const char* name;
      const std::vector<float>* score;
  };
  const std::vector<Ranking> rankings = {{"confidence", &confidence},
                                         {"projected", &projected},
                                         {"plain", &plain},
                                         {"largest gap (PCL)", &gap},
                                         {"confidence, parts capped at 1", &clamped}};
  std::printf ("| ranking | AUC | AP | precision in top P/10 | precision in top P | interior in "
               "top P within 1.5 MPD of a frontier / within LNR / farther |\n"
               "|---|---|---|---|---|---|\n");
  for (const Ranking& r : rankings)
  {
    const pcl_frontier::RocCurve roc = pcl_frontier::computeRoc (*r.score, result.truth);
    const auto tenth = top (*r.score, positives / 10), all = top (*r.score, positives);
    std::size_t tp_tenth = 0, tp = 0, adjacent = 0, within = 0, farther = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
      tp_tenth += tenth[i] && result.truth[i];
      if (!all[i])
        continue;
      if (result.truth[i])
        ++tp;
      else if (distance[i] <= 1.5 * mpd)
        ++adjacent;
      else if (distance[i] <= lnr)
        ++within;
      else
        ++farther;
    }
    std::printf ("| %s | %.4f | %.4f | %.3f | %.3f | %zu / %zu / %zu |\n", r.name, roc.auc,
                 roc.average_precision, static_cast<double> (tp_tenth) / (positives / 10),
                 static_cast<double> (tp) / positives, adjacent, within, farther);
  }

  const auto gap_top = top (gap, positives), confidence_top = top (confidence, positives);
  auto describe = [&] (const char* what, const std::function<bool (std::size_t)>& pick)
  {
    std::vector<double> inc, nbrs;
    std::size_t grazing = 0, by_kind[16] = {0};
    for (std::size_t i = 0; i < n; ++i)
      if (pick (i))
      {
        if (std::isfinite (incidence[i]))
          inc.push_back (incidence[i]);
        grazing += incidence[i] < 0.3;
        nbrs.push_back (count[i]);
        ++by_kind[kind[i]];
      }
    std::printf ("- %s: %zu; median |n . ray| %.2f, %zu below 0.3; median neighbours %.0f; "
                 "no return / near / far / border only %zu / %zu / %zu / %zu\n",
                 what, nbrs.size (), median (inc), grazing, median (nbrs), by_kind[kNoReturn],
                 by_kind[kNearSide], by_kind[kFarSide], by_kind[kBorder]);
  };
  std::printf ("\nTop P of the largest gap against the confidence's:\n\n");
  describe ("frontiers only the gap ranks in its top P",
            [&] (std::size_t i)
            {
              return result.truth[i] && gap_top[i] && !confidence_top[i];
            });
  describe ("frontiers only the confidence ranks in its top P",
            [&] (std::size_t i)
            {
              return result.truth[i] && confidence_top[i] && !gap_top[i];
            });
  describe ("all frontiers",
            [&] (std::size_t i)
            {
              return result.truth[i] != 0;
            });
  describe ("all interior voxels",
            [&] (std::size_t i)
            {
              return result.truth[i] == 0;
            });
  const auto confidence_tenth = top (confidence, positives / 10);
  describe ("interior voxels in the confidence's top P/10",
            [&] (std::size_t i)
            {
              return !result.truth[i] && confidence_tenth[i];
            });
  double parts[3] = {0.0, 0.0, 0.0}, raw_projected = 0.0;
  std::size_t fp = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (!result.truth[i] && confidence_tenth[i])
    {
      parts[0] += result.scores[i].parts.projected;
      parts[1] += result.scores[i].parts.missing_area;
      parts[2] += result.scores[i].parts.anisotropy;
      raw_projected += result.scores[i].projected_score;
      ++fp;
    }
  if (fp > 0)
    std::printf ("  their mean parts (straight edge 1): projected %.2f (raw %.3f), missing_area "
                 "%.2f, anisotropy %.2f\n",
                 parts[0] / fp, raw_projected / fp, parts[1] / fp, parts[2] / fp);
  return (0);
}
