/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file cell_hash_block.hpp
 *  \brief The block path of search::CellHash behind forEachNeighbourList and
 *  forEachNeighbourhood: detail::CellIndex's block traversal and the visitors of its queries.
 *  Included by impl/cell_hash.hpp (compiled into the library, or with PCL_NO_PRECOMPILE).
 *
 *  The block path gives every query the neighbour set of KdTreeFLANN and, through the canonical
 *  order, the same bits; these invariants make it so (and the tests that guard each):
 *  1. The distance test is FLANN's L2_Simple in float, (dx^2 + dy^2) + dz^2 < (float) r^2,
 *     strict, with the same IEEE operations in every SSE2/AVX2/AVX-512F lane as in the scalar
 *     reference (detail/distance_test.h; no FMA contraction in the AVX2 and AVX-512F kernels).
 *     Simd.SelectAndSumKernelsMatchTheScalarReference, Simd.Avx2KernelCountsAndSumsTheCandidatesOfTheScalarTest,
 *     CellHash.RadiusSearchMatchesKdTreeOnRandomClouds.
 *  2. No neighbour is dropped before the test: the cell range (cellRange) and the box test
 *     (detail::keepReachable) widen the radius by a relative 1e-5, more than the float rounding
 *     of any distance; padding candidates lie at +infinity and are never selected.
 *     Simd.BoxTestKeepsEveryNeighbourOfTheBox, CellHash.RadiusSearchMatchesKdTreeOnCellBorders,
 *     CellHash.RadiusSearchMatchesKdTreeOnShapes.
 *  3. The statistics are accumulated in the canonical order of common/neighbour_order.h: by
 *     index with the covariance, or whenever ExactSumCheck cannot prove the mean's sums exact.
 *     NeighbourOrder.ExactSumCheck, CellHash.FrontierDetectionNearTheOriginUsesTheSortedOrder,
 *     CellHash.MeanVectorEstimationIdenticalToKdTree.
 *  4. The mean's masked sums (any lane order) are used only when the block's exponent span
 *     proves them exact for the query's count (detail/exponent_span.h); otherwise the
 *     neighbours are selected and summed in the canonical order.
 *     Simd.ExponentScanMatchesTheScalarReference, Simd.BlockWisePathIdenticalAtEveryLevel
 *     (at 1000 m and near the origin, at both SIMD levels).
 *  5. Each query is visited once, from one thread, with results written to its own slot, so
 *     every thread count gives the same output.
 *     CellHash.FrontierDetectionIdenticalToKdTreeForEveryFilterAndThreadCount.
 *  6. std::bad_alloc inside the OpenMP region is caught there and thrown after it.
 *     OutOfMemory.CellHashBlockPathInsideTheParallelRegion.
 *  7. Queries beyond the 32-bit cell grid get the neighbours of radiusSearch as a block of
 *     their own. LargeCoordinates.SameFrontiersAndScoresAtOneHundredKilometres.
 */
#pragma once

#include <pcl_frontier/common/neighbour_order.h>
#include <pcl_frontier/search/cell_hash.h>
#include <pcl_frontier/search/detail/distance_test.h>
#include <pcl_frontier/search/detail/exponent_span.h>
#include <pcl_frontier/search/detail/gather.h>
#include <pcl_frontier/search/simd.h>

#include <pcl/common/point_tests.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <new>
#include <numeric>
#include <utility>

namespace pcl_frontier
{
  namespace search
  {
    namespace detail
    {
      /** \brief What one thread of the block traversal reuses from block to block. */
      struct BlockWorkspace
      {
          /** \brief The block's queries: their coordinates, and their slots as the index. */
          std::vector<CellEntry> queries;
          /** \brief The cells that the block's query balls touch. */
          std::vector<const CellRecord*> cells;
          /** \brief Their records, then those within reach of the block. */
          std::vector<CellEntry> gathered;
          /** \brief The block's candidate arrays. */
          CandidateBuffer candidates;
      };

