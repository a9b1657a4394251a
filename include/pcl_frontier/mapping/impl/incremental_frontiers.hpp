/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_frontier/filters/impl/frontier_detection.hpp>
#include <pcl_frontier/mapping/incremental_frontiers.h>
#include <pcl_frontier/common/thread_count.h>
#include <pcl_frontier/search/cell_hash.h>

#include <numeric>

template <typename PointT>
pcl_frontier::IncrementalFrontiers<PointT>::IncrementalFrontiers () : detector_ (new Detector)
{
}

template <typename PointT>
void
pcl_frontier::IncrementalFrontiers<PointT>::setDetector (const DetectorPtr& detector)
{
  if (!detector)
  {
    PCL_ERROR ("[pcl_frontier::IncrementalFrontiers::setDetector] Null detector; keeping the "
               "current one.\n");
    return;
  }
  detector_ = detector;
  search_.reset (); // the next update() recomputes
}

template <typename PointT>
void
pcl_frontier::IncrementalFrontiers<PointT>::setInputCloud (const PointCloudConstPtr& cloud)
{
  cloud_ = cloud;
  search_.reset ();
  scores_.clear ();
  labels_.clear ();
}

template <typename PointT>
pcl::Indices
pcl_frontier::IncrementalFrontiers<PointT>::getFrontiers () const
{
  pcl::Indices frontiers;
  for (std::size_t i = 0; i < labels_.size (); ++i)
    if (labels_[i])
      frontiers.push_back (static_cast<pcl::index_t> (i));
  return (frontiers);
}

template <typename PointT>
std::size_t
pcl_frontier::IncrementalFrontiers<PointT>::memoryBytes () const
{
  return ((search_ ? search_->memoryBytes () : 0) + scores_.memoryBytes () + labels_.capacity () +
          marks_.memoryBytes ());
}

template <typename PointT>
typename pcl_frontier::IncrementalFrontiers<PointT>::Changes
pcl_frontier::IncrementalFrontiers<PointT>::rescore (const pcl::IndicesPtr& indices)
{
  Changes changes;
  detector_->setNegative (false);
  detector_->setInputCloud (cloud_);
  detector_->setIndices (indices);
  detector_->setSearchMethod (search_);
  pcl::Indices frontiers;
  detector_->filter (frontiers);
  const ScoreCloud& scores = detector_->getScores ();
  if (scores.size () != indices->size ())
    return (changes); // parameter error, reported by the detector
  std::size_t f = 0;
  for (std::size_t k = 0; k < indices->size (); ++k)
  {
    const auto index = (*indices)[k];
    std::uint8_t label = 0;
    if (f < frontiers.size () && frontiers[f] == index)
    {
      label = 1;
      ++f;
    }
    scores_[index] = scores[k];
    if (label != labels_[index])
      (label ? changes.became_frontier : changes.stopped_frontier).push_back (index);
    labels_[index] = label;
  }
  // The detector's copy of the scores is no longer needed (after recompute() it holds one per
  // map point).
  detector_->releaseScores ();
  // Nor its indices: a removal may shrink the map below them, and its parameter check would
  // then refuse the next update.
  detector_->setIndices (pcl::make_shared<pcl::Indices> ());
  changes.rescored = *indices;
  return (changes);
}

template <typename PointT>
bool
pcl_frontier::IncrementalFrontiers<PointT>::markFrontiersWithinReach (const pcl::Indices& appended)
{
  const double reach = detector_->getReach ();
  if (!(reach > detector_->getParameters ().radius) || appended.empty ())
    return (false);
  // Beyond LNR an added point changes no statistics and can only make a frontier fail a
  // MapFrontierTest (FrontierTest::reach), so the frontiers within reach are all to retest.
  search::CellHash<PointT> added (reach);
  added.setNumberOfThreads (1);
  added.setInputCloud (cloud_, pcl::make_shared<const pcl::Indices> (appended));
  pcl::Indices found;
  std::vector<float> sqr_distances;
  for (std::size_t i = 0; i < labels_.size (); ++i)
    if (labels_[i] && added.radiusSearch ((*cloud_)[i], reach, found, sqr_distances, 1) > 0)
      marks_[i] = 1;
  return (true);
}

