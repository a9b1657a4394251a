/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/exploration/goal_blacklist.h>

#include <pcl/console/print.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using pcl_frontier::FrontierCluster;
using pcl_frontier::GoalBlacklist;

namespace
{
  FrontierCluster
  goalAt (float x, float y, float z, float utility)
  {
    FrontierCluster goal;
    goal.goal = Eigen::Vector3f (x, y, z);
    goal.utility = utility;
    return (goal);
  }
} // namespace

TEST (GoalBlacklist, ContainsUpToTheRadiusInclusive)
{
  GoalBlacklist blacklist;
  ASSERT_TRUE (blacklist.add (Eigen::Vector3f (1.0f, 2.0f, 3.0f), 0.5f));
  EXPECT_TRUE (blacklist.contains (Eigen::Vector3f (1.0f, 2.0f, 3.0f)));
  EXPECT_TRUE (blacklist.contains (Eigen::Vector3f (1.5f, 2.0f, 3.0f)));   // distance 0.5
  EXPECT_TRUE (blacklist.contains (Eigen::Vector3f (1.0f, 2.0f, 2.5f)));   // distance 0.5
  EXPECT_FALSE (blacklist.contains (Eigen::Vector3f (1.0f, 2.0f, 3.51f))); // 0.51
  blacklist.clear ();
  EXPECT_EQ (blacklist.size (), 0u);
  EXPECT_FALSE (blacklist.contains (Eigen::Vector3f (1.0f, 2.0f, 3.0f)));
}

TEST (GoalBlacklist, ApplyRemovesBlacklistedGoalsAndKeepsTheRanking)
{
  std::vector<FrontierCluster> goals{goalAt (0, 0, 0, 9), goalAt (5, 0, 0, 7), goalAt (0, 5, 0, 4),
                                     goalAt (5.2f, 0, 0, 2)};
  GoalBlacklist blacklist;
  ASSERT_TRUE (blacklist.add (Eigen::Vector3f (5.1f, 0.0f, 0.0f), 0.25f));
  EXPECT_EQ (blacklist.apply (goals), 2u);
  ASSERT_EQ (goals.size (), 2u);
  EXPECT_EQ (goals[0].utility, 9.0f);
  EXPECT_EQ (goals[1].utility, 4.0f);
  // Zero radius: only a goal exactly at the centre.
  ASSERT_TRUE (blacklist.add (Eigen::Vector3f (0.0f, 5.0f, 0.0f), 0.0f));
  EXPECT_EQ (blacklist.apply (goals), 1u);
  ASSERT_EQ (goals.size (), 1u);
  EXPECT_EQ (goals[0].utility, 9.0f);
}

TEST (GoalBlacklist, BadEntriesAreRejected)
{
  pcl::console::setVerbosityLevel (pcl::console::L_ALWAYS);
  GoalBlacklist blacklist;
  const float nan = std::numeric_limits<float>::quiet_NaN ();
  EXPECT_FALSE (blacklist.add (Eigen::Vector3f (0, 0, 0), -0.1f));
  EXPECT_FALSE (blacklist.add (Eigen::Vector3f (0, 0, 0), nan));
  EXPECT_FALSE (blacklist.add (Eigen::Vector3f (0, 0, 0), std::numeric_limits<float>::infinity ()));
  EXPECT_FALSE (blacklist.add (Eigen::Vector3f (nan, 0, 0), 1.0f));
  EXPECT_EQ (blacklist.size (), 0u);
  pcl::console::setVerbosityLevel (pcl::console::L_INFO);
}
