/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file goal_blacklist.h
 *  \brief GoalBlacklist: places a user or planner ruled out as exploration goals (unreachable,
 *  dangerous), each a point with a radius, applied to the ranked goals of FrontierClustering.
 */
#pragma once

#include <pcl_frontier/exploration/frontier_cluster.h>

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace pcl_frontier
{
  /** \brief GoalBlacklist holds blacklisted places, each a centre and a radius in the map frame,
    * and removes the goals that lie in one of them from a ranked goal list, keeping the order of
    * the others.
    *
    * A goal is blacklisted when the Euclidean distance from its goal position
    * (FrontierCluster::goal) to a blacklisted centre is at most that entry's radius. The
    * front ends share it: the ROS node's blacklist_point topic and ~clear_blacklist service, and
    * any planner that gives up on a goal.
    * \code
    * pcl_frontier::GoalBlacklist blacklist;
    * blacklist.add (Eigen::Vector3f (4.0f, 0.0f, 0.5f), 1.0f);   // the goal we could not reach
    * blacklist.apply (goals);                                     // goals[0]: the best one left
    * \endcode
    * \ingroup exploration
    * \beyondmethod{the project's own}
    */
  class GoalBlacklist
  {
    public:
      /** \brief One blacklisted place. */
      struct Entry
      {
          /** \brief The centre, in the map frame, in metres. */
          Eigen::Vector3f centre = Eigen::Vector3f::Zero ();
          /** \brief The radius, in metres (>= 0). */
          float radius = 0.0f;
      };

      /** \brief An empty blacklist. */
      GoalBlacklist () = default;

      /** \brief Blacklist the goals within \a radius metres of \a centre (map frame, metres).
        * \return false (and a PCL_ERROR naming the value) when \a centre is not finite or
        * \a radius is negative or not finite; the blacklist is then unchanged */
      bool
      add (const Eigen::Vector3f& centre, float radius);

      /** \brief Remove every entry. */
      void
      clear ();

      /** \brief The entries, in the order they were added. */
      inline const std::vector<Entry>&
      getEntries () const
      {
        return (entries_);
      }

      /** \brief The number of entries. */
      inline std::size_t
      size () const
      {
        return (entries_.size ());
      }

      /** \brief Whether \a position (map frame, metres) lies within an entry's radius. */
      bool
      contains (const Eigen::Vector3f& position) const;

      /** \brief Remove the goals whose goal position is blacklisted; the others keep their order
        * (best first stays best first).
        * \return the number of goals removed */
      std::size_t
      apply (std::vector<FrontierCluster>& goals) const;

    private:
      /** \brief The blacklisted places. */
      std::vector<Entry> entries_;
  };
} // namespace pcl_frontier
