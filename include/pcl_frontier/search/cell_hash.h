/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file cell_hash.h
 *  \brief search::CellHash: a neighbour search for maps with a known spacing (a hash of cube
 *  cells about one LNR wide), as a pcl::search::Search, plus the block-wise path that
 *  FrontierDetection uses when it is given one.
 */
#pragma once

#include <pcl_frontier/common/neighbourhood_statistics.h>
#include <pcl_frontier/search/detail/cell_index.h>
#include <pcl_frontier/search/neighbourhood_search.h>

#include <pcl/point_cloud.h>
#include <pcl/search/search.h>
#include <pcl/types.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <type_traits>
#include <vector>

namespace pcl_frontier
{
  namespace search
  {
    /** \brief The cell size, in search radii, for the block-wise path of FrontierDetection and
      * the false-positive filters: 2 (cells of 2 LNR). Larger blocks share the per-block work
      * (cell look-ups, gather, box test) among more queries, and the box test keeps the
      * candidates within reach. Point-by-point radiusSearch() prefers cells of one radius.
      * IncrementalFrontiers and the CLI use it. */
    constexpr double kBlockCellSizeInRadii = 2.0;

    /** \brief The cell sizes, in search radii, that the block-wise path uses as they are:
      * [1.5, 3]. Outside them it blocks the queries on a grid of its own, of
      * kBlockCellSizeInRadii radii (see CellHash). */
    constexpr double kBlockCellSizeMinInRadii = 1.5;
    constexpr double kBlockCellSizeMaxInRadii = 3.0;

    /** \brief The smallest cell size, in search radii, that a radius search builds its index
      * with: 0.5. A query scans (2 r / cell + 1)^3 cells, 125 at half a radius, 729 at the MPD
      * of 0.1 m and the LNR of 0.35 m, and such small cells cost a cell record per few points;
      * a smaller size given by the user is corrected to one radius, with a PCL_WARN that says
      * why (see CellHash). */
    constexpr double kMinCellSizeInRadii = 0.5;

    /** \brief The cell size a CellHash built without one takes when its first query has no
      * radius (nearestKSearch, addPoints): 0.35 m, the default LNR. */
    constexpr double kDefaultCellSize = 0.35;

