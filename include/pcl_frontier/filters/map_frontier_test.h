/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file map_frontier_test.h
 *  \brief MapFrontierTest: a FrontierTest that also reads the map around the candidate.
 */
#pragma once

#include <pcl_frontier/filters/frontier_test.h>

#include <pcl/point_cloud.h>
#include <pcl/search/search.h>
#include <pcl/types.h>

namespace pcl_frontier
{
  /** \brief MapFrontierTest judges a candidate on the map beyond its LNR neighbourhood: the
    * FrontierFilter that runs it calls acceptOnMap() with its input cloud and search after every
    * statistics test of the chain has kept the candidate.
    *
    * Its reach() (more than LNR) is the radius within which it reads the map; it must only
    * reject more as points are added beyond LNR of the candidate (see FrontierTest::reach).
    * accept() on the statistics alone keeps every candidate. The test runs only in a filter of
    * the same point type; in any other it is not called. Safe to call concurrently.
    * \ingroup filters
    * \beyondmethod{the project's own}
    */
  template <typename PointT>
  class MapFrontierTest : public FrontierTest
  {
    public:
      using Ptr = pcl::shared_ptr<MapFrontierTest<PointT> >;
      using ConstPtr = pcl::shared_ptr<const MapFrontierTest<PointT> >;
      using PointCloud = pcl::PointCloud<PointT>;
      using Search = pcl::search::Search<PointT>;

      /** \brief Keeps the candidate: the decision is acceptOnMap()'s. */
      bool
      accept (NeighbourhoodStatistics&, const FrontierParameters&) const override
      {
        return (true);
      }

      /** \brief Whether the candidate stays a frontier, judged on the map around it.
        * \param[in] cloud the map (the filter's input)
        * \param[in] search the filter's search over \a cloud
        * \param[in] index the candidate's index in \a cloud
        * \param[in] stats the moments of the candidate's LNR neighbourhood
        * \param[in] params MPD, LNR and T of the filter that runs the test
        * \return true to keep the candidate
        */
      virtual bool
      acceptOnMap (const PointCloud& cloud, const Search& search, pcl::index_t index,
                   const NeighbourhoodStatistics& stats,
                   const FrontierParameters& params) const = 0;
  };
} // namespace pcl_frontier
