/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "floor_worlds.h"

#include <pcl_frontier/exploration/grid_planner.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Grid = pcl_frontier::TraversabilityGrid<pcl::PointXYZ>;
using Planner = pcl_frontier::GridPlanner<pcl::PointXYZ>;
using Cell = Grid::CellIndex;
using pcl_frontier_test::addBox;
using pcl_frontier_test::addFlat;
using pcl_frontier_test::addFloor;

namespace
{
  constexpr float kCell = 0.2f;

  void
  build (Grid& grid, const Cloud::Ptr& cloud)
  {
    grid.setInputCloud (cloud);
    ASSERT_TRUE (grid.compute ());
  }

  // A floor of 6 x 6 m with pillars (1 cell, body height) at seeded random places, and a wall
  // with one door.
  Cloud::Ptr
  clutteredRoom ()
  {
    Cloud::Ptr cloud (new Cloud);
    addFlat (*cloud, 0.f, 6.f, 0.f, 6.f, 0.f);
    addBox (*cloud, 3.f, 3.2f, 0.f, 4.f, 0.f, 1.f);
    addBox (*cloud, 3.f, 3.2f, 5.4f, 6.f, 0.f, 1.f);
    std::mt19937 random (3);
    std::uniform_int_distribution<int> cell (0, 29);
    for (int k = 0; k < 6; ++k)
    {
      const float x = static_cast<float> (cell (random)) * kCell,
                  y = static_cast<float> (cell (random)) * kCell;
      addBox (*cloud, x, x + kCell, y, y + kCell, 0.2f, 0.5f);
    }
    return (cloud);
  }
} // namespace

TEST (GridPlanner, StraightCorridorCostIsItsLength)
{
  // A corridor 1.6 m wide: its traversable cells are the rows iy = 2..5.
  Cloud::Ptr cloud (new Cloud);
  addFlat (*cloud, 0.f, 6.f, 0.f, 1.6f, 0.f);
  Grid grid;
  build (grid, cloud);
  Planner planner;
  planner.setGrid (grid);
  const Eigen::Vector3f start (0.5f, 0.7f, 0.f), goal (5.5f, 0.7f, 0.f);
  ASSERT_TRUE (planner.computeCosts (start));
  // Cell centres 0.5 and 5.5 m along x: 25 cells of 0.2 m.
  EXPECT_NEAR (planner.costTo (goal), 5.0f, 1e-4f);
  EXPECT_NEAR (planner.costTo (goal), (goal - start).norm (), kCell);
  std::vector<Eigen::Vector3f> path;
  ASSERT_TRUE (planner.getPath (goal, path));
  EXPECT_EQ (path.size (), 26u);
  EXPECT_TRUE (grid.cellOf (path.front ()) == grid.cellOf (start));
  EXPECT_TRUE (grid.cellOf (path.back ()) == grid.cellOf (goal));
}

TEST (GridPlanner, RampCostIncludesTheClimb)
{
  // A ramp of gradient 0.15 along x: each 0.2 m cell step climbs 0.03 m (no sample lies on the
  // edge of a floor band, so every cell's floor sits at the same offset on the ramp).
  Cloud::Ptr cloud (new Cloud);
  addFloor (*cloud, 0.f, 6.f, 0.f, 1.6f,
            [] (float x, float)
            {
              return (0.15f * x);
            });
  Grid grid;
  build (grid, cloud);
  Planner planner;
  planner.setGrid (grid);
  ASSERT_TRUE (planner.computeCosts (Eigen::Vector3f (0.5f, 0.7f, 0.f)));
  EXPECT_NEAR (planner.costTo (Eigen::Vector3f (5.5f, 0.7f, 0.f)),
               5.0f * std::sqrt (1.f + 0.15f * 0.15f), 1e-4f);
}

