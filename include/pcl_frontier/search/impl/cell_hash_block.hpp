/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file cell_hash_block.hpp
 *  \brief The member templates of search::CellHash that take a callable (always compiled in):
 *  forEachCell and the block-wise forEachNeighbourhood.
 */
#pragma once

#include <pcl_frontier/common/neighbour_order.h>
#include <pcl_frontier/search/cell_hash.h>
#include <pcl_frontier/search/simd.h>

#include <pcl/common/point_tests.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <new>
#include <numeric>

#ifdef _OPENMP
#include <omp.h>
#endif

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace pcl_frontier
{
  namespace search
  {
    namespace detail
    {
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
    } // namespace detail
  } // namespace search
} // namespace pcl_frontier

template <typename PointT> template <typename F> void
pcl_frontier::search::CellHash<PointT>::forEachCell (const CellRange& range, F&& f) const
{
  const std::int64_t nx = static_cast<std::int64_t> (range.hi.x) - range.lo.x + 1;
  const std::int64_t ny = static_cast<std::int64_t> (range.hi.y) - range.lo.y + 1;
  const std::int64_t nz = static_cast<std::int64_t> (range.hi.z) - range.lo.z + 1;
  if (nx <= 0 || ny <= 0 || nz <= 0)
    return;
  if (nx * ny * nz > static_cast<std::int64_t> (cell_records_.size ()))
  {
    cells_.forEach ([&] (const CellCoordinates& c, std::uint32_t id)
    {
      if (c.x >= range.lo.x && c.x <= range.hi.x && c.y >= range.lo.y && c.y <= range.hi.y &&
          c.z >= range.lo.z && c.z <= range.hi.z)
        f (cell_records_[id]);
    });
    return;
  }
  CellCoordinates c;
  for (c.x = range.lo.x;; ++c.x)
  {
    for (c.y = range.lo.y;; ++c.y)
    {
      for (c.z = range.lo.z;; ++c.z)
      {
        const std::uint32_t id = cells_.find (c);
        if (id != CellTable::kEmpty)
          f (cell_records_[id]);
        if (c.z == range.hi.z)
          break;
      }
      if (c.y == range.hi.y)
        break;
    }
    if (c.x == range.hi.x)
      break;
  }
}

template <typename PointT> int
pcl_frontier::search::CellHash<PointT>::exponentSpanBound (std::int32_t lo, std::int32_t hi) const
{
  // A point of cell c has c <= fl (fl (v * fl (1 / size))) < c + 1, so v lies within
  // [c, c + 1] * size up to a relative 1e-15; the margin of 1e-9 covers it.
  double a = static_cast<double> (lo) * cell_size_;
  double b = (static_cast<double> (hi) + 1.0) * cell_size_;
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
    return (-1);   // the cells reach 0: coordinates may be arbitrarily small
  if (!std::isfinite (largest))
    return (-1);
  // Biased float exponent of a value v > 0: floor (log2 v) + 127, at least 1 (subnormals).
  int e_small = 0, e_large = 0;
  std::frexp (smallest, &e_small);
  std::frexp (largest, &e_large);
  return (std::max (e_large + 126, 1) - std::max (e_small + 126, 1));
}

