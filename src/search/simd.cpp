/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 *
 * The AVX2 and AVX-512F kernels live in this file alone, compiled through function attributes (no
 * -m flag for the file or the library): nothing here includes Eigen or a PCL type whose layout
 * could depend on the instruction set, and only plain arrays cross the call.
 */
#include <pcl_frontier/search/detail/distance_test.h>
#include <pcl_frontier/search/detail/gather.h>
#include <pcl_frontier/search/simd.h>

#include <pcl/console/print.h>

#include <atomic>
#include <cstdint>

#ifdef PCL_FRONTIER_AVX2_KERNEL
#include <immintrin.h>
#endif

namespace
{
  std::atomic<int>&
  chosenLevel ()
  {
    static std::atomic<int> level{static_cast<int> (pcl_frontier::search::supportedSimdLevel ())};
    return (level);
  }
} // namespace

pcl_frontier::search::SimdLevel
pcl_frontier::search::supportedSimdLevel ()
{
#ifdef PCL_FRONTIER_AVX2_KERNEL
  // libgcc's check covers the operating system too (XGETBV: the YMM and ZMM states are saved).
  static const bool avx512 = __builtin_cpu_supports ("avx512f");
  static const bool avx2 = __builtin_cpu_supports ("avx2");
  return (avx512 ? SimdLevel::avx512 : avx2 ? SimdLevel::avx2 : SimdLevel::sse2);
#else
  return (SimdLevel::sse2);
#endif
}

pcl_frontier::search::SimdLevel
pcl_frontier::search::getSimdLevel ()
{
  return (static_cast<SimdLevel> (chosenLevel ().load (std::memory_order_relaxed)));
}

bool
pcl_frontier::search::setSimdLevel (SimdLevel level)
{
  if (static_cast<int> (level) > static_cast<int> (supportedSimdLevel ()))
  {
    PCL_ERROR ("[pcl_frontier::search::setSimdLevel] Level %d is not supported by this processor "
               "(or its operating system, or this build), whose widest is %d; the level is "
               "unchanged.\n",
               static_cast<int> (level), static_cast<int> (supportedSimdLevel ()));
    return (false);
  }
  chosenLevel ().store (static_cast<int> (level), std::memory_order_relaxed);
  return (true);
}

#ifdef PCL_FRONTIER_AVX2_KERNEL
// AVX2 only, not FMA: with FMA allowed the compiler could contract the products and sums of the
// distance into fused operations, whose rounding differs from FLANN's.
__attribute__ ((target ("avx2"))) std::size_t
pcl_frontier::search::detail::sumWithinRadiusAvx2 (const float* x, const float* y, const float* z,
                                                   const double* x_double, const double* y_double,
                                                   const double* z_double, std::size_t padded,
                                                   float qx, float qy, float qz, float sqr_radius,
                                                   double sums[3])
{
  const __m256 qx8 = _mm256_set1_ps (qx), qy8 = _mm256_set1_ps (qy), qz8 = _mm256_set1_ps (qz);
  const __m256 r8 = _mm256_set1_ps (sqr_radius);
  __m256d sx0 = _mm256_setzero_pd (), sx1 = _mm256_setzero_pd ();
  __m256d sy0 = _mm256_setzero_pd (), sy1 = _mm256_setzero_pd ();
  __m256d sz0 = _mm256_setzero_pd (), sz1 = _mm256_setzero_pd ();
  __m256i counts = _mm256_setzero_si256 ();
  for (std::size_t j = 0; j < padded; j += 8)
  {
    const __m256 dx = _mm256_sub_ps (qx8, _mm256_loadu_ps (x + j));
    const __m256 dy = _mm256_sub_ps (qy8, _mm256_loadu_ps (y + j));
    const __m256 dz = _mm256_sub_ps (qz8, _mm256_loadu_ps (z + j));
    const __m256 d = _mm256_add_ps (_mm256_add_ps (_mm256_mul_ps (dx, dx), _mm256_mul_ps (dy, dy)),
                                    _mm256_mul_ps (dz, dz));
    // Ordered, signalling "less than", SSE2's cmplt exactly: false for NaN, as the scalar test.
    const __m256i in = _mm256_castps_si256 (_mm256_cmp_ps (d, r8, _CMP_LT_OS));
    counts = _mm256_sub_epi32 (counts, in); // -(-1) per lane inside
    // The 32-bit masks of lanes 0-3 and 4-7 widened to 64 bits, for the doubles.
    const __m256d in0 = _mm256_castsi256_pd (_mm256_cvtepi32_epi64 (_mm256_castsi256_si128 (in)));
    const __m256d in1 =
      _mm256_castsi256_pd (_mm256_cvtepi32_epi64 (_mm256_extracti128_si256 (in, 1)));
    sx0 = _mm256_add_pd (sx0, _mm256_and_pd (in0, _mm256_loadu_pd (x_double + j)));
    sx1 = _mm256_add_pd (sx1, _mm256_and_pd (in1, _mm256_loadu_pd (x_double + j + 4)));
    sy0 = _mm256_add_pd (sy0, _mm256_and_pd (in0, _mm256_loadu_pd (y_double + j)));
    sy1 = _mm256_add_pd (sy1, _mm256_and_pd (in1, _mm256_loadu_pd (y_double + j + 4)));
    sz0 = _mm256_add_pd (sz0, _mm256_and_pd (in0, _mm256_loadu_pd (z_double + j)));
    sz1 = _mm256_add_pd (sz1, _mm256_and_pd (in1, _mm256_loadu_pd (z_double + j + 4)));
  }
  // The sums, lane by lane (a lambda would not inherit the function's target).
  alignas (32) double lanes[3][4];
  _mm256_store_pd (lanes[0], _mm256_add_pd (sx0, sx1));
  _mm256_store_pd (lanes[1], _mm256_add_pd (sy0, sy1));
  _mm256_store_pd (lanes[2], _mm256_add_pd (sz0, sz1));
  for (int axis = 0; axis < 3; ++axis)
    sums[axis] = (lanes[axis][0] + lanes[axis][1]) + (lanes[axis][2] + lanes[axis][3]);
  alignas (32) std::uint32_t lane_counts[8];
  _mm256_store_si256 (reinterpret_cast<__m256i*> (lane_counts), counts);
  std::size_t count = 0;
  for (const std::uint32_t c : lane_counts)
    count += c;
  return (count);
}
#endif