TEST (GridPlanner, LShapedCorridorCostLiesBetweenItsBoundsAndAStarAgrees)
{
  // Two corridors 1.6 m wide meeting at a right angle: legs of 4 m along x, then 4 m along y.
  Cloud::Ptr cloud (new Cloud);
  addFlat (*cloud, 0.f, 5.6f, 0.f, 1.6f, 0.f);
  addFlat (*cloud, 4.f, 5.6f, 1.6f, 5.6f, 0.f);
  Grid grid;
  build (grid, cloud);
  Planner planner;
  planner.setGrid (grid);
  const Eigen::Vector3f start (0.5f, 0.7f, 0.f), goal (4.7f, 5.1f, 0.f);
  ASSERT_TRUE (planner.computeCosts (start));
  const float cost = planner.costTo (goal);
  // At least the straight line, at most the centre line (4.2 m + 4.4 m between the cell centres).
  EXPECT_GE (cost, (goal - start).norm ());
  EXPECT_LE (cost, 4.2f + 4.4f + 1e-4f);
  std::vector<Eigen::Vector3f> path;
  ASSERT_TRUE (planner.planPath (start, goal, path));
  EXPECT_NEAR (planner.getPlannedCost (), cost, 1e-4f);
}

TEST (GridPlanner, PathsStayOnTraversableCellsAndSumToTheirCost)
{
  Grid grid;
  build (grid, clutteredRoom ());
  Planner planner;
  planner.setGrid (grid);
  const Eigen::Vector3f start (1.1f, 1.1f, 0.f);
  ASSERT_TRUE (planner.computeCosts (start));
  std::size_t reached = 0;
  for (const Cell& cell : grid.getTraversableCells ())
  {
    const Eigen::Vector3f goal = grid.cellCentre (cell);
    std::vector<Eigen::Vector3f> path;
    if (!planner.getPath (goal, path))
    {
      EXPECT_FALSE (std::isfinite (planner.costTo (goal)));
      continue;
    }
    ++reached;
    float length = 0.f;
    for (std::size_t k = 0; k < path.size (); ++k)
    {
      const Cell c = grid.cellOf (path[k]);
      ASSERT_TRUE (grid.isKnown (c));
      ASSERT_TRUE (grid.isTraversable (c));
      if (k == 0)
        continue;
      const Cell previous = grid.cellOf (path[k - 1]);
      ASSERT_LE ((c - previous).cwiseAbs ().maxCoeff (), 1); // 8-connected
      length += (path[k] - path[k - 1]).norm ();
    }
    EXPECT_NEAR (length, planner.costTo (goal), 1e-3f);
  }
  EXPECT_EQ (reached, planner.reachedCount ());
  EXPECT_GT (reached, grid.traversableCount () / 2); // the door joins the two halves
  EXPECT_TRUE (std::isfinite (planner.costTo (Eigen::Vector3f (5.f, 1.f, 0.f))));
}

TEST (GridPlanner, DijkstraAndAStarAgree)
{
  Grid grid;
  build (grid, clutteredRoom ());
  Planner planner;
  planner.setGrid (grid);
  const Eigen::Vector3f start (1.1f, 1.1f, 0.f);
  ASSERT_TRUE (planner.computeCosts (start));
  const std::vector<Cell> cells = grid.getTraversableCells ();
  std::mt19937 random (11);
  std::uniform_int_distribution<std::size_t> pick (0, cells.size () - 1);
  for (int k = 0; k < 40; ++k)
  {
    const Eigen::Vector3f goal = grid.cellCentre (cells[pick (random)]);
    std::vector<Eigen::Vector3f> path;
    const bool found = planner.planPath (start, goal, path);
    const float dijkstra = planner.costTo (goal);
    ASSERT_EQ (found, std::isfinite (dijkstra));
    if (found)
    {
      EXPECT_NEAR (planner.getPlannedCost (), dijkstra, 1e-4f * (1.f + dijkstra));
      EXPECT_TRUE (grid.cellOf (path.back ()) == grid.cellOf (goal));
    }
  }
}

