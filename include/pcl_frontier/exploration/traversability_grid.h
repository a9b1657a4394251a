/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file traversability_grid.h
 *  \brief TraversabilityGrid: a 2.5D grid of the floor a ground robot can stand on, built from
 *  the points of a map and kept up to date as the map grows.
 */
#pragma once

#include <pcl_frontier/exploration/ground_robot.h>

#include <pcl/point_cloud.h>
#include <pcl/types.h>

#include <Eigen/Core>

#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

namespace pcl_frontier
{
  /** \brief TraversabilityGrid divides the map's x-y plane into square cells and finds, per cell,
    * the floor a ground robot (GroundRobot) stands on and whether the robot fits there.
    *
    * Per cell (column of map points):
    * - floor: the lowest point of the column that is supported, i.e. whose band [z - floor band
    *   / 2, z + floor band / 2] holds at least the minimum number of points of the cell and its
    *   8 neighbours (a lidar map samples its floor in rings, 1 to 4 points per 0.2 m cell), and
    *   that lies at most max_step above the lowest supported point of those 9 cells (a column
    *   holding only a tunnel's ceiling or a ledge has no floor of its own); the floor height is
    *   the median of the supporting points. Lone lower points (noise) are skipped. A cell
    *   without a supported floor of its own is filled when two opposite neighbours (along x, y or a
    *   diagonal) have floors within max_step of each other: the mean of the first such pair (a gap
    *   of one cell between two lidar rings), so the floor is interpolated, never extrapolated
    *   beyond the mapped floor. Any other cell is unknown.
    * - blocked: a point of the column lies in (floor + max_step, floor + height]: a wall, a beam
    *   or a rock at body height. Points above floor + height (a tunnel's ceiling) do not block.
    * - rough: a known 8-neighbour's floor differs by more than GroundRobot::climbable (the distance
    *   between the centres: max_step, or the rise of the slope limit when more) (a step, the foot of a
    *   wall seen from above), or the floor's gradient (central differences over the known
    *   4-neighbours) is steeper than max_slope_deg.
    *
    * The robot may stand at any of n x n stand positions of a cell, a lattice of pitch cell / n
    * (n odd, the smallest with pitch <= the stand step; the centre is one of them). A position
    * fits when every cell whose centre lies within GroundRobot::radius of it (and its own cell)
    * is known and not rough, and no blocking point (a point of a blocked column at body height
    * above that column's floor) lies within GroundRobot::radius of it, horizontally: the disc is
    * tested against the obstacles' own positions, not their whole cells. A cell is traversable
    * when one of its positions fits; its stand position (standPosition) is the fitting one
    * farthest from the blocking points (distances capped at radius + one cell, ties towards the
    * centre), so that the cells of a doorway line up on its middle. The lattice of positions
    * is the same across cells, so a doorway of width w has a fitting position on every cell
    * of a row crossing it, in every alignment of the grid, iff w > 2 radius + pitch; never
    * when w <= 2 radius. Unknown cells are never traversable, and a stand position lies inside
    * its cell, so a path over traversable cells never crosses unmapped space. isClearBetween
    * tells whether the disc stays clear of the blocking points along the segment between two
    * cells' stand positions (GridPlanner's moves).
    *
    * update (added) takes the indices of the points appended to the map since the last call
    * (PointCloudMap::insert's result) and re-evaluates only the cells near them (within radius +
    * 5 cells: support, filling and roughness each look one cell further); the grid is then
    * identical to compute () on the whole map, whatever the order in which the points arrived,
    * because each cell is a function of the set of points of its column and its neighbours.
    * \code
    * pcl_frontier::TraversabilityGrid<pcl::PointXYZ> grid;
    * grid.setInputCloud (map.getCloud ());
    * grid.compute ();
    * const pcl::Indices added = map.insert (*scan, sensor_pose);
    * grid.update (added);
    * \endcode
    * Bad parameters (cell size <= 0, a negative or non-finite robot dimension or stand step, no
    * input) print a PCL_ERROR naming the class and the value, and compute () / update () return
    * false with an empty grid.
    * \ingroup exploration
    * \beyondmethod{the project's own}
    */
  template <typename PointT>
  class TraversabilityGrid
  {
    public:
      using Cloud = pcl::PointCloud<PointT>;
      using CloudConstPtr = typename Cloud::ConstPtr;
      /** \brief A cell: (ix, iy) = (floor (x / cell size), floor (y / cell size)). */
      using CellIndex = Eigen::Vector2i;

