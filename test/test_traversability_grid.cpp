/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "floor_worlds.h"

#include <pcl_frontier/exploration/traversability_grid.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

using pcl_frontier::GroundRobot;
using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Grid = pcl_frontier::TraversabilityGrid<pcl::PointXYZ>;
using Cell = Grid::CellIndex;
using pcl_frontier_test::addBox;
using pcl_frontier_test::addFlat;
using pcl_frontier_test::addFloor;

namespace
{
  // Cells of 0.2 m, robot radius 0.4 m: the footprint reaches 2 cells along each axis.
  constexpr int kReach = 2;

  Grid
  gridOf (const Cloud::Ptr& cloud, float stand_step = 0.f)
  {
    Grid grid;
    grid.setStandStep (stand_step);
    grid.setInputCloud (cloud);
    EXPECT_TRUE (grid.compute ());
    return (grid);
  }

  // The traversable cells of a rectangle of known floor [0, nx) x [0, ny) cells whose columns
  // are all clear: those at least kReach cells from its border.
  bool
  insideRectangle (const Cell& c, int x0, int x1, int y0, int y1)
  {
    return (c.x () >= x0 + kReach && c.x () < x1 - kReach && c.y () >= y0 + kReach &&
            c.y () < y1 - kReach);
  }
} // namespace

TEST (TraversabilityGrid, FlatFloorIsTraversableExceptNearItsBorderAndAWall)
{
  Cloud::Ptr cloud (new Cloud);
  addFlat (*cloud, 0.f, 4.f, 0.f, 4.f, 0.f);      // 20 x 20 cells
  addBox (*cloud, 3.8f, 4.f, 0.f, 4.f, 0.f, 2.f); // a wall in column ix = 19
  const Grid grid = gridOf (cloud);
  std::size_t expected = 0;
  for (int ix = -3; ix < 23; ++ix)
    for (int iy = -3; iy < 23; ++iy)
    {
      const Cell c (ix, iy);
      const bool on_map = ix >= 0 && ix < 20 && iy >= 0 && iy < 20;
      EXPECT_EQ (grid.isKnown (c), on_map) << ix << " " << iy;
      if (on_map && ix < 19)
        EXPECT_FLOAT_EQ (grid.floorHeight (c), 0.f);
      // The wall's column blocks: the floor ends kReach cells before it, as at the map's edge.
      const bool traversable = insideRectangle (c, 0, 19, 0, 20);
      expected += traversable;
      EXPECT_EQ (grid.isTraversable (c), traversable) << ix << " " << iy;
    }
  EXPECT_EQ (grid.traversableCount (), expected);
  EXPECT_EQ (grid.getTraversableCells ().size (), expected);
  EXPECT_TRUE (std::isnan (grid.floorHeight (Cell (-1, 0))));
}

TEST (TraversabilityGrid, CeilingAboveBodyDoesNotBlockButBeamAtBodyHeightDoes)
{
  Cloud::Ptr floor (new Cloud);
  addFlat (*floor, 0.f, 4.f, 0.f, 4.f, 0.f);
  const std::size_t open = gridOf (floor).traversableCount ();
  ASSERT_EQ (open, 16u * 16u);

  Cloud::Ptr tunnel (new Cloud (*floor));
  addFlat (*tunnel, 0.f, 4.f, 0.f, 4.f, 1.0f); // ceiling above floor + height (0.8 m)
  EXPECT_EQ (gridOf (tunnel).traversableCount (), open);

  Cloud::Ptr beam (new Cloud (*floor));
  addBox (*beam, 2.0f, 2.2f, 0.f, 4.f, 0.5f, 0.6f); // a beam across the floor in column ix = 10
  const Grid blocked = gridOf (beam);
  for (int ix = 0; ix < 20; ++ix)
    for (int iy = 0; iy < 20; ++iy)
    {
      const Cell c (ix, iy);
      const bool traversable = insideRectangle (c, 0, 20, 0, 20) && std::abs (ix - 10) > kReach;
      EXPECT_EQ (blocked.isTraversable (c), traversable) << ix << " " << iy;
    }
  // The beam lies on the floor's column, so the floor stays where it is.
  EXPECT_FLOAT_EQ (blocked.floorHeight (Cell (10, 5)), 0.f);

  Cloud::Ptr pebbles (new Cloud (*floor));
  addFlat (*pebbles, 2.0f, 2.2f, 0.f, 4.f, 0.1f); // below max_step: no obstacle
  EXPECT_EQ (gridOf (pebbles).traversableCount (), open);
}

