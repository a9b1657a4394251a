/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_frontier/filters/frontier_filter.h>
#include <pcl_frontier/common/growing_array.h>
#include <pcl_frontier/common/thread_count.h>
#include <pcl_frontier/search/neighbourhood_loop.h>
#include <pcl_frontier/features/frontier_confidence.h>

#include <pcl/common/point_tests.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <new>

template <typename PointT>
pcl_frontier::FrontierFilter<PointT>::FrontierFilter (bool extract_removed_indices,
                                                      const char* name)
  : pcl::FilterIndices<PointT> (extract_removed_indices)
{
  filter_name_ = name;
  input_ = no_input_;
  setNumberOfThreads (0);
}

template <typename PointT>
bool
pcl_frontier::FrontierFilter<PointT>::canFilter () const
{
  if (input_ == no_input_)
  {
    PCL_ERROR ("[pcl_frontier::%s::filter] No input cloud given.\n", getClassName ().c_str ());
    return (false);
  }
  return (checkParameters ());
}

template <typename PointT>
void
pcl_frontier::FrontierFilter<PointT>::setNumberOfThreads (unsigned int nr_threads)
{
  threads_ = threadCount (nr_threads);
}

template <typename PointT>
bool
pcl_frontier::FrontierFilter<PointT>::needsCovariance () const
{
  for (const auto& test : tests_)
    if (test->needsCovariance ())
      return (true);
  return (false);
}

template <typename PointT>
double
pcl_frontier::FrontierFilter<PointT>::getReach () const
{
  double reach = params_.radius;
  for (const auto& test : tests_)
    reach = std::max (reach, test->reach (params_));
  return (reach);
}

template <typename PointT>
bool
pcl_frontier::FrontierFilter<PointT>::isFrontier (NeighbourhoodStatistics& stats,
                                                  const FrontierParameters& params) const
{
  for (const auto& test : tests_)
    if (!test->accept (stats, params))
      return (false);
  return (true);
}

template <typename PointT>
bool
pcl_frontier::FrontierFilter<PointT>::checkOwnParameters (const FrontierParameters& params) const
{
  for (const auto& test : tests_)
    if (!test->checkParameters (params, getClassName ().c_str ()))
      return (false);
  return (true);
}

template <typename PointT>
bool
pcl_frontier::FrontierFilter<PointT>::checkParameters () const
{
  const char* name = getClassName ().c_str ();
  const double mpd = params_.min_point_distance;
  const double lnr = params_.radius;
  const double t = params_.threshold;
  if (!(mpd > 0.0) || !std::isfinite (mpd))
  {
    PCL_ERROR ("[pcl_frontier::%s::filter] Invalid minimal point distance MPD = %g m: it must be "
               "positive and finite.\n",
               name, mpd);
    return (false);
  }
  if (!(lnr > 0.0) || !std::isfinite (lnr))
  {
    PCL_ERROR ("[pcl_frontier::%s::filter] Invalid local neighbourhood radius LNR = %g m: it must "
               "be positive and finite.\n",
               name, lnr);
    return (false);
  }
  if (!(lnr > mpd))
  {
    PCL_ERROR ("[pcl_frontier::%s::filter] Invalid local neighbourhood radius LNR = %g m: it must "
               "exceed the minimal point distance MPD = %g m (LNR / MPD = 3 to 4 is "
               "recommended).\n",
               name, lnr, mpd);
    return (false);
  }
  if (!(t > 0.0 && t < 1.0))
  {
    PCL_ERROR ("[pcl_frontier::%s::filter] Invalid threshold T = %g: it must lie in (0, 1).\n",
               name, t);
    return (false);
  }
  if (indices_ && input_)
    for (const auto index : *indices_)
      if (index < 0 || static_cast<std::size_t> (index) >= input_->size ())
      {
        PCL_ERROR ("[pcl_frontier::%s::filter] Index %d is out of range: the input cloud has %zu "
                   "points.\n",
                   name, static_cast<int> (index), input_->size ());
        return (false);
      }
  if (decision_ != FrontierDecision::PlainScore && !std::isfinite (confidence_threshold_))
  {
    PCL_ERROR ("[pcl_frontier::%s::filter] Invalid confidence threshold %g: it must be finite.\n",
               name, confidence_threshold_);
    return (false);
  }
  return (checkOwnParameters (params_));
}

template <typename PointT>
void
pcl_frontier::FrontierFilter<PointT>::clearOnOutOfMemory ()
{
  pcl::Indices ().swap (*removed_indices_);
  ScoreCloud ().swap (scores_);
}

template <typename PointT>
void
pcl_frontier::FrontierFilter<PointT>::prepareWholeCloudIndices ()
{
  if (input_)
    reserveWholeCloudIndices (indices_, fake_indices_, input_->size (), threads_);
}

template <typename PointT>
void
pcl_frontier::FrontierFilter<PointT>::applyFilter (PointCloud& output)
{
  if (!canFilter ())
  {
    output.clear ();
    removed_indices_->clear ();
    scores_.clear ();
    return;
  }
  try
  {
    pcl::FilterIndices<PointT>::applyFilter (output);
  }
  catch (const std::bad_alloc&) // copying the kept points; applyFilter (indices) catches its own
  {
    PCL_ERROR ("[pcl_frontier::%s::filter] Out of memory copying the result: it is empty.\n",
               getClassName ().c_str ());
    output.clear ();
    clearOnOutOfMemory ();
  }
}