      /** \brief The visitor of one thread of forEachNeighbourList(): selects each query's
        * neighbours among its block's candidates and hands them to the caller's visitor. */
      template <typename PointT, typename List>
      class NeighbourListSelection
      {
        public:
          NeighbourListSelection (const pcl::PointCloud<PointT>& query_cloud,
                                  const pcl::Indices& queries, float sqr_radius,
                                  std::unique_ptr<NeighbourListVisitor<List> > visitor)
            : query_cloud_ (query_cloud), queries_ (queries), sqr_radius_ (sqr_radius),
              visitor_ (std::move (visitor))
          {
          }

          void
          operator() (std::ptrdiff_t i, const CandidateBlock* block)
          {
            if (!block)
            {
              visitor_->visit (i, nullptr);
              return;
            }
            const PointT& query = query_cloud_[queries_[i]];
            const std::size_t count =
              selectWithinRadius (block->x, block->y, block->z, block->count, query.x, query.y,
                                  query.z, sqr_radius_, block->selected);
            List list{block->x,
                      block->y,
                      block->z,
                      block->index,
                      block->selected,
                      count,
                      block->exponent_span};
            visitor_->visit (i, &list);
          }

          /** \brief Every query of a block (coordinates and slot) against its candidates. */
          void
          visitBlock (const std::vector<CellEntry>& block_queries, const CandidateBlock& block)
          {
            for (const CellEntry& q : block_queries)
            {
              const std::size_t count = selectWithinRadius (
                block.x, block.y, block.z, block.count, q.x, q.y, q.z, sqr_radius_, block.selected);
              List list{
                block.x, block.y, block.z, block.index, block.selected, count, block.exponent_span};
              visitor_->visit (static_cast<std::ptrdiff_t> (q.index), &list);
            }
          }

        private:
          const pcl::PointCloud<PointT>& query_cloud_;
          const pcl::Indices& queries_;
          float sqr_radius_;
          std::unique_ptr<NeighbourListVisitor<List> > visitor_;
      };

      /** \brief The visitor of one thread of forEachNeighbourhood(): the NeighbourhoodStatistics
        * of each query's neighbours among its block's candidates, in the canonical order. */
      template <typename PointT>
      class NeighbourhoodStatisticsOfBlocks
      {
        public:
          NeighbourhoodStatisticsOfBlocks (const pcl::PointCloud<PointT>& query_cloud,
                                           const pcl::Indices& queries, double radius,
                                           bool with_covariance, SimdLevel level,
                                           const NeighbourhoodVisitor& visit)
            : query_cloud_ (query_cloud), queries_ (queries),
              sqr_radius_ (static_cast<float> (radius * radius)),
              with_covariance_ (with_covariance), level_ (level), visit_ (visit)
          {
          }

          void
          operator() (std::ptrdiff_t i, const CandidateBlock* block)
          {
            if (!block)
            {
              visit_ (i, nullptr);
              return;
            }
            const PointT& query = query_cloud_[queries_[i]];
            if (!with_covariance_ && visitExactMean (i, *block, query))
              return;
            const std::size_t count =
              selectWithinRadius (block->x, block->y, block->z, block->count, query.x, query.y,
                                  query.z, sqr_radius_, block->selected);
            if (count == 0)
            {
              visit_ (i, nullptr);
              return;
            }
            visitStatistics (i, *block, count);
          }

