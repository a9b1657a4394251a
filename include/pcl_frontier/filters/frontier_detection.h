/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file frontier_detection.h
 *  \brief FrontierDetection: the frontier points of a map, as a pcl::FilterIndices.
 */
#pragma once

#include <pcl_frontier/filters/frontier_filter.h>

#include <vector>

namespace pcl_frontier
{
  /** \brief FrontierDetection keeps the points of a map that lie on a frontier, the border
    * between the explored surface and unexplored space (the mean-vector method).
    *
    * A point P_t is a candidate when ||P_t - P_m|| / LNR > T, where P_m is the mean of the map
    * points within LNR of P_t. The score also fires on the edges of objects; the false-positive
    * filters (NeighbourCountFilter, PlaneDistanceFilter, PlaneProjectionFilter) added with
    * addFalsePositiveFilter() then judge each candidate on the same neighbourhood, without
    * searching again, and a point is a frontier when every filter of the chain keeps it. The
    * filters' decisions use this detector's MPD, LNR and T; their own setters for those are
    * ignored in a chain.
    *
    * It drops into a pipeline right after pcl::VoxelGrid:
    * \code
    * pcl::VoxelGrid<pcl::PointXYZ> grid;          // the map at MPD
    * grid.setLeafSize (0.1f, 0.1f, 0.1f);
    * grid.setInputCloud (scan);
    * grid.filter (*map);
    * pcl_frontier::FrontierDetection<pcl::PointXYZ> fd;
    * fd.setInputCloud (map);
    * fd.setMinPointDistance (0.1);
    * fd.setRadiusSearch (0.35);
    * fd.setThreshold (0.22);
    * fd.addFalsePositiveFilter (pcl::make_shared<pcl_frontier::NeighbourCountFilter<pcl::PointXYZ>> ());
    * pcl::Indices frontiers;
    * fd.filter (frontiers);
    * \endcode
    * See FrontierFilter for setNegative, setKeepOrganized, removed indices, threads, errors and
    * getScores().
    * \ingroup filters
    */
  template <typename PointT>
  class FrontierDetection : public FrontierFilter<PointT>
  {
    public:
      using Ptr = pcl::shared_ptr<FrontierDetection<PointT> >;
      using ConstPtr = pcl::shared_ptr<const FrontierDetection<PointT> >;
      using FilterPtr = typename FrontierFilter<PointT>::Ptr;

      /** \brief Constructor.
        * \param[in] extract_removed_indices whether the removed indices are kept (default false)
        */
      explicit FrontierDetection (bool extract_removed_indices = false)
        : FrontierFilter<PointT> (extract_removed_indices)
      {
        filter_name_ = "FrontierDetection";
      }

      /** \brief Append a false-positive filter to the chain (empty by default: plain
        * detection). A candidate is a frontier when every filter of the chain keeps it. */
      inline void
      addFalsePositiveFilter (const FilterPtr& filter)
      {
        if (filter)
          filters_.push_back (filter);
      }

      /** \brief Replace the chain of false-positive filters (an empty vector: plain detection). */
      inline void
      setFalsePositiveFilters (const std::vector<FilterPtr>& filters)
      {
        filters_.clear ();
        for (const auto& filter : filters)
          addFalsePositiveFilter (filter);
      }

      /** \brief The chain of false-positive filters, in the order they are applied. */
      inline const std::vector<FilterPtr>&
      getFalsePositiveFilters () const
      {
        return (filters_);
      }

      /** \brief True when a filter of the chain reads the covariance. */
      bool
      needsCovariance () const override;

      /** \brief True when every filter of the chain keeps the candidate. */
      bool
      isFrontier (NeighbourhoodStatistics& stats, const FrontierParameters& params) const override;

      /** \brief Checks the parameters of every filter of the chain against \a params. */
      bool
      checkOwnParameters (const FrontierParameters& params) const override;

    protected:
      using FrontierFilter<PointT>::filter_name_;

      /** \brief The false-positive filters, applied in order. */
      std::vector<FilterPtr> filters_;
  };
} // namespace pcl_frontier

#ifdef PCL_NO_PRECOMPILE
#include <pcl_frontier/filters/impl/frontier_detection.hpp>
#endif
