/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file depth_statistics.cpp
 *  \brief The depth statistics of organized scans behind doc/real_scans.md's "Simulated against
 *  real" table: valid-pixel share, plane-fit residual (all, facing and oblique patches), its
 *  neighbour correlation, the depth noise left without the Kinect's quantisation and the
 *  distinct-depth step per depth band, the share of true frontier pixels and voxels, and of
 *  flying pixels at depth jumps.
 *
 *  depth_statistics SCAN ...   (a PCD file, sim:SEED or sim:FAMILY:SEED[:SENSOR])
 */
#include "analysis_common.h"

#include <pcl_frontier/evaluation/organized_ground_truth.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <utility>

namespace
{
  /** Depth bands, m. */
  const double kBands[] = {0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0};
  constexpr int kBandCount = 7;
  /** Side of the square pixel patches a plane is fitted to. */
  constexpr int kPatch = 9;

  int
  bandOf (double z)
  {
    for (int b = 0; b < kBandCount; ++b)
      if (z >= kBands[b] && z < kBands[b + 1])
        return (b);
    return (-1);
  }

  double
  median (std::vector<double> values)
  {
    if (values.empty ())
      return (std::nan (""));
    std::nth_element (values.begin (), values.begin () + values.size () / 2, values.end ());
    return (values[values.size () / 2]);
  }

  /** The plane residuals of one depth band: each patch's RMS distance to its plane, split by
    * the angle between the plane's normal and the viewing ray, and the correlation of
    * neighbouring pixels' signed distances. */
  struct BandResiduals
  {
      std::vector<double> all, facing, oblique;
      /** Per patch: the depth noise left when the analytic quantisation is taken out. */
      std::vector<double> floor;
      /** Sums over horizontally adjacent pixel pairs of r_i r_j and over pixels of r_i^2. */
      double lag_sum = 0.0, square_sum = 0.0;
  };

  /** The Kinect's disparity step in depth at \a z, m (1/8 px, 575 px, 7.5 cm). */
  double
  kinectStep (double z)
  {
    return (z * z * 0.125 / (575.0 * 0.075));
  }

  /** Variance of the depth rounding at \a z, m^2: uniform errors of the disparity step and of
    * the driver's millimetres, independent when the plane crosses many of both. */
  double
  quantisationVariance (double z)
  {
    const double step = kinectStep (z);
    return ((step * step + 1e-6) / 12.0);
  }

  /** Signed distances to the plane (\a mean, \a normal) of the kPatch x kPatch patch at
    * (u0, v0): their lag-1 products along rows and their squares, added to \a band. */
  void
  addCorrelation (const analysis::Cloud& scan, std::uint32_t u0, std::uint32_t v0,
                  const Eigen::Vector3d& mean, const Eigen::Vector3d& normal, BandResiduals& band)
  {
    const auto distance = [&] (int du, int dv)
    {
      return (normal.dot (scan (u0 + du, v0 + dv).getVector3fMap ().cast<double> () - mean));
    };
    for (int dv = 0; dv < kPatch; ++dv)
      for (int du = 0; du < kPatch; ++du)
      {
        const double r = distance (du, dv);
        band.square_sum += r * r;
        if (du + 1 < kPatch)
          band.lag_sum += r * distance (du + 1, dv);
      }
  }

