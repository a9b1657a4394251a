/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "junction_map.h"

#include <pcl_frontier/exploration/frontier_clustering.h>
#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/filters/plane_projection_filter.h>
#include <pcl_frontier/sim/shape_generator.h>

#include <pcl/common/io.h>
#include <pcl/console/print.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

using pcl_frontier::FrontierCluster;
using pcl_frontier::FrontierClustering;
using pcl_frontier::FrontierDetection;
using pcl_frontier::FrontierScore;
using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using ScoreCloud = pcl::PointCloud<FrontierScore>;

namespace
{
  /** The README's pipeline: detection with the plane projection filter (defaults MPD 0.1,
    * LNR 0.35, T 0.22, T_p 0.20), then clustering with its defaults. */
  template <typename PointT = pcl::PointXYZ>
  std::vector<FrontierCluster>
  goalsOf (const typename pcl::PointCloud<PointT>::Ptr& map,
           const Eigen::Vector3f& robot = Eigen::Vector3f::Zero ())
  {
    FrontierDetection<PointT> detector;
    detector.setInputCloud (map);
    detector.addFalsePositiveFilter (
      pcl::make_shared<pcl_frontier::PlaneProjectionFilter<PointT> > ());
    pcl::IndicesPtr frontiers (new pcl::Indices);
    detector.filter (*frontiers);

    FrontierClustering<PointT> clustering;
    clustering.setInputCloud (map);
    clustering.setIndices (frontiers);
    clustering.setScores (detector);
    clustering.setRobotPosition (robot);
    std::vector<FrontierCluster> clusters;
    clustering.extract (clusters);
    return (clusters);
  }

  double
  angleDeg (const Eigen::Vector3f& a, const Eigen::Vector3f& b)
  {
    const double c = a.normalized ().dot (b.normalized ());
    return (std::acos (std::max (-1.0, std::min (1.0, c))) * 180.0 / M_PI);
  }

  /** Points with given directions as a map, its scores (one per point) and all indices. */
  struct Synthetic
  {
      Cloud::Ptr cloud{new Cloud};
      ScoreCloud::Ptr scores{new ScoreCloud};

      void
      add (const Eigen::Vector3f& p, const Eigen::Vector3f& direction)
      {
        cloud->push_back (pcl::PointXYZ (p.x (), p.y (), p.z ()));
        FrontierScore s;
        s.score = 0.4f;
        s.neighbours = 10;
        s.direction_x = direction.x ();
        s.direction_y = direction.y ();
        s.direction_z = direction.z ();
        scores->push_back (s);
      }

      /** \a n points evenly spaced on the segment a-b, all with \a direction. */
      void
      line (const Eigen::Vector3f& a, const Eigen::Vector3f& b, int n,
            const Eigen::Vector3f& direction)
      {
        for (int i = 0; i < n; ++i)
          add (a + (b - a) * (static_cast<float> (i) / static_cast<float> (n - 1)), direction);
      }

      std::vector<FrontierCluster>
      cluster (FrontierClustering<pcl::PointXYZ>& clustering) const
      {
        clustering.setInputCloud (cloud);
        clustering.setScores (scores);
        std::vector<FrontierCluster> clusters;
        clustering.extract (clusters);
        return (clusters);
      }
  };
} // namespace

// The junction: three round branches meeting at a T, each unexplored beyond a few
// metres. Exactly one goal per branch, near its mouth, looking out of the branch.
class TunnelJunction : public ::testing::TestWithParam<std::uint32_t>
{
};

