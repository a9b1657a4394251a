/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file neighbourhood_search.h
 *  \brief search::NeighbourhoodSearch: the interface of a search that computes the
 *  neighbourhood statistics of many queries at once (CellHash's block-wise path).
 */
#pragma once

#include <pcl_frontier/common/neighbourhood_statistics.h>

#include <pcl/point_cloud.h>
#include <pcl/types.h>

#include <cstddef>
#include <functional>

namespace pcl_frontier
{
  namespace search
  {
    /** \brief Called as visit (i, stats) for query i: stats are its neighbourhood's statistics,
      * or null when the query is not finite or has no neighbour. */
    using NeighbourhoodVisitor = std::function<void (std::ptrdiff_t, NeighbourhoodStatistics*)>;

    /** \brief NeighbourhoodSearch is what a neighbour search implements, next to
      * pcl::search::Search, when it can compute the NeighbourhoodStatistics of a whole set of
      * queries itself, faster than one radiusSearch() per query. The neighbourhood loop
      * (search::forEachNeighbourhood, neighbourhood_loop.h) that FrontierFilter,
      * MeanVectorEstimation and computeNeighbourhoodScores() run uses it when their search
      * implements it, with the same statistics bit for bit.
      * \ingroup search
      * \beyondmethod{the project's own}
      */
    template <typename PointT>
    class NeighbourhoodSearch
    {
      public:
        virtual ~NeighbourhoodSearch () = default;

        /** \brief For every query \a queries[i] of \a query_cloud, call visit (i, stats) with the
          * statistics of its neighbours within \a radius (the radiusSearch() neighbours, in the
          * canonical order of neighbour_order.h, with the covariance when \a with_covariance),
          * or visit (i, nullptr). Each i is visited once, on one of \a threads OpenMP threads;
          * \a visit must be safe to call concurrently. A std::bad_alloc inside the parallel
          * region is thrown after it. */
        virtual void
        visitNeighbourhoods (const pcl::PointCloud<PointT>& query_cloud,
                             const pcl::Indices& queries, double radius, bool with_covariance,
                             unsigned int threads, const NeighbourhoodVisitor& visit) const = 0;
    };

    /** \brief Implements NeighbourhoodSearch for a search class \a SearchT that has a template
      * forEachNeighbourhood (query_cloud, queries, radius, with_covariance, threads, visit) with
      * the same meaning: SearchT derives from NeighbourhoodSearchOf<PointT, SearchT>.
      * \ingroup search
      * \beyondmethod{the project's own} */
    template <typename PointT, typename SearchT>
    class NeighbourhoodSearchOf : public NeighbourhoodSearch<PointT>
    {
      public:
        void
        visitNeighbourhoods (const pcl::PointCloud<PointT>& query_cloud,
                             const pcl::Indices& queries, double radius, bool with_covariance,
                             unsigned int threads, const NeighbourhoodVisitor& visit) const override
        {
          static_cast<const SearchT&> (*this).forEachNeighbourhood (
            query_cloud, queries, radius, with_covariance, threads, visit);
        }
    };
  } // namespace search
} // namespace pcl_frontier
