/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file load_detect_input.h
 *  \brief The path of pcl_frontier_detect from bytes to frontiers (loadCloud, configureDetector
 *  with the defaults, FrontierDetection), with the invariants every accepted input must keep.
 *  Shared by the libFuzzer target (fuzz_load_detect.cpp) and the regression test that replays
 *  the seed corpus and every input the fuzzer ever found (test_fuzz_regressions.cpp).
 */
#pragma once

#include "cli_common.h"

#include <pcl_frontier/filters/frontier_detection.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>

namespace pcl_frontier_fuzz
{
  /** What became of one input. */
  struct Outcome
  {
      /** loadCloud accepted the bytes (otherwise it printed one error line). */
      bool loaded = false;
      /** Number of points loaded, and of frontiers found (with the defaults, 1 thread). */
      std::size_t points = 0;
      std::size_t frontiers = 0;
      /** Empty when every invariant held; otherwise which one failed. */
      std::string violation;
  };

  /** Largest map that is run through the detector (larger ones are only loaded), so that one
    * input stays well under a second. */
  constexpr std::size_t kMaxDetectedPoints = 20000;

  /** Writes \a data to a private temporary .pcd file (once per process, rewritten each call). */
  inline std::string
  writeInput (const std::uint8_t* data, std::size_t size)
  {
    static std::string path;
    if (path.empty ())
    {
      const char* dir = std::getenv ("TMPDIR");
      std::string pattern =
        std::string (dir && *dir ? dir : "/tmp") + "/pcl_frontier_fuzz_XXXXXX.pcd";
      const int fd = ::mkstemps (&pattern[0], 4);
      if (fd < 0)
        std::abort ();
      ::close (fd);
      path = pattern;
    }
    std::FILE* file = std::fopen (path.c_str (), "wb");
    if (!file)
      std::abort ();
    if (size > 0 && std::fwrite (data, 1, size, file) != size)
      std::abort ();
    std::fclose (file);
    return (path);
  }

  /** Frontiers of \a cloud with the CLI's default options on \a threads threads. */
  inline bool
  detect (const pcl_frontier_cli::LoadedCloud& cloud, unsigned int threads, pcl::Indices& frontiers,
          pcl::Indices& removed, pcl::PointCloud<pcl_frontier::FrontierScore>& scores,
          std::string& violation)
  {
    pcl_frontier_cli::DetectionOptions options;
    options.threads = threads;
    pcl_frontier::FrontierDetection<pcl::PointXYZ> detector (true);
    if (!pcl_frontier_cli::configureDetector (options, detector))
    {
      violation = "configureDetector rejected the default options";
      return (false);
    }
    detector.setInputCloud (cloud.xyz);
    detector.filter (frontiers);
    removed = *detector.getRemovedIndices ();
    scores = detector.getScores ();
    return (true);
  }

  /** Runs \a data through loadCloud and, when it loads, FrontierDetection; checks that the
    * result is consistent: one score per point, the frontiers and the removed indices partition
    * the points in increasing order, every frontier has a finite score above T, and 1 and 2
    * threads agree. */
  inline Outcome
  loadAndDetect (const std::uint8_t* data, std::size_t size)
  {
    Outcome outcome;
    const std::string path = writeInput (data, size);
    pcl_frontier_cli::LoadedCloud cloud;
    if (!pcl_frontier_cli::loadCloud (path, cloud))
      return (outcome);
    outcome.loaded = true;
    if (!cloud.xyz)
    {
      outcome.violation = "loadCloud accepted the file but gave no cloud";
      return (outcome);
    }
    const std::size_t n = cloud.xyz->size ();
    outcome.points = n;
    if (static_cast<std::size_t> (cloud.blob.width) * cloud.blob.height != n)
    {
      outcome.violation = "the loaded cloud's size differs from the file's width x height";
      return (outcome);
    }
    if (n > kMaxDetectedPoints)
      return (outcome);

    pcl::Indices frontiers, removed;
    pcl::PointCloud<pcl_frontier::FrontierScore> scores;
    if (!detect (cloud, 1, frontiers, removed, scores, outcome.violation))
      return (outcome);
    outcome.frontiers = frontiers.size ();
    if (scores.size () != n)
    {
      outcome.violation = "not one score per point";
      return (outcome);
    }
    if (frontiers.size () + removed.size () != n)
    {
      outcome.violation = "frontiers and removed indices do not cover the points";
      return (outcome);
    }
    std::size_t f = 0, r = 0;
    const double threshold = pcl_frontier::FrontierParameters ().threshold;
    for (std::size_t i = 0; i < n; ++i)
    {
      const bool is_frontier =
        f < frontiers.size () && frontiers[f] == static_cast<pcl::index_t> (i);
      const bool is_removed = r < removed.size () && removed[r] == static_cast<pcl::index_t> (i);
      if (is_frontier == is_removed)
      {
        outcome.violation = "point " + std::to_string (i) +
                            " is not in exactly one of the "
                            "frontiers and the removed indices (or they are not increasing)";
        return (outcome);
      }
      if (is_frontier)
      {
        ++f;
        if (!(std::isfinite (scores[i].score) && scores[i].score > threshold))
        {
          outcome.violation = "frontier " + std::to_string (i) + " has score " +
                              std::to_string (scores[i].score) + ", not above T";
          return (outcome);
        }
      }
      else
        ++r;
    }

    pcl::Indices frontiers2, removed2;
    pcl::PointCloud<pcl_frontier::FrontierScore> scores2;
    if (!detect (cloud, 2, frontiers2, removed2, scores2, outcome.violation))
      return (outcome);
    if (frontiers2 != frontiers)
      outcome.violation = "1 and 2 threads give different frontiers";
    return (outcome);
  }
} // namespace pcl_frontier_fuzz