TEST_P (TunnelJunction, GivesOneGoalPerBranchMouth)
{
  const junction_map::Junction junction = junction_map::makeJunction (0.1, GetParam ());
  ASSERT_GT (junction.cloud->size (), 5000u);
  const auto goals = goalsOf (junction.cloud);
  ASSERT_EQ (goals.size (), 3u);

  std::set<std::size_t> matched;
  for (const auto& branch : junction.branches)
  {
    std::size_t best = 0;
    double best_distance = 1e9;
    for (std::size_t g = 0; g < goals.size (); ++g)
    {
      const double d = (goals[g].goal.cast<double> () - branch.mouth ()).norm ();
      if (d < best_distance)
      {
        best_distance = d;
        best = g;
      }
    }
    matched.insert (best);
    const FrontierCluster& goal = goals[best];
    EXPECT_LT (best_distance, 1.5) << "branch along " << branch.axis.transpose ();
    EXPECT_LT (angleDeg (goal.direction, branch.axis.cast<float> ()), 30.0)
      << "branch along " << branch.axis.transpose () << ": direction "
      << goal.direction.transpose ();
    // Beyond the mouth, in the branch's continuation: away from the junction.
    EXPECT_GT (goal.goal.cast<double> ().dot (branch.axis), branch.length);
    EXPECT_NEAR (goal.direction.norm (), 1.0f, 1e-5f);
    EXPECT_NEAR (goal.heading, std::atan2 (goal.direction.y (), goal.direction.x ()), 1e-5f);
    EXPECT_NEAR ((goal.goal - goal.centroid).norm (), 1.0f, 1e-4f); // the default stand-off
  }
  EXPECT_EQ (matched.size (), 3u) << "two branches share a goal";

  // Clusters are disjoint, ranked by utility, and their nearest point is the nearest one.
  std::set<pcl::index_t> seen;
  for (std::size_t g = 0; g < goals.size (); ++g)
  {
    const auto& c = goals[g];
    EXPECT_GE (c.size (), 10u);
    EXPECT_TRUE (std::is_sorted (c.indices.begin (), c.indices.end ()));
    float nearest = 1e9f;
    for (const auto index : c.indices)
    {
      EXPECT_TRUE (seen.insert (index).second);
      nearest =
        std::min (nearest, ((*junction.cloud)[index].getVector3fMap () - c.centroid).norm ());
    }
    EXPECT_FLOAT_EQ (((*junction.cloud)[c.nearest_index].getVector3fMap () - c.centroid).norm (),
                     nearest);
    EXPECT_NEAR (c.utility, static_cast<float> (c.size ()) - c.goal.norm (), 1e-3f);
    if (g > 0)
      EXPECT_GE (goals[g - 1].utility, c.utility);
  }
}

// Three samplings of the same junction (dart-throwing seeds).
INSTANTIATE_TEST_SUITE_P (FrontierClustering, TunnelJunction, ::testing::Values (7u, 8u, 9u));

// A closed room has no opening: its edges and corners are removed by the plane projection
// filter, and what survives is below the minimum cluster size.
TEST (FrontierClustering, ClosedBoxHasNoGoals)
{
  const auto box = junction_map::makeClosedBox (Eigen::Vector3d (3.0, 2.5, 2.0));
  ASSERT_GT (box->size (), 2000u);
  EXPECT_TRUE (goalsOf (box).empty ());

  // Without the filter the edges fire and form clusters, but the box is symmetric: their
  // directions cancel and none has an outward direction.
  FrontierDetection<pcl::PointXYZ> plain;
  plain.setInputCloud (box);
  pcl::IndicesPtr edges (new pcl::Indices);
  plain.filter (*edges);
  FrontierClustering<pcl::PointXYZ> clustering;
  clustering.setInputCloud (box);
  clustering.setIndices (edges);
  clustering.setScores (plain);
  std::vector<FrontierCluster> clusters;
  clustering.extract (clusters);
  ASSERT_FALSE (clusters.empty ());
  for (const auto& c : clusters)
  {
    EXPECT_LT (c.coherence, clustering.getMinCoherence ());
    EXPECT_EQ (c.direction, Eigen::Vector3f::Zero ());
  }
}

