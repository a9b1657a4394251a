/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/evaluation/trail_audit.h>

#include <cmath>
#include <cstring>

namespace pcl_frontier
{
  double
  TrailAuditResult::trailLeftShare () const
  {
    return (trail_checked > 0 ? static_cast<double> (trail_left) / trail_checked
                              : std::numeric_limits<double>::quiet_NaN ());
  }

  double
  TrailAuditResult::staticRemovedShare () const
  {
    return (static_inserted > 0 ? static_cast<double> (static_removed) / static_inserted
                                : std::numeric_limits<double>::quiet_NaN ());
  }

  std::size_t
  TrailAudit::KeyHash::operator() (const Key& key) const
  {
    std::uint64_t h = 1469598103934665603ull;
    for (const std::uint32_t v : key)
      h = (h ^ v) * 1099511628211ull;
    return (static_cast<std::size_t> (h));
  }

  TrailAudit::Key
  TrailAudit::keyOf (const pcl::PointXYZ& point)
  {
    Key key;
    std::memcpy (key.data (), point.data, sizeof (key));
    return (key);
  }

  void
  TrailAudit::setStaticSurface (const Cloud::ConstPtr& samples)
  {
    samples_ = samples;
    if (samples_ && !samples_->empty ())
      surface_.setInputCloud (samples_);
    reset ();
  }

  void
  TrailAudit::setMovingObjects (const MovingObjects& moving)
  {
    moving_ = moving;
    reset ();
  }

  void
  TrailAudit::reset ()
  {
    static_points_.clear ();
    trail_.clear ();
    trail_index_.clear ();
    result_ = TrailAuditResult ();
  }

  bool
  TrailAudit::isStatic (const pcl::PointXYZ& point) const
  {
    if (!samples_ || samples_->empty ())
      return (false);
    pcl::Indices index (1);
    std::vector<float> sqr_distance (1);
    const double reach = 2.0 * mpd_;
    return (surface_.nearestKSearch (point, 1, index, sqr_distance) == 1 &&
            sqr_distance[0] <= static_cast<float> (reach * reach));
  }

  void
  TrailAudit::addScan (std::size_t scan, double time, const Cloud& map, const pcl::Indices& added)
  {
    const auto margin = static_cast<float> (2.0 * mpd_);
    MovingObjects doors;
    doors.doors = moving_.doors;
    for (const pcl::index_t i : added)
    {
      const pcl::PointXYZ& p = map[i];
      if (isStatic (p))
      {
        static_points_.insert (keyOf (p));
        ++result_.static_inserted;
        continue;
      }
      TrailPoint t;
      t.point = p;
      t.inserted = scan;
      t.door = doors.covers (p.getVector3fMap (), time, margin);
      result_.door_inserted += t.door ? 1 : 0;
      trail_index_[keyOf (p)] = trail_.size ();
      trail_.push_back (t);
      ++result_.trail_inserted;
    }
    for (const Door& door : moving_.doors)
      if (result_.door_open_scan < 0 && !door.closed (time))
        result_.door_open_scan = static_cast<long> (scan);
    if (trail_.empty ())
      return;
    // Which trail points the map still holds, by their coordinates.
    for (TrailPoint& t : trail_)
      t.present = false;
    for (const pcl::PointXYZ& p : map)
    {
      const auto found = trail_index_.find (keyOf (p));
      if (found != trail_index_.end ())
        trail_[found->second].present = true;
    }
    for (TrailPoint& t : trail_)
    {
      if (t.done || t.inserted >= scan)
        continue;
      if (moving_.covers (t.point.getVector3fMap (), time, margin))
        continue;
      if (t.moved_on < 0)
        t.moved_on = static_cast<long> (scan);
      if (static_cast<long> (scan) < t.moved_on + static_cast<long> (delay_))
        continue;
      t.done = true;
      ++result_.trail_checked;
      result_.trail_left += t.present ? 1 : 0;
    }
  }

  bool
  TrailAudit::onTrail (const Cloud& cloud, const FrontierCluster& cluster,
                       const pcl::KdTreeFLANN<pcl::PointXYZ>& tree) const
  {
    pcl::Indices index (1);
    std::vector<float> sqr_distance (1);
    const float sqr = cluster_distance_ * cluster_distance_;
    auto near = [&] (const pcl::PointXYZ& p)
    {
      return (tree.nearestKSearch (p, 1, index, sqr_distance) == 1 && sqr_distance[0] <= sqr);
    };
    pcl::PointXYZ centroid;
    centroid.getVector3fMap () = cluster.centroid;
    if (near (centroid))
      return (true);
    for (const pcl::index_t i : cluster.indices)
      if (near (cloud[i]))
        return (true);
    return (false);
  }

  void
  TrailAudit::addClusters (std::size_t scans, double time, const Cloud& cloud,
                           const std::vector<FrontierCluster>& clusters)
  {
    result_.clusters += clusters.size ();
    Cloud::Ptr trail (new Cloud);
    for (const TrailPoint& t : trail_)
      if (t.present)
        trail->push_back (t.point);
    if (!trail->empty ())
    {
      pcl::KdTreeFLANN<pcl::PointXYZ> tree;
      tree.setInputCloud (trail);
      std::size_t on = 0;
      for (const FrontierCluster& c : clusters)
        on += onTrail (cloud, c, tree) ? 1 : 0;
      result_.trail_clusters += on;
      result_.trail_cluster_cycles += on > 0 ? 1 : 0;
    }
    if (result_.door_frontier_scan >= 0)
      return;
    for (const Door& door : moving_.doors)
    {
      if (door.closed (time))
        continue;
      const Eigen::Vector3f across = door.across ();
      for (const FrontierCluster& c : clusters)
        for (const pcl::index_t i : c.indices)
        {
          const Eigen::Vector3f offset = cloud[i].getVector3fMap () - door.centre;
          const float behind = door.normal.dot (offset);
          if (behind >= -static_cast<float> (2.0 * mpd_) && behind <= doorway_depth_ &&
              std::abs (across.dot (offset)) <= 0.5f * door.width &&
              std::abs (offset.z ()) <= 0.5f * door.height)
          {
            result_.door_frontier_scan = static_cast<long> (scans);
            return;
          }
        }
    }
  }

  TrailAuditResult
  TrailAudit::getResult (const Cloud& map) const
  {
    TrailAuditResult r = result_;
    std::size_t static_present = 0;
    r.trail_present = r.door_present = 0;
    for (const pcl::PointXYZ& p : map)
    {
      const Key key = keyOf (p);
      static_present += static_points_.count (key);
      const auto found = trail_index_.find (key);
      if (found == trail_index_.end ())
        continue;
      ++r.trail_present;
      r.door_present += trail_[found->second].door ? 1 : 0;
    }
    r.static_removed = r.static_inserted - std::min (static_present, r.static_inserted);
    return (r);
  }
} // namespace pcl_frontier
