/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file frontier_clustering.h
 *  \brief FrontierClustering: frontier points grouped into clusters and ranked as exploration
 *  goals (position, outward direction, heading, expected reward).
 */
#pragma once

#include <pcl_frontier/exploration/frontier_cluster.h>
#include <pcl_frontier/filters/frontier_filter.h>
#include <pcl_frontier/common/point_types.h>

#include <pcl/pcl_base.h>
#include <pcl/point_cloud.h>
#include <pcl/search/search.h>

#include <Eigen/Core>

#include <limits>
#include <string>
#include <vector>

namespace pcl_frontier
{
  /** \brief FrontierClustering turns the frontier points of a map into a short, ranked list of
    * exploration goals, as voxel-based exploration does with its frontier voxels (the method's
    * section 4.2.3): connected frontier points form a cluster whose size predicts the reward,
    * and clusters under a minimum size (single outliers) are ignored.
    *
    * Inputs, straight from FrontierDetection:
    * - the map: setInputCloud;
    * - the frontier indices: setIndices (the indices that FrontierDetection::filter gave;
    *   without setIndices every map point is taken as a frontier point, e.g. for a cloud that
    *   holds the frontier points alone);
    * - the frontier scores: setScores (detector), which takes the detector's getScores() (one
    *   FrontierScore per index of the detector's indices, in index order) together with those
    *   indices; or setScores (scores, scored_indices) for scores from elsewhere
    *   (MeanVectorEstimation, a previous run).
    *
    * The frontier points are grouped by Euclidean connectivity with pcl::EuclideanClusterExtraction
    * (two points are connected when closer than the cluster tolerance), and for each cluster of
    * at least the minimum size it gives (FrontierCluster):
    * - its indices and size;
    * - its centroid, principal axes and extent (the oriented bounding box);
    * - its outward direction d = m / ||m||, m the mean of the points' unit FrontierScore
    *   directions (from P_m towards P_t). On an open tunnel end the rim's directions point along
    *   the tunnel axis and slightly outwards from the axis; around the rim the radial parts
    *   cancel and the axial part remains, so d is the axis, pointing out of the tunnel. The
    *   coherence ||m|| (in [0, 1]) says how well the points agree; below the minimum coherence
    *   the direction is undefined (zero), e.g. a closed ring of frontier points in a plane;
    * - a goal: goal = centroid + stand-off * d, in free space beyond the frontier, with the
    *   heading atan2 (d_y, d_x); the goal is the centroid when d is zero;
    * - the frontier point nearest to the centroid, for planners that want a point on the map.
    *
    * Ranking: the clusters are ordered by decreasing utility
    *   U = size_weight * size - distance_weight * ||goal - robot||,
    * the reward (frontier points) minus the cost of getting there (straight-line metres from the
    * robot position), so distance_weight / size_weight is how many frontier points one metre of
    * travel is worth. Equal utilities are ordered by size, then by the smallest index.
    *
    * \code
    * pcl_frontier::FrontierDetection<pcl::PointXYZ> detector;
    * detector.setInputCloud (map);
    * detector.addFalsePositiveFilter (pcl::make_shared<pcl_frontier::PlaneProjectionFilter<pcl::PointXYZ>> ());
    * pcl::IndicesPtr frontiers (new pcl::Indices);
    * detector.filter (*frontiers);
    *
    * pcl_frontier::FrontierClustering<pcl::PointXYZ> clustering;
    * clustering.setInputCloud (map);
    * clustering.setIndices (frontiers);
    * clustering.setScores (detector);
    * clustering.setRobotPosition (Eigen::Vector3f (0, 0, 0));
    * std::vector<pcl_frontier::FrontierCluster> goals;
    * clustering.extract (goals);                   // goals[0] is the best
    * \endcode
    *
    * Parameter errors (a tolerance, stand-off or weight out of range, missing or mismatched
    * scores, an index out of range) print a PCL_ERROR naming the class and the value, and
    * extract() gives an empty result. Non-finite frontier points are left out and duplicate
    * indices count once, so the result depends on the set of frontier indices, not their order.
    * \ingroup segmentation
    * \beyondmethod{the project's own ranking of the clusters of the method's section 4.2.3}
    */
  template <typename PointT>
  class FrontierClustering : public pcl::PCLBase<PointT>
  {
    public:
      using Ptr = pcl::shared_ptr<FrontierClustering<PointT> >;
      using ConstPtr = pcl::shared_ptr<const FrontierClustering<PointT> >;
      using PointCloud = pcl::PointCloud<PointT>;
      using Search = pcl::search::Search<PointT>;
      using SearchPtr = typename Search::Ptr;
      using ScoreCloud = pcl::PointCloud<FrontierScore>;
      using ScoreCloudConstPtr = typename ScoreCloud::ConstPtr;

