/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file gather.h
 *  \brief The kernels that turn the cells around a block of queries into its candidates: copy
 *  the cells' records, keep those within reach of the block's query box, transpose them into
 *  structure-of-arrays and widen the coordinates to double. Each SSE2 kernel has a scalar
 *  reference beside it that computes the same result (used where SSE2 is not available, and
 *  by test/test_simd.cpp).
 */
#pragma once

#include <pcl_frontier/search/detail/candidate_block.h>
#include <pcl_frontier/search/simd.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace pcl_frontier
{
  namespace search
  {
    namespace detail
    {
      /** \brief Copy the records of the cells \a cells[0, cell_count) of \a entries, one cell
        * after the other, into \a out (room for the sum of their counts); returns how many. */
      inline std::size_t
      gatherCells (const CellEntry* entries, const CellRecord* const* cells, std::size_t cell_count,
                   CellEntry* out)
      {
        std::size_t total = 0;
        for (std::size_t c = 0; c < cell_count; ++c)
        {
          std::memcpy (out + total, entries + cells[c]->begin,
                       cells[c]->count * sizeof (CellEntry));
          total += cells[c]->count;
        }
        return (total);
      }

      /** \brief The box [lo, hi] of a block's float query coordinates and the squared reach
        * of its queries, as keepReachable() tests them. */
      struct ReachBox
      {
          float lo[3];
          float hi[3];
          float reach_sqr;
      };

      /** \brief The ReachBox of the box [lo, hi] (bounds of float coordinates, so exact in
        * float) and \a radius. The squared distance from a candidate to the box is rounded at
        * most three times per term (a few 1e-7 relative, or towards 0 on underflow), as is the
        * query's distance test, so a relative margin of 1e-5 on the radius keeps every candidate
        * that any query in the box can select. */
      inline ReachBox
      reachBox (const double lo[3], const double hi[3], double radius)
      {
        ReachBox box;
        for (int axis = 0; axis < 3; ++axis)
        {
          box.lo[axis] = static_cast<float> (lo[axis]);
          box.hi[axis] = static_cast<float> (hi[axis]);
        }
        const float reach = static_cast<float> (radius * (1.0 + 1e-5));
        box.reach_sqr = reach * reach;
        return (box);
      }

      /** \brief Scalar reference of keepReachable(): compact \a entries [begin, count) in place
        * to those within reach of \a box, after the \a kept already kept; returns the new kept.
        * Every record is read before anything is written at or after its position. */
      inline std::size_t
      keepReachableScalar (const ReachBox& box, CellEntry* entries, std::size_t begin,
                           std::size_t count, std::size_t kept = 0)
      {
        for (std::size_t j = begin; j < count; ++j)
        {
          const CellEntry e = entries[j];
          const float gx = std::max (std::max (box.lo[0] - e.x, e.x - box.hi[0]), 0.0f);
          const float gy = std::max (std::max (box.lo[1] - e.y, e.y - box.hi[1]), 0.0f);
          const float gz = std::max (std::max (box.lo[2] - e.z, e.z - box.hi[2]), 0.0f);
          entries[kept] = e;
          kept += gx * gx + gy * gy + gz * gz <= box.reach_sqr ? 1 : 0;
        }
        return (kept);
      }

#if defined(__SSE2__)
      /** \brief SSE2 form of keepReachableScalar() over whole groups of four: compacts
        * \a entries [0, count / 4 * 4) and returns how many it kept (the caller finishes the
        * tail with the scalar reference). The same float operations per lane, so the same
        * decisions. */
      inline std::size_t
      keepReachableSse2 (const ReachBox& box, CellEntry* entries, std::size_t count)
      {
        const __m128 lx = _mm_set1_ps (box.lo[0]), ly = _mm_set1_ps (box.lo[1]);
        const __m128 lz = _mm_set1_ps (box.lo[2]);
        const __m128 hx = _mm_set1_ps (box.hi[0]), hy = _mm_set1_ps (box.hi[1]);
        const __m128 hz = _mm_set1_ps (box.hi[2]);
        const __m128 zero = _mm_setzero_ps (), r4 = _mm_set1_ps (box.reach_sqr);
        float* const out = reinterpret_cast<float*> (entries);
        std::size_t kept = 0;
        for (std::size_t j = 0; j + 4 <= count; j += 4)
        {
          const float* const record = reinterpret_cast<const float*> (entries + j);
          const __m128 e0 = _mm_loadu_ps (record), e1 = _mm_loadu_ps (record + 4);
          const __m128 e2 = _mm_loadu_ps (record + 8), e3 = _mm_loadu_ps (record + 12);
          __m128 px = e0, py = e1, pz = e2, pi = e3;
          _MM_TRANSPOSE4_PS (px, py, pz, pi);
          const __m128 gx =
            _mm_max_ps (_mm_max_ps (_mm_sub_ps (lx, px), _mm_sub_ps (px, hx)), zero);
          const __m128 gy =
            _mm_max_ps (_mm_max_ps (_mm_sub_ps (ly, py), _mm_sub_ps (py, hy)), zero);
          const __m128 gz =
            _mm_max_ps (_mm_max_ps (_mm_sub_ps (lz, pz), _mm_sub_ps (pz, hz)), zero);
          const __m128 d =
            _mm_add_ps (_mm_add_ps (_mm_mul_ps (gx, gx), _mm_mul_ps (gy, gy)), _mm_mul_ps (gz, gz));
          const unsigned mask = static_cast<unsigned> (_mm_movemask_ps (_mm_cmple_ps (d, r4)));
          // Each record is stored at the kept position and kept by advancing past it.
          _mm_storeu_ps (out + 4 * kept, e0);
          kept += mask & 1u;
          _mm_storeu_ps (out + 4 * kept, e1);
          kept += (mask >> 1) & 1u;
          _mm_storeu_ps (out + 4 * kept, e2);
          kept += (mask >> 2) & 1u;
          _mm_storeu_ps (out + 4 * kept, e3);
          kept += (mask >> 3) & 1u;
        }
        return (kept);
      }
#endif

#ifdef PCL_FRONTIER_AVX2_KERNEL
      /** \brief AVX-512F form of keepReachableSse2() (src/search/simd.cpp): four records per
        * vector, tested in place (no transpose) and compacted by a register compress; the same
        * float operations per coordinate, so the same decisions. Only to be called when
        * supportedSimdLevel() is SimdLevel::avx512. */
      std::size_t
      keepReachableAvx512 (const ReachBox& box, CellEntry* entries, std::size_t count);
#endif

      /** \brief Compact \a entries [0, count) in place, in their order, to those that may lie
        * within reach of a query of \a box (the box test), with the kernel of \a level (the
        * level chosen, getSimdLevel ()); returns how many remain. */
      inline std::size_t
      keepReachable (const ReachBox& box, CellEntry* entries, std::size_t count, SimdLevel level)
      {
#ifdef PCL_FRONTIER_AVX2_KERNEL
        if (level == SimdLevel::avx512)
        {
          const std::size_t kept = keepReachableAvx512 (box, entries, count);
          return (keepReachableScalar (box, entries, count / 4 * 4, count, kept));
        }
#endif
        (void)level;
#if defined(__SSE2__)
        const std::size_t kept = keepReachableSse2 (box, entries, count);
        return (keepReachableScalar (box, entries, count / 4 * 4, count, kept));
#else
        return (keepReachableScalar (box, entries, 0, count));
#endif
      }

      /** \brief Scalar reference of transposeEntries(): the records [begin, count) into the
        * arrays x, y, z and index. */
      inline void
      transposeEntriesScalar (const CellEntry* entries, std::size_t begin, std::size_t count,
                              float* x, float* y, float* z, std::uint32_t* index)
      {
        for (std::size_t k = begin; k < count; ++k)
        {
          x[k] = entries[k].x;
          y[k] = entries[k].y;
          z[k] = entries[k].z;
          index[k] = entries[k].index;
        }
      }

#if defined(__SSE2__)
      /** \brief SSE2 form of transposeEntriesScalar() over whole groups of four records (a 4x4
        * transpose each); returns how many it wrote. */
      inline std::size_t
      transposeEntriesSse2 (const CellEntry* entries, std::size_t count, float* x, float* y,
                            float* z, std::uint32_t* index)
      {
        std::size_t k = 0;
        for (; k + 4 <= count; k += 4)
        {
          const float* const record = reinterpret_cast<const float*> (entries + k);
          __m128 r0 = _mm_loadu_ps (record), r1 = _mm_loadu_ps (record + 4);
          __m128 r2 = _mm_loadu_ps (record + 8), r3 = _mm_loadu_ps (record + 12);
          _MM_TRANSPOSE4_PS (r0, r1, r2, r3);
          _mm_storeu_ps (x + k, r0);
          _mm_storeu_ps (y + k, r1);
          _mm_storeu_ps (z + k, r2);
          _mm_storeu_si128 (reinterpret_cast<__m128i*> (index + k), _mm_castps_si128 (r3));
        }
        return (k);
      }
#endif

      /** \brief The records \a entries [0, count) as the arrays x, y, z and index. */
      inline void
      transposeEntries (const CellEntry* entries, std::size_t count, float* x, float* y, float* z,
                        std::uint32_t* index)
      {
        std::size_t k = 0;
#if defined(__SSE2__)
        k = transposeEntriesSse2 (entries, count, x, y, z, index);
#endif
        transposeEntriesScalar (entries, k, count, x, y, z, index);
      }

      /** \brief Scalar reference of widenToDouble(): \a values [begin, count) as doubles. */
      inline void
      widenToDoubleScalar (const float* values, std::size_t begin, std::size_t count, double* out)
      {
        for (std::size_t k = begin; k < count; ++k)
          out[k] = static_cast<double> (values[k]);
      }

#if defined(__SSE2__)
      /** \brief SSE2 form of widenToDoubleScalar() over whole pairs; returns how many it wrote. */
      inline std::size_t
      widenToDoubleSse2 (const float* values, std::size_t count, double* out)
      {
        std::size_t k = 0;
        for (; k + 2 <= count; k += 2)
          _mm_storeu_pd (out + k, _mm_cvtps_pd (_mm_castsi128_ps (_mm_loadl_epi64 (
                                    reinterpret_cast<const __m128i*> (values + k)))));
        return (k);
      }
#endif

      /** \brief \a values [0, count) as doubles (exact: every float is a double). */
      inline void
      widenToDouble (const float* values, std::size_t count, double* out)
      {
        std::size_t k = 0;
#if defined(__SSE2__)
        k = widenToDoubleSse2 (values, count, out);
#endif
        widenToDoubleScalar (values, k, count, out);
      }

      /** \brief The storage behind a CandidateBlock, one per thread and reused from block to
        * block (it only grows, so a block allocates nothing once the largest has been seen).
        * Fill x, y, z, index [0, count) after reserve(), then finish() pads and widens and
        * view() describes the result: the one place where a block's arrays are filled. */
      class CandidateBuffer
      {
        public:
          /** \brief Make room for \a count candidates and their padding. */
          inline void
          reserve (std::size_t count)
          {
            const std::size_t capacity = paddedCount (count);
            if (x.size () < capacity)
            {
              x.resize (capacity);
              y.resize (capacity);
              z.resize (capacity);
              index.resize (capacity);
              selected.resize (capacity);
            }
          }

          /** \brief Put the padding past \a count at kFarAway and, with \a with_doubles, the
            * coordinates [0, paddedCount (count)) as doubles (the padding becomes +inf, which
            * the distance test's mask clears). */
          inline void
          finish (std::size_t count, bool with_doubles)
          {
            const std::size_t padded = paddedCount (count);
            for (std::size_t k = count; k < padded; ++k)
            {
              x[k] = kFarAway;
              y[k] = kFarAway;
              z[k] = kFarAway;
              index[k] = 0;
            }
            if (!with_doubles)
              return;
            if (x_double.size () < padded)
            {
              x_double.resize (padded);
              y_double.resize (padded);
              z_double.resize (padded);
            }
            widenToDouble (x.data (), padded, x_double.data ());
            widenToDouble (y.data (), padded, y_double.data ());
            widenToDouble (z.data (), padded, z_double.data ());
          }

          /** \brief The block of the \a count candidates written, with the doubles when
            * \a with_doubles (after finish() with the same arguments). */
          inline CandidateBlock
          view (std::size_t count, bool with_doubles, int exponent_span)
          {
            CandidateBlock block;
            block.x = x.data ();
            block.y = y.data ();
            block.z = z.data ();
            block.index = index.data ();
            if (with_doubles)
            {
              block.x_double = x_double.data ();
              block.y_double = y_double.data ();
              block.z_double = z_double.data ();
            }
            block.selected = selected.data ();
            block.count = count;
            block.padded = paddedCount (count);
            block.exponent_span = exponent_span;
            return (block);
          }

          /** \brief The candidates' float coordinates and indices (x.size () is the capacity). */
          std::vector<float> x, y, z;
          std::vector<std::uint32_t> index;
          /** \brief Room for the candidate numbers that a query selects. */
          std::vector<std::uint32_t> selected;
          /** \brief The coordinates as doubles, for the masked sums. */
          std::vector<double> x_double, y_double, z_double;
      };
    } // namespace detail
  }   // namespace search
} // namespace pcl_frontier