#ifdef PCL_FRONTIER_AVX2_KERNEL
// AVX-512F without FMA contraction (AVX-512F brings FMA with it; the pragma keeps the products and
// sums of the distance separate IEEE operations, as FLANN's). Sixteen candidates per step, the
// last eight under a load mask; masked-out lanes neither count nor add.
#pragma GCC push_options
#pragma GCC optimize("fp-contract=off")
// GCC 12's AVX-512 intrinsics start from _mm512_undefined_ps (), which -Wuninitialized reports.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
__attribute__ ((target ("avx512f"))) std::size_t
pcl_frontier::search::detail::sumWithinRadiusAvx512 (const float* x, const float* y, const float* z,
                                                     const double* x_double, const double* y_double,
                                                     const double* z_double, std::size_t padded,
                                                     float qx, float qy, float qz, float sqr_radius,
                                                     double sums[3])
{
  const __m512 qx16 = _mm512_set1_ps (qx), qy16 = _mm512_set1_ps (qy);
  const __m512 qz16 = _mm512_set1_ps (qz), r16 = _mm512_set1_ps (sqr_radius);
  __m512d sx0 = _mm512_setzero_pd (), sx1 = _mm512_setzero_pd ();
  __m512d sy0 = _mm512_setzero_pd (), sy1 = _mm512_setzero_pd ();
  __m512d sz0 = _mm512_setzero_pd (), sz1 = _mm512_setzero_pd ();
  __m512i counts = _mm512_setzero_si512 ();
  const __m512i ones = _mm512_set1_epi32 (1);
  for (std::size_t j = 0; j < padded; j += 16)
  {
    const __mmask16 lanes =
      padded - j >= 16 ? static_cast<__mmask16> (0xffff) : static_cast<__mmask16> (0x00ff);
    const __m512 dx = _mm512_sub_ps (qx16, _mm512_maskz_loadu_ps (lanes, x + j));
    const __m512 dy = _mm512_sub_ps (qy16, _mm512_maskz_loadu_ps (lanes, y + j));
    const __m512 dz = _mm512_sub_ps (qz16, _mm512_maskz_loadu_ps (lanes, z + j));
    const __m512 d = _mm512_add_ps (_mm512_add_ps (_mm512_mul_ps (dx, dx), _mm512_mul_ps (dy, dy)),
                                    _mm512_mul_ps (dz, dz));
    // Ordered, signalling "less than", SSE2's cmplt exactly; only the loaded lanes.
    const __mmask16 in = _mm512_mask_cmp_ps_mask (lanes, d, r16, _CMP_LT_OS);
    counts = _mm512_mask_add_epi32 (counts, in, counts, ones);
    const auto in0 = static_cast<__mmask8> (in & 0xff);
    const auto in1 = static_cast<__mmask8> (in >> 8);
    sx0 = _mm512_add_pd (sx0, _mm512_maskz_loadu_pd (in0, x_double + j));
    sx1 = _mm512_add_pd (sx1, _mm512_maskz_loadu_pd (in1, x_double + j + 8));
    sy0 = _mm512_add_pd (sy0, _mm512_maskz_loadu_pd (in0, y_double + j));
    sy1 = _mm512_add_pd (sy1, _mm512_maskz_loadu_pd (in1, y_double + j + 8));
    sz0 = _mm512_add_pd (sz0, _mm512_maskz_loadu_pd (in0, z_double + j));
    sz1 = _mm512_add_pd (sz1, _mm512_maskz_loadu_pd (in1, z_double + j + 8));
  }
  // Reduced as trees: exact sums (the only ones used) have the same bits in every order.
  sums[0] = _mm512_reduce_add_pd (_mm512_add_pd (sx0, sx1));
  sums[1] = _mm512_reduce_add_pd (_mm512_add_pd (sy0, sy1));
  sums[2] = _mm512_reduce_add_pd (_mm512_add_pd (sz0, sz1));
  return (static_cast<std::size_t> (_mm512_reduce_add_epi32 (counts)));
}