          /** \brief Every query of a block (coordinates and slot) against its candidates. Without
            * the covariance, first every query's masked sums, then the decisions: the visitor's
            * long chains of divisions and roots, one per query, then do not wait on the
            * distance loops between them. */
          void
          visitBlock (const std::vector<CellEntry>& block_queries, const CandidateBlock& block)
          {
            if (with_covariance_)
            {
              for (const CellEntry& q : block_queries)
                (*this) (static_cast<std::ptrdiff_t> (q.index), &block);
              return;
            }
            const std::size_t n = block_queries.size ();
            counts_.resize (n);
            sums_.resize (3 * n);
            for (std::size_t k = 0; k < n; ++k)
            {
              const CellEntry& q = block_queries[k];
              counts_[k] =
                sumWithinRadius (block, q.x, q.y, q.z, sqr_radius_, level_, &sums_[3 * k]);
            }
            for (std::size_t k = 0; k < n; ++k)
            {
              const CellEntry& q = block_queries[k];
              const auto i = static_cast<std::ptrdiff_t> (q.index);
              const std::size_t count = counts_[k];
              if (count == 0)
                visit_ (i, nullptr);
              else if (ExactSumCheck::exactForSpan (block.exponent_span, count))
              {
                NeighbourhoodStatistics stats;
                setNeighbourhoodMean (sums_[3 * k], sums_[3 * k + 1], sums_[3 * k + 2],
                                      static_cast<std::uint32_t> (count), q, stats);
                visit_ (i, &stats);
              }
              else
                visitSelected (i, block, q);
            }
          }

        private:
          /** \brief Query i (at q) by its selected neighbours: the path when the masked sums are
            * not provably exact. */
          void
          visitSelected (std::ptrdiff_t i, const CandidateBlock& block, const CellEntry& q)
          {
            const std::size_t count = selectWithinRadius (
              block.x, block.y, block.z, block.count, q.x, q.y, q.z, sqr_radius_, block.selected);
            if (count == 0)
              visit_ (i, nullptr);
            else
              visitStatistics (i, block, count);
          }

          /** \brief The mean alone, fused into the distance loop: when the block's exponent span
            * proves the sums exact for this count, they are the bits of the canonical order
            * without selecting (or ordering) a single neighbour. Whether query i was visited. */
          bool
          visitExactMean (std::ptrdiff_t i, const CandidateBlock& block, const PointT& query)
          {
            double sums[3];
            const std::size_t count =
              sumWithinRadius (block, query.x, query.y, query.z, sqr_radius_, level_, sums);
            if (count == 0)
            {
              visit_ (i, nullptr);
              return (true);
            }
            if (!ExactSumCheck::exactForSpan (block.exponent_span, count))
              return (false);
            NeighbourhoodStatistics stats;
            setNeighbourhoodMean (sums[0], sums[1], sums[2], static_cast<std::uint32_t> (count),
                                  query, stats);
            visit_ (i, &stats);
            return (true);
          }

          /** \brief The statistics of query i's neighbours block.selected[0, count), in the
            * canonical order (neighbour_order.h): by index unless the order provably does not
            * matter. */
          void
          visitStatistics (std::ptrdiff_t i, const CandidateBlock& block, std::size_t count)
          {
            std::uint32_t* const ps = block.selected;
            bool sort = with_covariance_;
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
                         [index] (std::uint32_t a, std::uint32_t b)
                         {
                           return (index[a] < index[b]);
                         });
            }
            NeighbourhoodStatistics stats;
            const PointT& query = query_cloud_[queries_[i]];
            if (!with_covariance_)
            {
              // The mean alone: summed straight from the candidate arrays, no copy.
              computeNeighbourhoodMean (block.x, block.y, block.z, ps, count, query, stats);
              visit_ (i, &stats);
              return;
            }
            copyNeighbours (block, count);
            computeNeighbourhoodStatistics (neighbours_, ordinal_, query, with_covariance_, stats);
            visit_ (i, &stats);
          }

          /** \brief The neighbours block.selected[0, count) into neighbours_, with ordinal_ their
            * numbers 0 .. count - 1. */
          void
          copyNeighbours (const CandidateBlock& block, std::size_t count)
          {
            const std::uint32_t* const ps = block.selected;
            neighbours_.resize (count);
            for (std::size_t k = 0; k < count; ++k)
            {
              PointT& p = neighbours_[k];
              p.x = block.x[ps[k]];
              p.y = block.y[ps[k]];
              p.z = block.z[ps[k]];
            }
            if (ordinal_.size () != count)
            {
              const std::size_t old = ordinal_.size ();
              ordinal_.resize (count);
              if (count > old)
                std::iota (ordinal_.begin () + old, ordinal_.end (),
                           static_cast<pcl::index_t> (old));
            }
          }

