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
    * points within LNR of P_t. The score also fires on the edges of objects; the chain of
    * FrontierTest objects (NeighbourCountTest, PlaneDistanceTest, PlaneProjectionTest,
    * DensityRelativeCountTest) added with addFrontierTest() then judges each candidate on the
    * same neighbourhood, without searching again, and a point is a frontier when every test of
    * the chain keeps it. A test holds only its own threshold; MPD, LNR, T, the search and the
    * threads are this detector's.
    *
    * addFalsePositiveFilter() takes a false-positive filter (NeighbourCountFilter, ...) instead
    * and adds its test: the filter's own MPD, LNR, T, search and threads are not used.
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
    * fd.addFrontierTest (pcl::make_shared<pcl_frontier::NeighbourCountTest> ());
    * pcl::Indices frontiers;
    * fd.filter (frontiers);
    * \endcode
    * With no setSearchMethod(), as here, it searches a search::CellHash that it builds on the
    * first filter() call and keeps for the next ones on the same cloud.
    * See FrontierFilter for the search, setNegative, setKeepOrganized, removed indices, threads,
    * errors and getScores().
    * \ingroup filters
    * \methodsource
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
        : FrontierFilter<PointT> (extract_removed_indices, "FrontierDetection")
      {
      }

      /** \brief Append a test to the chain (empty by default: plain detection); a null test is
        * ignored. A candidate is a frontier when every test of the chain keeps it. */
      inline void
      addFrontierTest (const FrontierTest::ConstPtr& test)
      {
        if (test)
          tests_.push_back (test);
      }

      /** \brief Replace the chain of tests (an empty vector: plain detection). */
      inline void
      setFrontierTests (const std::vector<FrontierTest::ConstPtr>& tests)
      {
        tests_.clear ();
        for (const auto& test : tests)
          addFrontierTest (test);
      }

      /** \brief Append the tests of a false-positive filter (its one test; a detector's whole
        * chain) to the chain; a null filter is ignored. Only the tests take part: the filter's
        * MPD, LNR, T, search and threads are not used, this detector's are. */
      inline void
      addFalsePositiveFilter (const FilterPtr& filter)
      {
        if (!filter)
          return;
        const std::vector<FrontierTest::ConstPtr> tests = filter->getFrontierTests ();
        for (const auto& test : tests)
          addFrontierTest (test);
      }

      /** \brief Replace the chain by the tests of \a filters, in order (an empty vector: plain
        * detection). */
      inline void
      setFalsePositiveFilters (const std::vector<FilterPtr>& filters)
      {
        tests_.clear ();
        for (const auto& filter : filters)
          addFalsePositiveFilter (filter);
      }

    protected:
      using FrontierFilter<PointT>::tests_;
  };
} // namespace pcl_frontier

#ifdef PCL_NO_PRECOMPILE
#include <pcl_frontier/filters/impl/frontier_detection.hpp>
#endif
