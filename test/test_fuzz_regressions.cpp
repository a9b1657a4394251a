/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file test_fuzz_regressions.cpp
 *  \brief Replays the fuzzer's inputs in every build (no clang needed): the seed corpus
 *  (test/fuzz_corpus/, valid maps that must load and give frontiers) and every input the fuzzer
 *  ever found to crash or break an invariant (test/fuzz_regressions/, which must now be
 *  rejected cleanly or detected consistently).
 */
#include "fuzz/load_detect_input.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

namespace
{
  std::vector<std::filesystem::path>
  filesIn (const char* folder)
  {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator (folder))
      if (entry.is_regular_file () && entry.path ().filename ().string ()[0] != '.')
        files.push_back (entry.path ());
    std::sort (files.begin (), files.end ());
    return (files);
  }

  pcl_frontier_fuzz::Outcome
  replay (const std::filesystem::path& file)
  {
    std::ifstream in (file, std::ios::binary);
    const std::vector<char> bytes ((std::istreambuf_iterator<char> (in)),
                                   std::istreambuf_iterator<char> ());
    return (pcl_frontier_fuzz::loadAndDetect (reinterpret_cast<const std::uint8_t*> (bytes.data ()),
                                              bytes.size ()));
  }
} // namespace

TEST (FuzzCorpus, EverySeedLoadsAndHasFrontiers)
{
  const auto files = filesIn (PCL_FRONTIER_FUZZ_CORPUS);
  // ascii, binary, binary_compressed, organized, double x y z (test/fuzz/make_corpus.py).
  ASSERT_GE (files.size (), 5u);
  for (const auto& file : files)
  {
    const pcl_frontier_fuzz::Outcome outcome = replay (file);
    EXPECT_TRUE (outcome.loaded) << file;
    EXPECT_TRUE (outcome.violation.empty ()) << file << ": " << outcome.violation;
    // Each seed is a 6 x 6 grid at MPD (two holes in the organized one): 36 points, some of
    // them on its border (frontiers), some inside (not).
    EXPECT_EQ (outcome.points, 36u) << file;
    EXPECT_GT (outcome.frontiers, 0u) << file;
    EXPECT_LT (outcome.frontiers, outcome.points) << file;
  }
}

TEST (FuzzRegressions, EveryFoundInputIsHandled)
{
  // An input here once crashed the load-and-detect path or broke an invariant; now it must be
  // rejected with one error line or detected consistently (reaching the end is the no-crash
  // half of the property).
  for (const auto& file : filesIn (PCL_FRONTIER_FUZZ_REGRESSIONS))
  {
    const pcl_frontier_fuzz::Outcome outcome = replay (file);
    EXPECT_TRUE (outcome.violation.empty ()) << file << ": " << outcome.violation;
  }
}
