/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file frontier_filter.h
 *  \brief FrontierFilter: the pcl::FilterIndices base shared by FrontierDetection and the
 *  false-positive filters; FalsePositiveFilter: the base of a filter that runs one FrontierTest.
 */
#pragma once

#include <pcl_frontier/common/neighbourhood_statistics.h>
#include <pcl_frontier/common/point_spacing.h>
#include <pcl_frontier/common/point_types.h>
#include <pcl_frontier/filters/frontier_decision.h>
#include <pcl_frontier/filters/frontier_test.h>
#include <pcl_frontier/filters/map_frontier_test.h>
#include <pcl_frontier/search/cell_hash.h>

#include <pcl/filters/filter_indices.h>
#include <pcl/search/search.h>

#include <cstdint>
#include <vector>

namespace pcl_frontier
{
  /** \brief FrontierFilter is the base of FrontierDetection and of the false-positive filters.
    *
    * It is a pcl::FilterIndices over a map (setInputCloud): for every index (setIndices, all
    * points by default) it searches the map within LNR, computes the neighbourhood's moments
    * once (NeighbourhoodStatistics), and keeps the point as a frontier when its score
    * ||P_t - P_m|| / LNR exceeds T and every FrontierTest it holds (getFrontierTests()) accepts
    * it, with this filter's MPD, LNR and T. A MapFrontierTest (HoleTest) of the same point type
    * then judges the candidate on the map around it, through the same search.
    *
    * The search, unless setSearchMethod() sets another, is a search::CellHash sized for LNR,
    * built on the first filter() call over the filter's threads and kept while the input cloud
    * stays the same, so a repeated call reuses it; its block-wise path gives the statistics of
    * pcl::search::KdTree bit for bit.
    * setNegative (true) returns the points that are not frontiers instead. Non-finite points are
    * never returned, in either mode; they are reported as removed. setKeepOrganized and the
    * removed indices behave as in PCL's own FilterIndices classes.
    *
    * Parameter errors (LNR <= 0, MPD <= 0, LNR <= MPD, T outside (0, 1), a test's own bad
    * value) print a PCL_ERROR naming the class and the value, and filter() gives an empty result;
    * so does running out of memory, whichever way filter() is called (applyFilter catches it).
    *
    * The OpenMP loop fills one slot per index and the output is compacted afterwards in index
    * order, so the output is identical for every number of threads.
    * \ingroup filters
    * \methodsource
    */
  template <typename PointT>
  class FrontierFilter : public pcl::FilterIndices<PointT>
  {
    public:
      using Ptr = pcl::shared_ptr<FrontierFilter<PointT> >;
      using ConstPtr = pcl::shared_ptr<const FrontierFilter<PointT> >;
      using PointCloud = pcl::PointCloud<PointT>;
      using Search = pcl::search::Search<PointT>;
      using SearchPtr = typename Search::Ptr;
      using ScoreCloud = pcl::PointCloud<FrontierScore>;

      ~FrontierFilter () override = default;

      /** \brief The class's name, as it appears in its error messages. */
      using pcl::FilterIndices<PointT>::getClassName;

      /** \brief Set the map to filter. Without one (null, the default) filter() gives an empty
        * result and a PCL_ERROR, and getInputCloud() returns an empty cloud. While no indices are
        * set, the whole cloud's indices that PCL's filter() makes get fresh, prefaulted pages
        * here, the last step before filter() that every call path runs. */
      void
      setInputCloud (const typename PointCloud::ConstPtr& cloud) override
      {
        pcl::FilterIndices<PointT>::setInputCloud (cloud ? cloud : no_input_);
        prepareWholeCloudIndices ();
      }

      /** \brief Set the minimal point distance MPD of the map, in metres (default 0.1). */
      inline void
      setMinPointDistance (double min_point_distance)
      {
        params_.min_point_distance = min_point_distance;
      }

      /** \brief Get the minimal point distance MPD, in metres. */
      inline double
      getMinPointDistance () const
      {
        return (params_.min_point_distance);
      }

      /** \brief Set the local neighbourhood radius LNR, in metres (default 0.35); it must exceed
        * MPD, and LNR / MPD between 3 and 4 is what the method recommends. */
      inline void
      setRadiusSearch (double radius)
      {
        params_.radius = radius;
      }

      /** \brief Get the local neighbourhood radius LNR, in metres. */
      inline double
      getRadiusSearch () const
      {
        return (params_.radius);
      }

      /** \brief Set the threshold T on the score ||P_t - P_m|| / LNR, in (0, 1) (default 0.22). */
      inline void
      setThreshold (double threshold)
      {
        params_.threshold = threshold;
      }

      /** \brief Get the threshold T on the score. */
      inline double
      getThreshold () const
      {
        return (params_.threshold);
      }