TEST (TraversabilityGrid, StepAboveMaxStepSplitsTheFloorAndASmallerOneDoesNot)
{
  for (const float step : {0.3f, 0.1f})
  {
    Cloud::Ptr cloud (new Cloud);
    addFlat (*cloud, 0.f, 2.f, 0.f, 4.f, 0.f);
    addFlat (*cloud, 2.f, 4.f, 0.f, 4.f, step);
    const Grid grid = gridOf (cloud);
    EXPECT_FLOAT_EQ (grid.floorHeight (Cell (12, 5)), step);
    EXPECT_FLOAT_EQ (grid.floorHeight (Cell (9, 5)), 0.f);
    EXPECT_EQ (grid.isKnown (Cell (10, 5)), step <= grid.getRobot ().max_step);
    const bool splits = step > grid.getRobot ().max_step;
    for (int ix = 0; ix < 20; ++ix)
    {
      // The upper edge's column (ix = 10) lies more than max_step above the lowest floor beside
      // it: no floor of its own, and none filled across the step. The footprint keeps kReach
      // cells away from it.
      const bool near_step = std::abs (ix - 10) <= kReach;
      EXPECT_EQ (grid.isTraversable (Cell (ix, 10)),
                 ix >= kReach && ix < 20 - kReach && !(splits && near_step))
        << "step " << step << " ix " << ix;
    }
  }
}

TEST (TraversabilityGrid, SlopeLimit)
{
  // Ramps along x of 20 and 40 degrees, flat across.
  for (const float degrees : {20.f, 40.f})
  {
    const float gradient = std::tan (degrees * static_cast<float> (M_PI) / 180.f);
    Cloud::Ptr cloud (new Cloud);
    addFloor (*cloud, 0.f, 4.f, 0.f, 4.f,
              [gradient] (float x, float)
              {
                return (gradient * x);
              });
    GroundRobot robot;
    robot.max_step =
      0.2f; // the 40 degree ramp climbs 0.17 m per cell: only the slope limit stops it
    Grid grid;
    grid.setRobot (robot);
    grid.setInputCloud (cloud);
    ASSERT_TRUE (grid.compute ());
    EXPECT_EQ (grid.isTraversable (Cell (10, 10)), degrees < robot.max_slope_deg) << degrees;
  }
}

TEST (TraversabilityGrid, ClimbableIsTheStepOrTheSlopesRise)
{
  // Between neighbours a slope within the limit is no step: the limit is the larger of max_step
  // and the rise of max_slope_deg over the distance (0.173 m across a 0.3 m cell, 0.245 m across
  // its diagonal, for 0.15 m and 30 degrees).
  GroundRobot robot;
  EXPECT_FLOAT_EQ (robot.climbable (0.1f), robot.max_step);
  EXPECT_NEAR (robot.climbable (0.3f), 0.3 * std::tan (M_PI / 6.0), 1e-6);
  EXPECT_NEAR (robot.climbable (0.3f * std::sqrt (2.f)),
               0.3 * std::sqrt (2.0) * std::tan (M_PI / 6.0), 1e-6);
}

