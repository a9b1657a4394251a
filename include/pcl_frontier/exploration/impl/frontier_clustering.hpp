/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_frontier/exploration/frontier_clustering.h>

#include <pcl/common/centroid.h>
#include <pcl/common/eigen.h>
#include <pcl/common/point_tests.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

template <typename PointT>
void
pcl_frontier::FrontierClustering<PointT>::setScores (const FrontierFilter<PointT>& detector)
{
  scores_.reset (new ScoreCloud (detector.getScores ()));
  const auto indices = detector.getIndices ();
  if (indices)
    scored_indices_.reset (new pcl::Indices (*indices));
  else
    scored_indices_.reset ();
}

template <typename PointT>
bool
pcl_frontier::FrontierClustering<PointT>::checkParameters () const
{
  const char* name = getClassName ().c_str ();
  if (!(tolerance_ > 0.0) || !std::isfinite (tolerance_))
  {
    PCL_ERROR ("[pcl_frontier::%s::extract] Invalid cluster tolerance %g m: it must be positive "
               "and finite.\n",
               name, tolerance_);
    return (false);
  }
  if (min_size_ < 1 || max_size_ < min_size_)
  {
    PCL_ERROR ("[pcl_frontier::%s::extract] Invalid cluster sizes: minimum %u, maximum %u "
               "points (1 <= minimum <= maximum).\n",
               name, min_size_, max_size_);
    return (false);
  }
  if (!(stand_off_ >= 0.0) || !std::isfinite (stand_off_))
  {
    PCL_ERROR ("[pcl_frontier::%s::extract] Invalid stand-off %g m: it must be >= 0 and "
               "finite.\n",
               name, stand_off_);
    return (false);
  }
  if (!(size_weight_ >= 0.0) || !std::isfinite (size_weight_) || !(distance_weight_ >= 0.0) ||
      !std::isfinite (distance_weight_))
  {
    PCL_ERROR ("[pcl_frontier::%s::extract] Invalid utility weights: size %g per point, distance "
               "%g per metre (both must be >= 0 and finite).\n",
               name, size_weight_, distance_weight_);
    return (false);
  }
  if (!(min_coherence_ >= 0.0 && min_coherence_ < 1.0))
  {
    PCL_ERROR ("[pcl_frontier::%s::extract] Invalid minimum coherence %g: it must lie in "
               "[0, 1).\n",
               name, min_coherence_);
    return (false);
  }
  if (!robot_.allFinite ())
  {
    PCL_ERROR ("[pcl_frontier::%s::extract] Invalid robot position (%g, %g, %g): it must be "
               "finite.\n",
               name, robot_.x (), robot_.y (), robot_.z ());
    return (false);
  }
  if (!scores_)
  {
    PCL_ERROR ("[pcl_frontier::%s::extract] No frontier scores given (setScores).\n", name);
    return (false);
  }
  return (!input_ || checkScoredIndices ());
}

template <typename PointT>
bool
pcl_frontier::FrontierClustering<PointT>::checkScoredIndices () const
{
  const char* name = getClassName ().c_str ();
  const std::size_t map_size = input_->size ();
  if (!scored_indices_ && scores_->size () != map_size)
  {
    PCL_ERROR ("[pcl_frontier::%s::extract] %zu scores for a map of %zu points: without scored "
               "indices there must be one score per map point.\n",
               name, scores_->size (), map_size);
    return (false);
  }
  if (scored_indices_)
  {
    if (scores_->size () != scored_indices_->size ())
    {
      PCL_ERROR ("[pcl_frontier::%s::extract] %zu scores for %zu scored indices: there must be "
                 "one score per index.\n",
                 name, scores_->size (), scored_indices_->size ());
      return (false);
    }
    for (const auto index : *scored_indices_)
      if (index < 0 || static_cast<std::size_t> (index) >= map_size)
      {
        PCL_ERROR ("[pcl_frontier::%s::extract] Scored index %d is out of range: the input "
                   "cloud has %zu points.\n",
                   name, static_cast<int> (index), map_size);
        return (false);
      }
  }
  if (indices_)
    for (const auto index : *indices_)
      if (index < 0 || static_cast<std::size_t> (index) >= map_size)
      {
        PCL_ERROR ("[pcl_frontier::%s::extract] Frontier index %d is out of range: the input "
                   "cloud has %zu points.\n",
                   name, static_cast<int> (index), map_size);
        return (false);
      }
  return (true);
}