      /** \brief Empty constructor: tolerance 0.4 m, minimum size 10 points, stand-off 1 m,
        * robot at the origin, size weight 1, distance weight 1, minimum coherence 0.1. */
      FrontierClustering () = default;

      ~FrontierClustering () override = default;

      /** \brief Set the frontier scores: \a scores[k] is the FrontierScore of map point
        * (*scored_indices)[k]; without \a scored_indices (null), \a scores[i] is that of map
        * point i, as FrontierDetection::getScores () after filtering a whole map. Every
        * frontier index must have a score. */
      inline void
      setScores (const ScoreCloudConstPtr& scores,
                 const pcl::IndicesConstPtr& scored_indices = pcl::IndicesConstPtr ())
      {
        scores_ = scores;
        scored_indices_ = scored_indices;
      }

      /** \brief Take the scores of the last filter () call of \a detector (a FrontierDetection
        * or any FrontierFilter) with the indices they belong to. Both are copied, so the
        * detector may be reused afterwards. */
      void
      setScores (const FrontierFilter<PointT>& detector);

      /** \brief Get the scores (null until set). */
      inline ScoreCloudConstPtr
      getScores () const
      {
        return (scores_);
      }

      /** \brief Get the map indices the scores belong to (null: one score per map point). */
      inline pcl::IndicesConstPtr
      getScoredIndices () const
      {
        return (scored_indices_);
      }

      /** \brief Set the cluster tolerance, in metres (default 0.4): two frontier points closer
        * than this belong to the same cluster. A little above LNR (LNR + MPD / 2 is 0.4 m at
        * the defaults) joins the frontier band of one opening and keeps openings apart. */
      inline void
      setClusterTolerance (double tolerance)
      {
        tolerance_ = tolerance;
      }

      /** \brief Get the cluster tolerance, in metres. */
      inline double
      getClusterTolerance () const
      {
        return (tolerance_);
      }

      /** \brief Set the minimum number of frontier points of a cluster (default 10); smaller
        * clusters (outliers, object edges that survived the filters) are dropped. */
      inline void
      setMinClusterSize (unsigned int min_size)
      {
        min_size_ = min_size;
      }

      /** \brief Get the minimum cluster size, in points. */
      inline unsigned int
      getMinClusterSize () const
      {
        return (min_size_);
      }

      /** \brief Set the maximum number of frontier points of a cluster (default: no limit);
        * larger clusters are dropped, as in pcl::EuclideanClusterExtraction. */
      inline void
      setMaxClusterSize (unsigned int max_size)
      {
        max_size_ = max_size;
      }

      /** \brief Get the maximum cluster size, in points. */
      inline unsigned int
      getMaxClusterSize () const
      {
        return (max_size_);
      }

      /** \brief Set the stand-off, in metres (default 1): how far the goal lies from the
        * cluster's centroid along its outward direction, into unexplored space. */
      inline void
      setStandOff (double stand_off)
      {
        stand_off_ = stand_off;
      }

      /** \brief Get the stand-off, in metres. */
      inline double
      getStandOff () const
      {
        return (stand_off_);
      }

      /** \brief Set the robot position in the map frame, in metres (default the origin): the
        * ranking's distance is measured from it. */
      inline void
      setRobotPosition (const Eigen::Vector3f& robot)
      {
        robot_ = robot;
      }

      /** \brief Get the robot position, in metres. */
      inline const Eigen::Vector3f&
      getRobotPosition () const
      {
        return (robot_);
      }

      /** \brief Set the size weight of the utility, per frontier point (default 1; >= 0). */
      inline void
      setSizeWeight (double weight)
      {
        size_weight_ = weight;
      }

      /** \brief Get the size weight, per frontier point. */
      inline double
      getSizeWeight () const
      {
        return (size_weight_);
      }

