/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_frontier/features/frontier_confidence.h>
#include <pcl_frontier/search/cell_hash.h>
#include <pcl_frontier/search/neighbourhood_loop.h>

#include <pcl/common/point_tests.h>
#include <pcl/console/print.h>

#include <new>
#include <vector>

namespace pcl_frontier
{
  namespace detail
  {
    /** The loop of neighbourhoodScores(), over a CellHash of one-LNR cells; may throw
      * std::bad_alloc (only outside its OpenMP region). */
    template <typename PointT>
    void
    neighbourhoodScoresLoop (const typename pcl::PointCloud<PointT>::ConstPtr& cloud, double radius,
                             double min_point_distance, bool with_rim, unsigned int threads,
                             std::vector<NeighbourhoodScores>& scores)
    {
      search::CellHash<PointT> search (radius);
      search.setNumberOfThreads (threads);
      search.setInputCloud (cloud);
      pcl::Indices queries (cloud->size ());
      for (std::size_t i = 0; i < queries.size (); ++i)
        queries[i] = static_cast<pcl::index_t> (i);
      // The scores of point i from its neighbourhood (null: not finite or no neighbour).
      const auto score =
        [&] (std::ptrdiff_t i, NeighbourhoodStatistics* stats, const pcl::Indices* nn_indices)
      {
        if (!stats)
          return;
        NeighbourhoodScores& out = scores[i];
        out.neighbours = stats->neighbours;
        out.score = static_cast<float> (stats->score (radius));
        out.confidence = static_cast<float> (frontierConfidence (*stats, radius));
        out.parts = frontierConfidenceParts (*stats, radius);
        out.projected_score = static_cast<float> (stats->projectedScore (radius));
        if (!nn_indices)
          return;
        const PointT& query = (*cloud)[i];
        out.open_ahead = openAhead (*cloud, *nn_indices, query, *stats, min_point_distance);
        // From the stored float, so that confidence_rim is reproducible from the fields.
        out.confidence_rim =
          static_cast<float> (rimConfidence (static_cast<double> (out.confidence), out.open_ahead));
        out.angular_gap = angularGap (*cloud, *nn_indices, query, *stats);
        out.confidence_gap =
          static_cast<float> (gapConfidence (out.parts, out.angular_gap, out.open_ahead));
      };
      if (with_rim)
        search::forEachNeighbourhood (
          search, *cloud, queries, radius, true, threads,
          [&score] (std::ptrdiff_t i, NeighbourhoodStatistics* stats, const pcl::Indices& nn)
          {
            score (i, stats, &nn);
          });
      else
        search::forEachNeighbourhood (search, *cloud, queries, radius, true, threads,
                                      [&score] (std::ptrdiff_t i, NeighbourhoodStatistics* stats)
                                      {
                                        score (i, stats, nullptr);
                                      });
    }

    /** The body of both computeNeighbourhoodScores(): the rim and gap fields only when
      * \a with_rim. */
    template <typename PointT>
    void
    neighbourhoodScores (const typename pcl::PointCloud<PointT>::ConstPtr& cloud, double radius,
                         double min_point_distance, bool with_rim, unsigned int threads,
                         std::vector<NeighbourhoodScores>& scores)
    {
      scores.resize (cloud->size ());
      if (cloud->empty ())
        return;
      try
      {
        neighbourhoodScoresLoop<PointT> (cloud, radius, min_point_distance, with_rim, threads,
                                         scores);
      }
      catch (const std::bad_alloc&)
      {
        PCL_ERROR ("[pcl_frontier::computeNeighbourhoodScores] Out of memory for %zu points (LNR "
                   "= %g m): the scores are empty.\n",
                   cloud->size (), radius);
        std::vector<NeighbourhoodScores> ().swap (scores);
      }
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
  detail::neighbourhoodScores<PointT> (cloud, radius, 0.0, false, threads, scores);
}

template <typename PointT>
void
pcl_frontier::computeNeighbourhoodScores (const typename pcl::PointCloud<PointT>::ConstPtr& cloud,
                                          double radius, double min_point_distance,
                                          unsigned int threads,
                                          std::vector<NeighbourhoodScores>& scores)
{
  scores.clear ();
  if (!cloud || !(radius > 0.0) || !std::isfinite (radius) || !(min_point_distance > 0.0) ||
      !(min_point_distance < radius))
  {
    PCL_ERROR ("[pcl_frontier::computeNeighbourhoodScores] Invalid input: %s, LNR = %g m, MPD = "
               "%g m (LNR must be positive and finite, MPD positive and below LNR).\n",
               cloud ? "a cloud" : "no cloud", radius, min_point_distance);
    return;
  }
  detail::neighbourhoodScores<PointT> (cloud, radius, min_point_distance, true, threads, scores);
}

#define PCL_INSTANTIATE_computeNeighbourhoodScores(T)                     \
  template PCL_EXPORTS void pcl_frontier::computeNeighbourhoodScores<T> ( \
    const pcl::PointCloud<T>::ConstPtr&, double, unsigned int,            \
    std::vector<pcl_frontier::NeighbourhoodScores>&);                     \
  template PCL_EXPORTS void pcl_frontier::computeNeighbourhoodScores<T> ( \
    const pcl::PointCloud<T>::ConstPtr&, double, double, unsigned int,    \
    std::vector<pcl_frontier::NeighbourhoodScores>&);