// The box test on the records as they lie (x, y, z, index in each 128-bit lane): the gaps of the
// three coordinates, (gx^2 + gy^2) + gz^2 summed into each record's x lane, and the kept records
// compressed to the front of the vector and stored at the kept position. The store writes four
// records' worth at a position at or before the ones just loaded, never past them.
__attribute__ ((target ("avx512f"))) std::size_t
pcl_frontier::search::detail::keepReachableAvx512 (const ReachBox& box, CellEntry* entries,
                                                   std::size_t count)
{
  const __m512 lo = _mm512_broadcast_f32x4 (_mm_setr_ps (box.lo[0], box.lo[1], box.lo[2], 0.0f));
  const __m512 hi = _mm512_broadcast_f32x4 (_mm_setr_ps (box.hi[0], box.hi[1], box.hi[2], 0.0f));
  const __m512 zero = _mm512_setzero_ps (), reach = _mm512_set1_ps (box.reach_sqr);
  const auto xyz = static_cast<__mmask16> (0x7777);   // the index lanes take no part
  const auto first = static_cast<__mmask16> (0x1111); // each record's x lane
  float* const out = reinterpret_cast<float*> (entries);
  std::size_t kept = 0;
  for (std::size_t j = 0; j + 4 <= count; j += 4)
  {
    const __m512 e = _mm512_loadu_ps (reinterpret_cast<const float*> (entries + j));
    const __m512 below = _mm512_maskz_sub_ps (xyz, lo, e);
    const __m512 above = _mm512_maskz_sub_ps (xyz, e, hi);
    const __m512 gap = _mm512_max_ps (_mm512_max_ps (below, above), zero);
    const __m512 sq = _mm512_mul_ps (gap, gap);
    const __m512 d =
      _mm512_add_ps (_mm512_add_ps (sq, _mm512_permute_ps (sq, _MM_SHUFFLE (1, 1, 1, 1))),
                     _mm512_permute_ps (sq, _MM_SHUFFLE (2, 2, 2, 2)));
    const unsigned in =
      static_cast<unsigned> (_mm512_mask_cmp_ps_mask (first, d, reach, _CMP_LE_OS));
    // Bits 0, 4, 8, 12: times 0xf selects the four lanes of each kept record.
    const auto records = static_cast<__mmask16> (in * 0xfu);
    _mm512_storeu_ps (out + 4 * kept, _mm512_maskz_compress_ps (records, e));
    kept += (in & 1u) + ((in >> 4) & 1u) + ((in >> 8) & 1u) + ((in >> 12) & 1u);
  }
  return (kept);
}
#pragma GCC diagnostic pop
#pragma GCC pop_options
#endif