TEST (GridPlanner, UnreachableAndUnknownGoals)
{
  // Two floors separated by a wall without a door, and a gap of unmapped floor beyond.
  Cloud::Ptr cloud (new Cloud);
  addFlat (*cloud, 0.f, 6.f, 0.f, 3.f, 0.f);
  addBox (*cloud, 3.f, 3.2f, 0.f, 3.f, 0.f, 1.f);
  addFlat (*cloud, 7.f, 9.f, 0.f, 3.f, 0.f);
  Grid grid;
  build (grid, cloud);
  Planner planner;
  planner.setGrid (grid);
  const Eigen::Vector3f start (1.1f, 1.5f, 0.f);
  ASSERT_TRUE (planner.computeCosts (start));
  std::vector<Eigen::Vector3f> path;
  for (const Eigen::Vector3f& goal :
       {Eigen::Vector3f (5.f, 1.5f, 0.f), Eigen::Vector3f (8.f, 1.5f, 0.f)})
  {
    ASSERT_TRUE (grid.isTraversable (grid.cellOf (goal)));
    EXPECT_FALSE (std::isfinite (planner.costTo (goal)));
    EXPECT_FALSE (planner.getPath (goal, path));
    EXPECT_TRUE (path.empty ());
    EXPECT_FALSE (planner.planPath (start, goal, path));
    EXPECT_FALSE (std::isfinite (planner.getPlannedCost ()));
  }
  EXPECT_FALSE (std::isfinite (planner.costTo (Eigen::Vector3f (6.5f, 1.5f, 0.f))));
  // A start off the map, or no grid at all.
  EXPECT_FALSE (planner.computeCosts (Eigen::Vector3f (-5.f, 0.f, 0.f)));
  EXPECT_FALSE (std::isfinite (planner.costTo (start)));
  Planner no_grid;
  EXPECT_FALSE (no_grid.computeCosts (start));
  EXPECT_FALSE (no_grid.planPath (start, start, path));
}

TEST (GridPlanner, StartNearAWallSnapsToTheNearestTraversableCell)
{
  Cloud::Ptr cloud (new Cloud);
  addFlat (*cloud, 0.f, 4.f, 0.f, 4.f, 0.f);
  Grid grid;
  build (grid, cloud);
  Planner planner;
  planner.setGrid (grid);
  // (0.3, 2.1) lies in cell (1, 10), one cell inside the border: the nearest traversable cell is
  // (2, 10), 0.2 m away.
  ASSERT_TRUE (planner.computeCosts (Eigen::Vector3f (0.3f, 2.1f, 0.f)));
  EXPECT_TRUE (planner.getStartCell () == Cell (2, 10));
  EXPECT_FLOAT_EQ (planner.costTo (Cell (2, 10)), 0.f);
  // Beyond radius + one cell from any traversable cell: no start.
  EXPECT_FALSE (planner.computeCosts (Eigen::Vector3f (-0.7f, 2.1f, 0.f)));
}

TEST (GridPlanner, BlindStartPlansFromEveryTraversableCellInReach)
{
  // The robot stands at (0.1, 0.1) with no mapped floor within 2.6 m (a lidar's blind zone).
  // Nearest to it, 3.0 m east, lies a fragment of floor (5 x 5 cells) whose only traversable
  // cell is (15, 0): a rough floor seen sparsely leaves such fragments. The real floor begins
  // 3.2 m west.
  Cloud::Ptr cloud (new Cloud);
  addFlat (*cloud, 2.6f, 3.6f, -0.4f, 0.6f, 0.f);
  addFlat (*cloud, -6.f, -2.7f, -2.f, 2.2f, 0.f);
  Grid grid;
  build (grid, cloud);
  Planner planner;
  planner.setGrid (grid);
  const Eigen::Vector3f robot (0.1f, 0.1f, 0.f), west (-4.9f, 0.1f, 0.f);
  ASSERT_TRUE (grid.isTraversable (Cell (15, 0)));
  ASSERT_FALSE (planner.computeCosts (robot));
  // Planning from the nearest traversable cell alone strands the robot on the fragment.
  ASSERT_TRUE (planner.computeCosts (grid.cellCentre (Cell (15, 0))));
  EXPECT_EQ (planner.reachedCount (), 1u);
  EXPECT_FALSE (std::isfinite (planner.costTo (west)));
  // From every cell within 4 m, each at its distance: the west floor costs the straight 5.0 m
  // (3.2 m to its first traversable cell on the line, then 9 cells), which bounds any path.
  ASSERT_TRUE (planner.computeCostsWithin (robot, 4.f));
  EXPECT_TRUE (planner.getStartCell () == Cell (15, 0));
  EXPECT_NEAR (planner.costTo (Cell (15, 0)), 3.0f, 1e-5f);
  EXPECT_NEAR (planner.costTo (west), 5.0f, 1e-4f);
  std::vector<Eigen::Vector3f> path;
  ASSERT_TRUE (planner.getPath (west, path));
  for (const auto& waypoint : path)
    EXPECT_TRUE (grid.isTraversable (grid.cellOf (waypoint)));
  EXPECT_GE ((path.front () - robot).head<2> ().norm () + 1e-4f, 3.2f);
  // Nothing within the radius, or a bad radius: no costs.
  EXPECT_FALSE (planner.computeCostsWithin (robot, 2.9f));
  EXPECT_FALSE (std::isfinite (planner.costTo (Cell (15, 0))));
  EXPECT_FALSE (planner.computeCostsWithin (robot, -1.f));
}

