/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file two_view_breakdown.cpp
 *  \brief What lies behind the two-view figures of doc/real_scans.md ("What the figures say"):
 *  for each outcome of the default detector against the two-view truth (TP, FN, FP on a covered
 *  point or a physical edge, TN covered or physical edge, unknown), the points, their mean
 *  neighbour count within LNR, the share whose neighbourhood is line-shaped (the second
 *  eigenvalue of the neighbours' covariance below 0.05 of the largest, fewer than 3 neighbours
 *  included) and their mean range from A's origin; then the share of the false positives that
 *  lie on physical edges and of the physical edges the detector fires on.
 *
 *  two_view_breakdown A.pcd B.pcd [MPD [RANGE_MIN RANGE_MAX]]   (defaults 0.1, 0, no limit)
 */
#include <pcl_frontier/evaluation/two_view_study.h>

#include <pcl/common/centroid.h>
#include <pcl/common/eigen.h>
#include <pcl/io/pcd_io.h>
#include <pcl/search/kdtree.h>

#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

namespace
{
  using pcl_frontier::TwoViewClass;

  /** The largest ratio lambda_1 / lambda_2 of a line-shaped neighbourhood. */
  constexpr double kLineRatio = 0.05;

  const char* const kOutcomes[] = {"unknown", "TN covered", "TN physical edge", "TP",
                                   "FN",      "FP covered", "FP physical edge"};

  int
  outcomeOf (TwoViewClass truth, bool said)
  {
    switch (truth)
    {
      case TwoViewClass::Frontier:
        return (said ? 3 : 4);
      case TwoViewClass::Covered:
        return (said ? 5 : 1);
      case TwoViewClass::PhysicalEdge:
        return (said ? 6 : 2);
      default:
        return (0);
    }
  }

  bool
  lineShaped (const pcl::PointCloud<pcl::PointXYZ>& cloud, const pcl::Indices& nn)
  {
    if (nn.size () < 3)
      return (true);
    Eigen::Matrix3f covariance;
    Eigen::Vector4f centroid;
    pcl::computeMeanAndCovarianceMatrix (cloud, nn, covariance, centroid);
    Eigen::Matrix3f vectors;
    Eigen::Vector3f values;
    pcl::eigen33 (covariance, vectors, values);
    return (values[1] < kLineRatio * values[2]);
  }
} // namespace

int
main (int argc, char** argv)
{
  if (argc < 3)
  {
    std::fprintf (stderr, "usage: %s A.pcd B.pcd [MPD [RANGE_MIN RANGE_MAX]]\n", argv[0]);
    return (1);
  }
  pcl::PointCloud<pcl::PointXYZ>::Ptr a (new pcl::PointCloud<pcl::PointXYZ>),
    b (new pcl::PointCloud<pcl::PointXYZ>);
  if (pcl::io::loadPCDFile (argv[1], *a) < 0 || pcl::io::loadPCDFile (argv[2], *b) < 0)
    return (1);
  pcl_frontier::TwoViewStudy study;
  const double mpd = argc > 3 ? std::atof (argv[3]) : 0.1;
  study.setMinPointDistance (mpd);
  if (argc > 5)
    study.setRangeLimits (std::atof (argv[4]), std::atof (argv[5]));
  pcl_frontier::TwoViewStudyResult result;
  if (!study.compute (a, b, result))
    return (1);
  pcl::search::KdTree<pcl::PointXYZ> tree (false);
  tree.setInputCloud (result.map);
  std::size_t count[7] = {}, lines[7] = {};
  double neighbours[7] = {}, range[7] = {};
  pcl::Indices nn;
  std::vector<float> nn_sqr;
  for (std::size_t i = 0; i < result.map->size (); ++i)
  {
    const int k = outcomeOf (result.classes[i], result.labels.front ().labels[i] != 0);
    tree.radiusSearch ((*result.map)[i], result.radius, nn, nn_sqr);
    ++count[k];
    lines[k] += lineShaped (*result.map, nn);
    neighbours[k] += static_cast<double> (nn.size ());
    range[k] += (*result.map)[i].getVector3fMap ().norm ();
  }
  std::printf ("| outcome | points | mean neighbours | line-shaped | mean range (m) |\n"
               "|---|---:|---:|---:|---:|\n");
  for (int k = 0; k < 7; ++k)
    std::printf ("| %s | %zu | %.1f | %.1f %% | %.1f |\n", kOutcomes[k], count[k],
                 count[k] ? neighbours[k] / count[k] : 0.0,
                 count[k] ? 100.0 * lines[k] / count[k] : 0.0,
                 count[k] ? range[k] / count[k] : 0.0);
  std::printf ("\nFalse positives on physical edges: %.1f %%; physical edges labelled frontier: "
               "%.1f %%.\n",
               100.0 * count[6] / std::max<std::size_t> (1, count[5] + count[6]),
               100.0 * count[6] / std::max<std::size_t> (1, count[2] + count[6]));
  return (0);
}