// The shape generator's tunnel (half cylinder over a floor, open at x = 0 and x = 4): a goal
// beyond each end, looking out along the axis; the floor's part of the rim does not tilt it.
TEST (FrontierClustering, GeneratedTunnelHasAGoalBeyondEachEnd)
{
  pcl_frontier::ShapeGenerator generator;
  const auto tunnel = generator.generate (pcl_frontier::Shape::Tunnel);
  const auto goals = goalsOf (tunnel.cloud, Eigen::Vector3f (3.5f, 0.0f, 0.5f));
  ASSERT_EQ (goals.size (), 2u);
  // The robot stands near the x = 4 end, whose goal is nearer: it ranks first.
  EXPECT_GT (goals[0].goal.x (), 4.5f);
  EXPECT_LT (goals[1].goal.x (), -0.5f);
  EXPECT_LT (angleDeg (goals[0].direction, Eigen::Vector3f::UnitX ()), 30.0);
  EXPECT_LT (angleDeg (goals[1].direction, -Eigen::Vector3f::UnitX ()), 30.0);
  for (const auto& g : goals)
    EXPECT_GT (g.coherence, 0.8f);
}

// A ring-shaped rim whose point directions point radially out of the ring AND along its axis:
// the radial parts cancel around the ring, the axial part remains.
TEST (FrontierClustering, RingRimKeepsTheAxialPartOfTheDirections)
{
  Synthetic ring;
  const int n = 72;
  const Eigen::Vector3f axis = Eigen::Vector3f::UnitX ();
  for (int i = 0; i < n; ++i)
  {
    const float t = 2.0f * static_cast<float> (M_PI) * static_cast<float> (i) / n;
    const Eigen::Vector3f radial (0.0f, std::cos (t), std::sin (t));
    ring.add (Eigen::Vector3f (2.0f, 0.0f, 0.0f) + radial, (0.5f * radial + axis).normalized ());
  }
  FrontierClustering<pcl::PointXYZ> clustering;
  clustering.setStandOff (2.5);
  const auto clusters = ring.cluster (clustering);
  ASSERT_EQ (clusters.size (), 1u);
  const auto& c = clusters[0];
  EXPECT_EQ (c.size (), static_cast<std::size_t> (n));
  EXPECT_LT (angleDeg (c.direction, axis), 1e-3);
  EXPECT_NEAR (c.coherence, 1.0 / std::sqrt (1.25), 1e-5); // the axial part of each unit vector
  EXPECT_LT ((c.centroid - Eigen::Vector3f (2.0f, 0.0f, 0.0f)).norm (), 1e-5f);
  EXPECT_LT ((c.goal - Eigen::Vector3f (4.5f, 0.0f, 0.0f)).norm (), 1e-5f);
  EXPECT_NEAR (c.heading, 0.0f, 1e-6f);
  // The ring spans 2 m in its plane and nothing along its axis, the smallest principal axis.
  EXPECT_NEAR (c.extent[0], 2.0f, 0.01f);
  EXPECT_NEAR (c.extent[1], 2.0f, 0.01f);
  EXPECT_NEAR (c.extent[2], 0.0f, 1e-5f);
  EXPECT_NEAR (std::abs (c.axes.col (2).dot (axis)), 1.0f, 1e-5f);
  EXPECT_NEAR (c.axes.determinant (), 1.0f, 1e-5f);
  EXPECT_NEAR (((*ring.cloud)[c.nearest_index].getVector3fMap () - c.centroid).norm (), 1.0f,
               1e-5f);
}

// A flat ring whose directions all point to its centre (a hole in a floor): they cancel, the
// cluster has no outward direction, and its goal is its centroid.
TEST (FrontierClustering, FlatRingDirectionsCancel)
{
  Synthetic ring;
  const int n = 60;
  for (int i = 0; i < n; ++i)
  {
    const float t = 2.0f * static_cast<float> (M_PI) * static_cast<float> (i) / n;
    const Eigen::Vector3f radial (std::cos (t), std::sin (t), 0.0f);
    ring.add (radial, -radial);
  }
  FrontierClustering<pcl::PointXYZ> clustering;
  const auto clusters = ring.cluster (clustering);
  ASSERT_EQ (clusters.size (), 1u);
  EXPECT_LT (clusters[0].coherence, 1e-5f);
  EXPECT_EQ (clusters[0].direction, Eigen::Vector3f::Zero ());
  EXPECT_EQ (clusters[0].goal, clusters[0].centroid);
  EXPECT_EQ (clusters[0].heading, 0.0f);
}