template <typename PointT>
void
pcl_frontier::FrontierFilter<PointT>::applyFilter (pcl::Indices& indices)
{
  indices.clear ();
  removed_indices_->clear ();
  if (!canFilter ())
  {
    scores_.clear ();
    return;
  }
  // Out of memory (a map larger than the machine) gives a PCL_ERROR and an empty result, never
  // an abort; no exception crosses the OpenMP region: its body records the failure in a flag.
  try
  {
    applyFilterIndices (indices);
  }
  catch (const std::bad_alloc&)
  {
    PCL_ERROR ("[pcl_frontier::%s::filter] Out of memory for %zu points (LNR = %g m): the "
               "result is empty.\n",
               getClassName ().c_str (), indices_->size (), params_.radius);
    pcl::Indices ().swap (indices);
    clearOnOutOfMemory ();
  }
}

template <typename PointT>
void
pcl_frontier::FrontierFilter<PointT>::prepareScoresAndSearch ()
{
  // Every slot is written by decideFrontiers(): scores of the same size are kept as they are,
  // not cleared and filled with zeros first.
  reserveFreshPages (scores_.points, indices_->size (), threads_);
  scores_.resize (indices_->size ());
  scores_.header = input_->header;
  if (indices_->empty ())
    return;
  if (!search_)
  {
    // Sized for the block path now: the data-fit check's radius searches come first.
    const auto hash =
      pcl::make_shared<search::CellHash<PointT> > (search::kBlockCellSizeInRadii * params_.radius);
    setSearchMethod (hash);
    own_search_ = hash;
  }
  if (own_search_)
    own_search_->setNumberOfThreads (threads_);
  if (search_->getInputCloud () != input_)
    search_->setInputCloud (input_);
  if (warn_on_unfit_data_)
    warnIfUnfitData ();
}

template <typename PointT>
void
pcl_frontier::FrontierFilter<PointT>::applyFilterIndices (pcl::Indices& indices)
{
  prepareScoresAndSearch ();
  if (indices_->empty ())
    return;
  // Written once per slot by decideFrontiers().
  std::vector<std::uint8_t> labels;
  reserveFreshPages (labels, indices_->size (), threads_);
  labels.resize (indices_->size ());
  decideFrontiers (labels);
  compactFrontiers (labels, indices);
}

template <typename PointT>
void
pcl_frontier::FrontierFilter<PointT>::decideFrontiers (std::vector<std::uint8_t>& labels)
{
  const FrontierParameters params = params_;
  const FrontierDecision decision = decision_;
  const double confidence_threshold = confidence_threshold_;
  const bool with_covariance = needsCovariance () || decision != FrontierDecision::PlainScore;
  const Search& search = *search_;
  const PointCloud& cloud = *input_;
  // The tests that read the map beyond the neighbourhood; they run last, on the survivors.
  std::vector<const MapFrontierTest<PointT>*> map_tests;
  for (const auto& test : tests_)
    if (const auto* map_test = dynamic_cast<const MapFrontierTest<PointT>*> (test.get ()))
      map_tests.push_back (map_test);

  // The decision rule for slot i from its neighbourhood's statistics (null: not finite or no
  // neighbour).
  const auto decide = [&] (std::ptrdiff_t i, NeighbourhoodStatistics* stats)
  {
    if (!stats)
    {
      setInvalidFrontierScore (scores_[i]);
      labels[i] = kInvalid;
      return;
    }
    setFrontierScore (scores_[i], stats->mean_offset, stats->neighbours, params.radius);
    bool candidate = static_cast<double> (scores_[i].score) > params.threshold;
    if (decision == FrontierDecision::Confidence)
      candidate = frontierConfidence (*stats, params.radius) > confidence_threshold;
    bool frontier = candidate && isFrontier (*stats, params);
    for (auto it = map_tests.begin (); frontier && it != map_tests.end (); ++it)
      frontier = (*it)->acceptOnMap (cloud, search, (*indices_)[i], *stats, params);
    labels[i] = frontier ? kFrontier : kInterior;
  };
  search::forEachNeighbourhood (search, cloud, *indices_, params.radius, with_covariance, threads_,
                                decide);
}

template <typename PointT>
void
pcl_frontier::FrontierFilter<PointT>::compactFrontiers (const std::vector<std::uint8_t>& labels,
                                                        pcl::Indices& indices)
{
  scores_.width = static_cast<std::uint32_t> (scores_.size ());
  scores_.height = 1;
  scores_.is_dense = true;
  const std::uint8_t wanted = negative_ ? kInterior : kFrontier;
  const auto size = static_cast<std::ptrdiff_t> (labels.size ());
  for (std::ptrdiff_t i = 0; i < size; ++i)
  {
    if (labels[i] == kInvalid)
      scores_.is_dense = false;
    if (labels[i] == wanted)
      indices.push_back ((*indices_)[i]);
    else if (extract_removed_indices_)
      removed_indices_->push_back ((*indices_)[i]);
  }
}

template <typename PointT>
void
pcl_frontier::FrontierFilter<PointT>::warnIfUnfitData ()
{
  if (fit_checked_input_ == input_.get () &&
      fit_checked_params_.min_point_distance == params_.min_point_distance &&
      fit_checked_params_.radius == params_.radius)
    return;
  fit_checked_input_ = input_.get ();
  fit_checked_params_ = params_;
  const PointSpacing spacing =
    estimatePointSpacing (*input_, *search_, params_.radius, indices_.get ());
  DataFitFixes fixes;
  fixes.voxel = "pcl::VoxelGrid (leaf size)";
  const std::string warning =
    describeDataFit (spacing, params_.min_point_distance, params_.radius, fixes);
  if (!warning.empty ())
    PCL_WARN ("[pcl_frontier::%s::filter] %s\n", getClassName ().c_str (), warning.c_str ());
}

#define PCL_INSTANTIATE_FrontierFilter(T) \
  template class PCL_EXPORTS pcl_frontier::FrontierFilter<T>;