template <typename PointT>
void
pcl_frontier::FrontierClustering<PointT>::describeCluster (
  const pcl::Indices& frontier, const std::vector<Eigen::Vector3f>& directions,
  FrontierCluster& cluster) const
{
  const PointCloud& cloud = *input_;

  // Centroid and principal axes (PCL's shifted single-pass covariance, in double).
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero ();
  Eigen::Vector4d mean = Eigen::Vector4d::Zero ();
  pcl::computeMeanAndCovarianceMatrix (cloud, cluster.indices, covariance, mean);
  const Eigen::Vector3d centroid = mean.head<3> ();
  Eigen::Matrix3d vectors;
  Eigen::Vector3d values; // ascending
  pcl::eigen33 (covariance, vectors, values);
  Eigen::Matrix3d axes;
  for (int k = 0; k < 2; ++k)
  {
    Eigen::Vector3d axis = vectors.col (2 - k);
    Eigen::Index largest = 0;
    axis.cwiseAbs ().maxCoeff (&largest);
    if (axis[largest] < 0.0)
      axis = -axis;
    axes.col (k) = axis;
  }
  axes.col (2) = axes.col (0).cross (axes.col (1)).normalized ();

  // Oriented bounding box; mean unit direction; point nearest to the centroid.
  Eigen::Vector3d low = Eigen::Vector3d::Constant (std::numeric_limits<double>::infinity ());
  Eigen::Vector3d high = -low;
  Eigen::Vector3d direction_sum = Eigen::Vector3d::Zero ();
  std::size_t with_direction = 0;
  double nearest = std::numeric_limits<double>::infinity ();
  for (const auto index : cluster.indices) // ascending: the sums do not depend on input order
  {
    const Eigen::Vector3d p = cloud[index].getVector3fMap ().template cast<double> ();
    const Eigen::Vector3d local = axes.transpose () * (p - centroid);
    low = low.cwiseMin (local);
    high = high.cwiseMax (local);
    const double sqr_distance = (p - centroid).squaredNorm ();
    if (sqr_distance < nearest)
    {
      nearest = sqr_distance;
      cluster.nearest_index = index;
    }
    const auto slot =
      std::lower_bound (frontier.begin (), frontier.end (), index) - frontier.begin ();
    const Eigen::Vector3d d = directions[slot].template cast<double> ();
    if (d.squaredNorm () > 0.0)
    {
      direction_sum += d;
      ++with_direction;
    }
  }

  cluster.centroid = centroid.cast<float> ();
  cluster.axes = axes.cast<float> ();
  cluster.extent = (high - low).cast<float> ();
  cluster.box_center = (centroid + axes * (0.5 * (low + high))).cast<float> ();

  const double coherence =
    with_direction > 0 ? direction_sum.norm () / static_cast<double> (with_direction) : 0.0;
  cluster.coherence = static_cast<float> (coherence);
  Eigen::Vector3d direction = Eigen::Vector3d::Zero ();
  if (with_direction > 0 && coherence >= min_coherence_ && direction_sum.norm () > 0.0)
    direction = direction_sum.normalized ();
  cluster.direction = direction.cast<float> ();
  const Eigen::Vector3d goal = centroid + stand_off_ * direction;
  cluster.goal = goal.cast<float> ();
  cluster.heading = (direction.x () == 0.0 && direction.y () == 0.0)
                      ? 0.0f
                      : static_cast<float> (std::atan2 (direction.y (), direction.x ()));
  const double distance = (goal - robot_.cast<double> ()).norm ();
  cluster.distance = static_cast<float> (distance);
  cluster.utility = static_cast<float> (size_weight_ * static_cast<double> (cluster.size ()) -
                                        distance_weight_ * distance);
}

template <typename PointT>
pcl::IndicesPtr
pcl_frontier::FrontierClustering<PointT>::finiteFrontier () const
{
  const PointCloud& cloud = *input_;
  pcl::IndicesPtr frontier (new pcl::Indices);
  frontier->reserve (indices_->size ());
  for (const auto index : *indices_)
    if (pcl::isXYZFinite (cloud[index]))
      frontier->push_back (index);
  std::sort (frontier->begin (), frontier->end ());
  frontier->erase (std::unique (frontier->begin (), frontier->end ()), frontier->end ());
  return (frontier);
}

