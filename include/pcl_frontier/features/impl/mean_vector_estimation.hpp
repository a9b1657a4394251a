/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_frontier/features/mean_vector_estimation.h>
#include <pcl_frontier/common/growing_array.h>
#include <pcl_frontier/common/neighbourhood_statistics.h>
#include <pcl_frontier/common/thread_count.h>
#include <pcl_frontier/search/cell_hash.h>
#include <pcl_frontier/search/neighbourhood_loop.h>

#include <pcl/common/point_tests.h>

#include <cmath>
#include <new>

template <typename PointInT, typename PointOutT>
void
pcl_frontier::MeanVectorEstimation<PointInT, PointOutT>::setNumberOfThreads (
  unsigned int nr_threads)
{
  threads_ = threadCount (nr_threads);
#ifndef _OPENMP
  if (nr_threads > 1)
    PCL_WARN ("[pcl_frontier::%s::setNumberOfThreads] Built without OpenMP: %u threads "
              "requested, running on 1.\n",
              getClassName ().c_str (), nr_threads);
#endif
}

template <typename PointInT, typename PointOutT>
bool
pcl_frontier::MeanVectorEstimation<PointInT, PointOutT>::initCompute ()
{
  if (!input_)
  {
    PCL_ERROR ("[pcl_frontier::%s::compute] No input cloud given.\n", getClassName ().c_str ());
    return (false);
  }
  if (k_ != 0)
  {
    PCL_ERROR ("[pcl_frontier::%s::compute] A k-nearest search (k = %d) is not supported: the "
               "mean-vector method is defined on a radius. Call setKSearch (0) and "
               "setRadiusSearch (LNR).\n",
               getClassName ().c_str (), k_);
    return (false);
  }
  if (!(search_radius_ > 0.0) || !std::isfinite (search_radius_))
  {
    PCL_ERROR ("[pcl_frontier::%s::compute] Invalid local neighbourhood radius LNR = %g m: it "
               "must be positive and finite (setRadiusSearch).\n",
               getClassName ().c_str (), search_radius_);
    return (false);
  }
  if (!tree_)
  {
    const auto hash = pcl::make_shared<search::CellHash<PointInT> > ();
    hash->setNumberOfThreads (threads_);
    tree_ = hash;
  }
  reserveWholeCloudIndices (indices_, fake_indices_, input_->size (), threads_);
  try // builds the search tree
  {
    if (!pcl::Feature<PointInT, PointOutT>::initCompute ())
      return (false);
  }
  catch (const std::bad_alloc&)
  {
    PCL_ERROR ("[pcl_frontier::%s::compute] Out of memory building the neighbour search of "
               "%zu points.\n",
               getClassName ().c_str (), input_->size ());
    return (false);
  }
  for (const auto index : *indices_)
  {
    if (index < 0 || static_cast<std::size_t> (index) >= input_->size ())
    {
      PCL_ERROR ("[pcl_frontier::%s::compute] Index %d is out of range: the input cloud has %zu "
                 "points.\n",
                 getClassName ().c_str (), static_cast<int> (index), input_->size ());
      this->deinitCompute ();
      return (false);
    }
  }
  return (true);
}

template <typename PointInT, typename PointOutT>
void
pcl_frontier::MeanVectorEstimation<PointInT, PointOutT>::computeFeature (PointCloudOut& output)
{
  const double radius = search_parameter_;
  // The score of slot i from its neighbourhood's statistics (null: not finite or no neighbour).
  const auto score = [&] (std::ptrdiff_t i, NeighbourhoodStatistics* stats)
  {
    if (!stats)
      setInvalidFrontierScore (output[i]);
    else if (plane_projection_)
    {
      stats->fitPlane ();
      setFrontierScore (output[i], stats->tangentialOffset (), stats->neighbours, radius);
    }
    else
      setFrontierScore (output[i], stats->mean_offset, stats->neighbours, radius);
  };
  try
  {
    search::forEachNeighbourhood (*tree_, *input_, *indices_, radius, plane_projection_, threads_,
                                  score);
  }
  catch (const std::bad_alloc&)
  {
    PCL_ERROR ("[pcl_frontier::%s::compute] Out of memory for %zu points (LNR = %g m): the "
               "output is empty.\n",
               getClassName ().c_str (), indices_->size (), radius);
    output.clear ();
    output.width = output.height = 0;
    output.is_dense = true;
    return;
  }

  output.is_dense = true;
  for (const auto& point : output)
    if (!std::isfinite (point.score))
    {
      output.is_dense = false;
      break;
    }
}

#define PCL_INSTANTIATE_MeanVectorEstimation(T) \
  template class PCL_EXPORTS pcl_frontier::MeanVectorEstimation<T, pcl_frontier::FrontierScore>;
