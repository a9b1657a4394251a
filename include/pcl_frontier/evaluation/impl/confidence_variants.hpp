/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_frontier/evaluation/confidence_variants.h>
#include <pcl_frontier/search/cell_hash.h>
#include <pcl_frontier/search/neighbourhood_loop.h>

#include <pcl/console/print.h>

#include <new>
#include <vector>

namespace pcl_frontier
{
  namespace detail
  {
    /** The scores of point \a i of \a cloud from its neighbourhood \a stats, \a nn_indices. */
    template <typename PointT>
    void
    scoreVariants (const pcl::PointCloud<PointT>& cloud, std::ptrdiff_t i,
                   NeighbourhoodStatistics& stats, const pcl::Indices& nn_indices, double radius,
                   double min_point_distance, ConfidenceVariantScores& out)
    {
      static_cast<NeighbourhoodScores&> (out) = scoreNeighbourhood (stats, radius);
      const PointT& query = cloud[i];
      out.open_ahead = openAhead (cloud, nn_indices, query, stats, min_point_distance);
      // From the stored float, so that confidence_rim is reproducible from the fields.
      out.confidence_rim =
        static_cast<float> (rimConfidence (static_cast<double> (out.confidence), out.open_ahead));
      out.angular_gap = angularGap (cloud, nn_indices, query, stats);
      out.confidence_gap =
        static_cast<float> (gapConfidence (out.parts, out.angular_gap, out.open_ahead));
    }

    /** The loop of computeConfidenceVariantScores(), over a CellHash of one-LNR cells; may
      * throw std::bad_alloc (only outside its OpenMP region). */
    template <typename PointT>
    void
    confidenceVariantsLoop (const typename pcl::PointCloud<PointT>::ConstPtr& cloud, double radius,
                            double min_point_distance, unsigned int threads,
                            std::vector<ConfidenceVariantScores>& scores)
    {
      search::CellHash<PointT> search (radius);
      search.setNumberOfThreads (threads);
      search.setInputCloud (cloud);
      pcl::Indices queries (cloud->size ());
      for (std::size_t i = 0; i < queries.size (); ++i)
        queries[i] = static_cast<pcl::index_t> (i);
      search::forEachNeighbourhood (
        search, *cloud, queries, radius, true, threads,
        [&] (std::ptrdiff_t i, NeighbourhoodStatistics* stats, const pcl::Indices& nn_indices)
        {
          if (stats)
            scoreVariants (*cloud, i, *stats, nn_indices, radius, min_point_distance, scores[i]);
        });
    }
  } // namespace detail
} // namespace pcl_frontier

template <typename PointT>
void
pcl_frontier::computeConfidenceVariantScores (
  const typename pcl::PointCloud<PointT>::ConstPtr& cloud, double radius, double min_point_distance,
  unsigned int threads, std::vector<ConfidenceVariantScores>& scores)
{
  scores.clear ();
  if (!cloud || !(radius > 0.0) || !std::isfinite (radius) || !(min_point_distance > 0.0) ||
      !(min_point_distance < radius))
  {
    PCL_ERROR ("[pcl_frontier::computeConfidenceVariantScores] Invalid input: %s, LNR = %g m, "
               "MPD = %g m (LNR must be positive and finite, MPD positive and below LNR).\n",
               cloud ? "a cloud" : "no cloud", radius, min_point_distance);
    return;
  }
  scores.resize (cloud->size ());
  if (cloud->empty ())
    return;
  try
  {
    detail::confidenceVariantsLoop<PointT> (cloud, radius, min_point_distance, threads, scores);
  }
  catch (const std::bad_alloc&)
  {
    PCL_ERROR ("[pcl_frontier::computeConfidenceVariantScores] Out of memory for %zu points (LNR "
               "= %g m): the scores are empty.\n",
               cloud->size (), radius);
    std::vector<ConfidenceVariantScores> ().swap (scores);
  }
}

#define PCL_INSTANTIATE_computeConfidenceVariantScores(T)                     \
  template PCL_EXPORTS void pcl_frontier::computeConfidenceVariantScores<T> ( \
    const pcl::PointCloud<T>::ConstPtr&, double, double, unsigned int,        \
    std::vector<pcl_frontier::ConfidenceVariantScores>&);
