/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file incremental_frontiers.h
 *  \brief IncrementalFrontiers: keeps the frontier scores and labels of a growing map up to
 *  date, rescoring only the points whose neighbourhood changed.
 */
#pragma once

#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/common/growing_array.h>
#include <pcl_frontier/common/point_types.h>
#include <pcl_frontier/mapping/see_through_removal.h>
#include <pcl_frontier/search/cell_hash.h>

#include <pcl/point_cloud.h>
#include <pcl/types.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

namespace pcl_frontier
{
  /** \brief IncrementalFrontiers keeps the FrontierScore and the frontier label of every point of
    * a map that only grows by appending (PointCloudMap's cloud), as a FrontierDetection over the
    * whole map would compute them.
    *
    * A point's neighbourhood within LNR changes only when a point is added within LNR of it, so
    * update() indexes the points appended since the last call in a search::CellHash (cells of
    * search::kBlockCellSizeInRadii LNR), collects the map points within LNR of them (the new
    * points included) and rescores just
    * those with the detector (same MPD, LNR, T and false-positive filters); when a test reads
    * the map farther than LNR (HoleFilter), the frontiers within its reach of the new points are
    * rescored too (FrontierTest::reach). Scores and labels are
    * identical, bit for bit, to a full recompute with any search (see neighbour_order.h).
    *
    * A map that also loses points (PointCloudMap's see-through removal) is followed by
    * update (removal) after the insert that removed them: the scores and labels are compacted
    * as the map was, the neighbour search is rebuilt over the map that remains, and the points
    * whose neighbourhood lost a point (within LNR of a removed one; within the detector's reach
    * when a test reads farther) are rescored with the appended points' neighbourhoods, so the
    * result is again that of a full recompute.
    *
    * \code
    * pcl_frontier::PointCloudMap<pcl::PointXYZ> map;
    * pcl_frontier::IncrementalFrontiers<pcl::PointXYZ> frontiers;
    * frontiers.getDetector ()->addFalsePositiveFilter (
    *     pcl::make_shared<pcl_frontier::NeighbourCountFilter<pcl::PointXYZ>> ());
    * frontiers.setInputCloud (map.getCloud ());
    * for (const auto& [scan, pose] : scans)
    * {
    *   map.insert (*scan, pose);
    *   const auto changes = frontiers.update ();   // became_frontier, stopped_frontier
    * }
    * \endcode
    *
    * Memory beyond the points: the CellHash (23 to 24 bytes per point on a tunnel surface), one
    * FrontierScore (20 bytes, in a GrowingArray that grows without copying), one label byte and
    * one work byte per point (doc/performance.md).
    * \ingroup mapping
    * \beyondmethod{the project's own incremental form of the method's detector}
    */
  template <typename PointT>
  class IncrementalFrontiers
  {
    public:
      using PointCloud = pcl::PointCloud<PointT>;
      using PointCloudConstPtr = typename PointCloud::ConstPtr;
      using Detector = FrontierDetection<PointT>;
      using DetectorPtr = typename Detector::Ptr;
      using ScoreCloud = pcl::PointCloud<FrontierScore>;

      /** \brief What one update() changed. All lists are ascending point indices. */
      struct Changes
      {
          /** \brief The points that were rescored (the new points and their LNR neighbours). */
          pcl::Indices rescored;
          /** \brief The points that are frontiers now and were not before (new points included). */
          pcl::Indices became_frontier;
          /** \brief The points that were frontiers and are not any more. */
          pcl::Indices stopped_frontier;
      };

      /** \brief A default detector: MPD 0.1 m, LNR 0.35 m, T 0.22, no false-positive filter,
        * all cores. */
      IncrementalFrontiers ();

      /** \brief Set the detector whose MPD, LNR, T, false-positive filters and thread count are
        * used; its input cloud, indices and search are set by this class. After changing any of
        * its parameters, call recompute() (a change of MPD, LNR or T is also noticed by update()). */
      void
      setDetector (const DetectorPtr& detector);

