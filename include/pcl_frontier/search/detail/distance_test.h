/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file distance_test.h
 *  \brief The distance test of CellHash's block path, FLANN's L2_Simple in float:
 *  (dx^2 + dy^2) + dz^2 < (float) radius^2, with dx = qx - x. Either it selects the candidates
 *  that pass, or it adds their double coordinates under the test's mask. Each SSE2 kernel has a
 *  scalar reference beside it (used where SSE2 is not available, and by test/test_simd.cpp); the
 *  AVX2 sums are compiled in src/search/simd.cpp alone and chosen at run time.
 *
 *  Kernel arrays: the candidates [0, count) followed by padding at +infinity up to
 *  paddedCount (count) (CandidateBlock), which the kernels may read and never select.
 */
#pragma once

#include <pcl_frontier/search/detail/candidate_block.h>
#include <pcl_frontier/search/simd.h>

#include <cstddef>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace pcl_frontier
{
  namespace search
  {
    namespace detail
    {
      /** \brief Scalar reference of selectWithinRadius(). */
      inline std::size_t
      selectWithinRadiusScalar (const float* x, const float* y, const float* z, std::size_t count,
                                float qx, float qy, float qz, float sqr_radius,
                                std::uint32_t* selected)
      {
        std::size_t n = 0;
        for (std::size_t j = 0; j < count; ++j)
        {
          const float dx = qx - x[j], dy = qy - y[j], dz = qz - z[j];
          const float d = dx * dx + dy * dy + dz * dz;
          selected[n] = static_cast<std::uint32_t> (j);
          n += d < sqr_radius ? 1 : 0;
        }
        return (n);
      }

#if defined(__SSE2__)
      /** \brief SSE2 form of selectWithinRadiusScalar(), four candidates at a time: the same IEEE
        * operations in every lane, so the same selection. Every candidate number is written and
        * the count advanced by the test's outcome: no branch on the data. */
      inline std::size_t
      selectWithinRadiusSse2 (const float* x, const float* y, const float* z, std::size_t count,
                              float qx, float qy, float qz, float sqr_radius,
                              std::uint32_t* selected)
      {
        const __m128 qx4 = _mm_set1_ps (qx), qy4 = _mm_set1_ps (qy), qz4 = _mm_set1_ps (qz);
        const __m128 r4 = _mm_set1_ps (sqr_radius);
        const std::size_t lanes_end = sse2Count (count);
        std::size_t n = 0;
        for (std::size_t j = 0; j < lanes_end; j += 4)
        {
          const __m128 dx = _mm_sub_ps (qx4, _mm_loadu_ps (x + j));
          const __m128 dy = _mm_sub_ps (qy4, _mm_loadu_ps (y + j));
          const __m128 dz = _mm_sub_ps (qz4, _mm_loadu_ps (z + j));
          const __m128 d =
            _mm_add_ps (_mm_add_ps (_mm_mul_ps (dx, dx), _mm_mul_ps (dy, dy)), _mm_mul_ps (dz, dz));
          const unsigned mask = static_cast<unsigned> (_mm_movemask_ps (_mm_cmplt_ps (d, r4)));
          const auto base = static_cast<std::uint32_t> (j);
          selected[n] = base;
          n += mask & 1u;
          selected[n] = base + 1;
          n += (mask >> 1) & 1u;
          selected[n] = base + 2;
          n += (mask >> 2) & 1u;
          selected[n] = base + 3;
          n += (mask >> 3) & 1u;
        }
        return (n);
      }
#endif

      /** \brief Write into \a selected (room for paddedCount (count)) the candidates within
        * the radius of the query, in candidate order; returns how many. */
      inline std::size_t
      selectWithinRadius (const float* x, const float* y, const float* z, std::size_t count,
                          float qx, float qy, float qz, float sqr_radius, std::uint32_t* selected)
      {
#if defined(__SSE2__)
        return (selectWithinRadiusSse2 (x, y, z, count, qx, qy, qz, sqr_radius, selected));
#else
        return (selectWithinRadiusScalar (x, y, z, count, qx, qy, qz, sqr_radius, selected));
#endif
      }

      /** \brief Scalar reference of sumWithinRadius(): the count of the candidates within the
        * radius, and the sums of their double coordinates in candidate order. */
      inline std::size_t
      sumWithinRadiusScalar (const float* x, const float* y, const float* z, const double* x_double,
                             const double* y_double, const double* z_double, std::size_t count,
                             float qx, float qy, float qz, float sqr_radius, double sums[3])
      {
        double sx = 0.0, sy = 0.0, sz = 0.0;
        std::size_t n = 0;
        for (std::size_t j = 0; j < count; ++j)
        {
          const float dx = qx - x[j], dy = qy - y[j], dz = qz - z[j];
          const float d = dx * dx + dy * dy + dz * dz;
          if (d < sqr_radius)
          {
            sx += x_double[j];
            sy += y_double[j];
            sz += z_double[j];
            ++n;
          }
        }
        sums[0] = sx;
        sums[1] = sy;
        sums[2] = sz;
        return (n);
      }

#if defined(__SSE2__)
      /** \brief SSE2 form of sumWithinRadiusScalar(): the same test, each candidate's doubles
        * added under its lane's mask (a rejected one adds +0) into four partial sums. Its sums
        * equal the scalar ones whenever those are exact (ExactSumCheck bounds every partial sum of
        * a subset too, and adding +0 to a sum that starts at +0 changes no bit); otherwise they
        * are to be discarded. */
      inline std::size_t
      sumWithinRadiusSse2 (const float* x, const float* y, const float* z, const double* x_double,
                           const double* y_double, const double* z_double, std::size_t count,
                           float qx, float qy, float qz, float sqr_radius, double sums[3])
      {
        const __m128 qx4 = _mm_set1_ps (qx), qy4 = _mm_set1_ps (qy), qz4 = _mm_set1_ps (qz);
        const __m128 r4 = _mm_set1_ps (sqr_radius);
        __m128d sx01 = _mm_setzero_pd (), sx23 = _mm_setzero_pd ();
        __m128d sy01 = _mm_setzero_pd (), sy23 = _mm_setzero_pd ();
        __m128d sz01 = _mm_setzero_pd (), sz23 = _mm_setzero_pd ();
        __m128i counts = _mm_setzero_si128 ();
        const std::size_t lanes_end = sse2Count (count);
        for (std::size_t j = 0; j < lanes_end; j += 4)
        {
          const __m128 dx = _mm_sub_ps (qx4, _mm_loadu_ps (x + j));
          const __m128 dy = _mm_sub_ps (qy4, _mm_loadu_ps (y + j));
          const __m128 dz = _mm_sub_ps (qz4, _mm_loadu_ps (z + j));
          const __m128 d =
            _mm_add_ps (_mm_add_ps (_mm_mul_ps (dx, dx), _mm_mul_ps (dy, dy)), _mm_mul_ps (dz, dz));
          const __m128 in = _mm_cmplt_ps (d, r4);
          counts = _mm_sub_epi32 (counts, _mm_castps_si128 (in)); // -(-1) per lane inside
          const __m128d in01 = _mm_castps_pd (_mm_unpacklo_ps (in, in));
          const __m128d in23 = _mm_castps_pd (_mm_unpackhi_ps (in, in));
          sx01 = _mm_add_pd (sx01, _mm_and_pd (in01, _mm_loadu_pd (x_double + j)));
          sx23 = _mm_add_pd (sx23, _mm_and_pd (in23, _mm_loadu_pd (x_double + j + 2)));
          sy01 = _mm_add_pd (sy01, _mm_and_pd (in01, _mm_loadu_pd (y_double + j)));
          sy23 = _mm_add_pd (sy23, _mm_and_pd (in23, _mm_loadu_pd (y_double + j + 2)));
          sz01 = _mm_add_pd (sz01, _mm_and_pd (in01, _mm_loadu_pd (z_double + j)));
          sz23 = _mm_add_pd (sz23, _mm_and_pd (in23, _mm_loadu_pd (z_double + j + 2)));
        }
        double lanes[2];
        const auto horizontal = [&lanes] (__m128d a, __m128d b)
        {
          _mm_storeu_pd (lanes, _mm_add_pd (a, b));
          return (lanes[0] + lanes[1]);
        };
        sums[0] = horizontal (sx01, sx23);
        sums[1] = horizontal (sy01, sy23);
        sums[2] = horizontal (sz01, sz23);
        std::uint32_t lane_counts[4];
        _mm_storeu_si128 (reinterpret_cast<__m128i*> (lane_counts), counts);
        return (static_cast<std::size_t> (lane_counts[0]) + lane_counts[1] + lane_counts[2] +
                lane_counts[3]);
      }
#endif

#ifdef PCL_FRONTIER_AVX2_KERNEL
      /** \brief The AVX2 form of sumWithinRadiusSse2(), eight lanes: over the candidates
        * [0, padded) (padded a multiple of 8, the ones past the real candidates at +infinity).
        * Only to be called when supportedSimdLevel() is SimdLevel::avx2 (src/search/simd.cpp). */
      std::size_t
      sumWithinRadiusAvx2 (const float* x, const float* y, const float* z, const double* x_double,
                           const double* y_double, const double* z_double, std::size_t padded,
                           float qx, float qy, float qz, float sqr_radius, double sums[3]);

      /** \brief The AVX-512F form, sixteen lanes, with the same arguments and results as
        * sumWithinRadiusAvx2() (\a padded a multiple of 8: the last eight under a load mask).
        * Only to be called when supportedSimdLevel() is SimdLevel::avx512. */
      std::size_t
      sumWithinRadiusAvx512 (const float* x, const float* y, const float* z, const double* x_double,
                             const double* y_double, const double* z_double, std::size_t padded,
                             float qx, float qy, float qz, float sqr_radius, double sums[3]);
#endif

      /** \brief The count of the candidates of \a block (which must carry its doubles) within the
        * radius of the query and their coordinate sums, with the kernel of \a level (the level
        * chosen, getSimdLevel ()): AVX-512F, AVX2, else SSE2 (else scalar). The sums are exact, hence the
        * bits of every order, when ExactSumCheck::exactForSpan (block.exponent_span, count)
        * holds; otherwise they are to be discarded. */
      inline std::size_t
      sumWithinRadius (const CandidateBlock& block, float qx, float qy, float qz, float sqr_radius,
                       SimdLevel level, double sums[3])
      {
#ifdef PCL_FRONTIER_AVX2_KERNEL
        if (level == SimdLevel::avx512)
          return (sumWithinRadiusAvx512 (block.x, block.y, block.z, block.x_double, block.y_double,
                                         block.z_double, block.padded, qx, qy, qz, sqr_radius,
                                         sums));
        if (level == SimdLevel::avx2)
          return (sumWithinRadiusAvx2 (block.x, block.y, block.z, block.x_double, block.y_double,
                                       block.z_double, block.padded, qx, qy, qz, sqr_radius, sums));
#else
        (void)level;
#endif
#if defined(__SSE2__)
        return (sumWithinRadiusSse2 (block.x, block.y, block.z, block.x_double, block.y_double,
                                     block.z_double, block.count, qx, qy, qz, sqr_radius, sums));
#else
        return (sumWithinRadiusScalar (block.x, block.y, block.z, block.x_double, block.y_double,
                                       block.z_double, block.count, qx, qy, qz, sqr_radius, sums));
#endif
      }
    } // namespace detail
  }   // namespace search
} // namespace pcl_frontier