template <typename PointT> template <typename Scratch, typename Visitor> void
pcl_frontier::search::CellHash<PointT>::forEachQueryInBlocks (const PointCloud& query_cloud,
                                                              const pcl::Indices& queries,
                                                              double radius, unsigned int threads,
                                                              bool with_doubles,
                                                              Visitor&& visit) const
{
  const std::size_t n = queries.size ();
  if (n == 0)
    return;
  if (indexed_ == 0 || !(radius >= 0.0))
  {
    Scratch scratch;
    for (std::size_t i = 0; i < n; ++i)
      visit (static_cast<std::ptrdiff_t> (i), static_cast<const CandidateBlock*> (nullptr),
             scratch);
    return;
  }

  // Blocks of queries that share their candidates: one block per cell of this hash's grid.
  // When the queries are the whole indexed input in order, the cells themselves are the blocks
  // (entry.index is the query's slot); otherwise the queries are grouped by cell here.
  bool identity = input_ && &query_cloud == input_.get () && !indices_ && seen_ == n &&
                  query_cloud.size () == n && out_of_grid_ == 0;
  for (std::size_t i = 0; identity && i < n; ++i)
    identity = queries[i] == static_cast<pcl::index_t> (i);

  std::vector<std::uint32_t> block_begin;   // blocks + 1 offsets into block_slots
  std::vector<std::uint32_t> block_slots;   // query slots, block by block
  std::size_t blocks = 0;
  if (identity)
  {
    blocks = cell_records_.size ();
    Scratch scratch;
    for (std::size_t i = 0; i < n; ++i)
      if (!pcl::isXYZFinite (query_cloud[i]))
        visit (static_cast<std::ptrdiff_t> (i), static_cast<const CandidateBlock*> (nullptr),
               scratch);
  }
  else
  {
    CellTable block_of;
    block_of.reserve (n / 4 + 16);
    std::vector<std::uint32_t> block_id (n, CellTable::kEmpty);
    std::vector<std::uint32_t> counts;
    Scratch scratch;
    for (std::size_t i = 0; i < n; ++i)
    {
      const PointT& p = query_cloud[queries[i]];
      CellCoordinates c;
      if (!pcl::isXYZFinite (p))
      {
        visit (static_cast<std::ptrdiff_t> (i), static_cast<const CandidateBlock*> (nullptr),
               scratch);
        continue;
      }
      if (!CellTable::cellOf (p.x, p.y, p.z, inverse_cell_size_, c))
      {
        // Out of the 32-bit grid: the virtual path (a scan of every cell) finds the neighbours.
        // They are the block of this query alone (the distance test, repeated on them, keeps
        // them all: it is the same float test).
        pcl::Indices nn;
        std::vector<float> d;
        radiusSearch (p, radius, nn, d);
        const std::size_t padded = detail::paddedCount (nn.size ());
        std::vector<float> x (padded, detail::kFarAway), y (padded, detail::kFarAway),
            z (padded, detail::kFarAway);
        std::vector<double> xd (padded, 0.0), yd (padded, 0.0), zd (padded, 0.0);
        std::vector<std::uint32_t> index (padded, 0), selected (padded, 0);
        for (std::size_t k = 0; k < nn.size (); ++k)
        {
          const PointT& q = (*input_)[nn[k]];
          x[k] = q.x;
          y[k] = q.y;
          z[k] = q.z;
          xd[k] = q.x;
          yd[k] = q.y;
          zd[k] = q.z;
          index[k] = static_cast<std::uint32_t> (nn[k]);
        }
        CandidateBlock block;
        block.x = x.data ();
        block.y = y.data ();
        block.z = z.data ();
        block.index = index.data ();
        if (with_doubles)
        {
          block.x_double = xd.data ();
          block.y_double = yd.data ();
          block.z_double = zd.data ();
        }
        block.selected = selected.data ();
        block.count = nn.size ();
        block.padded = padded;
        visit (static_cast<std::ptrdiff_t> (i), static_cast<const CandidateBlock*> (&block),
               scratch);
        continue;
      }
      std::uint32_t& id = block_of.insert (c);
      if (id == CellTable::kEmpty)
      {
        id = static_cast<std::uint32_t> (counts.size ());
        counts.push_back (0);
      }
      block_id[i] = id;
      ++counts[id];
    }
    blocks = counts.size ();
    block_begin.assign (blocks + 1, 0);
    for (std::size_t b = 0; b < blocks; ++b)
      block_begin[b + 1] = block_begin[b] + counts[b];
    block_slots.resize (block_begin[blocks]);
    for (std::size_t b = 0; b < blocks; ++b)
      counts[b] = block_begin[b];
    for (std::size_t i = 0; i < n; ++i)
      if (block_id[i] != CellTable::kEmpty)
        block_slots[counts[block_id[i]]++] = static_cast<std::uint32_t> (i);
  }

  const auto block_count = static_cast<std::ptrdiff_t> (blocks);

  // The table slots of the cells around a block's first query (27 when the cells are at least
  // the radius wide, else 125), prefetched while the block before it is processed: on a large
  // map (a table of many MB) a block's look-ups miss the caches, and their misses then overlap
  // with that work. A hint: it changes no result. The tolerance keeps a cell size equal to the
  // radius (up to rounding) at 27.
  const std::int32_t reach = inverse_cell_size_ * radius <= 1.0 + 1e-9 ? 1 : 2;
  const auto prefetchBlock = [&] (std::ptrdiff_t b)
  {
    float p[3];
    if (identity)
    {
      const Cell& cell = cell_records_[b];
      if (cell.count == 0)
        return;
      const Entry& e = entries_[cell.begin];
      p[0] = e.x;
      p[1] = e.y;
      p[2] = e.z;
    }
    else
    {
      const PointT& q = query_cloud[queries[block_slots[block_begin[b]]]];
      p[0] = q.x;
      p[1] = q.y;
      p[2] = q.z;
    }
    CellCoordinates c;
    if (!CellTable::cellOf (p[0], p[1], p[2], inverse_cell_size_, c))
      return;
    // Wrapping offsets: a cell at the edge of the 32-bit grid prefetches a harmless slot.
    const auto offset = [] (std::int32_t v, std::int32_t d)
    {
      return (static_cast<std::int32_t> (static_cast<std::uint32_t> (v) +
                                         static_cast<std::uint32_t> (d)));
    };
    for (std::int32_t dx = -reach; dx <= reach; ++dx)
      for (std::int32_t dy = -reach; dy <= reach; ++dy)
        for (std::int32_t dz = -reach; dz <= reach; ++dz)
          cells_.prefetch (CellCoordinates {offset (c.x, dx), offset (c.y, dy), offset (c.z, dz)});
  };

  bool out_of_memory = false;
#pragma omp parallel num_threads(threads)
  {
    // Per thread: the candidates of a block (structure of arrays, for the vectorised distance
    // loops, and as doubles for the masked sums), the gathered records, the selection and the
    // visitor's scratch.
    std::vector<float> cx, cy, cz;
    std::vector<double> cxd, cyd, czd;
    std::vector<Entry> gathered;
    std::vector<std::uint32_t> cidx, selected, slots;
    std::vector<const Cell*> cells;
    Scratch scratch;

#pragma omp for schedule(dynamic, 16)
    for (std::ptrdiff_t b = 0; b < block_count; ++b)
    {
      try
      {
        if (b + 1 < block_count)
          prefetchBlock (b + 1);
        // The block's query slots and bounding box.
        slots.clear ();
        if (identity)
        {
          const Cell& cell = cell_records_[b];
          for (std::uint32_t k = cell.begin; k < cell.begin + cell.count; ++k)
            slots.push_back (entries_[k].index);
        }
        else
          slots.assign (block_slots.begin () + block_begin[b],
                        block_slots.begin () + block_begin[b + 1]);
        if (slots.empty ())
          continue;
        double lo[3], hi[3];
        {
          const PointT& p = query_cloud[queries[slots[0]]];
          lo[0] = hi[0] = p.x;
          lo[1] = hi[1] = p.y;
          lo[2] = hi[2] = p.z;
        }
        for (const auto slot : slots)
        {
          const PointT& p = query_cloud[queries[slot]];
          lo[0] = std::min<double> (lo[0], p.x);
          hi[0] = std::max<double> (hi[0], p.x);
          lo[1] = std::min<double> (lo[1], p.y);
          hi[1] = std::max<double> (hi[1], p.y);
          lo[2] = std::min<double> (lo[2], p.z);
          hi[2] = std::max<double> (hi[2], p.z);
        }

        // Gather the candidates of every cell that the block's query balls touch: first the
        // cells, then one pass that copies their entries into the arrays.
        cells.clear ();
        CellRange range;
        const bool ranged = cellRange (lo, hi, radius, range);
        if (ranged)
          forEachCell (range, [&cells] (const Cell& cell) { cells.push_back (&cell); });
        else
          for (const auto& cell : cell_records_)
            cells.push_back (&cell);
        std::size_t in_cells = 0;
        for (const Cell* cell : cells)
          in_cells += cell->count;
        const std::size_t capacity = detail::paddedCount (in_cells);
        if (cx.size () < capacity)
        {
          cx.resize (capacity);
          cy.resize (capacity);
          cz.resize (capacity);
          cidx.resize (capacity);
          selected.resize (capacity);
        }
        std::size_t total = 0;
        {
          float* const wx = cx.data ();
          float* const wy = cy.data ();
          float* const wz = cz.data ();
          std::uint32_t* const wi = cidx.data ();
          // The cells' entries, one cell after the other; those the block's queries can reach;
          // then turned from (x, y, z, index) records into the four arrays, four at a time.
          if (gathered.size () < capacity)
            gathered.resize (capacity);
          for (const Cell* cell : cells)
          {
            std::memcpy (gathered.data () + total, entries_.data () + cell->begin,
                         cell->count * sizeof (Entry));
            total += cell->count;
          }
          total = keepReachable (lo, hi, radius, gathered.data (), total);
          std::size_t k = 0;
  #if defined(__SSE2__)
          static_assert (sizeof (Entry) == 4 * sizeof (float), "Entry is four 32-bit words");
          for (; k + 4 <= total; k += 4)
          {
            const float* const record = reinterpret_cast<const float*> (gathered.data () + k);
            __m128 r0 = _mm_loadu_ps (record), r1 = _mm_loadu_ps (record + 4);
            __m128 r2 = _mm_loadu_ps (record + 8), r3 = _mm_loadu_ps (record + 12);
            _MM_TRANSPOSE4_PS (r0, r1, r2, r3);
            _mm_storeu_ps (wx + k, r0);
            _mm_storeu_ps (wy + k, r1);
            _mm_storeu_ps (wz + k, r2);
            _mm_storeu_si128 (reinterpret_cast<__m128i*> (wi + k), _mm_castps_si128 (r3));
          }
  #endif
          for (; k < total; ++k)
          {
            const Entry& e = gathered[k];
            wx[k] = e.x;
            wy[k] = e.y;
            wz[k] = e.z;
            wi[k] = e.index;
          }
        }
        const std::size_t padded = detail::paddedCount (total);
        for (std::size_t k = total; k < padded; ++k)
        {
          cx[k] = detail::kFarAway;
          cy[k] = detail::kFarAway;
          cz[k] = detail::kFarAway;
          cidx[k] = 0;
        }
        if (with_doubles)
        {
          if (cxd.size () < padded)
          {
            cxd.resize (padded);
            cyd.resize (padded);
            czd.resize (padded);
          }
          // The sentinels convert to +inf, which sumNeighbours' mask (zero for them) clears.
          std::size_t k = 0;
  #if defined(__SSE2__)
          const auto widen = [] (const float* two)
          {
            return (_mm_cvtps_pd (_mm_castsi128_ps (
                _mm_loadl_epi64 (reinterpret_cast<const __m128i*> (two)))));
          };
          for (; k < padded; k += 2)
          {
            _mm_storeu_pd (cxd.data () + k, widen (cx.data () + k));
            _mm_storeu_pd (cyd.data () + k, widen (cy.data () + k));
            _mm_storeu_pd (czd.data () + k, widen (cz.data () + k));
          }
  #endif
          for (; k < padded; ++k)
          {
            cxd[k] = static_cast<double> (cx[k]);
            cyd[k] = static_cast<double> (cy[k]);
            czd[k] = static_cast<double> (cz[k]);
          }
        }
        const std::size_t m = total;
        // The exponent span of the candidates' coordinates: when it is small enough for a
        // query's neighbour count, that query's coordinate sums are exact (ExactSumCheck). An
        // axis on which the candidate cells keep away from 0 gets a bound from the cells' extent
        // (no pass over the candidates); otherwise the candidates' exponents are scanned.
        int exponent_span = 0;
        const std::int32_t range_lo[3] = {range.lo.x, range.lo.y, range.lo.z};
        const std::int32_t range_hi[3] = {range.hi.x, range.hi.y, range.hi.z};
        const float* const axes[3] = {cx.data (), cy.data (), cz.data ()};
        for (int axis = 0; axis < 3; ++axis)
        {
          const int bound = ranged ? exponentSpanBound (range_lo[axis], range_hi[axis]) : -1;
          if (bound >= 0)
          {
            exponent_span = std::max (exponent_span, bound);
            continue;
          }
          std::uint32_t max_bits = 0, min_bits = 0xffffffffu;
          const float* const values = axes[axis];
          std::size_t j = 0;
  #if defined(__SSE2__)
          {
            // |v| as floats orders as its bits; zeros take part in the minimum as +inf.
            const __m128 magnitude = _mm_castsi128_ps (_mm_set1_epi32 (0x7fffffff));
            const __m128 infinity = _mm_set1_ps (detail::kFarAway);
            __m128 largest = _mm_setzero_ps (), smallest = infinity;
            for (; j + 4 <= m; j += 4)
            {
              const __m128 v = _mm_and_ps (_mm_loadu_ps (values + j), magnitude);
              const __m128 zero = _mm_cmpeq_ps (v, _mm_setzero_ps ());
              largest = _mm_max_ps (largest, v);
              smallest = _mm_min_ps (smallest, _mm_or_ps (_mm_andnot_ps (zero, v),
                                                          _mm_and_ps (zero, infinity)));
            }
            float lanes_max[4], lanes_min[4];
            _mm_storeu_ps (lanes_max, largest);
            _mm_storeu_ps (lanes_min, smallest);
            for (int lane = 0; lane < 4; ++lane)
            {
              std::uint32_t hi_bits, lo_bits;
              std::memcpy (&hi_bits, lanes_max + lane, sizeof (hi_bits));
              std::memcpy (&lo_bits, lanes_min + lane, sizeof (lo_bits));
              max_bits = std::max (max_bits, hi_bits);
              // +inf (0x7f800000) stands for "no non-zero value" in this lane.
              min_bits = std::min (min_bits, lo_bits == 0x7f800000u ? 0xffffffffu : lo_bits);
            }
          }
  #endif
          for (; j < m; ++j)
          {
            std::uint32_t bits;
            std::memcpy (&bits, values + j, sizeof (bits));
            bits &= 0x7fffffffu;
            max_bits = std::max (max_bits, bits);
            min_bits = std::min (min_bits, bits == 0 ? 0xffffffffu : bits);
          }
          if (max_bits != 0)
            exponent_span = std::max (exponent_span,
                                      static_cast<int> (std::max (max_bits >> 23, 1u)) -
                                          static_cast<int> (std::max (min_bits >> 23, 1u)));
        }

        CandidateBlock block;
        block.x = cx.data ();
        block.y = cy.data ();
        block.z = cz.data ();
        block.index = cidx.data ();
        if (with_doubles)
        {
          block.x_double = cxd.data ();
          block.y_double = cyd.data ();
          block.z_double = czd.data ();
        }
        block.selected = selected.data ();
        block.count = m;
        block.padded = padded;
        block.exponent_span = exponent_span;
        for (const auto slot : slots)
          visit (static_cast<std::ptrdiff_t> (slot), static_cast<const CandidateBlock*> (&block),
                 scratch);
      }
      catch (const std::bad_alloc&)
      {
        // An exception must not leave the OpenMP region: mark it, rethrow after the region.
#pragma omp atomic write
        out_of_memory = true;
      }
    }
  }
  if (out_of_memory)
    throw std::bad_alloc ();
}