namespace
{
  // The horizontal distance from q to the segment [a, b].
  float
  distanceToSegment (const Eigen::Vector2f& q, const Eigen::Vector2f& a, const Eigen::Vector2f& b)
  {
    const Eigen::Vector2f along = b - a;
    const float squared = along.squaredNorm ();
    const float t = squared > 0.f ? std::clamp ((q - a).dot (along) / squared, 0.f, 1.f) : 0.f;
    return ((q - (a + t * along)).norm ());
  }
} // namespace

TEST (GridPlanner, DoorwayPathsKeepTheDiscClearInEveryAlignment)
{
  // 0.3 m cells, stand positions on a 0.1 m lattice: from one side of the wall to the other the
  // planner finds a path iff the doorway is wider than the robot by more than a stand position's
  // distance to its middle line (so in every alignment iff w > 0.9 m, never when w <= 0.8 m),
  // and every segment of the path keeps each body-height point of the map farther than the
  // radius: the disc never touches a jamb while driving through.
  for (const float w : {0.7f, 0.79f, 0.85f, 0.95f, 1.0f, 1.15f})
    for (int k = 0; k < 6; ++k)
    {
      const float c = 0.05f * static_cast<float> (k);
      const Cloud::Ptr cloud = pcl_frontier_test::doorwayWorld (w, c);
      Grid grid;
      grid.setCellSize (0.3f);
      grid.setStandStep (0.1f);
      build (grid, cloud);
      Planner planner;
      planner.setGrid (grid);
      std::vector<Eigen::Vector3f> path;
      const bool found =
        planner.planPath (Eigen::Vector3f (1.f, c, 0.f), Eigen::Vector3f (5.f, c, 0.f), path);
      const float off_lattice = k % 2 == 0 ? 0.05f : 0.f;
      EXPECT_EQ (found, off_lattice < 0.5f * (w - 0.8f)) << w << " " << c;
      const float radius = grid.getRobot ().radius;
      for (std::size_t i = 1; i < path.size (); ++i)
        for (const auto& q : *cloud)
          if (q.z > grid.getRobot ().max_step && q.z <= grid.getRobot ().height)
            ASSERT_GT (distanceToSegment (Eigen::Vector2f (q.x, q.y), path[i - 1].head<2> (),
                                          path[i].head<2> ()),
                       radius)
              << w << " " << c << " segment " << i;
    }
}

TEST (GridPlanner, PathAvoidsAPointBetweenTwoClearCells)
{
  // The point grazes the direct move (5, 5) -> (6, 5) (TraversabilityGrid's segment test), so the
  // path between them detours, and no segment of it comes within the radius of the point.
  Cloud::Ptr cloud (new Cloud);
  addFlat (*cloud, 0.f, 4.f, 0.f, 4.f, 0.f);
  const Eigen::Vector2f point (1.2f, 1.49f);
  cloud->push_back (pcl::PointXYZ (point.x (), point.y (), 0.5f));
  Grid grid;
  build (grid, cloud);
  Planner planner;
  planner.setGrid (grid);
  std::vector<Eigen::Vector3f> path;
  ASSERT_TRUE (
    planner.planPath (grid.cellCentre (Cell (5, 5)), grid.cellCentre (Cell (6, 5)), path));
  EXPECT_GT (path.size (), 2u);
  EXPECT_GT (planner.getPlannedCost (), kCell + 1e-3f);
  for (std::size_t i = 1; i < path.size (); ++i)
    EXPECT_GT (distanceToSegment (point, path[i - 1].head<2> (), path[i].head<2> ()),
               grid.getRobot ().radius)
      << i;
}
