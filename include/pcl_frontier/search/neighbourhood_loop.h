/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file neighbourhood_loop.h
 *  \brief search::forEachNeighbourhood(): the one loop over the LNR neighbourhoods of many
 *  queries that every score and filter of the library runs.
 */
#pragma once

#include <pcl_frontier/common/neighbour_order.h>
#include <pcl_frontier/common/neighbourhood_statistics.h>
#include <pcl_frontier/common/thread_count.h>
#include <pcl_frontier/search/neighbourhood_search.h>

#include <pcl/common/point_tests.h>
#include <pcl/point_cloud.h>
#include <pcl/search/search.h>
#include <pcl/types.h>

#include <cstddef>
#include <new>
#include <type_traits>
#include <vector>

namespace pcl_frontier
{
  namespace search
  {
    /** \brief Call \a visit for every query \a queries[i] of \a query_cloud with the
      * NeighbourhoodStatistics of its neighbours within \a radius in the input cloud of
      * \a search (the surface), accumulated in the canonical order of neighbour_order.h, with the
      * covariance when \a with_covariance.
      *
      * \a visit is called as visit (i, stats), stats null when the query is not finite or has no
      * neighbour. When \a search implements NeighbourhoodSearch (search::CellHash does), its
      * block-wise path computes the statistics; any other pcl::search::Search is asked one
      * radiusSearch() per query, with the same statistics bit for bit. A visitor that also takes
      * the neighbours, visit (i, stats, nn_indices) with nn_indices the radiusSearch() indices into
      * the surface in the canonical order (empty when stats is null), is always run point by point.
      *
      * The queries run on threadCount (\a threads) OpenMP threads; each i is visited once, from
      * one thread, so a visitor that writes slot i only gives the same output for every thread
      * count. A std::bad_alloc inside the parallel region (the search's or the visitor's) is
      * caught there and thrown after it, as std::bad_alloc; no other exception may leave
      * \a visit. The search's input cloud must be set. */
    template <typename PointT, typename Visitor>
    void
    forEachNeighbourhood (const pcl::search::Search<PointT>& search,
                          const pcl::PointCloud<PointT>& query_cloud, const pcl::Indices& queries,
                          double radius, bool with_covariance, unsigned int threads,
                          Visitor&& visit)
    {
      constexpr bool with_neighbours =
        std::is_invocable_v<Visitor&, std::ptrdiff_t, NeighbourhoodStatistics*,
                            const pcl::Indices&>;
      const unsigned int nr_threads = threadCount (threads);
      if constexpr (!with_neighbours)
        if (const auto* block = dynamic_cast<const NeighbourhoodSearch<PointT>*> (&search))
        {
          block->visitNeighbourhoods (query_cloud, queries, radius, with_covariance, nr_threads,
                                      [&visit] (std::ptrdiff_t i, NeighbourhoodStatistics* stats)
                                      {
                                        visit (i, stats);
                                      });
          return;
        }
      const pcl::PointCloud<PointT>& surface = *search.getInputCloud ();
      const auto size = static_cast<std::ptrdiff_t> (queries.size ());
      pcl::Indices nn_indices;
      std::vector<float> nn_sqr_distances;
      bool out_of_memory = false;
#pragma omp parallel for num_threads(nr_threads) schedule(dynamic, 256) \
  firstprivate(nn_indices, nn_sqr_distances)
      for (std::ptrdiff_t i = 0; i < size; ++i)
      {
        try
        {
          const PointT& query = query_cloud[queries[i]];
          NeighbourhoodStatistics stats;
          NeighbourhoodStatistics* found = nullptr;
          if (pcl::isXYZFinite (query) &&
              search.radiusSearch (query, radius, nn_indices, nn_sqr_distances) > 0)
          {
            orderNeighbours (surface, nn_indices, with_covariance);
            computeNeighbourhoodStatistics (surface, nn_indices, query, with_covariance, stats);
            found = &stats;
          }
          else
            nn_indices.clear ();
          if constexpr (with_neighbours)
            visit (i, found, static_cast<const pcl::Indices&> (nn_indices));
          else
            visit (i, found);
        }
        catch (const std::bad_alloc&)
        {
#pragma omp atomic write
          out_of_memory = true;
        }
      }
      if (out_of_memory)
        throw std::bad_alloc ();
    }
  } // namespace search
} // namespace pcl_frontier
