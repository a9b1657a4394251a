/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file grid_planner.h
 *  \brief GridPlanner: shortest paths for a ground robot over the traversable cells of a
 *  TraversabilityGrid (Dijkstra to every cell, A* for one query).
 */
#pragma once

#include <pcl_frontier/exploration/traversability_grid.h>

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace pcl_frontier
{
  /** \brief GridPlanner finds shortest paths between traversable cells of a TraversabilityGrid,
    * 8-connected, the cost of a move being the metres driven: the 3D distance between the two
    * cells' stand positions (TraversabilityGrid::standPosition) on their floors. A move needs the
    * robot's disc clear of the blocking points along its segment (isClearBetween), a diagonal
    * move both cells beside it traversable (no corner cutting), and a move never climbs more
    * than GroundRobot::climbable over its length.
    *
    * computeCosts (start) runs Dijkstra from the robot to every reachable cell, so that the
    * goals are ranked by the length of the path to them (costTo), and getPath follows its tree;
    * planPath runs A* (Euclidean heuristic, admissible since every move costs at least the
    * straight distance it covers) for one start and goal and gives the same cost. A start or goal
    * whose cell is not traversable is snapped to the nearest traversable cell within
    * GroundRobot::radius + one cell (horizontal distance to the stand position, ties by lower
    * (ix, iy)).
    *
    * Every path is a list of traversable cells' stand positions, so it never crosses unmapped
    * space.
    * Equal costs are broken by the cell index, so a run is repeatable.
    * \ingroup exploration
    * \beyondmethod{based on Dijkstra's algorithm and A\* search on a grid}
    */
  template <typename PointT>
  class GridPlanner
  {
    public:
      using Grid = TraversabilityGrid<PointT>;
      using CellIndex = typename Grid::CellIndex;

      /** \brief A planner without a grid. */
      GridPlanner () = default;

      /** \brief Set the grid to plan on; the planner keeps a reference, so the grid must
        * outlive it. Clears the costs. */
      void
      setGrid (const Grid& grid);

      /** \brief Dijkstra from the cell of \a start (snapped as above) to every reachable cell.
        * \return false (no costs) without a grid or when no traversable cell is near start */
      bool
      computeCosts (const Eigen::Vector3f& start);

      /** \brief Dijkstra from every traversable cell whose stand position lies within \a radius metres
        * (horizontally) of \a centre, each starting at its horizontal distance from \a centre:
        * the costs of a robot whose own floor is unmapped (a lidar's blind zone), which may first
        * reach any of those cells. Starting from the nearest one alone could strand the robot
        * on an isolated traversable cell of a rough floor.
        * \return false (no costs) without a grid, a finite centre and radius, or a cell in reach */
      bool
      computeCostsWithin (const Eigen::Vector3f& centre, float radius);

      /** \brief The path cost, in metres, from the last computeCosts start to the cell of \a p;
        * +inf when unreachable or before computeCosts. */
      float
      costTo (const Eigen::Vector3f& p) const;

      /** \brief The path cost, in metres, to \a cell; +inf when unreachable. */
      float
      costTo (const CellIndex& cell) const;

      /** \brief The path from the last computeCosts start to the cell of \a goal, along the
        * Dijkstra tree: stand positions on their floors, start first, goal last.
        * \return false (empty \a waypoints) when the goal cell is unreachable */
      bool
      getPath (const Eigen::Vector3f& goal, std::vector<Eigen::Vector3f>& waypoints) const;

      /** \brief A* from the cell of \a start to the cell of \a goal (both snapped as above);
        * leaves the Dijkstra costs alone.
        * \return false (empty \a waypoints, getPlannedCost () +inf) when unreachable */
      bool
      planPath (const Eigen::Vector3f& start, const Eigen::Vector3f& goal,
                std::vector<Eigen::Vector3f>& waypoints);

      /** \brief The cost, in metres, of the last planPath; +inf when it failed. */
      inline float
      getPlannedCost () const
      {
        return (planned_cost_);
      }

      /** \brief The cell the last computeCosts started from (after snapping). */
      inline const CellIndex&
      getStartCell () const
      {
        return (start_cell_);
      }

      /** \brief The number of cells reached by the last computeCosts. */
      inline std::size_t
      reachedCount () const
      {
        return (nodes_.size ());
      }

      /** \brief The traversable cell nearest to \a p within radius + one cell.
        * \return false when there is none */
      bool
      snap (const Eigen::Vector3f& p, CellIndex& cell) const;

    protected:
      using Key = std::int64_t;

      /** \brief A reached cell: its cost and the cell it was reached from. */
      struct Node
      {
          /** \brief Path cost from the start, metres. */
          float cost;
          /** \brief The previous cell's key (itself for the start). */
          Key parent;
      };

      /** \brief The hash key of a cell. */
      static inline Key
      keyOf (const CellIndex& c)
      {
        return (static_cast<Key> (c.x ()) * (Key (1) << 32) + static_cast<std::uint32_t> (c.y ()));
      }

      /** \brief The cell of a key. */
      static inline CellIndex
      cellOfKey (Key k)
      {
        return (CellIndex (static_cast<int> (k >> 32),
                           static_cast<int> (static_cast<std::uint32_t> (k))));
      }

      /** \brief The traversable cells whose stand positions lie within \a radius metres (horizontally)
        * of \a p, each with that distance, by ascending (ix, iy). */
      std::vector<std::pair<CellIndex, float>>
      traversableWithin (const Eigen::Vector3f& p, float radius) const;

      /** \brief Run Dijkstra (\a goal null) or A* towards \a goal from the \a starts (cells
        * with their initial costs) into \a nodes.
        * \return the goal's cost (+inf when unreached; 0 for Dijkstra) */
      float
      search (const std::vector<std::pair<CellIndex, float>>& starts, const CellIndex* goal,
              std::unordered_map<Key, Node>& nodes) const;

      /** \brief Follow \a nodes' parents from \a goal back to the start. */
      void
      trace (const std::unordered_map<Key, Node>& nodes, const CellIndex& goal,
             std::vector<Eigen::Vector3f>& waypoints) const;

      /** \brief The class name, for messages. */
      std::string name_ = "GridPlanner";
      /** \brief The grid (not owned). */
      const Grid* grid_ = nullptr;
      /** \brief Dijkstra's reached cells. */
      std::unordered_map<Key, Node> nodes_;
      /** \brief The Dijkstra start. */
      CellIndex start_cell_ = CellIndex::Zero ();
      /** \brief The cost of the last planPath, metres. */
      float planned_cost_ = 0.f;
  };
} // namespace pcl_frontier

#ifdef PCL_NO_PRECOMPILE
#include <pcl_frontier/exploration/impl/grid_planner.hpp>
#endif