          const pcl::PointCloud<PointT>& query_cloud_;
          const pcl::Indices& queries_;
          float sqr_radius_;
          bool with_covariance_;
          SimdLevel level_;
          const NeighbourhoodVisitor& visit_;
          /** \brief The neighbours' coordinates and their ordinals, for the covariance. */
          pcl::PointCloud<PointT> neighbours_;
          pcl::Indices ordinal_;
          /** \brief A block's neighbour counts and masked sums (x, y, z a query). */
          std::vector<std::size_t> counts_;
          std::vector<double> sums_;
      };
    } // namespace detail
  }   // namespace search
} // namespace pcl_frontier

template <typename PointT>
void
pcl_frontier::search::CellHash<PointT>::visitNeighbourLists (
  const PointCloud& query_cloud, const pcl::Indices& queries, double radius, unsigned int threads,
  const detail::NeighbourListVisitors<NeighbourList>& make) const
{
  const float sqr_radius = static_cast<float> (radius * radius);
  forEachQueryInBlocks (query_cloud, queries, radius, threads, false,
                        [&] ()
                        {
                          return (detail::NeighbourListSelection<PointT, NeighbourList> (
                            query_cloud, queries, sqr_radius, make ()));
                        });
}

template <typename PointT>
void
pcl_frontier::search::CellHash<PointT>::visitStatistics (const PointCloud& query_cloud,
                                                         const pcl::Indices& queries, double radius,
                                                         bool with_covariance, unsigned int threads,
                                                         const NeighbourhoodVisitor& visit) const
{
  const SimdLevel level = getSimdLevel ();
  forEachQueryInBlocks (query_cloud, queries, radius, threads, !with_covariance,
                        [&] ()
                        {
                          return (detail::NeighbourhoodStatisticsOfBlocks<PointT> (
                            query_cloud, queries, radius, with_covariance, level, visit));
                        });
}

template <typename PointT>
template <typename MakeVisitor>
void
pcl_frontier::search::CellHash<PointT>::forEachQueryInBlocks (const PointCloud& query_cloud,
                                                              const pcl::Indices& queries,
                                                              double radius, unsigned int threads,
                                                              bool with_doubles,
                                                              const MakeVisitor& make) const
{
  if (queries.empty ())
    return;
  // The blocks are the cells of an index of about kBlockCellSizeInRadii radii: this one when
  // its cells are near that size, else its grid for this radius.
  const bool usable = radius > 0.0 && std::isfinite (radius);
  if (!usable)
    ensureIndex (kDefaultCellSize);
  const detail::CellIndex<PointT>& index = usable ? blockingIndex (radius) : index_;
  // A query beyond the grid gets the neighbours of radiusSearch: sorted as this search sorts
  // them when the blocks are its own cells.
  const bool sorted = &index == &index_ && sorted_results_;
  index.forEachQueryInBlocks (query_cloud, queries, radius, threads, with_doubles, sorted, make);
}