template <typename PointT>
typename pcl_frontier::IncrementalFrontiers<PointT>::Changes
pcl_frontier::IncrementalFrontiers<PointT>::recompute ()
{
  if (!cloud_)
  {
    PCL_ERROR ("[pcl_frontier::IncrementalFrontiers::recompute] No input cloud given.\n");
    return (Changes ());
  }
  if (!detector_->checkParameters ())
    return (Changes ());
  const FrontierParameters params = detector_->getParameters ();
  search_.reset (new search::CellHash<PointT> (search::kBlockCellSizeInRadii * params.radius));
  search_->setInputCloud (cloud_);
  indexed_parameters_ = params;
  const std::size_t n = cloud_->size ();
  scores_.resize (n);
  labels_.resize (n, 0);
  pcl::IndicesPtr all (new pcl::Indices (n));
  std::iota (all->begin (), all->end (), 0);
  return (rescore (all));
}

template <typename PointT>
pcl::IndicesPtr
pcl_frontier::IncrementalFrontiers<PointT>::affectedBy (const pcl::Indices& appended)
{
  const FrontierParameters params = detector_->getParameters ();
  const std::size_t n = cloud_->size ();
  // The marks grow in place (GrowingArray: fresh pages are zero, none is copied).
  if (marks_.size () < n)
    marks_.resize (n);

  // The points whose LNR neighbourhood gained a point: the LNR neighbours of the new points
  // (the distance test is symmetric, bit for bit), the new points included. The marks are set
  // by atomic stores (several threads may mark one point); [lowest, highest] bounds them, so
  // that only that range is read back, not the whole map.
  struct NoScratch
  {
  };
  std::uint8_t* const marks = marks_.data ();
  std::atomic<std::uint32_t> lowest (static_cast<std::uint32_t> (scores_.size ()));
  std::atomic<std::uint32_t> highest (static_cast<std::uint32_t> (n - 1));
  using List = typename search::CellHash<PointT>::NeighbourList;
  search_->template forEachNeighbourList<NoScratch> (
    *cloud_, appended, params.radius,
    threadCountForWork (detector_->getNumberOfThreads (), appended.size ()),
    [marks, &lowest, &highest] (std::ptrdiff_t, List* list, NoScratch&)
    {
      if (!list || list->count == 0)
        return;
      std::uint32_t lo = list->index[list->selected[0]], hi = lo;
      for (std::size_t k = 0; k < list->count; ++k)
      {
        const std::uint32_t index = list->index[list->selected[k]];
        __atomic_store_n (marks + index, std::uint8_t{1}, __ATOMIC_RELAXED);
        lo = std::min (lo, index);
        hi = std::max (hi, index);
      }
      for (std::uint32_t seen = lowest.load (std::memory_order_relaxed);
           lo < seen && !lowest.compare_exchange_weak (seen, lo, std::memory_order_relaxed);)
      {
      }
      for (std::uint32_t seen = highest.load (std::memory_order_relaxed);
           hi > seen && !highest.compare_exchange_weak (seen, hi, std::memory_order_relaxed);)
      {
      }
    });
  for (const auto index : appended)
    marks[index] = 1;
  std::size_t first = lowest.load (), last = highest.load ();
  if (markFrontiersWithinReach (appended))
  {
    first = 0;
    last = n - 1;
  }

  pcl::IndicesPtr affected (new pcl::Indices);
  for (std::size_t i = first; i <= last; ++i)
    if (marks[i])
    {
      affected->push_back (static_cast<pcl::index_t> (i));
      marks[i] = 0;
    }
  return (affected);
}

template <typename PointT>
typename pcl_frontier::IncrementalFrontiers<PointT>::Changes
pcl_frontier::IncrementalFrontiers<PointT>::update ()
{
  if (!cloud_)
  {
    PCL_ERROR ("[pcl_frontier::IncrementalFrontiers::update] No input cloud given.\n");
    return (Changes ());
  }
  if (cloud_->size () < scores_.size ())
  {
    PCL_ERROR ("[pcl_frontier::IncrementalFrontiers::update] The map shrank from %zu to %zu "
               "points; scoring it again.\n",
               scores_.size (), cloud_->size ());
    scores_.clear ();
    labels_.clear ();
    return (recompute ());
  }
  const FrontierParameters params = detector_->getParameters ();
  if (!search_ || params.radius != indexed_parameters_.radius ||
      params.min_point_distance != indexed_parameters_.min_point_distance ||
      params.threshold != indexed_parameters_.threshold)
    return (recompute ());
  if (!detector_->checkParameters ())
    return (Changes ());

  const std::size_t n = cloud_->size ();
  if (n == scores_.size ())
    return (Changes ());
  const pcl::Indices appended = search_->addAppendedPoints ();
  const pcl::IndicesPtr affected = affectedBy (appended);
  // The scores grow in place (GrowingArray); the labels' room grows by a quarter at a time,
  // not the vector's doubling, into fresh pages faulted in at once.
  if (n > labels_.capacity ())
    growInFreshPages (labels_, std::max (n, labels_.capacity () + labels_.capacity () / 4), n,
                      detector_->getNumberOfThreads ());
  scores_.resize (n);
  labels_.resize (n, 0);
  // A scan's few thousand points run on one thread per kMinPointsPerThread of them (the same
  // scores for any count); the detector keeps its own setting.
  const unsigned int threads = detector_->getNumberOfThreads ();
  detector_->setNumberOfThreads (threadCountForWork (threads, affected->size ()));
  Changes changes = rescore (affected);
  detector_->setNumberOfThreads (threads);
  return (changes);
}