TEST (TraversabilityGrid, UnmappedFloorIsUnknownAndNeverTraversable)
{
  // A floor with a hole of 4 x 4 cells (ix, iy = 9..12) and one missing row of cells (iy = 16).
  Cloud::Ptr cloud (new Cloud);
  addFlat (*cloud, 0.f, 4.f, 0.f, 1.8f, 0.f);
  addFlat (*cloud, 0.f, 1.8f, 1.8f, 2.6f, 0.f);
  addFlat (*cloud, 2.6f, 4.f, 1.8f, 2.6f, 0.f);
  addFlat (*cloud, 0.f, 4.f, 2.6f, 3.2f, 0.f);
  addFlat (*cloud, 0.f, 4.f, 3.4f, 4.f, 0.f);
  const Grid grid = gridOf (cloud);
  for (int ix = 0; ix < 20; ++ix)
    for (int iy = 0; iy < 20; ++iy)
    {
      const Cell c (ix, iy);
      const bool hole = ix >= 9 && ix <= 12 && iy >= 9 && iy <= 12;
      // Filled: the missing row (between its two neighbours) and the hole's corners (between
      // the two floor cells on their outer diagonal); the rest of the hole stays unknown.
      const bool corner = hole && (ix == 9 || ix == 12) && (iy == 9 || iy == 12);
      EXPECT_EQ (grid.isKnown (c), !hole || corner) << ix << " " << iy;
      if (iy == 16)
        EXPECT_FLOAT_EQ (grid.floorHeight (c), 0.f);
      if (!grid.isTraversable (c))
        continue;
      // Every traversable cell's footprint is known floor.
      for (int dx = -kReach; dx <= kReach; ++dx)
        for (int dy = -kReach; dy <= kReach; ++dy)
          if (dx * dx + dy * dy <= kReach * kReach)
            EXPECT_TRUE (grid.isKnown (Cell (ix + dx, iy + dy)));
    }
  EXPECT_FALSE (grid.isTraversable (Cell (9, 9)));
  EXPECT_FALSE (grid.isTraversable (Cell (8, 10))); // beside the hole
  EXPECT_TRUE (grid.isTraversable (Cell (5, 10)));
  EXPECT_TRUE (grid.isTraversable (Cell (5, 16))); // on the filled row
  // Beyond the floor's edge nothing is filled: only interpolated, never extrapolated.
  EXPECT_FALSE (grid.isKnown (Cell (20, 5)));
  EXPECT_FALSE (grid.isKnown (Cell (-1, 5)));
}

namespace
{
  // A world with every feature: floor, step, wall, beam, ceiling, a hole, a ramp, noise below.
  Cloud::Ptr
  mixedWorld ()
  {
    Cloud::Ptr cloud (new Cloud);
    addFlat (*cloud, 0.f, 3.f, 0.f, 3.f, 0.f);
    addFlat (*cloud, 3.f, 4.f, 0.f, 3.f, 0.3f);
    addFloor (*cloud, 0.f, 4.f, 3.f, 4.f,
              [] (float x, float)
              {
                return (0.1f * x);
              });
    addBox (*cloud, 1.f, 1.2f, 0.f, 2.f, 0.f, 1.5f);
    addBox (*cloud, 2.f, 2.2f, 1.f, 3.f, 0.4f, 0.5f);
    addFlat (*cloud, 0.f, 4.f, 0.f, 4.f, 2.0f);
    cloud->push_back (pcl::PointXYZ (0.55f, 0.55f, -0.5f)); // a lone point below the floor
    cloud->push_back (pcl::PointXYZ (std::numeric_limits<float>::quiet_NaN (), 0.f, 0.f));
    return (cloud);
  }

  void
  expectSameGrid (const Grid& a, const Grid& b)
  {
    ASSERT_EQ (a.traversableCount (), b.traversableCount ());
    ASSERT_EQ (a.knownCount (), b.knownCount ());
    for (int ix = -3; ix < 23; ++ix)
      for (int iy = -3; iy < 23; ++iy)
      {
        const Cell c (ix, iy);
        ASSERT_EQ (a.isKnown (c), b.isKnown (c));
        ASSERT_EQ (a.isTraversable (c), b.isTraversable (c));
        if (a.isKnown (c))
          ASSERT_EQ (a.floorHeight (c), b.floorHeight (c)); // bit for bit
        if (a.isTraversable (c))
          ASSERT_EQ (a.standPosition (c), b.standPosition (c));
      }
  }
} // namespace