    /** \brief CellHash indexes a cloud in a hash of cube cells of a fixed size and answers
      * radius and k-nearest queries by scanning the cells that the query ball touches.
      *
      * The cell size: built without one (the default), a CellHash waits for its first query and
      * sizes its cells from that query's radius: one radius for radiusSearch(),
      * kBlockCellSizeInRadii radii for the block-wise path, kDefaultCellSize without a radius.
      * Given one (the constructor or setCellSize), radiusSearch() scans cells of that size, and
      * the block-wise path uses them when they are kBlockCellSizeMinInRadii to
      * kBlockCellSizeMaxInRadii radii wide; otherwise it builds, on its first call for that
      * radius, a second index of cells of kBlockCellSizeInRadii radii (16 more bytes per point,
      * dropped by setInputCloud, setCellSize and addPoints), so that its speed does not depend on
      * the cell size. Either way the index waits for the first query that needs it (or size(),
      * cellCount()): a block-wise detection on cells outside that range builds only its own
      * grid, not cells it would not use. The index is built on setNumberOfThreads() OpenMP threads; it is the same
      * for every thread count. It is a pcl::search::Search, so setSearchMethod() of our
      * classes and of PCL's features (pcl::NormalEstimation, ...) take it.
      *
      * radiusSearch() returns exactly the neighbour set of pcl::search::KdTree (KdTreeFLANN): a
      * point is a neighbour when its squared distance, computed in float as FLANN computes it,
      * is strictly below (float) radius^2. The order is the cell order unless setSortedResults
      * (true) asks for ascending distance. nearestKSearch() returns the k nearest, ascending.
      * Points with a non-finite coordinate are not indexed; a non-finite query finds nothing.
      * Neither are points more than 2^31 cells from the origin (750000 km at 0.35 m cells).
      *
      * Unlike a kd-tree it can grow: addPoints() indexes points appended to the input cloud
      * (PointCloudMap only appends), in amortised constant time per point.
      *
      * Memory: 16 bytes per point (a copy of x, y, z and the index, stored cell by cell), 12 bytes
      * per cell record and the CellTable (16 bytes per slot, 3/8 to 3/4 full). Growth by
      * addPoints() leaves room in the cells it moves (half their size) and compacts the entries
      * in place when the free space passes a quarter of them.
      *
      * forEachNeighbourhood() is the block-wise path used by FrontierDetection: the queries of
      * one cell share the candidates of the surrounding cells that lie within reach of the
      * block, and their distances are computed four (SSE2), eight (AVX2) or sixteen (AVX-512F,
      * search/simd.h) at a time; the statistics are those of computeNeighbourhoodStatistics() in
      * the canonical order of neighbour_order.h, so the results are identical. The invariants
      * that make them so are listed at the top of impl/cell_hash_block.hpp.
      *
      * The index and the block path are compiled into the library for the point types of
      * point_types.h; with PCL_NO_PRECOMPILE defined, this header includes their definitions for
      * any point type with x, y, z, as PCL's do.
      * \ingroup search
      * \beyondmethod{the project's own uniform cell grid behind pcl::search::Search}
      */
    template <typename PointT>
    class CellHash : public pcl::search::Search<PointT>,
                     public NeighbourhoodSearchOf<PointT, CellHash<PointT> >
    {
      public:
        using Ptr = pcl::shared_ptr<CellHash<PointT> >;
        using ConstPtr = pcl::shared_ptr<const CellHash<PointT> >;
        using PointCloud = typename pcl::search::Search<PointT>::PointCloud;
        using PointCloudConstPtr = typename pcl::search::Search<PointT>::PointCloudConstPtr;
        using IndicesConstPtr = typename pcl::search::Search<PointT>::IndicesConstPtr;
        using pcl::search::Search<PointT>::nearestKSearch;
        using pcl::search::Search<PointT>::radiusSearch;

        /** \brief One indexed point: its coordinates and its index in the input cloud. */
        using Entry = detail::CellEntry;

        /** \brief Constructor.
          * \param[in] cell_size edge of the cube cells, in metres; 0 (the default): sized from
          * the radius of the first query (see the class comment)
          * \param[in] sorted_results whether radiusSearch sorts by distance (default false)
          */
        explicit CellHash (double cell_size = 0.0, bool sorted_results = false);

        ~CellHash () override = default;

        /** \brief Set the edge of the cube cells, in metres (default: sized from the first
          * query's radius); positive and finite, otherwise a PCL_ERROR and the size is unchanged.
          * A radius search scans the cells within the radius, so a cell of about the search
          * radius (the LNR) scans 27 cells; when the first radius search that builds the index
          * has a radius above 1 / kMinCellSizeInRadii cells, the cells are made one radius wide
          * instead (a one-line PCL_WARN says so). Rebuilds the index when a cloud is set. */
        void
        setCellSize (double cell_size);

        /** \brief Get the edge of the cube cells, in metres; 0 while a CellHash built without a
          * cell size waits for its first query. */
        inline double
        getCellSize () const
        {
          return (index_.cellSize ());
        }

        /** \brief Set the number of OpenMP threads that build the index.
          * \param[in] nr_threads number of threads; 0 (the default) uses all cores */
        void
        setNumberOfThreads (unsigned int nr_threads = 0);

        /** \brief Get the number of OpenMP threads that build the index. */
        inline unsigned int
        getNumberOfThreads () const
        {
          return (threads_);
        }

        /** \brief Index \a cloud (or the points \a indices of it): at once when the cell size
          * is known, else on the first query (the points the cloud has now). */
        void
        setInputCloud (const PointCloudConstPtr& cloud,
                       const IndicesConstPtr& indices = IndicesConstPtr ()) override;

        /** \brief Index more points of the input cloud, typically the ones just appended to it
          * (PointCloudMap::insert returns them). Each point must be indexed at most once. */
        void
        addPoints (const pcl::Indices& indices);

        /** \brief Index the points of the input cloud from the first not yet seen to its current
          * end (the cloud grew by appending, as PointCloudMap's does); returns their indices. */
        pcl::Indices
        addAppendedPoints ();

        /** \brief The k nearest neighbours of \a point, by ascending distance. */
        int
        nearestKSearch (const PointT& point, int k, pcl::Indices& k_indices,
                        std::vector<float>& k_sqr_distances) const override;

        /** \brief Every indexed point whose squared float distance to \a point is below
          * (float) radius^2, as KdTreeFLANN; \a max_nn > 0 keeps the max_nn nearest (sorted). */
        int
        radiusSearch (const PointT& point, double radius, pcl::Indices& k_indices,
                      std::vector<float>& k_sqr_distances, unsigned int max_nn = 0) const override;

        /** \brief Number of indexed points (without a cell size, 0 while the index waits for its
          * first query; with one, the index is built now if it was not yet). */
        inline std::size_t
        size () const
        {
          ensureSizedIndex ();
          return (index_.size ());
        }

        /** \brief Number of occupied cells (without a cell size, 0 while the index waits for its
          * first query; with one, the index is built now if it was not yet). */
        inline std::size_t
        cellCount () const
        {
          ensureSizedIndex ();
          return (index_.cellCount ());
        }

        /** \brief Bytes held by the index (entries, cell records and cell table, and those of the
          * block-wise path's own grid when it has one). */
        std::size_t
        memoryBytes () const;

        /** \brief The neighbours of one query in forEachNeighbourList(): neighbour k is
          * candidate selected[k], at (x, y, z)[selected[k]], with index index[selected[k]] in the
          * input cloud; the visitor may reorder selected[0, count). */
        struct NeighbourList
        {
            const float* x = nullptr;
            const float* y = nullptr;
            const float* z = nullptr;
            const std::uint32_t* index = nullptr;
            std::uint32_t* selected = nullptr;
            std::size_t count = 0;
            /** \brief The largest span of float exponents, over the three axes, among the
              * non-zero coordinates of all the candidates the list was selected from (a superset of
              * the neighbours); 255 when unknown. See ExactSumCheck. */
            int exponent_span = 255;
        };

        /** \brief For every query \a queries[i] of \a query_cloud, call
          * visit (i, list, scratch) with its radiusSearch neighbours (list is null when the query
          * is not finite). The queries are processed cell by cell on \a threads OpenMP threads,
          * with one default-constructed \a Scratch per thread passed to the visitor; each i is
          * visited once. Out of memory inside the parallel region (the visitor's or the block's
          * std::bad_alloc) ends the work and is thrown as std::bad_alloc after the region, where
          * FrontierFilter turns it into a PCL_ERROR and an empty result. */
        template <typename Scratch, typename Visitor>
        void
        forEachNeighbourList (const PointCloud& query_cloud, const pcl::Indices& queries,
                              double radius, unsigned int threads, Visitor&& visit) const;

        /** \brief For every query \a queries[i] of \a query_cloud, call visit (i, stats) with the
          * NeighbourhoodStatistics of its neighbours within \a radius (the neighbours of
          * radiusSearch, accumulated in the canonical order, with the covariance when
          * \a with_covariance), or visit (i, nullptr) when the query is not finite or has no
          * neighbour. The queries are processed cell by cell on \a threads OpenMP threads; each
          * i is visited once, from one thread.
          * \param[in] query_cloud the cloud the queries index
          * \param[in] queries the indices of the query points
          * \param[in] radius the search radius, in metres
          * \param[in] with_covariance also accumulate the covariance
          * \param[in] threads OpenMP threads (0: all cores)
          * \param[in] visit callable as visit (std::ptrdiff_t, NeighbourhoodStatistics*); it must
          * be safe to call concurrently for different i */
        template <typename Visitor>
        void
        forEachNeighbourhood (const PointCloud& query_cloud, const pcl::Indices& queries,
                              double radius, bool with_covariance, unsigned int threads,
                              Visitor&& visit) const;

      protected:
        using pcl::search::Search<PointT>::input_;
        using pcl::search::Search<PointT>::indices_;
        using pcl::search::Search<PointT>::sorted_results_;

      private:
        /** \brief forEachNeighbourList() with the visitors type-erased (compiled in). */
        void
        visitNeighbourLists (const PointCloud& query_cloud, const pcl::Indices& queries,
                             double radius, unsigned int threads,
                             const detail::NeighbourListVisitors<NeighbourList>& make) const;

        /** \brief forEachNeighbourhood() with the visitor type-erased (compiled in). */
        void
        visitStatistics (const PointCloud& query_cloud, const pcl::Indices& queries, double radius,
                         bool with_covariance, unsigned int threads,
                         const NeighbourhoodVisitor& visit) const;

        /** \brief The block traversal of the index that suits \a radius (the index's
          * forEachQueryInBlocks), which builds the index first when it waits for a query. */
        template <typename MakeVisitor>
        void
        forEachQueryInBlocks (const PointCloud& query_cloud, const pcl::Indices& queries,
                              double radius, unsigned int threads, bool with_doubles,
                              const MakeVisitor& make) const;

        /** \brief Build the index if it waits for its first query, with cells of \a cell_size
          * when none was given, or when the given ones are below kMinCellSizeInRadii times
          * \a radius (a radius search's); safe to call from concurrent queries. */
        void
        ensureIndex (double cell_size, double radius = 0.0) const;

        /** \brief Build the index when it has a cell size of its own and waits for a query. */
        void
        ensureSizedIndex () const;

        /** \brief The index that the block-wise path uses for \a radius: this one, or the grid of
          * kBlockCellSizeInRadii radii built for it (kept until the index changes). */
        const detail::CellIndex<PointT>&
        blockingIndex (double radius) const;

        /** \brief The cells and the entries (built late, by a const query, when the cell size
          * waits for one). */
        mutable detail::CellIndex<PointT> index_;
        /** \brief OpenMP threads of the build. */
        unsigned int threads_ = 1;
        /** \brief False while the index waits for its first query to know its cell size. */
        mutable std::atomic<bool> built_{true};
        /** \brief Serialises the deferred build and that of blocking_. */
        mutable std::mutex build_mutex_;
        /** \brief The block-wise path's own grid, when the cell size does not suit it. */
        mutable std::shared_ptr<const detail::CellIndex<PointT> > blocking_;
    };

