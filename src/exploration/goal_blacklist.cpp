/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/exploration/goal_blacklist.h>

#include <pcl/console/print.h>

#include <algorithm>
#include <cmath>

namespace pcl_frontier
{
  bool
  GoalBlacklist::add (const Eigen::Vector3f& centre, float radius)
  {
    if (!centre.allFinite ())
    {
      PCL_ERROR ("[pcl_frontier::GoalBlacklist::add] The centre (%g, %g, %g) is not finite.\n",
                 centre.x (), centre.y (), centre.z ());
      return (false);
    }
    if (!std::isfinite (radius) || radius < 0.0f)
    {
      PCL_ERROR ("[pcl_frontier::GoalBlacklist::add] The radius %g is not a finite distance "
                 ">= 0 m.\n",
                 radius);
      return (false);
    }
    entries_.push_back (Entry{centre, radius});
    return (true);
  }

  void
  GoalBlacklist::clear ()
  {
    entries_.clear ();
  }

  bool
  GoalBlacklist::contains (const Eigen::Vector3f& position) const
  {
    return (std::any_of (entries_.begin (), entries_.end (),
                         [&position] (const Entry& e)
                         {
                           return ((position - e.centre).squaredNorm () <= e.radius * e.radius);
                         }));
  }

  std::size_t
  GoalBlacklist::apply (std::vector<FrontierCluster>& goals) const
  {
    const std::size_t before = goals.size ();
    goals.erase (std::remove_if (goals.begin (), goals.end (),
                                 [this] (const FrontierCluster& g)
                                 {
                                   return (contains (g.goal));
                                 }),
                 goals.end ());
    return (before - goals.size ());
  }
} // namespace pcl_frontier