template <typename PointT> std::size_t
pcl_frontier::search::CellHash<PointT>::selectNeighbours (const CandidateBlock& block, float qx,
                                                          float qy, float qz, float sqr_radius)
{
  // FLANN's L2_Simple distance, term by term: (dx^2 + dy^2) + dz^2 in float, the same IEEE
  // operations in the SSE2 lanes as in the scalar loop, so the same bits. Every candidate number
  // is written and the count advanced by the test's outcome: no branch on the data.
  const float* const px = block.x;
  const float* const py = block.y;
  const float* const pz = block.z;
  std::uint32_t* const ps = block.selected;
  std::size_t count = 0;
#if defined(__SSE2__)
  const __m128 qx4 = _mm_set1_ps (qx), qy4 = _mm_set1_ps (qy), qz4 = _mm_set1_ps (qz);
  const __m128 r4 = _mm_set1_ps (sqr_radius);
  const std::size_t lanes_end = detail::sse2Count (block.count);
  for (std::size_t j = 0; j < lanes_end; j += 4)
  {
    const __m128 dx = _mm_sub_ps (qx4, _mm_loadu_ps (px + j));
    const __m128 dy = _mm_sub_ps (qy4, _mm_loadu_ps (py + j));
    const __m128 dz = _mm_sub_ps (qz4, _mm_loadu_ps (pz + j));
    const __m128 d = _mm_add_ps (_mm_add_ps (_mm_mul_ps (dx, dx), _mm_mul_ps (dy, dy)),
                                 _mm_mul_ps (dz, dz));
    const unsigned mask = static_cast<unsigned> (_mm_movemask_ps (_mm_cmplt_ps (d, r4)));
    const auto base = static_cast<std::uint32_t> (j);
    ps[count] = base;
    count += mask & 1u;
    ps[count] = base + 1;
    count += (mask >> 1) & 1u;
    ps[count] = base + 2;
    count += (mask >> 2) & 1u;
    ps[count] = base + 3;
    count += (mask >> 3) & 1u;
  }
#else
  for (std::size_t j = 0; j < block.padded; ++j)
  {
    const float dx = qx - px[j], dy = qy - py[j], dz = qz - pz[j];
    const float d = dx * dx + dy * dy + dz * dz;
    ps[count] = static_cast<std::uint32_t> (j);
    count += d < sqr_radius ? 1 : 0;
  }
#endif
  return (count);
}

