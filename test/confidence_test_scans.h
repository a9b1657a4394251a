/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file confidence_test_scans.h
 *  \brief The clouds the tests of the frontier confidence and of its research variants score:
 *  simulated organized scans of the table scenes with their truth, and the nearest point of a
 *  planar cloud.
 */
#pragma once

#include <pcl_frontier/evaluation/organized_ground_truth.h>
#include <pcl_frontier/sim/organized_scan_simulator.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace pcl_frontier_test
{
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;

  /** The index of the point of \a cloud nearest to (x, y, 0). */
  inline std::size_t
  nearest (const Cloud& cloud, double x, double y)
  {
    std::size_t best = 0;
    double best_d = 1e30;
    for (std::size_t i = 0; i < cloud.size (); ++i)
    {
      const double d = std::hypot (cloud[i].x - x, cloud[i].y - y);
      if (d < best_d)
      {
        best_d = d;
        best = i;
      }
    }
    return (best);
  }

  /** A simulated organized scan (320 x 240) of the table scene \a seed, downsampled at MPD =
    * twice its median pixel spacing: \a voxels, their frontier \a labels and \a mpd. */
  inline bool
  simulatedTableVoxels (std::uint32_t seed, Cloud& voxels, std::vector<std::uint8_t>& labels,
                        double& mpd)
  {
    pcl_frontier::OrganizedScanSimulator simulator;
    simulator.setImageSize (320, 240);
    simulator.setSeed (seed);
    simulator.setScene (pcl_frontier::OrganizedScanSimulator::tableScene (seed));
    Cloud::Ptr scan (new Cloud);
    simulator.scan (*scan);
    pcl_frontier::OrganizedGroundTruth<pcl::PointXYZ> truth;
    truth.setInputCloud (scan);
    mpd = 2.0 * truth.medianPixelSpacing ();
    pcl::Indices voxel_of_pixel;
    return (truth.downsample (mpd, voxels, labels, voxel_of_pixel));
  }

  /** A small organized scan (160 x 120, focal length 131.25 px) of the simulator's table scene
    * 4, downsampled at MPD = twice its median pixel spacing: \a voxels and \a mpd. */
  inline bool
  smallTableScan (Cloud& voxels, double& mpd)
  {
    pcl_frontier::OrganizedScanSimulator simulator;
    simulator.setImageSize (160, 120);
    simulator.setFocalLength (131.25);
    simulator.setScene (pcl_frontier::OrganizedScanSimulator::tableScene (4));
    Cloud::Ptr scan (new Cloud);
    simulator.scan (*scan);
    pcl_frontier::OrganizedGroundTruth<pcl::PointXYZ> truth;
    truth.setInputCloud (scan);
    mpd = 2.0 * truth.medianPixelSpacing ();
    std::vector<std::uint8_t> labels;
    pcl::Indices voxel_of_pixel;
    return (truth.downsample (mpd, voxels, labels, voxel_of_pixel));
  }
} // namespace pcl_frontier_test