// A straight frontier segment: its extent, axes, box, centroid and nearest point are known.
TEST (FrontierClustering, SegmentGeometry)
{
  Synthetic segment;
  const Eigen::Vector3f a (1.0f, 1.0f, 0.0f), b (4.0f, 5.0f, 0.0f); // 5 m long
  segment.line (a, b, 51, Eigen::Vector3f (0.0f, 0.0f, 2.0f));      // directions not unit
  FrontierClustering<pcl::PointXYZ> clustering;
  const auto clusters = segment.cluster (clustering);
  ASSERT_EQ (clusters.size (), 1u);
  const auto& c = clusters[0];
  const Eigen::Vector3f middle = 0.5f * (a + b);
  EXPECT_LT ((c.centroid - middle).norm (), 1e-5f);
  EXPECT_LT ((c.box_center - middle).norm (), 1e-5f);
  EXPECT_NEAR (c.extent[0], 5.0f, 1e-4f);
  EXPECT_NEAR (c.extent[1], 0.0f, 1e-4f);
  EXPECT_NEAR (c.extent[2], 0.0f, 1e-4f);
  EXPECT_LT ((c.axes.col (0) - Eigen::Vector3f (0.6f, 0.8f, 0.0f)).norm (), 1e-5f);
  EXPECT_EQ (c.nearest_index, 25);
  EXPECT_LT ((c.direction - Eigen::Vector3f::UnitZ ()).norm (), 1e-6f);
  EXPECT_FLOAT_EQ (c.coherence, 1.0f);
  EXPECT_LT ((c.goal - (middle + Eigen::Vector3f::UnitZ ())).norm (), 1e-5f);
  EXPECT_EQ (c.heading, 0.0f); // vertical direction: no yaw
}

// The ranking is the documented utility, and the distance weight trades size for distance.
TEST (FrontierClustering, RankingFollowsTheDocumentedUtility)
{
  Synthetic map;
  const Eigen::Vector3f out = Eigen::Vector3f::UnitX ();
  map.line (Eigen::Vector3f (10.0f, 0.0f, 0.0f), Eigen::Vector3f (10.0f, 2.9f, 0.0f), 30, out);
  map.line (Eigen::Vector3f (2.0f, 0.0f, 0.0f), Eigen::Vector3f (2.0f, 1.4f, 0.0f), 15, out);
  const Eigen::Vector3f robot (0.0f, 0.0f, 0.0f);
  auto utility = [&] (const FrontierCluster& c, double ws, double wd)
  {
    return (ws * static_cast<double> (c.size ()) - wd * (c.goal - robot).norm ());
  };

  FrontierClustering<pcl::PointXYZ> clustering;
  clustering.setRobotPosition (robot);
  auto clusters = map.cluster (clustering); // weights 1 and 1: 30 - 11.1 against 15 - 3.1
  ASSERT_EQ (clusters.size (), 2u);
  EXPECT_EQ (clusters[0].size (), 30u);
  for (const auto& c : clusters)
  {
    EXPECT_NEAR (c.utility, utility (c, 1.0, 1.0), 1e-4);
    EXPECT_NEAR (c.distance, (c.goal - robot).norm (), 1e-5f);
  }

  clustering.setDistanceWeight (3.0); // 30 - 33.3 against 15 - 9.2: the near one wins
  clusters = map.cluster (clustering);
  ASSERT_EQ (clusters.size (), 2u);
  EXPECT_EQ (clusters[0].size (), 15u);
  for (const auto& c : clusters)
    EXPECT_NEAR (c.utility, utility (c, 1.0, 3.0), 1e-4);

  clustering.setSizeWeight (4.0); // 120 - 33.3 against 60 - 9.2: size wins again
  clusters = map.cluster (clustering);
  ASSERT_EQ (clusters.size (), 2u);
  EXPECT_EQ (clusters[0].size (), 30u);
  for (const auto& c : clusters)
    EXPECT_NEAR (c.utility, utility (c, 4.0, 3.0), 1e-4);
}

