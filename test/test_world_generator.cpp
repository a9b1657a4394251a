/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** Tests of the worlds with loops (WorldGenerator's mine and labyrinth) and of passageLength:
 *  reproducible from a seed, a connected centre-line graph with cycles and dead ends, a centre
 *  line inside passages a ground robot fits through, and the passage length against hand-built
 *  polylines. */
#include <pcl_frontier/sim/triangle_bvh.h>
#include <pcl_frontier/sim/world.h>
#include <pcl_frontier/sim/world_generator.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <map>
#include <numeric>
#include <vector>

namespace
{
  using pcl_frontier::CentreLine;
  using pcl_frontier::World;
  using pcl_frontier::WorldType;

  /** The worlds with loops, generated once (seed 1, default cell size) for all tests. */
  const World&
  loopWorld (WorldType type)
  {
    static std::map<WorldType, World> worlds;
    auto it = worlds.find (type);
    if (it == worlds.end ())
    {
      pcl_frontier::WorldGenerator generator;
      it = worlds.emplace (type, generator.generate (type)).first;
    }
    return (it->second);
  }

  /** Number of connected components of the centre-line graph. */
  int
  components (const CentreLine& line)
  {
    std::vector<int> parent (line.nodes.size ());
    std::iota (parent.begin (), parent.end (), 0);
    auto find = [&] (int x)
    {
      while (parent[x] != x)
        x = parent[x] = parent[parent[x]];
      return (x);
    };
    for (const auto& edge : line.edges)
      parent[find (edge.from)] = find (edge.to);
    int count = 0;
    for (std::size_t i = 0; i < parent.size (); ++i)
      count += find (static_cast<int> (i)) == static_cast<int> (i) ? 1 : 0;
    return (count);
  }
} // namespace

TEST (PassageLength, SumOfPolylineSegments)
{
  CentreLine line;
  EXPECT_EQ (pcl_frontier::passageLength (line), 0.0f);
  line.nodes = {Eigen::Vector3f (0, 0, 1), Eigen::Vector3f (3, 4, 3), Eigen::Vector3f (-1, 0, 1)};
  // 0 -> 1 over (3, 4, 1): 5 m in the plane, then 2 m up: 7 m.
  line.edges.push_back ({0, 1, {line.nodes[0], Eigen::Vector3f (3, 4, 1), line.nodes[1]}});
  line.edges.push_back ({0, 2, {line.nodes[0], line.nodes[2]}});
  // A loop back: 1 -> 2 straight, |(-4, -4, -2)| = 6 m.
  line.edges.push_back ({1, 2, {line.nodes[1], line.nodes[2]}});
  EXPECT_FLOAT_EQ (pcl_frontier::passageLength (line.edges[0]), 7.0f);
  EXPECT_FLOAT_EQ (pcl_frontier::passageLength (line), 7.0f + 1.0f + 6.0f);
}

TEST (LoopWorlds, SeededAndReproducible)
{
  pcl_frontier::WorldGenerator generator;
  generator.setCellSize (0.8); // coarse: the test is about reproducibility, not detail
  for (const auto type : {WorldType::Mine, WorldType::Labyrinth})
  {
    generator.setSeed (3);
    const World a = generator.generate (type), b = generator.generate (type);
    generator.setSeed (4);
    const World c = generator.generate (type);
    ASSERT_FALSE (a.empty ()) << pcl_frontier::worldTypeName (type);
    ASSERT_EQ (a.vertices, b.vertices);
    ASSERT_EQ (a.triangles, b.triangles);
    EXPECT_EQ (a.centre_line.nodes, b.centre_line.nodes);
    EXPECT_TRUE (a.vertices != c.vertices);
    WorldType parsed;
    ASSERT_TRUE (pcl_frontier::parseWorldType (pcl_frontier::worldTypeName (type), parsed));
    EXPECT_EQ (parsed, type);
  }
}

TEST (LoopWorlds, GraphHasLoopsDeadEndsAndAMainRoute)
{
  for (const auto type : {WorldType::Mine, WorldType::Labyrinth})
  {
    const CentreLine& line = loopWorld (type).centre_line;
    const std::string name = pcl_frontier::worldTypeName (type);
    ASSERT_FALSE (line.edges.empty ()) << name;
    // Connected, so E - V + 1 independent cycles: at least two loops.
    EXPECT_EQ (components (line), 1) << name;
    EXPECT_GE (line.edges.size (), line.nodes.size () + 1) << name;
    std::vector<int> degree (line.nodes.size (), 0);
    for (const auto& edge : line.edges)
    {
      ++degree[edge.from];
      ++degree[edge.to];
      ASSERT_GE (edge.points.size (), 2u);
      EXPECT_LT ((edge.points.front () - line.nodes[edge.from]).norm (), 1e-4f) << name;
      EXPECT_LT ((edge.points.back () - line.nodes[edge.to]).norm (), 1e-4f) << name;
    }
    int dead_ends = 0;
    for (std::size_t i = 1; i < degree.size (); ++i)
      dead_ends += degree[i] == 1 ? 1 : 0;
    EXPECT_GE (dead_ends, 3) << name;
    // A few hundred metres of passages: one exploration run stays affordable.
    const float length = pcl_frontier::passageLength (line);
    EXPECT_GT (length, 100.0f) << name;
    EXPECT_LT (length, 300.0f) << name;
    ::testing::Test::RecordProperty (name + "_passage_length_m", std::to_string (length));
    // The main route starts at node 0 and follows edges.
    ASSERT_GE (line.main_route.size (), 3u) << name;
    EXPECT_EQ (line.main_route.front (), 0) << name;
    for (std::size_t i = 0; i + 1 < line.main_route.size (); ++i)
    {
      bool joined = false;
      for (const auto& edge : line.edges)
        joined |= (edge.from == line.main_route[i] && edge.to == line.main_route[i + 1]) ||
                  (edge.to == line.main_route[i] && edge.from == line.main_route[i + 1]);
      EXPECT_TRUE (joined) << name << " route step " << i;
    }
  }
}

TEST (LoopWorlds, CentreLineInsidePassagesARobotFits)
{
  for (const auto type : {WorldType::Mine, WorldType::Labyrinth})
  {
    const World& world = loopWorld (type);
    const std::string name = pcl_frontier::worldTypeName (type);
    pcl_frontier::TriangleBvh bvh;
    bvh.build (world);
    int samples = 0;
    for (const auto& edge : world.centre_line.edges)
      for (std::size_t i = 0; i + 1 < edge.points.size (); ++i)
      {
        const Eigen::Vector3f a = edge.points[i], b = edge.points[i + 1];
        const Eigen::Vector3f along = (b - a).normalized ();
        const Eigen::Vector3f side =
          Eigen::Vector3f::UnitZ ().cross (along).normalized (); // level, across the passage
        const int steps = std::max (1, static_cast<int> (std::ceil ((b - a).norm () / 0.5f)));
        float previous_floor = std::nanf ("");
        for (int s = 0; s <= steps; ++s)
        {
          const Eigen::Vector3f p = a + (b - a) * (static_cast<float> (s) / steps);
          float up = 0.0f, down = 0.0f, left = 0.0f, right = 0.0f;
          // Floor and roof within the passage height (at most 5 m plus the wall roughness).
          ASSERT_TRUE (bvh.intersect (p, -Eigen::Vector3f::UnitZ (), 6.0f, down)) << name;
          ASSERT_TRUE (bvh.intersect (p, Eigen::Vector3f::UnitZ (), 6.0f, up)) << name;
          // The sensor is 1 m above the floor, give or take the floor's roughness.
          EXPECT_NEAR (down, 1.0f, 0.45f) << name << " at " << p.transpose ();
          EXPECT_GE (up + down, 2.5f) << name << " at " << p.transpose ();
          EXPECT_LE (up + down, 5.0f + 0.8f) << name << " at " << p.transpose ();
          // At least 2.5 m wide at sensor height, across the direction of travel.
          ASSERT_TRUE (bvh.intersect (p, side, 60.0f, left)) << name;
          ASSERT_TRUE (bvh.intersect (p, -side, 60.0f, right)) << name;
          EXPECT_GE (left + right, 2.5f) << name << " at " << p.transpose ();
          // A continuous floor: no step a wheeled robot could not take between 0.5 m samples.
          const float floor_z = p.z () - down;
          if (std::isfinite (previous_floor))
            EXPECT_LT (std::abs (floor_z - previous_floor), 0.3f)
              << name << " at " << p.transpose ();
          previous_floor = floor_z;
          ++samples;
        }
      }
    EXPECT_GT (samples, 200) << name;
  }
}