      /** \brief The detector (never null), to configure in place. */
      inline DetectorPtr
      getDetector () const
      {
        return (detector_);
      }

      /** \brief Set the map; it must only grow by appending points (PointCloudMap::getCloud()),
        * or lose points that update (removal) is told of. Its current points are scored by the
        * next update(). */
      void
      setInputCloud (const PointCloudConstPtr& cloud);

      /** \brief Index and score the points appended since the last call, and rescore the map
        * points within LNR of them, on at most one of the detector's threads per
        * kMinPointsPerThread (32768) points (threadCountForWork; the same result for any count). Empty changes (and a PCL_ERROR) on a parameter error or when
        * no cloud is set. */
      Changes
      update ();

      /** \brief update() after an insert that removed points from the map (see MapRemoval):
        * compact the scores and labels as \a removal says, rebuild the neighbour search over
        * the map that remains, and rescore the points within the detector's reach (at least
        * LNR) of a removed point together with the appended points and their neighbours. The
        * lists of the changes use the indices after the removal; the removed points are in none
        * of them. \a removal must be the one insert since the last update (its size_before is
        * the number of points scored); otherwise a PCL_WARN, and every point is scored again.
        * An empty removal is update(). */
      Changes
      update (const MapRemoval<PointT>& removal);

      /** \brief Score every point again (after a change of the detector's filters). */
      Changes
      recompute ();

      /** \brief One FrontierScore per map point (up to the last update()), in a GrowingArray:
        * the scores of a growing map are never copied when it grows. For a point cloud of them:
        * ScoreCloud cloud; cloud.assign (getScores ().begin (), getScores ().end (), width). */
      inline const GrowingArray<FrontierScore>&
      getScores () const
      {
        return (scores_);
      }

      /** \brief One label per map point: 1 frontier, 0 not (or not finite). */
      inline const std::vector<std::uint8_t>&
      getLabels () const
      {
        return (labels_);
      }

      /** \brief The frontier points, ascending. */
      pcl::Indices
      getFrontiers () const;

      /** \brief The neighbour search over the map that this class maintains (cell = 2 LNR); it can
        * be passed to other classes that search the same map. */
      inline typename search::CellHash<PointT>::ConstPtr
      getSearch () const
      {
        return (search_);
      }

      /** \brief Bytes held beyond the map's points: the CellHash, the scores, labels and marks. */
      std::size_t
      memoryBytes () const;

    private:
      /** \brief Mark the frontiers within the detector's reach of \a appended, when a
        * MapFrontierTest reads the map beyond LNR; whether it looked (it then marks anywhere). */
      bool
      markFrontiersWithinReach (const pcl::Indices& appended);

      /** \brief Mark the points of the map within \a radius of the removed \a points. */
      void
      markNearRemoved (const PointCloud& points, double radius);

      /** \brief The points to rescore after \a appended (the points appended to the map, already
        * indexed): those within LNR of them, they themselves, and the frontiers
        * markFrontiersWithinReach marks; ascending. */
      pcl::IndicesPtr
      affectedBy (const pcl::Indices& appended);

      /** \brief Score \a indices (ascending) and record the changes. */
      Changes
      rescore (const pcl::IndicesPtr& indices);

      DetectorPtr detector_;
      PointCloudConstPtr cloud_;
      typename search::CellHash<PointT>::Ptr search_;
      FrontierParameters indexed_parameters_;
      GrowingArray<FrontierScore> scores_;
      std::vector<std::uint8_t> labels_;
      /** \brief Work marks (all zero between calls), one per point; grown in place. */
      GrowingArray<std::uint8_t> marks_;
  };
} // namespace pcl_frontier

#ifdef PCL_NO_PRECOMPILE
#include <pcl_frontier/mapping/impl/incremental_frontiers.hpp>
#endif