// Connectivity at the tolerance, and the size limits.
TEST (FrontierClustering, ToleranceAndSizeLimits)
{
  Synthetic map;
  const Eigen::Vector3f out = Eigen::Vector3f::UnitY ();
  map.line (Eigen::Vector3f (0.0f, 0.0f, 0.0f), Eigen::Vector3f (1.1f, 0.0f, 0.0f), 12, out);
  map.line (Eigen::Vector3f (1.6f, 0.0f, 0.0f), Eigen::Vector3f (2.7f, 0.0f, 0.0f), 12, out);
  FrontierClustering<pcl::PointXYZ> clustering;
  EXPECT_EQ (map.cluster (clustering).size (), 2u); // 0.5 m gap > 0.4 m
  clustering.setClusterTolerance (0.6);
  ASSERT_EQ (map.cluster (clustering).size (), 1u);
  EXPECT_EQ (map.cluster (clustering)[0].size (), 24u);
  clustering.setMaxClusterSize (20);
  EXPECT_TRUE (map.cluster (clustering).empty ());
  clustering.setClusterTolerance (0.4);
  clustering.setMinClusterSize (12);
  EXPECT_EQ (map.cluster (clustering).size (), 2u);
  clustering.setMinClusterSize (13);
  EXPECT_TRUE (map.cluster (clustering).empty ());
}

static bool
sameClusters (const std::vector<FrontierCluster>& a, const std::vector<FrontierCluster>& b)
{
  if (a.size () != b.size ())
    return (false);
  for (std::size_t i = 0; i < a.size (); ++i)
    if (a[i].indices != b[i].indices || a[i].centroid != b[i].centroid || a[i].axes != b[i].axes ||
        a[i].extent != b[i].extent || a[i].direction != b[i].direction ||
        a[i].coherence != b[i].coherence || a[i].goal != b[i].goal ||
        a[i].heading != b[i].heading || a[i].nearest_index != b[i].nearest_index ||
        a[i].utility != b[i].utility)
      return (false);
  return (true);
}

// The detector's scores belong to the detector's indices: a detector run on the frontier
// indices only, in reverse order, gives the same clusters as one run on the whole map.
TEST (FrontierClustering, ScoresOfADetectorOnASubsetOfIndices)
{
  const auto junction = junction_map::makeJunction ();
  FrontierDetection<pcl::PointXYZ> whole;
  whole.setInputCloud (junction.cloud);
  whole.addFalsePositiveFilter (
    pcl::make_shared<pcl_frontier::PlaneProjectionFilter<pcl::PointXYZ> > ());
  pcl::IndicesPtr frontiers (new pcl::Indices);
  whole.filter (*frontiers);

  FrontierClustering<pcl::PointXYZ> clustering;
  clustering.setInputCloud (junction.cloud);
  clustering.setIndices (frontiers);
  clustering.setScores (whole);
  ASSERT_FALSE (clustering.getScoredIndices () == nullptr);
  std::vector<FrontierCluster> reference;
  clustering.extract (reference);
  ASSERT_EQ (reference.size (), 3u);

  // Plain scores for the whole map, without scored indices.
  clustering.setScores (pcl::make_shared<ScoreCloud> (whole.getScores ()));
  std::vector<FrontierCluster> plain;
  clustering.extract (plain);
  EXPECT_TRUE (sameClusters (plain, reference));

  pcl::IndicesPtr reversed (new pcl::Indices (frontiers->rbegin (), frontiers->rend ()));
  FrontierDetection<pcl::PointXYZ> subset;
  subset.setInputCloud (junction.cloud);
  subset.setIndices (reversed);
  subset.setFrontierTests (whole.getFrontierTests ());
  pcl::IndicesPtr again (new pcl::Indices);
  subset.filter (*again);
  ASSERT_EQ (subset.getScores ().size (), reversed->size ());
  clustering.setIndices (again);
  clustering.setScores (subset);
  std::vector<FrontierCluster> from_subset;
  clustering.extract (from_subset);
  EXPECT_TRUE (sameClusters (from_subset, reference));

  // The same scores with the wrong indices (not reversed) mix the directions up.
  clustering.setScores (pcl::make_shared<ScoreCloud> (subset.getScores ()), frontiers);
  std::vector<FrontierCluster> mixed;
  clustering.extract (mixed);
  EXPECT_FALSE (sameClusters (mixed, reference));
}

