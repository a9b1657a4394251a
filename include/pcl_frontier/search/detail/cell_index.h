/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file cell_index.h
 *  \brief The internals of search::CellHash: the index of cells and entries it searches, and
 *  the type-erased visitors of its block-wise path. Not API: include search/cell_hash.h; what
 *  is here can change in any release. The definitions are in search/impl/cell_hash.hpp and
 *  search/impl/cell_hash_block.hpp.
 */
#pragma once

#include <pcl_frontier/common/cell_table.h>
#include <pcl_frontier/common/growing_array.h>
#include <pcl_frontier/search/detail/candidate_block.h>

#include <pcl/point_cloud.h>
#include <pcl/types.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace pcl_frontier
{
  namespace search
  {
    namespace detail
    {
      class CandidateBuffer;

      /** \brief Inclusive range of cell coordinates. */
      struct CellRange
      {
          CellCoordinates lo;
          CellCoordinates hi;
      };

      /** \brief The visitor of one thread of CellHash::forEachNeighbourList(): called for each
        * of its queries with the query's neighbours (null when the query is not finite). */
      template <typename List>
      class NeighbourListVisitor
      {
        public:
          virtual ~NeighbourListVisitor () = default;

          virtual void
          visit (std::ptrdiff_t i, List* list) = 0;
      };

      /** \brief Makes the NeighbourListVisitor of one thread. */
      template <typename List>
      using NeighbourListVisitors = std::function<std::unique_ptr<NeighbourListVisitor<List> > ()>;

      /** \brief The NeighbourListVisitor that calls visit (i, list, scratch) with a Scratch of its
        * own. */
      template <typename List, typename Scratch, typename Visitor>
      class ScratchListVisitor final : public NeighbourListVisitor<List>
      {
        public:
          explicit ScratchListVisitor (Visitor& visit) : visit_ (visit)
          {
          }

          void
          visit (std::ptrdiff_t i, List* list) override
          {
            visit_ (i, list, scratch_);
          }

        private:
          Visitor& visit_;
          Scratch scratch_;
      };

      /** \brief What one thread of the block traversal reuses from block to block (defined in
        * impl/cell_hash_block.hpp). */
      struct BlockWorkspace;

      /** \brief The queries of a block traversal grouped into blocks that share their
        * candidates, one per cell of the index's grid. */
      struct QueryBlocks
      {
          /** \brief Whether the queries are the whole indexed input in order: the cells are then
            * the blocks, and an entry's index is its query's slot. */
          bool identity = false;
          /** \brief Number of blocks. */
          std::size_t count = 0;
          /** \brief Without identity: count + 1 offsets into slots, and the query slots block by
            * block. */
          std::vector<std::uint32_t> begin;
          std::vector<std::uint32_t> slots;
      };

      /** \brief The index of a search::CellHash: the points of its input in a hash of cube cells,
        * their records stored cell by cell, and the searches and the block traversal over them.
        * The CellHash adds what a pcl::search::Search needs around it: the deferred build, the
        * locking, the grid of the block-wise path and the sorting of radiusSearch. */
      template <typename PointT>
      class CellIndex
      {
        public:
          using PointCloud = pcl::PointCloud<PointT>;
          using PointCloudConstPtr = typename PointCloud::ConstPtr;
          using IndicesConstPtr = pcl::IndicesConstPtr;

          /** \brief Set the edge of the cells, in metres (positive and finite). */
          void
          setCellSize (double cell_size);

          /** \brief Edge of the cells, in metres; 0 until set. */
          inline double
          cellSize () const
          {
            return (cell_size_);
          }

          /** \brief Drop the index and take \a cloud (or its points \a indices) as the input. */
          void
          reset (const PointCloudConstPtr& cloud, const IndicesConstPtr& indices);

          /** \brief Set the number of input points a build without indices covers. */
          inline void
          setInputCount (std::size_t count)
          {
            input_count_ = count;
          }

          /** \brief Build the index of the input on \a threads OpenMP threads, the same for every
            * thread count: a counting sort by cell in chunks of consecutive points. */
          void
          build (unsigned int threads);

          /** \brief Build, with cells of \a cell_size, an index of the points that \a other
            * indexes: those of its input, or, once it has grown, its points by ascending index. */
          void
          buildGridOf (const CellIndex& other, double cell_size, unsigned int threads);

          /** \brief Index the points \a indices of the input (with compaction when growth has
            * left too much free space). */
          void
          addPoints (const pcl::Indices& indices);

          /** \brief The indices from the first input point not yet seen to the input's end,
            * which are then seen. */
          pcl::Indices
          takeAppendedPoints ();

          /** \brief Number of indexed points. */
          inline std::size_t
          size () const
          {
            return (indexed_);
          }

          /** \brief Number of occupied cells. */
          inline std::size_t
          cellCount () const
          {
            return (cells_.size ());
          }

          /** \brief Bytes held by the entries, the cell records and the cell table. */
          std::size_t
          memoryBytes () const;

          /** \brief CellHash::radiusSearch() on this index; by ascending distance when
            * \a sorted. */
          int
          radiusSearch (const PointT& point, double radius, pcl::Indices& k_indices,
                        std::vector<float>& k_sqr_distances, unsigned int max_nn,
                        bool sorted) const;

          /** \brief CellHash::nearestKSearch() on this index. */
          int
          nearestKSearch (const PointT& point, int k, pcl::Indices& k_indices,
                          std::vector<float>& k_sqr_distances) const;

          /** \brief The block-wise traversal: visitor (i, block) for every query i, with the
            * candidates of its block (null when the query is not finite), where each thread
            * calls \a make () once for its visitor; with \a with_doubles the block carries its
            * coordinates as doubles too. A query beyond the 32-bit grid gets the neighbours of
            * radiusSearch (sorted when \a sorted) as a block of its own. std::bad_alloc inside
            * the OpenMP region ends the work and is thrown after it. */
          template <typename MakeVisitor>
          void
          forEachQueryInBlocks (const PointCloud& query_cloud, const pcl::Indices& queries,
                                double radius, unsigned int threads, bool with_doubles, bool sorted,
                                const MakeVisitor& make) const;

        private:
          /** \brief The cells, counts and entry places of one chunk of a build. */
          struct BuildChunk;

          /** \brief The input cloud index of the k-th point to index. */
          pcl::index_t
          pointIndex (std::size_t k) const;

          /** \brief Build phase 1, in parallel: number the cells of each chunk's points in the
            * chunk, write each point's number into \a local and count the points per cell. */
          void
          countChunkCells (std::vector<BuildChunk>& chunks, GrowingArray<std::uint32_t>& local,
                           unsigned int threads) const;

          /** \brief Phase 1 for the points [first, end). */
          void
          countCellsOf (std::size_t first, std::size_t end, BuildChunk& chunk,
                        GrowingArray<std::uint32_t>& local) const;

          /** \brief Build phase 2: the index's cells, numbered by first appearance in the whole
            * input, with their point counts; \a global maps each chunk's cell to its number. */
          void
          numberCells (std::vector<BuildChunk>& chunks,
                       std::vector<std::vector<std::uint32_t> >& global, unsigned int threads);

          /** \brief Build phase 3: each cell's place in the entries, and in it each chunk's
            * place (after those of the chunks before it); returns the number of entries. */
          std::uint32_t
          placeCells (std::vector<BuildChunk>& chunks,
                      const std::vector<std::vector<std::uint32_t> >& global);

          /** \brief Build phase 4, in parallel: every chunk writes its points' entries. */
          void
          writeEntries (std::vector<BuildChunk>& chunks, const GrowingArray<std::uint32_t>& local,
                        unsigned int threads);

          /** \brief The cells that may hold points within \a radius of the box [lo, hi]; false
            * when the range does not fit into 32-bit cell coordinates. */
          bool
          cellRange (const double lo[3], const double hi[3], double radius, CellRange& range) const;

          /** \brief Call f (const CellRecord&) for every occupied cell of \a range (every cell
            * when the range is larger than the number of occupied cells). */
          template <typename F>
          void
          forEachCell (const CellRange& range, F&& f) const;

          /** \brief Group \a queries into \a blocks; the non-finite queries are visited here
            * with a null block, and those out of the 32-bit grid with a block of their own. */
          template <typename MakeVisitor>
          void
          groupQueries (const PointCloud& query_cloud, const pcl::Indices& queries, double radius,
                        bool with_doubles, bool sorted, const MakeVisitor& make,
                        QueryBlocks& blocks) const;

          /** \brief Whether \a queries are the whole indexed input cloud, in order. */
          bool
          queriesAreTheIndexedInput (const PointCloud& query_cloud,
                                     const pcl::Indices& queries) const;

          /** \brief The block of a query beyond the 32-bit grid: its radiusSearch neighbours,
            * written into \a buffer. */
          CandidateBlock
          outOfGridBlock (const PointT& query, double radius, bool with_doubles, bool sorted,
                          CandidateBuffer& buffer) const;

          /** \brief Prefetch the table slots of the cells within \a reach cells of block \a b's
            * first query (a hint: changes no result). */
          void
          prefetchBlock (const PointCloud& query_cloud, const pcl::Indices& queries,
                         const QueryBlocks& blocks, std::ptrdiff_t b, std::int32_t reach) const;

          /** \brief The queries of block \a b into \a block_queries, each as its coordinates
            * and its slot (the index field): the entries of its cell when the queries are the
            * indexed input (contiguous, no look-up into the cloud), else from the cloud. */
          void
          blockQueries (const PointCloud& query_cloud, const pcl::Indices& queries,
                        const QueryBlocks& blocks, std::ptrdiff_t b,
                        std::vector<CellEntry>& block_queries) const;

          /** \brief The bounding box [lo, hi] of the (non-empty) \a block_queries. */
          static void
          queryBox (const std::vector<CellEntry>& block_queries, double lo[3], double hi[3]);

          /** \brief The candidates of the block whose queries span [lo, hi]: the entries of the
            * cells their balls touch that lie within reach of the box, in \a workspace. */
          CandidateBlock
          gatherCandidates (const double lo[3], const double hi[3], double radius,
                            bool with_doubles, BlockWorkspace& workspace) const;

          /** \brief CandidateBlock::exponent_span of the \a count candidates, from the cell
            * \a range where it keeps away from 0 (null: unknown), else from their coordinates. */
          int
          blockExponentSpan (const CellRange* range, const CandidateBuffer& candidates,
                             std::size_t count) const;

          /** \brief Index one point (no compaction). */
          void
          addPoint (std::uint32_t index);

          /** \brief Append \a extra entry slots (GrowingArray: no entry is copied). */
          void
          growEntries (std::size_t extra);

          /** \brief Rewrite entries_ without the free space left by growth. */
          void
          compact ();

          /** \brief The input cloud and the points of it to index (null: all). */
          PointCloudConstPtr input_;
          IndicesConstPtr indices_;
          /** \brief Edge of the cells, in metres. */
          double cell_size_ = 0.0;
          /** \brief 1 / cell_size_. */
          double inverse_cell_size_ = 0.0;
          /** \brief Cell coordinates -> cell number. */
          CellTable cells_;
          /** \brief Cell records, by cell number. */
          std::vector<CellRecord> cell_records_;
          /** \brief The indexed points, cell by cell (grown in place, GrowingArray). */
          GrowingArray<CellEntry> entries_;
          /** \brief Number of indexed points. */
          std::size_t indexed_ = 0;
          /** \brief Number of entry slots lost to growth. */
          std::size_t free_entries_ = 0;
          /** \brief Input points seen so far (indexed or not finite), for takeAppendedPoints. */
          std::size_t seen_ = 0;
          /** \brief Finite points not indexed because their cell does not fit into 32-bit cell
            * coordinates (beyond 2^31 cells from the origin). */
          std::size_t out_of_grid_ = 0;
          /** \brief Points of the input cloud when it was set: what a build without indices
            * indexes. */
          std::size_t input_count_ = 0;
          /** \brief Whether addPoints() indexed points since the input was set. */
          bool grown_ = false;
      };
    } // namespace detail
  }   // namespace search
} // namespace pcl_frontier