      /** \brief An empty grid: cell 0.2 m, the default GroundRobot, 3 floor points in a 0.1 m
        * band, the robot standing at cell centres. */
      TraversabilityGrid () = default;

      /** \brief Set the cell size, in metres (default 0.2; > 0). */
      inline void
      setCellSize (float metres)
      {
        cell_ = metres;
        valid_ = false;
      }

      /** \brief Get the cell size, in metres. */
      inline float
      getCellSize () const
      {
        return (cell_);
      }

      /** \brief Set the robot (default GroundRobot ()). */
      inline void
      setRobot (const GroundRobot& robot)
      {
        robot_ = robot;
        valid_ = false;
      }

      /** \brief Get the robot. */
      inline const GroundRobot&
      getRobot () const
      {
        return (robot_);
      }

      /** \brief Set the minimum number of points, in a cell and its 8 neighbours, that support
        * a floor point (default 3; >= 1): fewer leave the cell unknown. */
      inline void
      setMinFloorPoints (unsigned int points)
      {
        min_floor_points_ = points;
        valid_ = false;
      }

      /** \brief Get the minimum number of floor points of a cell. */
      inline unsigned int
      getMinFloorPoints () const
      {
        return (min_floor_points_);
      }

      /** \brief Set the floor band, in metres (default 0.1; > 0 and <= max_step): the height
        * range, centred on a candidate floor point, of the points that support it. */
      inline void
      setFloorBand (float metres)
      {
        floor_band_ = metres;
        valid_ = false;
      }

      /** \brief Get the floor band, in metres. */
      inline float
      getFloorBand () const
      {
        return (floor_band_);
      }

      /** \brief Set the stand step, in metres (default 0: the cell centre only; >= 0): the
        * largest pitch of the lattice of positions the robot may stand at within a cell, so the
        * margin by which a doorway must be wider than the robot to pass in every alignment. */
      inline void
      setStandStep (float metres)
      {
        stand_step_ = metres;
        valid_ = false;
      }

      /** \brief Get the stand step, in metres. */
      inline float
      getStandStep () const
      {
        return (stand_step_);
      }

      /** \brief Set the map (e.g. PointCloudMap::getCloud ()); compute () reads all of it,
        * update () the given indices. */
      inline void
      setInputCloud (const CloudConstPtr& map)
      {
        input_ = map;
        valid_ = false;
      }

      /** \brief Get the map. */
      inline CloudConstPtr
      getInputCloud () const
      {
        return (input_);
      }

      /** \brief Check the parameters: a PCL_ERROR naming the class and the value, and false. */
      bool
      checkParameters () const;

      /** \brief Build the grid from every finite point of the map.
        * \return false (and an empty grid) on bad parameters */
      bool
      compute ();

      /** \brief Add the map points \a added (indices into the input cloud, each given once, over
        * all calls) and re-evaluate the cells near them; runs compute () when the parameters or
        * the input changed since the last compute ().
        * \return false (and an empty grid) on bad parameters or an index out of range */
      bool
      update (const pcl::Indices& added);

      /** \brief Whether the cell has a mapped floor. */
      bool
      isKnown (const CellIndex& cell) const;

      /** \brief Whether the robot can stand on the cell (known floor, footprint clear). */
      bool
      isTraversable (const CellIndex& cell) const;

      /** \brief The cell's floor height, in metres; NaN when unknown. */
      float
      floorHeight (const CellIndex& cell) const;

      /** \brief The cell that holds \a p (x and y only). */
      CellIndex
      cellOf (const Eigen::Vector3f& p) const;

      /** \brief The cell's centre: x, y of the centre, z its floor height (NaN when unknown). */
      Eigen::Vector3f
      cellCentre (const CellIndex& cell) const;

      /** \brief Where the robot stands on a traversable cell: x, y of its stand position (the
        * centre on other cells), z the floor height (NaN when unknown). */
      Eigen::Vector3f
      standPosition (const CellIndex& cell) const;

      /** \brief Whether the robot's disc, driven along the segment between the stand positions
        * of two traversable cells, stays farther than GroundRobot::radius from every blocking
        * point; false when either cell is not traversable. */
      bool
      isClearBetween (const CellIndex& a, const CellIndex& b) const;

      /** \brief The number of traversable cells. */
      inline std::size_t
      traversableCount () const
      {
        return (traversable_count_);
      }