      /** \brief Set the distance weight of the utility, per metre from the robot to the goal
        * (default 1; >= 0; 0 ranks by size alone). */
      inline void
      setDistanceWeight (double weight)
      {
        distance_weight_ = weight;
      }

      /** \brief Get the distance weight, per metre. */
      inline double
      getDistanceWeight () const
      {
        return (distance_weight_);
      }

      /** \brief Set the minimum coherence, in [0, 1) (default 0.1): a cluster whose mean unit
        * direction is shorter than this has no outward direction (zero), and its goal is its
        * centroid. */
      inline void
      setMinCoherence (double coherence)
      {
        min_coherence_ = coherence;
      }

      /** \brief Get the minimum coherence. */
      inline double
      getMinCoherence () const
      {
        return (min_coherence_);
      }

      /** \brief Set the neighbour search that pcl::EuclideanClusterExtraction builds over the
        * frontier points (default: a pcl::search::KdTree). */
      inline void
      setSearchMethod (const SearchPtr& search)
      {
        search_ = search;
      }

      /** \brief Get the neighbour search (null until set or built by extract ()). */
      inline SearchPtr
      getSearchMethod () const
      {
        return (search_);
      }

      /** \brief Check the parameters, the scores against the input cloud and the indices: a
        * PCL_ERROR naming the class and the first invalid value, and false. extract () runs the
        * same check. */
      bool
      checkParameters () const;

      /** \brief Cluster the frontier points and rank the clusters.
        * \param[out] clusters the clusters of at least the minimum size, best (highest utility)
        * first; empty on a parameter error or when there is no frontier cluster
        */
      void
      extract (std::vector<FrontierCluster>& clusters);

    protected:
      using pcl::PCLBase<PointT>::input_;
      using pcl::PCLBase<PointT>::indices_;
      using pcl::PCLBase<PointT>::initCompute;
      using pcl::PCLBase<PointT>::deinitCompute;

      /** \brief The class name, for messages. */
      inline const std::string&
      getClassName () const
      {
        return (name_);
      }

      /** \brief The part of checkParameters that needs the input: the scores match their indices
        * and every index lies in the input cloud. */
      bool
      checkScoredIndices () const;

      /** \brief The frontier points: finite, each once, ascending. */
      pcl::IndicesPtr
      finiteFrontier () const;

      /** \brief The unit direction (or zero) of every point of \a frontier, from its score;
        * false, with a message, when a point has no score. */
      bool
      frontierDirections (const pcl::Indices& frontier,
                          std::vector<Eigen::Vector3f>& directions) const;

      /** \brief Fill the geometry, direction, goal, distance and utility of \a cluster from its
        * indices; \a directions[k] is the unit direction (or zero) of map point \a frontier[k],
        * \a frontier sorted. */
      void
      describeCluster (const pcl::Indices& frontier, const std::vector<Eigen::Vector3f>& directions,
                       FrontierCluster& cluster) const;

      /** \brief The name of the class. */
      std::string name_ = "FrontierClustering";
      /** \brief The frontier scores. */
      ScoreCloudConstPtr scores_;
      /** \brief The map indices of the scores (null: one per map point). */
      pcl::IndicesConstPtr scored_indices_;
      /** \brief Cluster tolerance, metres. */
      double tolerance_ = 0.4;
      /** \brief Minimum cluster size, points. */
      unsigned int min_size_ = 10;
      /** \brief Maximum cluster size, points. */
      unsigned int max_size_ = std::numeric_limits<unsigned int>::max ();
      /** \brief Stand-off, metres. */
      double stand_off_ = 1.0;
      /** \brief Robot position, metres. */
      Eigen::Vector3f robot_ = Eigen::Vector3f::Zero ();
      /** \brief Utility weight per frontier point. */
      double size_weight_ = 1.0;
      /** \brief Utility weight per metre. */
      double distance_weight_ = 1.0;
      /** \brief Minimum coherence of the directions. */
      double min_coherence_ = 0.1;
      /** \brief Search over the frontier points. */
      SearchPtr search_;
  };
} // namespace pcl_frontier

#ifdef PCL_NO_PRECOMPILE
#include <pcl_frontier/exploration/impl/frontier_clustering.hpp>
#endif
