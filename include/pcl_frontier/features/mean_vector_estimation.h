/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file mean_vector_estimation.h
 *  \brief MeanVectorEstimation: the mean-vector frontier score of every point, as a pcl::Feature.
 */
#pragma once

#include <pcl_frontier/common/growing_array.h>
#include <pcl_frontier/common/point_types.h>

#include <pcl/features/feature.h>

namespace pcl_frontier
{
  /** \brief MeanVectorEstimation computes, for every input point P_t, the mean P_m of the
    * surface points within the local neighbourhood radius LNR and the frontier score
    * ||P_t - P_m|| / LNR (the mean-vector method). Points on the border of the explored surface
    * score high: about 4 / (3 pi) = 0.42 on a straight edge, 0.60 on a 90 degree corner and near
    * 0 inside a uniformly sampled surface.
    *
    * The neighbourhood is a radius, set with setRadiusSearch (LNR, in metres); a k-nearest
    * search is refused, since the method is defined on a radius. setSearchSurface scores the
    * (indexed) input points against another cloud, typically the whole map. The default search
    * is a search::CellHash sized for the radius, built on the first compute() over this
    * estimator's threads and kept while the surface stays the same; its block-wise path scores
    * the points cell by cell. Any pcl::search::Search may be set (setSearchMethod); a
    * pcl::search::KdTree gives the same output bit for bit, point by point.
    *
    * The output holds one pcl_frontier::FrontierScore per input index, in index order. A
    * non-finite input point, or one with no neighbour in the surface, gets a NaN score, zero
    * neighbours and a zero direction, and the output is then marked is_dense = false.
    *
    * With setPlaneProjection (true) the score is the method's plane-projection variant (section
    * 3.3.2): the neighbourhood and P_t are projected onto the plane fitted to the neighbourhood
    * before the mean vector is taken, which removes the part of the score that comes from the
    * surface bending (object edges, creases); the direction is then the in-plane one.
    *
    * The OpenMP loop writes one slot per index, so the output is bit for bit identical for every
    * number of threads.
    *
    * \code
    * pcl_frontier::MeanVectorEstimation<pcl::PointXYZ> mve;
    * mve.setInputCloud (map);
    * mve.setRadiusSearch (0.35);
    * pcl::PointCloud<pcl_frontier::FrontierScore> scores;
    * mve.compute (scores);
    * \endcode
    * \ingroup features
    * \methodsource
    */
  template <typename PointInT, typename PointOutT = FrontierScore>
  class MeanVectorEstimation : public pcl::Feature<PointInT, PointOutT>
  {
    public:
      using Ptr = pcl::shared_ptr<MeanVectorEstimation<PointInT, PointOutT> >;
      using ConstPtr = pcl::shared_ptr<const MeanVectorEstimation<PointInT, PointOutT> >;
      using PointCloudOut = typename pcl::Feature<PointInT, PointOutT>::PointCloudOut;
      using PointCloudIn = typename pcl::Feature<PointInT, PointOutT>::PointCloudIn;

      /** \brief Constructor.
        * \param[in] nr_threads number of OpenMP threads (0, the default: all cores)
        */
      MeanVectorEstimation (unsigned int nr_threads = 0)
      {
        feature_name_ = "MeanVectorEstimation";
        setNumberOfThreads (nr_threads);
      }

      /** \brief Set the number of OpenMP threads.
        * \param[in] nr_threads number of threads; 0 (the default) uses all cores; 1 without
        * OpenMP
        */
      void
      setNumberOfThreads (unsigned int nr_threads = 0);

      /** \brief Get the number of OpenMP threads the loop uses. */
      inline unsigned int
      getNumberOfThreads () const
      {
        return (threads_);
      }

      /** \brief Score every indexed input point (pcl::Feature::compute), with an output too
        * small for the input given fresh, prefaulted pages first (the first call would
        * otherwise trap on each 4 KiB page as it sizes the output). Called through a
        * pcl::Feature reference the scores are the same; only this step is skipped, since
        * pcl::Feature::compute sizes the caller's output between initCompute() and
        * computeFeature(), with no virtual step between that could see the output. */
      inline void
      compute (PointCloudOut& output)
      {
        if (input_)
          reserveFreshPages (output.points,
                             indices_ && !fake_indices_ ? indices_->size () : input_->size (),
                             threads_);
        pcl::Feature<PointInT, PointOutT>::compute (output);
      }

      /** \brief Score after projection onto the fitted plane instead of the plain score.
        * \param[in] plane_projection true for the plane-projection score (default: false)
        */
      inline void
      setPlaneProjection (bool plane_projection)
      {
        plane_projection_ = plane_projection;
      }

      /** \brief Whether the plane-projection score is computed (default: false). */
      inline bool
      getPlaneProjection () const
      {
        return (plane_projection_);
      }

    protected:
      using pcl::Feature<PointInT, PointOutT>::feature_name_;
      using pcl::Feature<PointInT, PointOutT>::getClassName;
      using pcl::Feature<PointInT, PointOutT>::indices_;
      using pcl::Feature<PointInT, PointOutT>::fake_indices_;
      using pcl::Feature<PointInT, PointOutT>::input_;
      using pcl::Feature<PointInT, PointOutT>::surface_;
      using pcl::Feature<PointInT, PointOutT>::tree_;
      using pcl::Feature<PointInT, PointOutT>::k_;
      using pcl::Feature<PointInT, PointOutT>::search_radius_;
      using pcl::Feature<PointInT, PointOutT>::search_parameter_;

      /** \brief Validate the parameters (a positive radius, no k-search, indices within the
        * input) and set up the default search::CellHash, then PCL's own checks. */
      bool
      initCompute () override;

      /** \brief Score every indexed input point against the surface. */
      void
      computeFeature (PointCloudOut& output) override;

      /** \brief Number of OpenMP threads. */
      unsigned int threads_ = 1;

      /** \brief Plane-projection mode. */
      bool plane_projection_ = false;
  };
} // namespace pcl_frontier

#ifdef PCL_NO_PRECOMPILE
#include <pcl_frontier/features/impl/mean_vector_estimation.hpp>
#endif
