/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file simd.h
 *  \brief Which vector instructions CellHash's block-wise distance loop uses: SSE2 (the x86-64
 *  baseline, always there), AVX2 or AVX-512F, chosen at run time from the processor.
 *
 *  The library is built for baseline x86-64, without any -m flag (Debian's PCL is built so, and
 *  Eigen's alignment must agree between the two). One kernel, the fused distance test and masked
 *  sums of the mean (detail::sumWithinRadiusAvx2 and detail::sumWithinRadiusAvx512,
 *  search/detail/distance_test.h), is also compiled for AVX2 and for AVX-512F through function
 *  attributes, in a file that includes no Eigen or PCL header and passes only plain float and
 *  double arrays; each runs only when the processor and the operating system support its
 *  instructions. All kernels make the same IEEE
 *  float operations in their lanes, and their double sums are used only when ExactSumCheck proves
 *  them exact (hence the same in every lane order), so every result is identical bit for bit
 *  whichever kernel runs (test/test_simd.cpp).
 */
#pragma once

#include <cstddef>

#if defined(__x86_64__) && defined(__GNUC__)
/** \brief Defined where the library has the AVX2 and AVX-512F kernels (x86-64 with GCC or
  * Clang). */
#define PCL_FRONTIER_AVX2_KERNEL 1
#endif

namespace pcl_frontier
{
  namespace search
  {
    /** \brief A set of vector instructions for the block-wise distance loop. */
    enum class SimdLevel
    {
      sse2,  ///< the baseline: SSE2's four float and two double lanes on x86-64, scalar elsewhere
      avx2,  ///< eight float lanes, four double lanes (AVX2 processors with OS support)
      avx512 ///< sixteen float lanes, eight double lanes (AVX-512F processors with OS support)
    };

    /** \brief The widest level that this processor and operating system support (SimdLevel::sse2,
      * the baseline, where the library was built for another architecture than x86-64). */
    SimdLevel
    supportedSimdLevel ();

    /** \brief The level the block-wise loop uses now: supportedSimdLevel() unless
      * setSimdLevel() chose a narrower one. */
    SimdLevel
    getSimdLevel ();

    /** \brief Use \a level, for comparisons and benchmarks (results never depend on it); a
      * level above supportedSimdLevel() is refused with PCL_ERROR and changes nothing. Takes
      * effect for traversals that start after it; safe to call from any thread.
      * \return whether the level is now \a level */
    bool
    setSimdLevel (SimdLevel level);
  } // namespace search
} // namespace pcl_frontier
