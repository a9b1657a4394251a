/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/sim/triangle_bvh.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace pcl_frontier
{
  namespace
  {
    constexpr std::uint32_t kLeafSize = 4;
    constexpr int kBins = 16;

    float
    halfArea (const Eigen::Vector3f& lo, const Eigen::Vector3f& hi)
    {
      const Eigen::Vector3f d = (hi - lo).cwiseMax (0.0f);
      return (d.x () * d.y () + d.y () * d.z () + d.z () * d.x ());
    }
    /** A binned-SAH split: the axis, the first bin of the right side and the cost (axis -1:
      * none found). */
    struct SahSplit
    {
        int axis = -1, bin = -1;
        float cost = std::numeric_limits<float>::max ();
    };

    /** Bin the triangles \a order[begin, end) by centroid along \a axis of the centroid bounds
      * [\a clo, \a chi], and keep in \a best the cheapest split between bins if it beats it. */
    void
    findSahSplit (int axis, const Eigen::Vector3f& clo, const Eigen::Vector3f& chi,
                  const std::vector<std::uint32_t>& order, std::uint32_t begin, std::uint32_t end,
                  const std::vector<Eigen::Vector3f>& centroids,
                  const std::vector<Eigen::Vector3f>& lower,
                  const std::vector<Eigen::Vector3f>& upper, SahSplit& best)
    {
      const float extent = chi[axis] - clo[axis];
      if (!(extent > 0.0f))
        return;
      std::array<Eigen::Vector3f, kBins> bin_lo, bin_hi;
      std::array<std::uint32_t, kBins> bin_count{};
      bin_lo.fill (Eigen::Vector3f::Constant (std::numeric_limits<float>::max ()));
      bin_hi.fill (Eigen::Vector3f::Constant (-std::numeric_limits<float>::max ()));
      const float scale = kBins / extent;
      for (std::uint32_t i = begin; i < end; ++i)
      {
        const std::uint32_t t = order[i];
        const int b =
          std::min (kBins - 1, static_cast<int> ((centroids[t][axis] - clo[axis]) * scale));
        ++bin_count[b];
        bin_lo[b] = bin_lo[b].cwiseMin (lower[t]);
        bin_hi[b] = bin_hi[b].cwiseMax (upper[t]);
      }
      // Sweep from the left: the count and area of bins [0, b]; then from the right, costing
      // each split against the left side.
      std::array<float, kBins> left_area{};
      std::array<std::uint32_t, kBins> left_count{};
      Eigen::Vector3f l_lo = Eigen::Vector3f::Constant (std::numeric_limits<float>::max ()),
                      l_hi = -l_lo;
      std::uint32_t l_n = 0;
      for (int b = 0; b < kBins - 1; ++b)
      {
        l_n += bin_count[b];
        if (bin_count[b])
        {
          l_lo = l_lo.cwiseMin (bin_lo[b]);
          l_hi = l_hi.cwiseMax (bin_hi[b]);
        }
        left_count[b] = l_n;
        left_area[b] = l_n ? halfArea (l_lo, l_hi) : 0.0f;
      }
      Eigen::Vector3f r_lo = Eigen::Vector3f::Constant (std::numeric_limits<float>::max ()),
                      r_hi = -r_lo;
      std::uint32_t r_n = 0;
      for (int b = kBins - 1; b > 0; --b)
      {
        r_n += bin_count[b];
        if (bin_count[b])
        {
          r_lo = r_lo.cwiseMin (bin_lo[b]);
          r_hi = r_hi.cwiseMax (bin_hi[b]);
        }
        const std::uint32_t l = left_count[b - 1];
        if (l == 0 || r_n == 0)
          continue;
        const float cost = left_area[b - 1] * static_cast<float> (l) +
                           halfArea (r_lo, r_hi) * static_cast<float> (r_n);
        if (cost < best.cost)
        {
          best.cost = cost;
          best.axis = axis;
          best.bin = b;
        }
      }
    }
  } // namespace

  void
  TriangleBvh::build (const World& world)
  {
    nodes_.clear ();
    triangles_.clear ();
    triangle_index_.clear ();
    const std::size_t n = world.triangles.size ();
    if (n == 0)
      return;
    std::vector<Eigen::Vector3f> centroids (n), lower (n), upper (n);
    triangle_index_.resize (n);
    for (std::size_t i = 0; i < n; ++i)
    {
      const auto& t = world.triangles[i];
      const Eigen::Vector3f& a = world.vertices[t[0]];
      const Eigen::Vector3f& b = world.vertices[t[1]];
      const Eigen::Vector3f& c = world.vertices[t[2]];
      lower[i] = a.cwiseMin (b).cwiseMin (c);
      upper[i] = a.cwiseMax (b).cwiseMax (c);
      centroids[i] = (a + b + c) / 3.0f;
      triangle_index_[i] = static_cast<std::uint32_t> (i);
    }
    nodes_.reserve (2 * n / kLeafSize + 1);
    buildRecursive (0, static_cast<std::uint32_t> (n), centroids, lower, upper);
    triangles_.resize (n);
    for (std::size_t i = 0; i < n; ++i)
    {
      const auto& t = world.triangles[triangle_index_[i]];
      const Eigen::Vector3f& a = world.vertices[t[0]];
      triangles_[i] = Triangle{a, world.vertices[t[1]] - a, world.vertices[t[2]] - a};
    }
  }

  std::uint32_t
  TriangleBvh::buildRecursive (std::uint32_t begin, std::uint32_t end,
                               std::vector<Eigen::Vector3f>& centroids,
                               std::vector<Eigen::Vector3f>& lower,
                               std::vector<Eigen::Vector3f>& upper)
  {
    // Work on the permutation triangle_index_[begin, end); centroids etc. are indexed by triangle.
    Eigen::Vector3f lo = Eigen::Vector3f::Constant (std::numeric_limits<float>::max ());
    Eigen::Vector3f hi = -lo, clo = lo, chi = -lo;
    for (std::uint32_t i = begin; i < end; ++i)
    {
      const std::uint32_t t = triangle_index_[i];
      lo = lo.cwiseMin (lower[t]);
      hi = hi.cwiseMax (upper[t]);
      clo = clo.cwiseMin (centroids[t]);
      chi = chi.cwiseMax (centroids[t]);
    }
    const auto index = static_cast<std::uint32_t> (nodes_.size ());
    nodes_.push_back (Node{});
    {
      Node& node = nodes_[index];
      for (int k = 0; k < 3; ++k)
      {
        node.min_pt[k] = lo[k];
        node.max_pt[k] = hi[k];
      }
    }
    const std::uint32_t count = end - begin;
    auto makeLeaf = [&] ()
    {
      nodes_[index].offset = begin;
      nodes_[index].count_axis = count;
      return (index);
    };
    if (count <= kLeafSize)
      return (makeLeaf ());

    // Binned SAH over the centroid bounds, on every axis.
    SahSplit best;
    for (int axis = 0; axis < 3; ++axis)
      findSahSplit (axis, clo, chi, triangle_index_, begin, end, centroids, lower, upper, best);
    const int best_axis = best.axis, best_bin = best.bin;

    std::uint32_t middle = begin;
    if (best_axis >= 0)
    {
      const float extent = chi[best_axis] - clo[best_axis];
      const float scale = kBins / extent;
      const auto split = std::partition (
        triangle_index_.begin () + begin, triangle_index_.begin () + end,
        [&] (std::uint32_t t)
        {
          const int b = std::min (
            kBins - 1, static_cast<int> ((centroids[t][best_axis] - clo[best_axis]) * scale));
          return (b < best_bin);
        });
      middle = static_cast<std::uint32_t> (split - triangle_index_.begin ());
    }
    if (middle == begin || middle == end)
    {
      // All centroids coincide (or no useful split): split the list in half.
      if (count <= 4 * kLeafSize && best_axis < 0)
        return (makeLeaf ());
      middle = begin + count / 2;
    }
    buildRecursive (begin, middle, centroids, lower, upper);
    const std::uint32_t second = buildRecursive (middle, end, centroids, lower, upper);
    nodes_[index].offset = second;
    nodes_[index].count_axis = 0;
    return (index);
  }

  inline float
  TriangleBvh::boxEntry (const Node& node, const Eigen::Vector3f& origin,
                         const Eigen::Vector3f& inv, float limit)
  {
    float t0 = 0.0f, t1 = limit;
    for (int k = 0; k < 3; ++k)
    {
      float a = (node.min_pt[k] - origin[k]) * inv[k];
      float b = (node.max_pt[k] - origin[k]) * inv[k];
      if (a > b)
        std::swap (a, b);
      t0 = a > t0 ? a : t0; // NaN (0 * inf) leaves t0 / t1 unchanged
      t1 = b < t1 ? b : t1;
      if (t0 > t1)
        return (std::numeric_limits<float>::infinity ());
    }
    return (t0);
  }

  inline void
  TriangleBvh::intersectLeaf (const Node& node, const Eigen::Vector3f& origin,
                              const Eigen::Vector3f& direction, float& best,
                              std::uint32_t& best_triangle) const
  {
    for (std::uint32_t i = node.offset; i < node.offset + node.count_axis; ++i)
    {
      const Triangle& tri = triangles_[i];
      const Eigen::Vector3f p = direction.cross (tri.e2);
      const float det = tri.e1.dot (p);
      if (std::abs (det) < 1e-12f)
        continue;
      const float inv_det = 1.0f / det;
      const Eigen::Vector3f s = origin - tri.v0;
      const float u = s.dot (p) * inv_det;
      if (u < 0.0f || u > 1.0f)
        continue;
      const Eigen::Vector3f q = s.cross (tri.e1);
      const float v = direction.dot (q) * inv_det;
      if (v < 0.0f || u + v > 1.0f)
        continue;
      const float t = tri.e2.dot (q) * inv_det;
      if (t > 0.0f && t <= best)
      {
        best = t;
        best_triangle = i;
      }
    }
  }

  bool
  TriangleBvh::intersect (const Eigen::Vector3f& origin, const Eigen::Vector3f& direction,
                          float max_distance, float& distance, std::uint32_t* triangle) const
  {
    if (nodes_.empty ())
      return (false);
    const Eigen::Vector3f inv (1.0f / direction.x (), 1.0f / direction.y (), 1.0f / direction.z ());
    float best = max_distance;
    std::uint32_t best_triangle = std::numeric_limits<std::uint32_t>::max ();
    auto entry = [&] (const Node& node, float limit)
    {
      return (boxEntry (node, origin, inv, limit));
    };
    std::uint32_t stack[128];
    int top = 0;
    std::uint32_t current = 0;
    if (entry (nodes_[0], best) == std::numeric_limits<float>::infinity ())
      return (false);
    while (true)
    {
      const Node& node = nodes_[current];
      if (node.count_axis > 0)
        intersectLeaf (node, origin, direction, best, best_triangle);
      else
      {
        const std::uint32_t first = current + 1, second = node.offset;
        const float d1 = entry (nodes_[first], best);
        const float d2 = entry (nodes_[second], best);
        const bool hit1 = d1 != std::numeric_limits<float>::infinity ();
        const bool hit2 = d2 != std::numeric_limits<float>::infinity ();
        if (hit1 && hit2)
        {
          const bool first_near = d1 <= d2;
          stack[top++] = first_near ? second : first;
          current = first_near ? first : second;
          continue;
        }
        if (hit1 || hit2)
        {
          current = hit1 ? first : second;
          continue;
        }
      }
      // Pop the next node that can still hold a nearer hit.
      bool found = false;
      while (top > 0)
      {
        const std::uint32_t candidate = stack[--top];
        if (entry (nodes_[candidate], best) != std::numeric_limits<float>::infinity ())
        {
          current = candidate;
          found = true;
          break;
        }
      }
      if (!found)
        break;
    }
    if (best_triangle == std::numeric_limits<std::uint32_t>::max ())
      return (false);
    distance = best;
    if (triangle)
      *triangle = triangle_index_[best_triangle];
    return (true);
  }
} // namespace pcl_frontier