template <typename PointT>
template <typename F>
void
pcl_frontier::search::detail::CellIndex<PointT>::forEachCell (const CellRange& range, F&& f) const
{
  const std::int64_t nx = static_cast<std::int64_t> (range.hi.x) - range.lo.x + 1;
  const std::int64_t ny = static_cast<std::int64_t> (range.hi.y) - range.lo.y + 1;
  const std::int64_t nz = static_cast<std::int64_t> (range.hi.z) - range.lo.z + 1;
  if (nx <= 0 || ny <= 0 || nz <= 0)
    return;
  if (nx * ny * nz > static_cast<std::int64_t> (cell_records_.size ()))
  {
    cells_.forEach (
      [&] (const CellCoordinates& c, std::uint32_t id)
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

template <typename PointT>
template <typename MakeVisitor>
void
pcl_frontier::search::detail::CellIndex<PointT>::forEachQueryInBlocks (
  const PointCloud& query_cloud, const pcl::Indices& queries, double radius, unsigned int threads,
  bool with_doubles, bool sorted, const MakeVisitor& make) const
{
  const std::size_t n = queries.size ();
  if (n == 0)
    return;
  if (indexed_ == 0 || !(radius >= 0.0))
  {
    auto visitor = make ();
    for (std::size_t i = 0; i < n; ++i)
      visitor (static_cast<std::ptrdiff_t> (i), static_cast<const CandidateBlock*> (nullptr));
    return;
  }
  QueryBlocks blocks;
  groupQueries (query_cloud, queries, radius, with_doubles, sorted, make, blocks);
  const auto block_count = static_cast<std::ptrdiff_t> (blocks.count);
  // The cells around a block: 27 when they are at least the radius wide, else 125 (the
  // tolerance keeps a cell size equal to the radius up to rounding at 27).
  const std::int32_t reach = inverse_cell_size_ * radius <= 1.0 + 1e-9 ? 1 : 2;

  bool out_of_memory = false;
#pragma omp parallel num_threads(threads)
  {
    BlockWorkspace workspace;
    auto visitor = make ();
#pragma omp for schedule(dynamic, 16)
    for (std::ptrdiff_t b = 0; b < block_count; ++b)
    {
      try
      {
        if (b + 1 < block_count)
          prefetchBlock (query_cloud, queries, blocks, b + 1, reach);
        blockQueries (query_cloud, queries, blocks, b, workspace.queries);
        if (workspace.queries.empty ())
          continue;
        double lo[3], hi[3];
        queryBox (workspace.queries, lo, hi);
        const CandidateBlock block = gatherCandidates (lo, hi, radius, with_doubles, workspace);
        visitor.visitBlock (workspace.queries, block);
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

template <typename PointT>
template <typename MakeVisitor>
void
pcl_frontier::search::detail::CellIndex<PointT>::groupQueries (const PointCloud& query_cloud,
                                                               const pcl::Indices& queries,
                                                               double radius, bool with_doubles,
                                                               bool sorted, const MakeVisitor& make,
                                                               QueryBlocks& blocks) const
{
  const std::size_t n = queries.size ();
  auto visitAlone = make ();
  blocks.identity = queriesAreTheIndexedInput (query_cloud, queries);
  if (blocks.identity)
  {
    // The cells themselves are the blocks (entry.index is the query's slot). When every point
    // is indexed, none is non-finite.
    blocks.count = cell_records_.size ();
    for (std::size_t i = 0; indexed_ != n && i < n; ++i)
      if (!pcl::isXYZFinite (query_cloud[i]))
        visitAlone (static_cast<std::ptrdiff_t> (i), static_cast<const CandidateBlock*> (nullptr));
    return;
  }
  CellTable block_of;
  block_of.reserve (n / 4 + 16);
  std::vector<std::uint32_t> block_id (n, CellTable::kEmpty);
  std::vector<std::uint32_t> counts;
  CandidateBuffer alone;
  for (std::size_t i = 0; i < n; ++i)
  {
    const PointT& p = query_cloud[queries[i]];
    CellCoordinates c;
    if (!pcl::isXYZFinite (p))
      visitAlone (static_cast<std::ptrdiff_t> (i), static_cast<const CandidateBlock*> (nullptr));
    else if (!CellTable::cellOf (p.x, p.y, p.z, inverse_cell_size_, c))
    {
      const CandidateBlock block = outOfGridBlock (p, radius, with_doubles, sorted, alone);
      visitAlone (static_cast<std::ptrdiff_t> (i), &block);
    }
    else
    {
      std::uint32_t& id = block_of.insert (c);
      if (id == CellTable::kEmpty)
      {
        id = static_cast<std::uint32_t> (counts.size ());
        counts.push_back (0);
      }
      block_id[i] = id;
      ++counts[id];
    }
  }
  // Counting sort of the query slots by block.
  blocks.count = counts.size ();
  blocks.begin.assign (blocks.count + 1, 0);
  for (std::size_t b = 0; b < blocks.count; ++b)
    blocks.begin[b + 1] = blocks.begin[b] + counts[b];
  blocks.slots.resize (blocks.begin[blocks.count]);
  for (std::size_t b = 0; b < blocks.count; ++b)
    counts[b] = blocks.begin[b];
  for (std::size_t i = 0; i < n; ++i)
    if (block_id[i] != CellTable::kEmpty)
      blocks.slots[counts[block_id[i]]++] = static_cast<std::uint32_t> (i);
}

template <typename PointT>
bool
pcl_frontier::search::detail::CellIndex<PointT>::queriesAreTheIndexedInput (
  const PointCloud& query_cloud, const pcl::Indices& queries) const
{
  const std::size_t n = queries.size ();
  bool identity = input_ && &query_cloud == input_.get () && !indices_ && seen_ == n &&
                  query_cloud.size () == n && out_of_grid_ == 0;
  for (std::size_t i = 0; identity && i < n; ++i)
    identity = queries[i] == static_cast<pcl::index_t> (i);
  return (identity);
}

template <typename PointT>
pcl_frontier::search::detail::CandidateBlock
pcl_frontier::search::detail::CellIndex<PointT>::outOfGridBlock (const PointT& query, double radius,
                                                                 bool with_doubles, bool sorted,
                                                                 CandidateBuffer& buffer) const
{
  // The point-by-point search (a scan of every cell) finds the neighbours; the distance test,
  // repeated on them, keeps them all (it is the same float test).
  pcl::Indices nn;
  std::vector<float> d;
  radiusSearch (query, radius, nn, d, 0, sorted);
  buffer.reserve (nn.size ());
  for (std::size_t k = 0; k < nn.size (); ++k)
  {
    const PointT& q = (*input_)[nn[k]];
    buffer.x[k] = q.x;
    buffer.y[k] = q.y;
    buffer.z[k] = q.z;
    buffer.index[k] = static_cast<std::uint32_t> (nn[k]);
  }
  buffer.finish (nn.size (), with_doubles);
  return (buffer.view (nn.size (), with_doubles, 255));
}

template <typename PointT>
void
pcl_frontier::search::detail::CellIndex<PointT>::prefetchBlock (const PointCloud& query_cloud,
                                                                const pcl::Indices& queries,
                                                                const QueryBlocks& blocks,
                                                                std::ptrdiff_t b,
                                                                std::int32_t reach) const
{
  // The table slots of the cells around the block's first query, prefetched while the block
  // before it is processed, so that their cache misses on a large table overlap with that work.
  // A hint: it changes no result.
  float p[3];
  if (blocks.identity)
  {
    const CellRecord& cell = cell_records_[b];
    if (cell.count == 0)
      return;
    const CellEntry& e = entries_[cell.begin];
    p[0] = e.x;
    p[1] = e.y;
    p[2] = e.z;
  }
  else
  {
    const PointT& q = query_cloud[queries[blocks.slots[blocks.begin[b]]]];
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
    return (
      static_cast<std::int32_t> (static_cast<std::uint32_t> (v) + static_cast<std::uint32_t> (d)));
  };
  for (std::int32_t dx = -reach; dx <= reach; ++dx)
    for (std::int32_t dy = -reach; dy <= reach; ++dy)
      for (std::int32_t dz = -reach; dz <= reach; ++dz)
        cells_.prefetch (CellCoordinates{offset (c.x, dx), offset (c.y, dy), offset (c.z, dz)});
}

template <typename PointT>
void
pcl_frontier::search::detail::CellIndex<PointT>::blockQueries (
  const PointCloud& query_cloud, const pcl::Indices& queries, const QueryBlocks& blocks,
  std::ptrdiff_t b, std::vector<CellEntry>& block_queries) const
{
  if (blocks.identity)
  {
    // The cell's entries are the queries' own coordinates, and their indices the slots.
    const CellRecord& cell = cell_records_[b];
    block_queries.assign (entries_.data () + cell.begin,
                          entries_.data () + cell.begin + cell.count);
    return;
  }
  block_queries.clear ();
  for (std::uint32_t k = blocks.begin[b]; k < blocks.begin[b + 1]; ++k)
  {
    const std::uint32_t slot = blocks.slots[k];
    const PointT& p = query_cloud[queries[slot]];
    block_queries.push_back (CellEntry{p.x, p.y, p.z, slot});
  }
}

template <typename PointT>
void
pcl_frontier::search::detail::CellIndex<PointT>::queryBox (
  const std::vector<CellEntry>& block_queries, double lo[3], double hi[3])
{
  const CellEntry& first = block_queries[0];
  lo[0] = hi[0] = first.x;
  lo[1] = hi[1] = first.y;
  lo[2] = hi[2] = first.z;
  for (const CellEntry& p : block_queries)
  {
    lo[0] = std::min<double> (lo[0], p.x);
    hi[0] = std::max<double> (hi[0], p.x);
    lo[1] = std::min<double> (lo[1], p.y);
    hi[1] = std::max<double> (hi[1], p.y);
    lo[2] = std::min<double> (lo[2], p.z);
    hi[2] = std::max<double> (hi[2], p.z);
  }
}

template <typename PointT>
pcl_frontier::search::detail::CandidateBlock
pcl_frontier::search::detail::CellIndex<PointT>::gatherCandidates (const double lo[3],
                                                                   const double hi[3],
                                                                   double radius, bool with_doubles,
                                                                   BlockWorkspace& workspace) const
{
  // The cells that the block's query balls touch (all of them when the range leaves the grid),
  // their records copied one cell after the other, those within reach of the query box kept,
  // then transposed into the candidate arrays.
  std::vector<const CellRecord*>& cells = workspace.cells;
  cells.clear ();
  CellRange range;
  const bool ranged = cellRange (lo, hi, radius, range);
  if (ranged)
    forEachCell (range,
                 [&cells] (const CellRecord& cell)
                 {
                   cells.push_back (&cell);
                 });
  else
    for (const auto& cell : cell_records_)
      cells.push_back (&cell);
  std::size_t in_cells = 0;
  for (const CellRecord* cell : cells)
    in_cells += cell->count;
  CandidateBuffer& candidates = workspace.candidates;
  candidates.reserve (in_cells);
  if (workspace.gathered.size () < in_cells)
    workspace.gathered.resize (paddedCount (in_cells));
  CellEntry* const gathered = workspace.gathered.data ();
  std::size_t count = gatherCells (entries_.data (), cells.data (), cells.size (), gathered);
  count = keepReachable (reachBox (lo, hi, radius), gathered, count, getSimdLevel ());
  transposeEntries (gathered, count, candidates.x.data (), candidates.y.data (),
                    candidates.z.data (), candidates.index.data ());
  candidates.finish (count, with_doubles);
  return (candidates.view (count, with_doubles,
                           blockExponentSpan (ranged ? &range : nullptr, candidates, count)));
}

template <typename PointT>
int
pcl_frontier::search::detail::CellIndex<PointT>::blockExponentSpan (
  const CellRange* range, const CandidateBuffer& candidates, std::size_t count) const
{
  // Per axis: the bound from the cells' extent when they keep away from 0 (no pass over the
  // candidates), else a scan of the candidates' exponents.
  const float* const axes[3] = {candidates.x.data (), candidates.y.data (), candidates.z.data ()};
  int span = 0;
  for (int axis = 0; axis < 3; ++axis)
  {
    int bound = -1;
    if (range)
    {
      const std::int32_t lo[3] = {range->lo.x, range->lo.y, range->lo.z};
      const std::int32_t hi[3] = {range->hi.x, range->hi.y, range->hi.z};
      bound = exponentSpanOfCells (lo[axis], hi[axis], cell_size_);
    }
    span = std::max (span, bound >= 0 ? bound : magnitudeRange (axes[axis], count).span ());
  }
  return (span);
}