template <typename PointT>
void
pcl_frontier::IncrementalFrontiers<PointT>::markNearRemoved (const PointCloud& points,
                                                             double radius)
{
  // The distance test is symmetric, bit for bit: the points within radius of a removed point
  // are those whose neighbourhood held it.
  pcl::Indices found;
  std::vector<float> sqr_distances;
  for (const PointT& p : points)
  {
    search_->radiusSearch (p, radius, found, sqr_distances);
    for (const auto j : found)
      marks_[j] = 1;
  }
}

template <typename PointT>
typename pcl_frontier::IncrementalFrontiers<PointT>::Changes
pcl_frontier::IncrementalFrontiers<PointT>::update (const MapRemoval<PointT>& removal)
{
  if (removal.empty ())
    return (update ());
  if (!cloud_)
  {
    PCL_ERROR ("[pcl_frontier::IncrementalFrontiers::update] No input cloud given.\n");
    return (Changes ());
  }
  const FrontierParameters params = detector_->getParameters ();
  const std::size_t remaining = removal.size_before - removal.removed.size ();
  if (removal.size_before != scores_.size () || cloud_->size () < remaining || !search_ ||
      params.radius != indexed_parameters_.radius ||
      params.min_point_distance != indexed_parameters_.min_point_distance ||
      params.threshold != indexed_parameters_.threshold)
  {
    if (removal.size_before != scores_.size ())
      PCL_WARN ("[pcl_frontier::IncrementalFrontiers::update] The removal is of a map of %zu "
                "points, %zu were scored; scoring every point again.\n",
                removal.size_before, scores_.size ());
    scores_.clear ();
    labels_.clear ();
    return (recompute ());
  }
  if (!detector_->checkParameters ())
    return (Changes ());
  removal.compact (scores_);
  removal.compact (labels_);
  // The map that remains, appended points included, indexed afresh.
  const std::size_t n = cloud_->size ();
  search_.reset (new search::CellHash<PointT> (search::kBlockCellSizeInRadii * params.radius));
  search_->setNumberOfThreads (detector_->getNumberOfThreads ());
  search_->setInputCloud (cloud_);
  if (marks_.size () < n)
    marks_.resize (n);
  pcl::Indices appended (n - remaining);
  std::iota (appended.begin (), appended.end (), static_cast<pcl::index_t> (remaining));
  PointCloud appended_points;
  for (const auto index : appended)
  {
    appended_points.push_back ((*cloud_)[index]);
    marks_[index] = 1;
  }
  // Within LNR a neighbourhood changes; beyond it, within the reach of a MapFrontierTest, a
  // label may flip either way where a point went, and only a frontier where one came.
  markNearRemoved (appended_points, params.radius);
  markNearRemoved (removal.points, std::max (params.radius, detector_->getReach ()));
  scores_.resize (remaining);
  labels_.resize (remaining);
  markFrontiersWithinReach (appended);
  pcl::IndicesPtr affected (new pcl::Indices);
  for (std::size_t i = 0; i < n; ++i)
    if (marks_[i])
    {
      affected->push_back (static_cast<pcl::index_t> (i));
      marks_[i] = 0;
    }
  scores_.resize (n);
  labels_.resize (n, 0);
  return (rescore (affected));
}

#define PCL_INSTANTIATE_IncrementalFrontiers(T) \
  template class PCL_EXPORTS pcl_frontier::IncrementalFrontiers<T>;
