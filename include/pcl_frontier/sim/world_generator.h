/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file world_generator.h
 *  \brief WorldGenerator: seeded procedural underground worlds (tunnel network, cave, urban
 *  floor) as triangle meshes with their centre lines (part of the pcl_frontier::sim library).
 */
#pragma once

#include <pcl_frontier/sim/world.h>

#include <cstdint>
#include <string>
#include <vector>

namespace pcl_frontier
{
  /** \brief The procedural worlds. */
  enum class WorldType
  {
    /** A tree of straight tunnels 2 to 8 m wide with junctions, branches and dead ends (round
      * caps); boxy cross-section with rounded corners, flat floor, rough walls (0.1 to 0.15 m). */
    Tunnel,
    /** A cave: curved passages whose width (3 to 8 m) and height vary along their length,
      * elliptic cross-section over a flat-ish floor, strongly noise-perturbed walls. */
    Cave,
    /** An urban-like floor: two corridors with rooms on both sides, joined to them through
      * doorways (and some rooms to their neighbour); flat walls 0.4 m thick. */
    Urban,
    /** A room-and-pillar mine: a 3 x 3 grid of straight drifts 4 to 5 m wide and 3.4 to 3.8 m
      * high on a gentle grade, entered by a portal drift; one drift is missing and one has
      * collapsed in its middle (two dead ends), and short dead-end stubs leave the outer drifts.
      * The grid's loops and the dead ends are what an exploration loop must cope with. */
    Mine,
    /** A labyrinth of irregular cave-like tunnels (3.8 to 7 m wide, 3.4 to 5 m high, rough walls)
      * between the jittered nodes of a 3 x 3 lattice: some lattice edges are missing, the others
      * form loops, and curved dead-end tunnels leave the outer nodes. */
    Labyrinth
  };

  /** \brief Lower-case name: tunnel, cave, urban, mine, labyrinth. */
  std::string
  worldTypeName (WorldType type);

  /** \brief Parse a lower-case world name; false when it names none. */
  bool
  parseWorldType (const std::string& name, WorldType& type);

  /** \brief WorldGenerator builds the procedural worlds of WorldType, reproducibly from a seed.
    *
    * A world is the boundary of its free space: the free space is an implicit function (union
    * of tunnel tubes or of boxes, plus smooth value noise for the rough walls) sampled on a grid
    * of cell size setCellSize(), and the surface is extracted with marching tetrahedra into an
    * indexed, closed triangle mesh. Junctions and doorways are therefore real openings in the
    * walls, with no hidden inner faces. The centre line (the passages' graph at sensor height,
    * 1 m above the floor) comes with it; node 0 is the start.
    * \ingroup sim
    * \beyondmethod{based on marching tetrahedra on an implicit function}
    */
  class WorldGenerator
  {
    public:
      /** \brief Set the random seed (default 1); the same seed gives the same world. */
      inline void
      setSeed (std::uint32_t seed)
      {
        seed_ = seed;
      }

      /** \brief Get the random seed. */
      inline std::uint32_t
      getSeed () const
      {
        return (seed_);
      }

      /** \brief Set the cell size of the surface-extraction grid, in metres; 0 (the default)
        * uses 0.25 m for tunnels, caves, the mine and the labyrinth, 0.15 m for the urban floor. */
      inline void
      setCellSize (double cell_size)
      {
        cell_size_ = cell_size;
      }

      /** \brief Get the cell size that was set (0: per world type). */
      inline double
      getCellSize () const
      {
        return (cell_size_);
      }

      /** \brief Set the sensor height above the floor along the centre line, in metres
        * (default 1.0). */
      inline void
      setSensorHeight (double height)
      {
        sensor_height_ = height;
      }

      /** \brief Get the sensor height above the floor, in metres. */
      inline double
      getSensorHeight () const
      {
        return (sensor_height_);
      }

      /** \brief Generate a world of \a type. Empty (with a PCL_ERROR) on an invalid parameter. */
      World
      generate (WorldType type) const;

      /** \brief Tunnels of the Tunnel world's cross-section along a given centre line (nodes and
        * polyline edges at sensor height): \a widths holds one width in metres per edge. Handy
        * for a small test world. Empty (with a PCL_ERROR) when the sizes disagree or a width is
        * outside [1, 20] m. */
      World
      generateTunnels (const CentreLine& centre_line, const std::vector<float>& widths) const;

    private:
      std::uint32_t seed_ = 1;
      double cell_size_ = 0.0;
      double sensor_height_ = 1.0;
  };
} // namespace pcl_frontier
