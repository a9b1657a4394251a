/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/exploration/frontier_explorer.h>
#include <pcl_frontier/exploration/frontier_clustering.h>
#include <pcl_frontier/filters/filter_chain.h>

#include <pcl/console/print.h>
#include <pcl/filters/voxel_grid.h>

#include <cmath>
#include <sstream>

namespace pcl_frontier
{
  namespace
  {
    using Point = pcl::PointXYZ;

    std::string
    describe (const char* field, double value, const char* rule)
    {
      std::ostringstream text;
      text << field << " = " << value << ": " << rule;
      return (text.str ());
    }
  } // namespace

  FrontierExplorer::FrontierExplorer ()
  {
    reset ();
  }

  std::string
  FrontierExplorer::checkParameters (const ExplorerParameters& p)
  {
    if (!(p.min_point_distance > 0.0) || !std::isfinite (p.min_point_distance))
      return (describe ("mpd", p.min_point_distance, "must be a finite distance > 0 m"));
    if (!(p.radius > p.min_point_distance) || !std::isfinite (p.radius))
      return (describe ("radius", p.radius, "must be a finite distance > mpd"));
    if (!(p.threshold > 0.0 && p.threshold < 1.0))
      return (describe ("threshold", p.threshold, "must lie in (0, 1)"));
    std::vector<FrontierFilter<Point>::Ptr> filters;
    const std::string chain_error =
      makeFalsePositiveFilters<Point> (splitFilterChain (p.filter), filters);
    if (!chain_error.empty ())
      return ("filter = '" + p.filter + "': " + chain_error);
    if (p.min_cluster_size < 1)
      return (describe ("min_cluster_size", p.min_cluster_size, "must be >= 1 point"));
    if (!(p.cluster_tolerance > 0.0) || !std::isfinite (p.cluster_tolerance))
      return (
        describe ("cluster_tolerance", p.cluster_tolerance, "must be a finite distance > 0 m"));
    if (!(p.standoff >= 0.0) || !std::isfinite (p.standoff))
      return (describe ("standoff", p.standoff, "must be a finite distance >= 0 m"));
    if (!(p.blacklist_radius >= 0.0) || !std::isfinite (p.blacklist_radius))
      return (
        describe ("blacklist_radius", p.blacklist_radius, "must be a finite distance >= 0 m"));
    if (p.threads < 0)
      return (describe ("threads", p.threads, "must be >= 0 (0: all cores)"));
    return ("");
  }

  bool
  FrontierExplorer::setParameters (const ExplorerParameters& parameters)
  {
    const std::string error = checkParameters (parameters);
    if (!error.empty ())
    {
      PCL_ERROR ("[pcl_frontier::FrontierExplorer::setParameters] %s.\n", error.c_str ());
      return (false);
    }
    parameters_ = parameters;
    map_->setMinPointDistance (parameters_.min_point_distance);
    map_->setNumberOfThreads (static_cast<unsigned int> (parameters_.threads));
    map_->setScanRegistration (parameters_.register_scans);
    map_->setSeeThroughRemoval (parameters_.see_through);
    frontiers_->setDetector (makeDetector ());
    frontiers_->recompute ();
    return (true);
  }

  IncrementalFrontiers<Point>::DetectorPtr
  FrontierExplorer::makeDetector () const
  {
    auto detector = pcl::make_shared<FrontierDetection<Point> > ();
    detector->setMinPointDistance (parameters_.min_point_distance);
    detector->setRadiusSearch (parameters_.radius);
    detector->setThreshold (parameters_.threshold);
    detector->setNumberOfThreads (static_cast<unsigned int> (parameters_.threads));
    std::vector<FrontierFilter<Point>::Ptr> filters;
    makeFalsePositiveFilters<Point> (splitFilterChain (parameters_.filter), filters);
    detector->setFalsePositiveFilters (filters);
    return (detector);
  }

  void
  FrontierExplorer::reset ()
  {
    map_ = std::make_unique<PointCloudMap<Point> > ();
    map_->setMinPointDistance (parameters_.min_point_distance);
    map_->setNumberOfThreads (static_cast<unsigned int> (parameters_.threads));
    map_->setScanRegistration (parameters_.register_scans);
    map_->setSeeThroughRemoval (parameters_.see_through);
    frontiers_ = std::make_unique<IncrementalFrontiers<Point> > ();
    frontiers_->setDetector (makeDetector ());
    frontiers_->setInputCloud (map_->getCloud ());
    goals_.clear ();
    goals_computed_ = false;
  }

  std::size_t
  FrontierExplorer::insertScan (const PointCloud& scan, const Eigen::Affine3f& sensor_pose)
  {
    PointCloud::Ptr input (new PointCloud (scan));
    input->is_dense = false; // let VoxelGrid skip non-finite returns
    PointCloud filtered;
    pcl::VoxelGrid<Point> voxel;
    const float leaf = static_cast<float> (parameters_.min_point_distance);
    voxel.setLeafSize (leaf, leaf, leaf);
    voxel.setInputCloud (input);
    voxel.filter (filtered);
    const std::size_t added = map_->insert (filtered, sensor_pose).size ();
    frontiers_->update (map_->getLastRemoval ());
    return (added);
  }

  std::size_t
  FrontierExplorer::insertMap (const PointCloud& cloud, MapUpdate update)
  {
    if (update == MapUpdate::Whole)
      reset ();
    const std::size_t added = map_->insert (cloud).size ();
    frontiers_->update ();
    return (added);
  }

  pcl::Indices
  FrontierExplorer::getFrontiers () const
  {
    return (frontiers_->getFrontiers ());
  }

  const std::vector<FrontierCluster>&
  FrontierExplorer::computeGoals ()
  {
    goals_.clear ();
    goals_computed_ = true;
    pcl::IndicesPtr frontier (new pcl::Indices (frontiers_->getFrontiers ()));
    if (frontier->empty ())
      return (goals_);
    ScoreCloud::Ptr scores (new ScoreCloud);
    const auto& all = frontiers_->getScores ();
    scores->assign (all.begin (), all.end (), static_cast<pcl::index_t> (all.size ()));
    FrontierClustering<Point> clustering;
    clustering.setInputCloud (map_->getCloud ());
    clustering.setIndices (frontier);
    clustering.setScores (scores);
    clustering.setRobotPosition (robot_);
    clustering.setMinClusterSize (static_cast<unsigned int> (parameters_.min_cluster_size));
    clustering.setClusterTolerance (parameters_.cluster_tolerance);
    clustering.setStandOff (parameters_.standoff);
    clustering.extract (goals_);
    blacklist_.apply (goals_);
    return (goals_);
  }

  bool
  FrontierExplorer::isDone () const
  {
    return (goals_computed_ && map_->size () > 0 && goals_.empty ());
  }

  bool
  FrontierExplorer::blacklist (const Eigen::Vector3f& point)
  {
    return (blacklist_.add (point, static_cast<float> (parameters_.blacklist_radius)));
  }

  void
  FrontierExplorer::clearBlacklist ()
  {
    blacklist_.clear ();
  }
} // namespace pcl_frontier