// The result depends on the set of frontier indices only, not on their order or repeats.
TEST (FrontierClustering, OrderAndDuplicatesDoNotMatter)
{
  const auto junction = junction_map::makeJunction ();
  FrontierDetection<pcl::PointXYZ> detector;
  detector.setInputCloud (junction.cloud);
  pcl::IndicesPtr frontiers (new pcl::Indices);
  detector.filter (*frontiers); // plain detection: the rims and a few crease points
  FrontierClustering<pcl::PointXYZ> clustering;
  clustering.setMinClusterSize (1); // every crease point's group too
  clustering.setInputCloud (junction.cloud);
  clustering.setScores (detector);
  clustering.setIndices (frontiers);
  std::vector<FrontierCluster> reference;
  clustering.extract (reference);
  ASSERT_GT (reference.size (), 3u);

  pcl::IndicesPtr shuffled (new pcl::Indices (*frontiers));
  shuffled->insert (shuffled->end (), frontiers->begin (), frontiers->begin () + 100);
  std::mt19937 engine (3);
  std::shuffle (shuffled->begin (), shuffled->end (), engine);
  clustering.setIndices (shuffled);
  std::vector<FrontierCluster> other;
  clustering.extract (other);
  EXPECT_TRUE (sameClusters (other, reference));
}

// The library is compiled for PCL's other XYZ point types; they give the same goals.
TEST (FrontierClustering, OtherPointTypesAgree)
{
  const auto junction = junction_map::makeJunction ();
  const auto reference = goalsOf (junction.cloud);
  pcl::PointCloud<pcl::PointXYZI>::Ptr map (new pcl::PointCloud<pcl::PointXYZI>);
  pcl::copyPointCloud (*junction.cloud, *map);
  EXPECT_TRUE (sameClusters (goalsOf<pcl::PointXYZI> (map), reference));
}

