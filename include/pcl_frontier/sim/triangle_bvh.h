/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file triangle_bvh.h
 *  \brief TriangleBvh: a compact bounding-volume hierarchy for casting rays against a triangle
 *  mesh (part of the pcl_frontier::sim library).
 */
#pragma once

#include <pcl_frontier/sim/world.h>

#include <Eigen/Core>

#include <cstdint>
#include <limits>
#include <vector>

namespace pcl_frontier
{
  /** \brief TriangleBvh answers "where does this ray first hit the mesh": a binary tree of
    * axis-aligned boxes over the triangles, built with binned surface-area heuristic splits
    * (leaves of at most four triangles), flattened depth-first into 32-byte nodes, and traversed
    * near child first with the Moeller-Trumbore ray-triangle test. intersect() is const and
    * thread-safe, so one tree serves all threads of a scan.
    * \ingroup sim
    * \beyondmethod{based on a surface-area-heuristic BVH and the Moeller-Trumbore test}
    */
  class TriangleBvh
  {
    public:
      /** \brief Build the tree over \a world's triangles (replacing any previous one). */
      void
      build (const World& world);

      /** \brief The first hit of the ray origin + t * direction with 0 < t <= max_distance
        * (\a direction need not be unit length; t is in its units).
        * \param[in] origin the ray's origin
        * \param[in] direction the ray's direction
        * \param[in] max_distance the largest t that counts as a hit
        * \param[out] distance t of the hit
        * \param[out] triangle index of the triangle hit, when not null
        * \return false when the ray hits nothing within max_distance */
      bool
      intersect (const Eigen::Vector3f& origin, const Eigen::Vector3f& direction,
                 float max_distance, float& distance, std::uint32_t* triangle = nullptr) const;

      /** \brief Number of triangles in the tree. */
      inline std::size_t
      size () const
      {
        return (triangle_index_.size ());
      }

      /** \brief Number of tree nodes. */
      inline std::size_t
      nodeCount () const
      {
        return (nodes_.size ());
      }

    private:
      struct Node
      {
          float min_pt[3];
          /** Inner node: index of the second child (the first follows the node). Leaf: first
            * triangle in triangle_index_. */
          std::uint32_t offset;
          float max_pt[3];
          /** 0 for an inner node (the split axis in the high bits), else the triangle count. */
          std::uint32_t count_axis;
      };

      struct Triangle
      {
          Eigen::Vector3f v0, e1, e2;
      };

      /** The ray's entry distance into \a node's box within [0, \a limit], infinity on a miss;
        * \a inv holds the direction's reciprocals. Inline, like intersectLeaf, so that the ray
        * loop keeps them in its body. */
      static inline float
      boxEntry (const Node& node, const Eigen::Vector3f& origin, const Eigen::Vector3f& inv,
                float limit);

      /** Test the ray against the triangles of leaf \a node, keeping the nearest hit within
        * \a best. */
      inline void
      intersectLeaf (const Node& node, const Eigen::Vector3f& origin,
                     const Eigen::Vector3f& direction, float& best,
                     std::uint32_t& best_triangle) const;

      std::uint32_t
      buildRecursive (std::uint32_t begin, std::uint32_t end,
                      std::vector<Eigen::Vector3f>& centroids, std::vector<Eigen::Vector3f>& lower,
                      std::vector<Eigen::Vector3f>& upper);

      std::vector<Node> nodes_;
      std::vector<Triangle> triangles_;           ///< in leaf order
      std::vector<std::uint32_t> triangle_index_; ///< leaf order -> world triangle
  };
} // namespace pcl_frontier