      /** \brief Set the score that decides whether a point is a frontier candidate:
        * FrontierDecision::PlainScore (the default) compares ||P_t - P_m|| / LNR with T;
        * FrontierDecision::Confidence compares frontierConfidence() (which needs the covariance)
        * with \a confidence_threshold (dimensionless, default kDefaultConfidenceThreshold = 0.5).
        * The tests decide after it, as for the plain score. */
      inline void
      setDecision (FrontierDecision decision,
                   double confidence_threshold = kDefaultConfidenceThreshold)
      {
        decision_ = decision;
        confidence_threshold_ = confidence_threshold;
      }

      /** \brief Get the score that decides (default FrontierDecision::PlainScore). */
      inline FrontierDecision
      getDecision () const
      {
        return (decision_);
      }

      /** \brief Get the threshold of the Confidence decision. */
      inline double
      getConfidenceThreshold () const
      {
        return (confidence_threshold_);
      }

      /** \brief Get MPD, LNR and T together. */
      inline const FrontierParameters&
      getParameters () const
      {
        return (params_);
      }

      /** \brief Set the number of OpenMP threads; 0 (the default) uses all cores. */
      void
      setNumberOfThreads (unsigned int nr_threads = 0);

      /** \brief Get the number of OpenMP threads. */
      inline unsigned int
      getNumberOfThreads () const
      {
        return (threads_);
      }

      /** \brief Set the neighbour search over the input cloud (default: a search::CellHash
        * sized for LNR, built on the first call). A search whose input cloud is already the input
        * is reused as is; one that also implements search::NeighbourhoodSearch (search::CellHash
        * does) computes the statistics block-wise, and any other (pcl::search::KdTree, ...) one
        * radiusSearch() per point, with the same result. */
      inline void
      setSearchMethod (const SearchPtr& search)
      {
        search_ = search;
        own_search_.reset ();
      }

      /** \brief Get the neighbour search (null until one is set or a filter() call built it). */
      inline SearchPtr
      getSearchMethod () const
      {
        return (search_);
      }

      /** \brief Whether filter() warns (PCL_WARN, once per input cloud, MPD and LNR) when the
        * data or the parameters do not fit the method: LNR / MPD outside about 1.5 to 4, or, from
        * 256 of the indices (estimatePointSpacing), a median point spacing closer than MPD / 2
        * or a median neighbour count far above what MPD predicts (describeDataFit). The check
        * changes no result. Default true. */
      inline void
      setWarnOnUnfitData (bool warn)
      {
        warn_on_unfit_data_ = warn;
      }

      /** \brief The plain scores of the last filter() call: one FrontierScore per index, in
        * index order (NaN score for a non-finite point). Empty after a parameter error. */
      inline const ScoreCloud&
      getScores () const
      {
        return (scores_);
      }

      /** \brief Free the scores of the last filter() call (getScores() is empty afterwards):
        * for a caller that has copied them and keeps the filter, as IncrementalFrontiers does. */
      inline void
      releaseScores ()
      {
        scores_ = ScoreCloud ();
      }

      /** \brief The tests a candidate must pass, in the order they run (FrontierDetection's
        * chain, or the one test of a false-positive filter). */
      inline const std::vector<FrontierTest::ConstPtr>&
      getFrontierTests () const
      {
        return (tests_);
      }

      /** \brief Whether a test reads the covariance. */
      bool
      needsCovariance () const;

      /** \brief How far from a point its decision reads the map, in metres: LNR, or the largest
        * FrontierTest::reach of the tests (a MapFrontierTest's, such as HoleTest's). */
      double
      getReach () const;

      /** \brief Whether every test keeps a candidate whose plain score exceeds T.
        * \param[in,out] stats the moments of its neighbourhood (with the covariance when
        * needsCovariance()); the plane may be fitted in place
        * \param[in] params MPD, LNR and T to judge with
        */
      bool
      isFrontier (NeighbourhoodStatistics& stats, const FrontierParameters& params) const;

      /** \brief Check the tests' own thresholds against \a params (PCL_ERROR and false on the
        * first invalid one). */
      bool
      checkOwnParameters (const FrontierParameters& params) const;

      /** \brief Check MPD, LNR, T, the indices (against the input cloud, when both are set) and
        * the tests' thresholds: a PCL_ERROR naming the class and the first invalid value, and
        * false. filter() runs the same check. */
      bool
      checkParameters () const;

    protected:
      /** \brief Constructor, for the derived classes.
        * \param[in] extract_removed_indices whether the removed indices are kept
        * \param[in] name the class's name, for its error messages
        */
      FrontierFilter (bool extract_removed_indices, const char* name);

      using pcl::FilterIndices<PointT>::input_;
      using pcl::FilterIndices<PointT>::indices_;
      using pcl::FilterIndices<PointT>::fake_indices_;
      using pcl::FilterIndices<PointT>::negative_;
      using pcl::FilterIndices<PointT>::removed_indices_;
      using pcl::FilterIndices<PointT>::extract_removed_indices_;
      using pcl::FilterIndices<PointT>::filter_name_;