  /** RMS distance to the least-squares plane of each full, jump-free kPatch x kPatch patch, per
    * band of the patch's mean depth. Facing: the normal within 25 degrees of the ray; oblique:
    * beyond 45 (depth noise shows most on facing patches, lateral jitter on oblique ones). */
  std::vector<BandResiduals>
  planeResiduals (const analysis::Cloud& scan)
  {
    std::vector<BandResiduals> residuals (kBandCount);
    for (std::uint32_t v0 = 0; v0 + kPatch <= scan.height; v0 += kPatch)
      for (std::uint32_t u0 = 0; u0 + kPatch <= scan.width; u0 += kPatch)
      {
        Eigen::Vector3d mean = Eigen::Vector3d::Zero ();
        Eigen::Matrix3d second = Eigen::Matrix3d::Zero ();
        double z_min = 1e9, z_max = 0.0;
        bool full = true;
        for (int dv = 0; dv < kPatch && full; ++dv)
          for (int du = 0; du < kPatch; ++du)
          {
            const auto& p = scan (u0 + du, v0 + dv);
            if (!std::isfinite (p.z))
            {
              full = false;
              break;
            }
            const Eigen::Vector3d q = p.getVector3fMap ().cast<double> ();
            mean += q;
            second += q * q.transpose ();
            z_min = std::min (z_min, q.z ());
            z_max = std::max (z_max, q.z ());
          }
        const double n = kPatch * kPatch;
        mean /= n;
        // A patch across a depth jump is no plane.
        if (!full || z_max - z_min > 0.05 * z_min)
          continue;
        const Eigen::Matrix3d covariance = second / n - mean * mean.transpose ();
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver (covariance);
        const int band = bandOf (mean.z ());
        if (band < 0)
          continue;
        const double rms = std::sqrt (std::max (0.0, solver.eigenvalues ()[0]));
        const Eigen::Vector3d normal = solver.eigenvectors ().col (0);
        const double cos_view = std::abs (normal.dot (mean.normalized ()));
        residuals[band].all.push_back (rms);
        if (cos_view > std::cos (25.0 * M_PI / 180.0))
          residuals[band].facing.push_back (rms);
        else if (cos_view < std::cos (45.0 * M_PI / 180.0))
          residuals[band].oblique.push_back (rms);
        addCorrelation (scan, u0, v0, mean, normal, residuals[band]);
        // A depth error dz moves a point along its ray, dz c from the plane.
        const double c = std::abs (normal.dot (mean)) / mean.z ();
        const double q2 = quantisationVariance (mean.z ());
        residuals[band].floor.push_back (std::sqrt (std::max (0.0, rms * rms - c * c * q2)) / c);
      }
    return (residuals);
  }

  /** Median gap between consecutive distinct depths (z) of the valid pixels, per band. */
  std::vector<double>
  depthSteps (const analysis::Cloud& scan)
  {
    std::vector<std::vector<double>> depths (kBandCount);
    for (const auto& p : scan)
      if (std::isfinite (p.z) && bandOf (p.z) >= 0)
        depths[bandOf (p.z)].push_back (p.z);
    std::vector<double> steps (kBandCount);
    for (int b = 0; b < kBandCount; ++b)
    {
      auto& d = depths[b];
      std::sort (d.begin (), d.end ());
      std::vector<double> gaps;
      for (std::size_t i = 1; i < d.size (); ++i)
        if (d[i] - d[i - 1] > 1e-6)
          gaps.push_back (d[i] - d[i - 1]);
      steps[b] = median (gaps);
    }
    return (steps);
  }

  /** Of the pixel triples (left, centre, right, or above, centre, below) whose outer two differ by
    * more than 10 % in depth, the share whose centre lies in the middle half between them: the
    * flying pixels a sensor leaves at depth jumps. Returns the share; \a triples their count. */
  double
  flyingShare (const analysis::Cloud& scan, std::size_t& triples)
  {
    std::size_t between = 0;
    triples = 0;
    const int w = static_cast<int> (scan.width), h = static_cast<int> (scan.height);
    for (int v = 1; v + 1 < h; ++v)
      for (int u = 1; u + 1 < w; ++u)
        for (const auto& [du, dv] : {std::pair (1, 0), std::pair (0, 1)})
        {
          const float a = scan (u - du, v - dv).z, c = scan (u, v).z, b = scan (u + du, v + dv).z;
          if (!std::isfinite (a) || !std::isfinite (b) || !std::isfinite (c) ||
              std::abs (a - b) <= 0.1f * std::min (a, b))
            continue;
          ++triples;
          const float low = std::min (a, b), high = std::max (a, b), quarter = 0.25f * (high - low);
          between += c > low + quarter && c < high - quarter;
        }
    return (triples == 0 ? 0.0 : static_cast<double> (between) / triples);
  }