TEST (FrontierClustering, ParameterErrorsGiveEmptyResults)
{
  const auto level = pcl::console::getVerbosityLevel ();
  pcl::console::setVerbosityLevel (pcl::console::L_ALWAYS);
  Synthetic map;
  map.line (Eigen::Vector3f::Zero (), Eigen::Vector3f (2.0f, 0.0f, 0.0f), 21,
            Eigen::Vector3f::UnitY ());
  FrontierClustering<pcl::PointXYZ> valid;
  ASSERT_EQ (map.cluster (valid).size (), 1u);

  auto expectEmpty = [&] (FrontierClustering<pcl::PointXYZ>& clustering, const char* what)
  {
    std::vector<FrontierCluster> clusters (1);
    clustering.extract (clusters);
    EXPECT_TRUE (clusters.empty ()) << what;
    EXPECT_FALSE (clustering.checkParameters ()) << what;
  };
  auto configured = [&] ()
  {
    FrontierClustering<pcl::PointXYZ> clustering;
    clustering.setInputCloud (map.cloud);
    clustering.setScores (map.scores);
    return (clustering);
  };
  {
    FrontierClustering<pcl::PointXYZ> c;
    c.setInputCloud (map.cloud);
    expectEmpty (c, "no scores");
  }
  {
    auto c = configured ();
    c.setScores (pcl::make_shared<ScoreCloud> (*map.scores, pcl::Indices{0, 1, 2}));
    expectEmpty (c, "fewer scores than points");
  }
  {
    auto c = configured ();
    c.setScores (map.scores, pcl::make_shared<pcl::Indices> (pcl::Indices{0, 1}));
    expectEmpty (c, "more scores than scored indices");
  }
  {
    auto c = configured ();
    c.setScores (map.scores, pcl::make_shared<pcl::Indices> (pcl::Indices (21, 99)));
    expectEmpty (c, "scored index out of range");
  }
  {
    auto c = configured ();
    c.setIndices (pcl::make_shared<pcl::Indices> (pcl::Indices{0, 21}));
    expectEmpty (c, "frontier index out of range");
  }
  {
    auto c = configured ();
    c.setClusterTolerance (0.0);
    expectEmpty (c, "tolerance 0");
  }
  {
    auto c = configured ();
    c.setMinClusterSize (0);
    expectEmpty (c, "minimum size 0");
  }
  {
    auto c = configured ();
    c.setMaxClusterSize (5);
    expectEmpty (c, "maximum below minimum");
  }
  {
    auto c = configured ();
    c.setStandOff (-1.0);
    expectEmpty (c, "negative stand-off");
  }
  {
    auto c = configured ();
    c.setDistanceWeight (-1.0);
    expectEmpty (c, "negative distance weight");
  }
  {
    auto c = configured ();
    c.setSizeWeight (std::nan (""));
    expectEmpty (c, "NaN size weight");
  }
  {
    auto c = configured ();
    c.setMinCoherence (1.0);
    expectEmpty (c, "coherence 1");
  }
  {
    auto c = configured ();
    c.setRobotPosition (Eigen::Vector3f (0.0f, std::nanf (""), 0.0f));
    expectEmpty (c, "NaN robot");
  }
  {
    // A frontier index whose score is missing from the scored indices: empty, no crash.
    auto c = configured ();
    pcl::IndicesPtr scored (new pcl::Indices);
    for (int i = 0; i < 21; ++i)
      scored->push_back (i == 7 ? 8 : i);
    c.setScores (map.scores, scored);
    std::vector<FrontierCluster> clusters (1);
    c.extract (clusters);
    EXPECT_TRUE (clusters.empty ());
  }
  {
    FrontierClustering<pcl::PointXYZ> c;
    std::vector<FrontierCluster> clusters (1);
    c.extract (clusters);
    EXPECT_TRUE (clusters.empty ()) << "no input";
  }
  pcl::console::setVerbosityLevel (level);
}

// Non-finite frontier points are left out; a map of them alone gives no cluster.
TEST (FrontierClustering, NonFinitePointsAreLeftOut)
{
  Synthetic map;
  map.line (Eigen::Vector3f::Zero (), Eigen::Vector3f (2.0f, 0.0f, 0.0f), 21,
            Eigen::Vector3f::UnitY ());
  const float nan = std::numeric_limits<float>::quiet_NaN ();
  map.add (Eigen::Vector3f (nan, nan, nan), Eigen::Vector3f::UnitY ());
  FrontierClustering<pcl::PointXYZ> clustering;
  const auto clusters = map.cluster (clustering);
  ASSERT_EQ (clusters.size (), 1u);
  EXPECT_EQ (clusters[0].size (), 21u);
  clustering.setIndices (pcl::make_shared<pcl::Indices> (pcl::Indices{21}));
  std::vector<FrontierCluster> none (1);
  clustering.extract (none);
  EXPECT_TRUE (none.empty ());
}