      /** \brief The frontiers (or the rest, with setNegative) among the indices; empty, with a
        * PCL_ERROR, on a parameter error or out of memory. */
      void
      applyFilter (pcl::Indices& indices) override;

      /** \brief As applyFilter (indices), into a point cloud. */
      void
      applyFilter (PointCloud& output) override;

      /** \brief The body of applyFilter (indices) once the parameters are valid; may throw
        * std::bad_alloc (only outside its OpenMP region). */
      void
      applyFilterIndices (pcl::Indices& indices);

      /** \brief Deciding: the score of every index into scores_ and its label (FrontierLabel)
        * into \a labels, sized for the indices; one neighbourhood loop over search_. */
      void
      decideFrontiers (std::vector<std::uint8_t>& labels);

      /** \brief Compacting: the indices labelled as wanted (frontiers, or the rest with
        * setNegative) into \a indices and the others into the removed indices, in index order;
        * the scores' shape and is_dense. */
      void
      compactFrontiers (const std::vector<std::uint8_t>& labels, pcl::Indices& indices);

      /** \brief The label of one index in decideFrontiers(). */
      enum FrontierLabel : std::uint8_t
      {
        /** Finite, not a frontier. */
        kInterior = 0,
        /** A frontier. */
        kFrontier = 1,
        /** Not finite, or no neighbour. */
        kInvalid = 2
      };

      /** \brief Without indices set, room for the whole cloud's indices, which PCL's initCompute
        * fills, in fresh, prefaulted pages. */
      void
      prepareWholeCloudIndices ();

      /** \brief Size the scores for the indices and point search_ at the input (a CellHash sized
        * for the block path when none is set). */
      void
      prepareScoresAndSearch ();

      /** \brief Whether there is an input cloud and the parameters are valid (a PCL_ERROR and
        * false otherwise). */
      bool
      canFilter () const;

      /** \brief The PCL_WARN of setWarnOnUnfitData(), when it applies; search_ searches the
        * input. */
      void
      warnIfUnfitData ();

      /** \brief Empty the removed indices and the scores after running out of memory, freeing
        * their storage. */
      void
      clearOnOutOfMemory ();

      /** \brief The input while none is set: an empty cloud, so that PCL's filter() reaches
        * applyFilter, which reports it. */
      const typename PointCloud::ConstPtr no_input_{new PointCloud};
      /** \brief MPD, LNR and T. */
      FrontierParameters params_;
      /** \brief Number of OpenMP threads. */
      unsigned int threads_ = 1;
      /** \brief Neighbour search over the input. */
      SearchPtr search_;
      /** \brief The default search, when the filter made search_ itself. */
      typename search::CellHash<PointT>::Ptr own_search_;
      /** \brief The tests a candidate must pass. */
      std::vector<FrontierTest::ConstPtr> tests_;
      /** \brief Plain scores of the last call, one per index. */
      ScoreCloud scores_;
      /** \brief The deciding score (default PlainScore). */
      FrontierDecision decision_ = FrontierDefaults::decision;
      /** \brief Threshold of the confidence decision (default 0.5). */
      double confidence_threshold_ = kDefaultConfidenceThreshold;
      /** \brief Whether filter() checks that the data fit (default true). */
      bool warn_on_unfit_data_ = true;
      /** \brief The input, MPD and LNR last checked (the check runs once for them). */
      const PointCloud* fit_checked_input_ = nullptr;
      FrontierParameters fit_checked_params_;
  };

  /** \brief FalsePositiveFilter is the base of a false-positive filter: a FrontierFilter that
    * runs one test of type \a TestT (a FrontierTest), so that the rule can be used alone, as a
    * pcl::FilterIndices with its own MPD, LNR, T, search and threads.
    *
    * In FrontierDetection's chain only the test takes part (addFalsePositiveFilter adds
    * getFrontierTest()): its threshold counts, the filter's MPD, LNR, T, search, threads and
    * input do not; the detector's are used. The test is shared, not copied, so changing the
    * filter's threshold later changes the chain's too.
    * \ingroup filters
    * \methodsource
    */
  template <typename PointT, typename TestT>
  class FalsePositiveFilter : public FrontierFilter<PointT>
  {
    public:
      /** \brief The test that decides (shared with every chain the filter was added to). */
      inline const pcl::shared_ptr<TestT>&
      getFrontierTest () const
      {
        return (test_);
      }

    protected:
      /** \brief Constructor, for the derived classes.
        * \param[in] extract_removed_indices whether the removed indices are kept
        * \param[in] name the class's name, for its error messages
        */
      FalsePositiveFilter (bool extract_removed_indices, const char* name)
        : FrontierFilter<PointT> (extract_removed_indices, name), test_ (new TestT)
      {
        this->tests_.push_back (test_);
      }

      /** \brief The test, also the only element of tests_. */
      pcl::shared_ptr<TestT> test_;
  };
} // namespace pcl_frontier

#ifdef PCL_NO_PRECOMPILE
#include <pcl_frontier/filters/impl/frontier_filter.hpp>
#endif