  void
  report (const std::string& name)
  {
    analysis::Cloud::Ptr scan (new analysis::Cloud);
    if (!analysis::loadScan (name, *scan) || scan->height <= 1)
    {
      std::fprintf (stderr, "depth_statistics: error: cannot read the organized scan '%s'.\n",
                    name.c_str ());
      std::exit (1);
    }
    std::vector<std::size_t> band_pixels (kBandCount, 0);
    std::size_t valid = 0;
    for (const auto& p : *scan)
      if (std::isfinite (p.z))
      {
        ++valid;
        if (bandOf (p.z) >= 0)
          ++band_pixels[bandOf (p.z)];
      }
    pcl_frontier::OrganizedGroundTruth<pcl::PointXYZ> truth;
    truth.setInputCloud (scan);
    std::vector<std::uint8_t> pixels, voxel_labels;
    analysis::Cloud voxels;
    pcl::Indices voxel_of_pixel;
    truth.labelPixels (pixels);
    const double mpd = 2.0 * truth.medianPixelSpacing ();
    truth.downsample (mpd, voxels, voxel_labels, voxel_of_pixel);
    const auto share = [] (const std::vector<std::uint8_t>& labels, std::uint8_t value)
    {
      const auto count = std::count (labels.begin (), labels.end (), value);
      return (labels.empty () ? 0.0 : static_cast<double> (count) / labels.size ());
    };
    const double frontier_pixels = share (pixels, pcl_frontier::kPixelFrontier) * scan->size () /
                                   std::max<std::size_t> (valid, 1);
    std::size_t triples = 0;
    const double flying = flyingShare (*scan, triples);
    std::printf ("\n## %s\n\nvalid pixels %.3f, frontier pixels %.3f of the valid, MPD %.4f m, "
                 "frontier voxels %.3f of %zu, flying pixels %.3f of %zu jump triples\n\n",
                 analysis::shortName (name).c_str (), static_cast<double> (valid) / scan->size (),
                 frontier_pixels, mpd, share (voxel_labels, 1), voxels.size (), flying, triples);
    const auto residuals = planeResiduals (*scan);
    const auto steps = depthSteps (*scan);
    std::printf (
      "| depth band, m | share of valid | patches | plane residual, mm | facing / oblique "
      "(patches), mm | neighbour correlation | depth noise without quantisation, mm | depth step, "
      "mm | Kinect step, mm |\n|---|---:|---:|---:|---|---:|---:|---:|---:|\n");
    for (int b = 0; b < kBandCount; ++b)
    {
      const double z = 0.5 * (kBands[b] + kBands[b + 1]);
      const BandResiduals& r = residuals[b];
      std::printf (
        "| %.1f-%.1f | %.3f | %zu | %.2f | %.2f (%zu) / %.2f (%zu) | %.2f | %.2f | %.2f | "
        "%.2f |\n",
        kBands[b], kBands[b + 1],
        static_cast<double> (band_pixels[b]) / std::max<std::size_t> (valid, 1), r.all.size (),
        1e3 * median (r.all), 1e3 * median (r.facing), r.facing.size (), 1e3 * median (r.oblique),
        r.oblique.size (), r.square_sum > 0.0 ? r.lag_sum / r.square_sum : std::nan (""),
        1e3 * median (r.floor), 1e3 * steps[b], 1e3 * kinectStep (z));
    }
  }
} // namespace

int
main (int argc, char** argv)
{
  if (argc < 2)
  {
    std::fprintf (stderr, "usage: depth_statistics SCAN ...\n");
    return (1);
  }
  for (int i = 1; i < argc; ++i)
    report (argv[i]);
  return (0);
}
