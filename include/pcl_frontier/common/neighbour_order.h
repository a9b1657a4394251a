/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file neighbour_order.h
 *  \brief The canonical order in which a neighbourhood is accumulated, so that every neighbour
 *  search (KdTreeFLANN, CellHash, any pcl::search::Search) gives bit-identical scores.
 *
 *  Floating-point sums depend on the order of their terms, and each search returns its neighbours
 *  in its own order. The rule, applied by every class of the library before
 *  computeNeighbourhoodStatistics():
 *  - with the covariance (pcl::computeMeanAndCovarianceMatrix shifts by the first neighbour and
 *    sums rounded products): the neighbours are sorted by index;
 *  - without it (pcl::compute3DCentroid sums the float coordinates in double): when
 *    ExactSumCheck proves that the double sums are exact, every order gives the same bits and the
 *    neighbours are left as the search returned them; otherwise they are sorted by index.
 *  Both branches give the result of the index-sorted order, whatever the search.
 */
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/types.h>

#include <algorithm>
#include <cstdint>
#include <cstring>

namespace pcl_frontier
{
  /** \brief Proves that summing a set of floats in double precision is exact, and therefore
    * independent of the order of the terms, one check per coordinate axis.
    *
    * A non-zero float with biased exponent E is a multiple of 2^(E - 150) and smaller than
    * 2^(E - 126). With E_min and E_max over the non-zero terms of one axis, every partial sum of
    * N terms is a multiple of 2^(E_min - 150) below N * 2^(E_max - 126), so it is exact in double
    * (53 bits) when E_max - E_min + 24 + ceil(log2 N) <= 53. Zeros are exact in any sum and are
    * ignored; subnormals count as E = 1.
    * \ingroup common
    * \beyondmethod{the project's own}
    */
  class ExactSumCheck
  {
    public:
      /** \brief Add one point's coordinates. */
      inline void
      add (float x, float y, float z)
      {
        addValue (x, 0);
        addValue (y, 1);
        addValue (z, 2);
      }

      /** \brief Whether the double sums of the \a n points added are exact on every axis. */
      inline bool
      exact (std::size_t n) const
      {
        for (int axis = 0; axis < 3; ++axis)
          if (max_[axis] >= min_[axis] && !exactForSpan (max_[axis] - min_[axis], n))
            return (false);
        return (true);
      }

      /** \brief Whether n floats whose non-zero exponents span \a span (E_max - E_min) sum
        * exactly in double, in every order. */
      static inline bool
      exactForSpan (int span, std::size_t n)
      {
        // ceil (log2 n): the bits above the highest set bit of n - 1 (0 for n <= 1).
        const int log2n =
          n <= 1 ? 0 : 64 - __builtin_clzll (static_cast<unsigned long long> (n - 1));
        return (span + 24 + log2n <= 53);
      }

    private:
      inline void
      addValue (float v, int axis)
      {
        std::uint32_t bits;
        std::memcpy (&bits, &v, sizeof (bits));
        bits &= 0x7fffffffu;
        if (bits == 0)
          return;
        int e = static_cast<int> (bits >> 23);
        if (e == 0)
          e = 1;
        min_[axis] = std::min (min_[axis], e);
        max_[axis] = std::max (max_[axis], e);
      }

      int min_[3] = {255, 255, 255};
      int max_[3] = {0, 0, 0};
  };

  /** \brief Put \a nn_indices (indices into \a surface) into the canonical accumulation order:
    * sorted by index, unless the statistics need no covariance and ExactSumCheck proves the order
    * irrelevant. */
  template <typename PointT>
  inline void
  orderNeighbours (const pcl::PointCloud<PointT>& surface, pcl::Indices& nn_indices,
                   bool with_covariance)
  {
    if (!with_covariance)
    {
      ExactSumCheck check;
      for (const auto index : nn_indices)
      {
        const PointT& p = surface[index];
        check.add (p.x, p.y, p.z);
      }
      if (check.exact (nn_indices.size ()))
        return;
    }
    std::sort (nn_indices.begin (), nn_indices.end ());
  }
} // namespace pcl_frontier
