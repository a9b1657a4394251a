/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file candidate_block.h
 *  \brief The point-type-free data of CellHash's block path: the indexed records, the cell
 *  records, and the candidates of one block of queries as structure-of-arrays.
 */
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>

namespace pcl_frontier
{
  namespace search
  {
    namespace detail
    {
      /** \brief One indexed point: its float coordinates and its index in the input cloud (four
        * 32-bit words, which the SSE2 transpose relies on). */
      struct CellEntry
      {
          float x;
          float y;
          float z;
          std::uint32_t index;
      };
      static_assert (sizeof (CellEntry) == 4 * sizeof (float), "CellEntry is four 32-bit words");

      /** \brief One occupied cell: its entries are [begin, begin + count) of the entry array,
        * with room for \a capacity before the next cell. */
      struct CellRecord
      {
          std::uint32_t begin;
          std::uint32_t count;
          std::uint32_t capacity;
      };

      /** \brief Where the padding candidates of a block lie: no finite query is within any radius
        * of it (q - inf = -inf, squared +inf, never below r^2). */
      constexpr float kFarAway = std::numeric_limits<float>::infinity ();

      /** \brief The candidates of a block are padded to a multiple of this (the AVX2 lanes). */
      constexpr std::size_t kCandidatePadding = 8;

      /** \brief \a count rounded up to a multiple of kCandidatePadding. */
      constexpr std::size_t
      paddedCount (std::size_t count)
      {
        return ((count + kCandidatePadding - 1) / kCandidatePadding * kCandidatePadding);
      }

      /** \brief \a count rounded up to a multiple of 4 (the SSE2 lanes). */
      constexpr std::size_t
      sse2Count (std::size_t count)
      {
        return ((count + 3) / 4 * 4);
      }

      /** \brief The candidates of one block of queries (the entries of the cells that the
        * block's query balls touch), as structure-of-arrays for the vectorised distance loops.
        * The arrays hold \a padded >= \a count entries, a multiple of 8 (the AVX2 lanes): the
        * ones past \a count are at +infinity (no finite query reaches them, and their doubles
        * are never added). */
      struct CandidateBlock
      {
          const float* x = nullptr;
          const float* y = nullptr;
          const float* z = nullptr;
          const std::uint32_t* index = nullptr;
          /** \brief The coordinates as doubles, or null when the block was not asked for them. */
          const double* x_double = nullptr;
          const double* y_double = nullptr;
          const double* z_double = nullptr;
          /** \brief Room for \a padded candidate numbers, for selectWithinRadius(). */
          std::uint32_t* selected = nullptr;
          std::size_t count = 0;
          std::size_t padded = 0;
          /** \brief The largest span of float exponents, over the three axes, among the non-zero
            * coordinates of the candidates (ExactSumCheck); 255 when unknown. */
          int exponent_span = 255;
      };
    } // namespace detail
  }   // namespace search
} // namespace pcl_frontier