template <typename PointT>
bool
pcl_frontier::FrontierClustering<PointT>::frontierDirections (
  const pcl::Indices& frontier, std::vector<Eigen::Vector3f>& directions) const
{
  const char* name = getClassName ().c_str ();
  directions.assign (frontier.size (), Eigen::Vector3f::Zero ());
  std::vector<std::uint8_t> has_score (frontier.size (), 0);
  auto take = [&] (std::size_t slot, const FrontierScore& score)
  {
    const Eigen::Vector3f d (score.direction_x, score.direction_y, score.direction_z);
    const float norm = d.norm ();
    directions[slot] =
      (std::isfinite (norm) && norm > 0.0f) ? Eigen::Vector3f (d / norm) : Eigen::Vector3f::Zero ();
    has_score[slot] = 1;
  };
  if (!scored_indices_)
  {
    for (std::size_t slot = 0; slot < frontier.size (); ++slot)
      take (slot, (*scores_)[frontier[slot]]);
  }
  else
  {
    std::unordered_map<pcl::index_t, std::size_t> slot_of;
    slot_of.reserve (frontier.size ());
    for (std::size_t slot = 0; slot < frontier.size (); ++slot)
      slot_of.emplace (frontier[slot], slot);
    for (std::size_t k = 0; k < scored_indices_->size (); ++k)
    {
      const auto it = slot_of.find ((*scored_indices_)[k]);
      if (it != slot_of.end () && !has_score[it->second])
        take (it->second, (*scores_)[k]);
    }
  }
  for (std::size_t slot = 0; slot < frontier.size (); ++slot)
    if (!has_score[slot])
    {
      PCL_ERROR ("[pcl_frontier::%s::extract] Frontier index %d has no score: the scores belong "
                 "to other indices than the frontier indices came from.\n",
                 name, static_cast<int> (frontier[slot]));
      return (false);
    }
  return (true);
}

template <typename PointT>
void
pcl_frontier::FrontierClustering<PointT>::extract (std::vector<FrontierCluster>& clusters)
{
  clusters.clear ();
  const char* name = getClassName ().c_str ();
  if (!input_)
  {
    PCL_ERROR ("[pcl_frontier::%s::extract] No input cloud given.\n", name);
    return;
  }
  if (!initCompute ()) // without setIndices: every map point is a frontier point
    return;
  if (!checkParameters ())
  {
    deinitCompute ();
    return;
  }

  const pcl::IndicesPtr frontier = finiteFrontier ();
  if (frontier->empty ())
  {
    deinitCompute ();
    return;
  }
  std::vector<Eigen::Vector3f> directions;
  if (!frontierDirections (*frontier, directions))
  {
    deinitCompute ();
    return;
  }

  // Euclidean connectivity, by PCL.
  pcl::EuclideanClusterExtraction<PointT> extraction;
  if (!search_)
    search_.reset (new pcl::search::KdTree<PointT> (false));
  extraction.setSearchMethod (search_);
  extraction.setInputCloud (input_);
  extraction.setIndices (frontier);
  extraction.setClusterTolerance (tolerance_);
  extraction.setMinClusterSize (min_size_);
  extraction.setMaxClusterSize (max_size_);
  std::vector<pcl::PointIndices> groups;
  extraction.extract (groups);

  clusters.resize (groups.size ());
  for (std::size_t c = 0; c < groups.size (); ++c)
  {
    clusters[c].indices = std::move (groups[c].indices); // PCL sorts them ascending
    describeCluster (*frontier, directions, clusters[c]);
  }
  std::sort (clusters.begin (), clusters.end (),
             [] (const FrontierCluster& a, const FrontierCluster& b)
             {
               if (a.utility != b.utility)
                 return (a.utility > b.utility);
               if (a.size () != b.size ())
                 return (a.size () > b.size ());
               return (a.indices.front () < b.indices.front ());
             });
  deinitCompute ();
}

#define PCL_INSTANTIATE_FrontierClustering(T) \
  template class PCL_EXPORTS pcl_frontier::FrontierClustering<T>;
