/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_frontier/features/frontier_confidence.h>
#include <pcl_frontier/common/neighbour_order.h>
#include <pcl_frontier/search/cell_hash.h>

#include <pcl/common/point_tests.h>
#include <pcl/console/print.h>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace pcl_frontier
{
  namespace detail
  {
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
#ifdef _OPENMP
      const int nr_threads = threads == 0 ? omp_get_num_procs () : static_cast<int> (threads);
#else
      (void)threads;
#endif
      search::CellHash<PointT> search (radius);
      search.setNumberOfThreads (threads);
      search.setInputCloud (cloud);
      pcl::Indices nn_indices;
      std::vector<float> nn_sqr_distances;
      const auto size = static_cast<std::ptrdiff_t> (cloud->size ());
#pragma omp parallel for num_threads(nr_threads) schedule(dynamic, 256) \
  firstprivate(nn_indices, nn_sqr_distances)
      for (std::ptrdiff_t i = 0; i < size; ++i)
      {
        const PointT& query = (*cloud)[i];
        if (!pcl::isXYZFinite (query) ||
            search.radiusSearch (query, radius, nn_indices, nn_sqr_distances) <= 0)
          continue;
        orderNeighbours (*cloud, nn_indices, true);
        NeighbourhoodStatistics stats;
        computeNeighbourhoodStatistics (*cloud, nn_indices, query, true, stats);
        NeighbourhoodScores& out = scores[i];
        out.neighbours = stats.neighbours;
        out.score = static_cast<float> (stats.score (radius));
        out.confidence = static_cast<float> (frontierConfidence (stats, radius));
        out.parts = frontierConfidenceParts (stats, radius);
        out.projected_score = static_cast<float> (stats.projectedScore (radius));
        if (with_rim)
        {
          out.open_ahead = openAhead (*cloud, nn_indices, query, stats, min_point_distance);
          // From the stored float, so that confidence_rim is reproducible from the fields.
          out.confidence_rim = static_cast<float> (
            rimConfidence (static_cast<double> (out.confidence), out.open_ahead));
          out.angular_gap = angularGap (*cloud, nn_indices, query, stats);
          out.confidence_gap =
            static_cast<float> (gapConfidence (out.parts, out.angular_gap, out.open_ahead));
        }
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