TEST (TraversabilityGrid, UpdateEqualsComputeForRandomInsertOrders)
{
  const Cloud::Ptr world = mixedWorld ();
  std::mt19937 random (7);
  // Standing at cell centres, and anywhere on a 0.1 m lattice (the stand positions too).
  for (int order = 0; order < 4; ++order)
  {
    const float stand_step = order < 3 ? 0.f : 0.1f;
    const Grid reference = gridOf (world, stand_step);
    EXPECT_GT (reference.traversableCount (), 0u);
    // The lone point below the floor is skipped: the floor there is the real one.
    EXPECT_FLOAT_EQ (reference.floorHeight (Cell (2, 2)), 0.f);
    std::vector<std::size_t> permutation (world->size ());
    std::iota (permutation.begin (), permutation.end (), 0);
    std::shuffle (permutation.begin (), permutation.end (), random);
    Cloud::Ptr map (new Cloud);
    Grid grid;
    grid.setStandStep (stand_step);
    grid.setInputCloud (map);
    ASSERT_TRUE (grid.compute ());
    const std::size_t chunk = world->size () / 7 + 1;
    for (std::size_t begin = 0; begin < permutation.size (); begin += chunk)
    {
      pcl::Indices added;
      for (std::size_t k = begin; k < std::min (begin + chunk, permutation.size ()); ++k)
      {
        added.push_back (static_cast<pcl::index_t> (map->size ()));
        map->push_back ((*world)[permutation[k]]);
      }
      ASSERT_TRUE (grid.update (added));
    }
    expectSameGrid (grid, reference);
  }
}

TEST (TraversabilityGrid, UpdateChangesOnlyCellsNearTheAddedPoints)
{
  const Cloud::Ptr world = mixedWorld ();
  Cloud::Ptr map (new Cloud (*world));
  Grid grid;
  grid.setInputCloud (map);
  ASSERT_TRUE (grid.compute ());
  const Grid before = grid;
  // A pillar at body height in the middle of the floor, one cell wide.
  Cloud pillar;
  addBox (pillar, 0.4f, 0.6f, 0.4f, 0.6f, 0.2f, 0.6f);
  pcl::Indices added;
  for (const auto& p : pillar)
  {
    added.push_back (static_cast<pcl::index_t> (map->size ()));
    map->push_back (p);
  }
  ASSERT_TRUE (grid.update (added));
  const Cell centre (2, 2);
  EXPECT_TRUE (before.isTraversable (Cell (2, 4)));
  EXPECT_FALSE (grid.isTraversable (Cell (2, 4)));
  // Cells whose footprint cannot reach the pillar's cell (kReach + 1 cells: the rough flag looks
  // at the 8-neighbours) keep their state.
  for (int ix = -3; ix < 23; ++ix)
    for (int iy = -3; iy < 23; ++iy)
    {
      const Cell c (ix, iy);
      if (std::max (std::abs (ix - centre.x ()), std::abs (iy - centre.y ())) > kReach + 1)
        EXPECT_EQ (grid.isTraversable (c), before.isTraversable (c)) << ix << " " << iy;
    }
  Grid fresh;
  fresh.setInputCloud (map);
  ASSERT_TRUE (fresh.compute ());
  expectSameGrid (grid, fresh);
}

namespace
{
  // Whether the robot can stand on the doorway's wall cell (ix = 9) in some row iy.
  bool
  doorwayPasses (float w, float c, float stand_step)
  {
    Grid grid;
    grid.setCellSize (0.3f);
    grid.setStandStep (stand_step);
    grid.setInputCloud (pcl_frontier_test::doorwayWorld (w, c));
    EXPECT_TRUE (grid.compute ());
    for (int iy = -2; iy <= 2; ++iy)
      if (grid.isTraversable (Cell (9, iy)))
        return (true);
    return (false);
  }
} // namespace

TEST (TraversabilityGrid, DoorwayPassesIffWiderThanTheRobotPlusTheCellOffset)
{
  // Standing at cell centres only, the disc (radius 0.4 m) against the jambs' points: with the
  // doorway's middle line on a row of cell centres (c = 0.15) it passes iff w > 0.8 m; with the
  // middle line on a cell border (c = 0.3: the nearest centres 0.15 m off it) iff w - 0.3 > 0.8.
  for (const float w : {0.6f, 0.75f, 0.85f, 0.95f, 1.0f, 1.05f, 1.15f, 1.3f})
  {
    EXPECT_EQ (doorwayPasses (w, 0.15f, 0.f), w > 0.8f) << w;
    EXPECT_EQ (doorwayPasses (w, 0.3f, 0.f), w > 1.1f) << w;
  }
}