    template <typename PointT>
    template <typename Scratch, typename Visitor>
    void
    CellHash<PointT>::forEachNeighbourList (const PointCloud& query_cloud,
                                            const pcl::Indices& queries, double radius,
                                            unsigned int threads, Visitor&& visit) const
    {
      using Thread =
        detail::ScratchListVisitor<NeighbourList, Scratch, std::remove_reference_t<Visitor> >;
      visitNeighbourLists (query_cloud, queries, radius, threads,
                           [&visit] ()
                           {
                             return (std::unique_ptr<detail::NeighbourListVisitor<NeighbourList> > (
                               new Thread (visit)));
                           });
    }

    template <typename PointT>
    template <typename Visitor>
    void
    CellHash<PointT>::forEachNeighbourhood (const PointCloud& query_cloud,
                                            const pcl::Indices& queries, double radius,
                                            bool with_covariance, unsigned int threads,
                                            Visitor&& visit) const
    {
      if constexpr (std::is_same<std::decay_t<Visitor>, NeighbourhoodVisitor>::value)
        visitStatistics (query_cloud, queries, radius, with_covariance, threads, visit);
      else
        visitStatistics (query_cloud, queries, radius, with_covariance, threads,
                         NeighbourhoodVisitor (std::ref (visit)));
    }
  } // namespace search
} // namespace pcl_frontier

#ifdef PCL_NO_PRECOMPILE
#include <pcl_frontier/search/impl/cell_hash.hpp>
#endif
