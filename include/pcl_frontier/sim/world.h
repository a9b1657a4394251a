/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file world.h
 *  \brief World: a triangle mesh to scan, with the centre line of its passages and its moving
 *  objects (part of the pcl_frontier::sim library).
 */
#pragma once

#include <pcl_frontier/sim/moving_objects.h>

#include <pcl/PolygonMesh.h>
#include <pcl/memory.h>

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace pcl_frontier
{
  /** \brief The centre line of a world's passages: a graph whose edges are polylines at the
    * height where a sensor travels. A procedural world fills it; a mesh loaded from a file has
    * none (give such a world a trajectory file). */
  struct CentreLine
  {
      /** \brief One passage between two nodes. */
      struct Edge
      {
          /** \brief Index of the first node. */
          int from = 0;
          /** \brief Index of the last node. */
          int to = 0;
          /** \brief The polyline from nodes[from] to nodes[to], both included, in metres. */
          std::vector<Eigen::Vector3f> points;
      };

      /** \brief Junctions, dead ends and the start (node 0), in metres. */
      std::vector<Eigen::Vector3f> nodes;
      /** \brief The passages. The graph is a tree for the tunnel, cave and urban worlds and has
        * cycles (loops) for the mine and the labyrinth. */
      std::vector<Edge> edges;
      /** \brief The main route, as node indices from node 0 along edges (the trunk of a tunnel
        * or cave, the corridors of the urban floor); empty: the longest path from node 0. */
      std::vector<int> main_route;
  };

  /** \brief Length of one passage: the sum of its polyline's segment lengths, in metres. */
  float
  passageLength (const CentreLine::Edge& edge);

  /** \brief Total length of all passages (every edge once), in metres: e.g. the scale of an
    * exploration budget. Zero for a centre line without edges (a loaded mesh). */
  float
  passageLength (const CentreLine& centre_line);

  /** \brief World is what the lidar simulator scans and what the ground truth is sampled on: a
    * triangle mesh (metres, world frame, z up) and, for the procedural worlds, the centre line
    * of its passages. Only the triangles matter: normals and orientation are not used.
    * \ingroup sim
    * \beyondmethod{the project's own}
    */
  class World
  {
    public:
      using Ptr = pcl::shared_ptr<World>;
      using ConstPtr = pcl::shared_ptr<const World>;
      using Triangle = std::array<std::uint32_t, 3>;

      /** \brief A short name ("tunnel", "cave", "urban", or the file it was loaded from). */
      std::string name;
      /** \brief Mesh vertices, in metres. */
      std::vector<Eigen::Vector3f> vertices;
      /** \brief Triangles as indices into vertices. */
      std::vector<Triangle> triangles;
      /** \brief The passages' centre line (empty for a loaded mesh). */
      CentreLine centre_line;
      /** \brief People and doors that the lidar sees beside the triangles (default none); they
        * are not part of the static mesh (the ground truth samples the triangles only). */
      MovingObjects moving;

      /** \brief True when there is no triangle. */
      inline bool
      empty () const
      {
        return (triangles.empty ());
      }

      /** \brief Total surface area of the triangles, in square metres. */
      double
      area () const;

      /** \brief Axis-aligned bounds of the vertices (min, max), in metres; zeros when empty. */
      void
      getBounds (Eigen::Vector3f& min_pt, Eigen::Vector3f& max_pt) const;

      /** \brief The mesh as a pcl::PolygonMesh (x y z vertices), e.g. to save with
        * pcl::io::savePolygonFile. */
      void
      toPolygonMesh (pcl::PolygonMesh& mesh) const;

      /** \brief Fill from a pcl::PolygonMesh: polygons with more than three vertices are split
        * into fans, polygons with fewer, or with an index out of range, are skipped. False (with
        * a PCL_ERROR) when the mesh has no x y z fields or no triangle. */
      bool
      fromPolygonMesh (const pcl::PolygonMesh& mesh);
  };

  /** \brief Load a world from a mesh file (PLY, OBJ, STL or VTK, by extension, through
    * pcl::io::loadPolygonFile). False with a PCL_ERROR naming the file when it cannot be read or
    * holds no triangle. */
  bool
  loadWorld (const std::string& file, World& world);
} // namespace pcl_frontier
