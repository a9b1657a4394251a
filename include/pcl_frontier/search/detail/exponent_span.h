/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file exponent_span.h
 *  \brief E_max - E_min (ExactSumCheck, common/neighbour_order.h) of a block's candidates along
 *  one axis: bounded from the extent of the candidate cells when they keep away from 0, else
 *  scanned from the coordinates. When the span is small enough for a query's neighbour count,
 *  that query's double sums are exact, hence the bits of the canonical order. The SSE2 scan has
 *  a scalar reference beside it (used where SSE2 is not available, and by test/test_simd.cpp).
 */
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace pcl_frontier
{
  namespace search
  {
    namespace detail
    {
      /** \brief The largest and the smallest magnitude bits (|v| as an unsigned, which orders as
        * |v|) of the non-zero values of a set; min_bits stays 0xffffffff while there is none. */
      struct MagnitudeRange
      {
          std::uint32_t max_bits = 0;
          std::uint32_t min_bits = 0xffffffffu;

          /** \brief Biased exponent span E_max - E_min (subnormals as E = 1); 0 without a non-zero
            * value. */
          inline int
          span () const
          {
            if (max_bits == 0)
              return (0);
            return (static_cast<int> (std::max (max_bits >> 23, 1u)) -
                    static_cast<int> (std::max (min_bits >> 23, 1u)));
          }
      };

      /** \brief Scalar reference of magnitudeRange(): fold \a values [begin, count) into
        * \a range. */
      inline void
      magnitudeRangeScalar (const float* values, std::size_t begin, std::size_t count,
                            MagnitudeRange& range)
      {
        for (std::size_t j = begin; j < count; ++j)
        {
          std::uint32_t bits;
          std::memcpy (&bits, values + j, sizeof (bits));
          bits &= 0x7fffffffu;
          range.max_bits = std::max (range.max_bits, bits);
          range.min_bits = std::min (range.min_bits, bits == 0 ? 0xffffffffu : bits);
        }
      }

#if defined(__SSE2__)
      /** \brief SSE2 form of magnitudeRangeScalar() over whole groups of four of \a values
        * [0, count), which must be finite (|v| as floats then orders as its bits); returns how
        * many it read. */
      inline std::size_t
      magnitudeRangeSse2 (const float* values, std::size_t count, MagnitudeRange& range)
      {
        const __m128 magnitude = _mm_castsi128_ps (_mm_set1_epi32 (0x7fffffff));
        const __m128 infinity = _mm_set1_ps (std::numeric_limits<float>::infinity ());
        __m128 largest = _mm_setzero_ps (), smallest = infinity;
        std::size_t j = 0;
        for (; j + 4 <= count; j += 4)
        {
          const __m128 v = _mm_and_ps (_mm_loadu_ps (values + j), magnitude);
          // Zeros take part in the minimum as +inf.
          const __m128 zero = _mm_cmpeq_ps (v, _mm_setzero_ps ());
          largest = _mm_max_ps (largest, v);
          smallest =
            _mm_min_ps (smallest, _mm_or_ps (_mm_andnot_ps (zero, v), _mm_and_ps (zero, infinity)));
        }
        float lanes_max[4], lanes_min[4];
        _mm_storeu_ps (lanes_max, largest);
        _mm_storeu_ps (lanes_min, smallest);
        for (int lane = 0; lane < 4; ++lane)
        {
          std::uint32_t hi_bits, lo_bits;
          std::memcpy (&hi_bits, lanes_max + lane, sizeof (hi_bits));
          std::memcpy (&lo_bits, lanes_min + lane, sizeof (lo_bits));
          range.max_bits = std::max (range.max_bits, hi_bits);
          // +inf (0x7f800000) stands for "no non-zero value" in this lane.
          range.min_bits =
            std::min (range.min_bits, lo_bits == 0x7f800000u ? 0xffffffffu : lo_bits);
        }
        return (j);
      }
#endif

      /** \brief The MagnitudeRange of the finite \a values [0, count). */
      inline MagnitudeRange
      magnitudeRange (const float* values, std::size_t count)
      {
        MagnitudeRange range;
        std::size_t j = 0;
#if defined(__SSE2__)
        j = magnitudeRangeSse2 (values, count, range);
#endif
        magnitudeRangeScalar (values, j, count, range);
        return (range);
      }

      /** \brief An upper bound on E_max - E_min of the float coordinates, along one axis, of the
        * points in the cells lo .. hi of that axis (cells of \a cell_size metres); -1 when the
        * cells reach 0 (no bound: a coordinate may be arbitrarily close to 0). */
      inline int
      exponentSpanOfCells (std::int32_t lo, std::int32_t hi, double cell_size)
      {
        // A point of cell c has c <= fl (fl (v * fl (1 / size))) < c + 1, so v lies within
        // [c, c + 1] * size up to a relative 1e-15; the margin of 1e-9 covers it.
        double a = static_cast<double> (lo) * cell_size;
        double b = (static_cast<double> (hi) + 1.0) * cell_size;
        a -= std::abs (a) * 1e-9;
        b += std::abs (b) * 1e-9;
        double smallest, largest;
        if (a > 0.0)
        {
          smallest = a;
          largest = b;
        }
        else if (b < 0.0)
        {
          smallest = -b;
          largest = -a;
        }
        else
          return (-1);
        if (!std::isfinite (largest))
          return (-1);
        // Biased float exponent of a value v > 0: floor (log2 v) + 127, at least 1 (subnormals).
        int e_small = 0, e_large = 0;
        std::frexp (smallest, &e_small);
        std::frexp (largest, &e_large);
        return (std::max (e_large + 126, 1) - std::max (e_small + 126, 1));
      }
    } // namespace detail
  }   // namespace search
} // namespace pcl_frontier