      /** \brief The number of known cells. */
      std::size_t
      knownCount () const;

      /** \brief The traversable cells, sorted by (ix, iy). */
      std::vector<CellIndex>
      getTraversableCells () const;

    protected:
      /** \brief A column of map points and what the grid derived from it. */
      struct Column
      {
          /** \brief The heights of the column's points, ascending. */
          std::vector<float> z;
          /** \brief The column's points, in the order they arrived. */
          std::vector<Eigen::Vector3f> points;
          /** \brief The x, y of the points at body height above the floor (blocking points). */
          std::vector<Eigen::Vector2f> obstacles;
          /** \brief The floor from the column's own supported points; NaN when none. */
          float own_floor = std::numeric_limits<float>::quiet_NaN ();
          /** \brief The floor height (own or filled); NaN when unknown. */
          float floor = std::numeric_limits<float>::quiet_NaN ();
          /** \brief A point at body height above the floor. */
          bool blocked = false;
          /** \brief A step or slope to a neighbour beyond the robot's limits. */
          bool rough = false;
          /** \brief The robot can stand here. */
          bool traversable = false;
          /** \brief The stand position (x, y) when traversable. */
          Eigen::Vector2f stand = Eigen::Vector2f::Zero ();
          /** \brief The stand position's distance to the nearest blocking point, capped at
            * radius + one cell. */
          float clearance = 0.f;
      };
      using Key = std::int64_t;

      /** \brief The hash key of a cell. */
      static inline Key
      keyOf (int ix, int iy)
      {
        return (static_cast<Key> (ix) * (Key (1) << 32) + static_cast<std::uint32_t> (iy));
      }

      /** \brief The column of a cell, or null. */
      const Column*
      find (int ix, int iy) const;

      /** \brief Add map point \a index to its column; false when not finite. */
      bool
      addPoint (pcl::index_t index, std::vector<Key>& touched);

      /** \brief The supported floor of a cell's own points (NaN when none). */
      float
      ownFloor (int ix, int iy) const;

      /** \brief The floor filled between two opposite neighbours (NaN when none). */
      float
      filledFloor (int ix, int iy) const;

      /** \brief The existing cells within \a reach cells (Chebyshev) of \a keys, sorted; with
        * \a create, also the missing ones. */
      std::vector<Key>
      dilate (const std::vector<Key>& keys, int reach, bool create) const;

      /** \brief The rough flag of a cell from its neighbours' floors. */
      bool
      isRough (int ix, int iy) const;

      /** \brief The traversable flag of a cell, its stand position and clearance. */
      bool
      fitsFootprint (int ix, int iy, Eigen::Vector2f& stand, float& clearance) const;

      /** \brief The blocking points of the cells within obstacle_reach_ of (ix, iy). */
      void
      gatherObstacles (int ix, int iy, std::vector<Eigen::Vector2f>& out) const;

      /** \brief Re-evaluate the cells that the columns \a touched influence. */
      void
      refresh (std::vector<Key> touched);

      /** \brief The class name, for messages. */
      std::string name_ = "TraversabilityGrid";
      /** \brief Cell size, metres. */
      float cell_ = 0.2f;
      /** \brief The robot. */
      GroundRobot robot_;
      /** \brief Minimum points of a floor band. */
      unsigned int min_floor_points_ = 3;
      /** \brief Floor band height, metres. */
      float floor_band_ = 0.1f;
      /** \brief The map. */
      CloudConstPtr input_;
      /** \brief The columns by key. */
      std::unordered_map<Key, Column> columns_;
      /** \brief Stand step, metres. */
      float stand_step_ = 0.f;
      /** \brief The stand positions' offsets from the cell centre, nearest the centre first. */
      std::vector<Eigen::Vector2f> stands_;
      /** \brief Per stand position, the cell offsets (dx, dy) of its footprint: its own cell and
        * the cells whose centre lies within the radius of it. */
      std::vector<std::vector<Eigen::Vector2i>> footprints_;
      /** \brief Cells (Chebyshev) within which a blocking point can lie within radius + one
        * cell of a stand position. */
      int obstacle_reach_ = 0;
      /** \brief Number of traversable cells. */
      std::size_t traversable_count_ = 0;
      /** \brief compute () ran with the current parameters and input. */
      bool valid_ = false;
  };
} // namespace pcl_frontier

#ifdef PCL_NO_PRECOMPILE
#include <pcl_frontier/exploration/impl/traversability_grid.hpp>
#endif
