/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_frontier/features/frontier_confidence.h>
#include <pcl_frontier/search/cell_hash.h>
#include <pcl_frontier/search/neighbourhood_loop.h>

#include <pcl/console/print.h>

#include <new>
#include <vector>

namespace pcl_frontier
{
  namespace detail
  {
    /** The loop of computeNeighbourhoodScores(), over a CellHash of one-LNR cells; may throw
      * std::bad_alloc (only outside its OpenMP region). */
    template <typename PointT>
    void
    neighbourhoodScoresLoop (const typename pcl::PointCloud<PointT>::ConstPtr& cloud, double radius,
                             unsigned int threads, std::vector<NeighbourhoodScores>& scores)
    {
      search::CellHash<PointT> search (radius);
      search.setNumberOfThreads (threads);
      search.setInputCloud (cloud);
      pcl::Indices queries (cloud->size ());
      for (std::size_t i = 0; i < queries.size (); ++i)
        queries[i] = static_cast<pcl::index_t> (i);
      search::forEachNeighbourhood (search, *cloud, queries, radius, true, threads,
                                    [&] (std::ptrdiff_t i, NeighbourhoodStatistics* stats)
                                    {
                                      if (stats)
                                        scores[i] = scoreNeighbourhood (*stats, radius);
                                    });
    }
  } // namespace detail
} // namespace pcl_frontier

template <typename PointT>
void
pcl_frontier::computeNeighbourhoodScores (const typename pcl::PointCloud<PointT>::ConstPtr& cloud,
                                          double radius, unsigned int threads,
                                          std::vector<NeighbourhoodScores>& scores)
{
  scores.clear ();
  if (!cloud || !(radius > 0.0) || !std::isfinite (radius))
  {
    PCL_ERROR ("[pcl_frontier::computeNeighbourhoodScores] Invalid input: %s, LNR = %g m (it "
               "must be positive and finite).\n",
               cloud ? "a cloud" : "no cloud", radius);
    return;
  }
  scores.resize (cloud->size ());
  if (cloud->empty ())
    return;
  try
  {
    detail::neighbourhoodScoresLoop<PointT> (cloud, radius, threads, scores);
  }
  catch (const std::bad_alloc&)
  {
    PCL_ERROR ("[pcl_frontier::computeNeighbourhoodScores] Out of memory for %zu points (LNR = "
               "%g m): the scores are empty.\n",
               cloud->size (), radius);
    std::vector<NeighbourhoodScores> ().swap (scores);
  }
}

#define PCL_INSTANTIATE_computeNeighbourhoodScores(T)                     \
  template PCL_EXPORTS void pcl_frontier::computeNeighbourhoodScores<T> ( \
    const pcl::PointCloud<T>::ConstPtr&, double, unsigned int,            \
    std::vector<pcl_frontier::NeighbourhoodScores>&);