TEST (TraversabilityGrid, DoorwayPassesInEveryAlignmentIffWiderThanTheRobotPlusTheStandPitch)
{
  // Stand positions on the 0.1 m lattice y = 0.05 + 0.1 k: the doorway passes iff one lies
  // closer than (w - 0.8) / 2 to its middle line y = c, so in every alignment iff w > 0.9 and
  // never when w <= 0.8.
  for (const float w : {0.6f, 0.7f, 0.79f, 0.85f, 0.95f, 1.0f, 1.05f, 1.15f, 1.3f})
    for (int k = 0; k < 6; ++k)
    {
      const float c = 0.05f * static_cast<float> (k);
      const float off_lattice = k % 2 == 0 ? 0.05f : 0.f; // distance to the nearest position
      const bool passes = doorwayPasses (w, c, 0.1f);
      EXPECT_EQ (passes, off_lattice < 0.5f * (w - 0.8f)) << w << " " << c;
      if (w > 0.9f)
        EXPECT_TRUE (passes) << w << " " << c;
      if (w < 0.8f)
        EXPECT_FALSE (passes) << w << " " << c;
    }
}

TEST (TraversabilityGrid, BadParametersGiveFalseAndAnEmptyGrid)
{
  Cloud::Ptr cloud (new Cloud);
  addFlat (*cloud, 0.f, 2.f, 0.f, 2.f, 0.f);
  const float nan = std::numeric_limits<float>::quiet_NaN ();
  for (const float cell : {0.f, -0.2f, nan, std::numeric_limits<float>::infinity ()})
  {
    Grid grid;
    grid.setInputCloud (cloud);
    grid.setCellSize (cell);
    EXPECT_FALSE (grid.compute ()) << cell;
    EXPECT_FALSE (grid.update (pcl::Indices{0})) << cell;
    EXPECT_EQ (grid.traversableCount (), 0u);
    EXPECT_FALSE (grid.isKnown (Cell (0, 0)));
  }
  GroundRobot negative;
  negative.radius = -0.1f;
  GroundRobot not_a_number;
  not_a_number.height = nan;
  GroundRobot steep;
  steep.max_slope_deg = 90.f;
  for (const GroundRobot& robot : {negative, not_a_number, steep})
  {
    Grid grid;
    grid.setInputCloud (cloud);
    grid.setRobot (robot);
    EXPECT_FALSE (grid.compute ());
  }
  Grid no_input;
  EXPECT_FALSE (no_input.compute ());
  Grid grid;
  grid.setInputCloud (cloud);
  ASSERT_TRUE (grid.compute ());
  EXPECT_FALSE (grid.update (pcl::Indices{static_cast<pcl::index_t> (cloud->size ())}));
  EXPECT_EQ (grid.traversableCount (), 0u);
}

TEST (TraversabilityGrid, SegmentBetweenTwoClearPositionsCanGrazeAPoint)
{
  // One body-height point 0.39 m beside the middle of the move between the centres of cells
  // (5, 5) and (6, 5), 0.2 m apart: both centres lie sqrt (0.1^2 + 0.39^2) = 0.403 m > 0.4 m from
  // it, so both cells are traversable, but the disc driven between them touches it.
  Cloud::Ptr cloud (new Cloud);
  addFlat (*cloud, 0.f, 4.f, 0.f, 4.f, 0.f);
  cloud->push_back (pcl::PointXYZ (1.2f, 1.49f, 0.5f));
  const Grid grid = gridOf (cloud);
  ASSERT_TRUE (grid.isTraversable (Cell (5, 5)));
  ASSERT_TRUE (grid.isTraversable (Cell (6, 5)));
  EXPECT_FALSE (grid.isClearBetween (Cell (5, 5), Cell (6, 5)));
  EXPECT_TRUE (grid.isClearBetween (Cell (5, 4), Cell (6, 4))); // 0.59 m from the point
  EXPECT_TRUE (grid.isClearBetween (Cell (5, 5), Cell (5, 5)));
  EXPECT_FALSE (grid.isClearBetween (Cell (5, 5), Cell (-5, 5))); // not traversable
}