template <typename PointT> std::size_t
pcl_frontier::search::CellHash<PointT>::sumNeighbours (const CandidateBlock& block, float qx,
                                                       float qy, float qz, float sqr_radius,
                                                       double sums[3])
{
  // The same distance test as selectNeighbours(); each candidate's double coordinates are
  // added under the test's mask (a rejected one adds +0). The partial sums of the lanes are
  // exact whenever the whole sum is (ExactSumCheck bounds every partial sum of a subset too), and
  // adding +0 to an exact sum changes no bit (a sum that starts at +0 never becomes -0).
  const float* const px = block.x;
  const float* const py = block.y;
  const float* const pz = block.z;
  const double* const xd = block.x_double;
  const double* const yd = block.y_double;
  const double* const zd = block.z_double;
#if defined(__SSE2__)
  const __m128 qx4 = _mm_set1_ps (qx), qy4 = _mm_set1_ps (qy), qz4 = _mm_set1_ps (qz);
  const __m128 r4 = _mm_set1_ps (sqr_radius);
  __m128d sx01 = _mm_setzero_pd (), sx23 = _mm_setzero_pd ();
  __m128d sy01 = _mm_setzero_pd (), sy23 = _mm_setzero_pd ();
  __m128d sz01 = _mm_setzero_pd (), sz23 = _mm_setzero_pd ();
  __m128i counts = _mm_setzero_si128 ();
  const std::size_t lanes_end = detail::sse2Count (block.count);
  for (std::size_t j = 0; j < lanes_end; j += 4)
  {
    const __m128 dx = _mm_sub_ps (qx4, _mm_loadu_ps (px + j));
    const __m128 dy = _mm_sub_ps (qy4, _mm_loadu_ps (py + j));
    const __m128 dz = _mm_sub_ps (qz4, _mm_loadu_ps (pz + j));
    const __m128 d = _mm_add_ps (_mm_add_ps (_mm_mul_ps (dx, dx), _mm_mul_ps (dy, dy)),
                                 _mm_mul_ps (dz, dz));
    const __m128 in = _mm_cmplt_ps (d, r4);
    counts = _mm_sub_epi32 (counts, _mm_castps_si128 (in));   // -(-1) per lane inside
    const __m128d in01 = _mm_castps_pd (_mm_unpacklo_ps (in, in));
    const __m128d in23 = _mm_castps_pd (_mm_unpackhi_ps (in, in));
    sx01 = _mm_add_pd (sx01, _mm_and_pd (in01, _mm_loadu_pd (xd + j)));
    sx23 = _mm_add_pd (sx23, _mm_and_pd (in23, _mm_loadu_pd (xd + j + 2)));
    sy01 = _mm_add_pd (sy01, _mm_and_pd (in01, _mm_loadu_pd (yd + j)));
    sy23 = _mm_add_pd (sy23, _mm_and_pd (in23, _mm_loadu_pd (yd + j + 2)));
    sz01 = _mm_add_pd (sz01, _mm_and_pd (in01, _mm_loadu_pd (zd + j)));
    sz23 = _mm_add_pd (sz23, _mm_and_pd (in23, _mm_loadu_pd (zd + j + 2)));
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
#else
  double sx = 0.0, sy = 0.0, sz = 0.0;
  std::size_t count = 0;
  for (std::size_t j = 0; j < block.padded; ++j)
  {
    const float dx = qx - px[j], dy = qy - py[j], dz = qz - pz[j];
    const float d = dx * dx + dy * dy + dz * dz;
    if (d < sqr_radius)
    {
      sx += xd[j];
      sy += yd[j];
      sz += zd[j];
      ++count;
    }
  }
  sums[0] = sx;
  sums[1] = sy;
  sums[2] = sz;
  return (count);
#endif
}

template <typename PointT> template <typename Scratch, typename Visitor> void
pcl_frontier::search::CellHash<PointT>::forEachNeighbourList (const PointCloud& query_cloud,
                                                              const pcl::Indices& queries,
                                                              double radius, unsigned int threads,
                                                              Visitor&& visit) const
{
  const float sqr_radius = static_cast<float> (radius * radius);
  forEachQueryInBlocks<Scratch> (query_cloud, queries, radius, threads, false,
      [&] (std::ptrdiff_t i, const CandidateBlock* block, Scratch& scratch)
  {
    if (!block)
    {
      visit (i, static_cast<NeighbourList*> (nullptr), scratch);
      return;
    }
    const PointT& query = query_cloud[queries[i]];
    const std::size_t count = selectNeighbours (*block, query.x, query.y, query.z, sqr_radius);
    NeighbourList list {block->x, block->y, block->z, block->index, block->selected, count,
                        block->exponent_span};
    visit (i, &list, scratch);
  });
}

template <typename PointT> template <typename Visitor> void
pcl_frontier::search::CellHash<PointT>::forEachNeighbourhood (const PointCloud& query_cloud,
                                                              const pcl::Indices& queries,
                                                              double radius, bool with_covariance,
                                                              unsigned int threads,
                                                              Visitor&& visit) const
{
  struct Scratch
  {
    pcl::PointCloud<PointT> neighbours;
    pcl::Indices ordinal;
  };
  const float sqr_radius = static_cast<float> (radius * radius);
#ifdef PCL_FRONTIER_AVX2_KERNEL
  const bool avx2 = getSimdLevel () == SimdLevel::avx2;
#endif
  // The statistics of one query's neighbours block->selected[0, count), in the canonical order
  // (neighbour_order.h): by index unless the order provably does not matter.
  const auto statistics = [&] (std::ptrdiff_t i, const CandidateBlock& block, std::size_t count,
                               Scratch& scratch)
  {
    std::uint32_t* const ps = block.selected;
    bool sort = with_covariance;
    if (!sort && !ExactSumCheck::exactForSpan (block.exponent_span, count))
    {
      ExactSumCheck check;
      for (std::size_t k = 0; k < count; ++k)
        check.add (block.x[ps[k]], block.y[ps[k]], block.z[ps[k]]);
      sort = !check.exact (count);
    }
    if (sort)
    {
      const std::uint32_t* const index = block.index;
      std::sort (ps, ps + count,
                 [index] (std::uint32_t a, std::uint32_t b) { return (index[a] < index[b]); });
    }
    NeighbourhoodStatistics stats;
    if (!with_covariance)
    {
      // The mean alone: summed straight from the candidate arrays, no copy.
      computeNeighbourhoodMean (block.x, block.y, block.z, ps, count, query_cloud[queries[i]],
                                stats);
      visit (i, &stats);
      return;
    }
    scratch.neighbours.resize (count);
    for (std::size_t k = 0; k < count; ++k)
    {
      PointT& p = scratch.neighbours[k];
      p.x = block.x[ps[k]];
      p.y = block.y[ps[k]];
      p.z = block.z[ps[k]];
    }
    pcl::Indices& ordinal = scratch.ordinal;
    if (ordinal.size () != count)
    {
      const std::size_t old = ordinal.size ();
      ordinal.resize (count);
      if (count > old)
        std::iota (ordinal.begin () + old, ordinal.end (), static_cast<pcl::index_t> (old));
    }
    computeNeighbourhoodStatistics (scratch.neighbours, ordinal, query_cloud[queries[i]],
                                    with_covariance, stats);
    visit (i, &stats);
  };

  forEachQueryInBlocks<Scratch> (query_cloud, queries, radius, threads, !with_covariance,
      [&] (std::ptrdiff_t i, const CandidateBlock* block, Scratch& scratch)
  {
    if (!block)
    {
      visit (i, static_cast<NeighbourhoodStatistics*> (nullptr));
      return;
    }
    const PointT& query = query_cloud[queries[i]];
    if (!with_covariance)
    {
      // The mean alone, fused into the distance loop: when the block's exponent span proves the
      // sums exact for this count, they are the bits of the canonical order without selecting
      // (or ordering) a single neighbour.
      double sums[3];
#ifdef PCL_FRONTIER_AVX2_KERNEL
      const std::size_t count =
          avx2 ? detail::sumWithinRadiusAvx2 (block->x, block->y, block->z, block->x_double,
                                              block->y_double, block->z_double, block->padded,
                                              query.x, query.y, query.z, sqr_radius, sums)
               : sumNeighbours (*block, query.x, query.y, query.z, sqr_radius, sums);
#else
      const std::size_t count =
          sumNeighbours (*block, query.x, query.y, query.z, sqr_radius, sums);
#endif
      if (count == 0)
      {
        visit (i, static_cast<NeighbourhoodStatistics*> (nullptr));
        return;
      }
      if (ExactSumCheck::exactForSpan (block->exponent_span, count))
      {
        NeighbourhoodStatistics stats;
        setNeighbourhoodMean (sums[0], sums[1], sums[2], static_cast<std::uint32_t> (count),
                              query, stats);
        visit (i, &stats);
        return;
      }
    }
    const std::size_t count = selectNeighbours (*block, query.x, query.y, query.z, sqr_radius);
    if (count == 0)
    {
      visit (i, static_cast<NeighbourhoodStatistics*> (nullptr));
      return;
    }
    statistics (i, *block, count, scratch);
  });
}

template <typename PointT> std::size_t
pcl_frontier::search::CellHash<PointT>::keepReachable (const double lo[3], const double hi[3],
                                                       double radius, Entry* entries,
                                                       std::size_t count)
{
  // The squared distance from a candidate to the box, in float: each term is rounded at most
  // three times (a few 1e-7 relative, or towards 0 on underflow), as is the query distance test;
  // a relative margin of 1e-5 on the radius therefore keeps every candidate that any query in
  // the box can select. The box is that of float query coordinates, so its float bounds are exact.
  const float reach = static_cast<float> (radius * (1.0 + 1e-5));
  const float reach_sqr = reach * reach;
  const float box[6] = {static_cast<float> (lo[0]), static_cast<float> (lo[1]),
                        static_cast<float> (lo[2]), static_cast<float> (hi[0]),
                        static_cast<float> (hi[1]), static_cast<float> (hi[2])};
  // In place: every record is read before anything is written at or after its position.
  std::size_t kept = 0;
  std::size_t j = 0;
#if defined(__SSE2__)
  const __m128 lx = _mm_set1_ps (box[0]), ly = _mm_set1_ps (box[1]), lz = _mm_set1_ps (box[2]);
  const __m128 hx = _mm_set1_ps (box[3]), hy = _mm_set1_ps (box[4]), hz = _mm_set1_ps (box[5]);
  const __m128 zero = _mm_setzero_ps (), r4 = _mm_set1_ps (reach_sqr);
  for (; j + 4 <= count; j += 4)
  {
    float* const record = reinterpret_cast<float*> (entries + j);
    const __m128 e0 = _mm_loadu_ps (record), e1 = _mm_loadu_ps (record + 4);
    const __m128 e2 = _mm_loadu_ps (record + 8), e3 = _mm_loadu_ps (record + 12);
    __m128 px = e0, py = e1, pz = e2, pi = e3;
    _MM_TRANSPOSE4_PS (px, py, pz, pi);
    const __m128 gx = _mm_max_ps (_mm_max_ps (_mm_sub_ps (lx, px), _mm_sub_ps (px, hx)), zero);
    const __m128 gy = _mm_max_ps (_mm_max_ps (_mm_sub_ps (ly, py), _mm_sub_ps (py, hy)), zero);
    const __m128 gz = _mm_max_ps (_mm_max_ps (_mm_sub_ps (lz, pz), _mm_sub_ps (pz, hz)), zero);
    const __m128 d = _mm_add_ps (_mm_add_ps (_mm_mul_ps (gx, gx), _mm_mul_ps (gy, gy)),
                                 _mm_mul_ps (gz, gz));
    const unsigned mask = static_cast<unsigned> (_mm_movemask_ps (_mm_cmple_ps (d, r4)));
    float* const out = reinterpret_cast<float*> (entries);
    _mm_storeu_ps (out + 4 * kept, e0);
    kept += mask & 1u;
    _mm_storeu_ps (out + 4 * kept, e1);
    kept += (mask >> 1) & 1u;
    _mm_storeu_ps (out + 4 * kept, e2);
    kept += (mask >> 2) & 1u;
    _mm_storeu_ps (out + 4 * kept, e3);
    kept += (mask >> 3) & 1u;
  }
#endif
  for (; j < count; ++j)
  {
    const Entry e = entries[j];
    const float gx = std::max (std::max (box[0] - e.x, e.x - box[3]), 0.0f);
    const float gy = std::max (std::max (box[1] - e.y, e.y - box[4]), 0.0f);
    const float gz = std::max (std::max (box[2] - e.z, e.z - box[5]), 0.0f);
    entries[kept] = e;
    kept += gx * gx + gy * gy + gz * gz <= reach_sqr ? 1 : 0;
  }
  return (kept);
}
