/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file fuzz_load_detect.cpp
 *  \brief libFuzzer target (clang, -fsanitize=fuzzer,address,undefined): arbitrary bytes as a
 *  PCD file through pcl_frontier_detect's load-and-detect path. A sanitizer report, a crash, a
 *  hang or a broken invariant (load_detect_input.h) is a finding; scripts/run_fuzz.sh runs it
 *  from the seed corpus test/fuzz_corpus/, and every finding goes to test/fuzz_regressions/,
 *  which test_fuzz_regressions replays in every build.
 */
#include "load_detect_input.h"

#include <cstdio>
#include <cstdlib>

extern "C" int
LLVMFuzzerTestOneInput (const std::uint8_t* data, std::size_t size)
{
  const pcl_frontier_fuzz::Outcome outcome = pcl_frontier_fuzz::loadAndDetect (data, size);
  if (!outcome.violation.empty ())
  {
    std::fprintf (stderr, "fuzz_load_detect: invariant broken: %s\n", outcome.violation.c_str ());
    std::abort ();
  }
  return (0);
}
