/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/evaluation/surface_ground_truth.h>

#include "sim/sim_random.h"

#include <pcl/console/print.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>

namespace pcl_frontier
{
  namespace
  {
    /** Union-find with path halving. */
    struct DisjointSets
    {
        std::vector<int> parent;

        explicit DisjointSets (std::size_t n) : parent (n)
        {
          std::iota (parent.begin (), parent.end (), 0);
        }

        int
        find (int x)
        {
          while (parent[x] != x)
          {
            parent[x] = parent[parent[x]];
            x = parent[x];
          }
          return (x);
        }

        void
        unite (int a, int b)
        {
          a = find (a);
          b = find (b);
          if (a != b)
            parent[std::max (a, b)] = std::min (a, b);
        }
    };

    /** Sort \a corner lexicographically and hash its coordinates' bits with \a seed: the same
      * key for the same triangle whatever its vertex order. */
    std::uint64_t
    triangleKey (std::array<Eigen::Vector3f, 3>& corner, std::uint32_t seed)
    {
      std::sort (corner.begin (), corner.end (),
                 [] (const Eigen::Vector3f& a, const Eigen::Vector3f& b)
                 {
                   return (std::lexicographical_compare (a.data (), a.data () + 3, b.data (),
                                                         b.data () + 3));
                 });
      std::uint64_t h = sim_detail::splitMix64 (seed);
      for (const auto& c : corner)
        for (int d = 0; d < 3; ++d)
        {
          const float value = c[d] + 0.0f; // -0 and +0 alike
          std::uint32_t bits;
          std::memcpy (&bits, &value, sizeof (bits));
          h = sim_detail::splitMix64 (h ^ bits);
        }
      return (h);
    }

    /** The \a k-th uniform variate in (0, 1) of the stream \a key. */
    double
    uniformAt (std::uint64_t key, std::uint64_t k)
    {
      const std::uint64_t x = sim_detail::splitMix64 (key + k * 0xD1B54A32D192ED03ull);
      return ((static_cast<double> (x >> 11) + 0.5) / 9007199254740992.0);
    }

    inline int
    cellOf (float v, double cell)
    {
      return (static_cast<int> (std::floor (static_cast<double> (v) / cell)));
    }
  } // namespace

  SurfaceGroundTruth::CellKey
  SurfaceGroundTruth::cellKey (int x, int y, int z)
  {
    return ((static_cast<CellKey> (x & 0x1FFFFF) << 42) |
            (static_cast<CellKey> (y & 0x1FFFFF) << 21) | static_cast<CellKey> (z & 0x1FFFFF));
  }

  void
  SurfaceGroundTruth::buildGrid (const pcl::PointCloud<pcl::PointXYZ>& points,
                                 const std::vector<int>& indices, double cell, Grid& grid)
  {
    grid.cell = cell;
    grid.cells.clear ();
    for (const int i : indices)
    {
      const auto& p = points[i];
      grid.cells[cellKey (cellOf (p.x, cell), cellOf (p.y, cell), cellOf (p.z, cell))].push_back (
        i);
    }
  }

  template <typename Visit>
  void
  SurfaceGroundTruth::forNeighbours (const Grid& grid, const Eigen::Vector3f& p, Visit visit)
  {
    const int cx = cellOf (p.x (), grid.cell), cy = cellOf (p.y (), grid.cell),
              cz = cellOf (p.z (), grid.cell);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz)
        {
          const auto it = grid.cells.find (cellKey (cx + dx, cy + dy, cz + dz));
          if (it == grid.cells.end ())
            continue;
          for (const int i : it->second)
            if (!visit (i))
              return;
        }
  }

  bool
  SurfaceGroundTruth::setWorld (const World& world)
  {
    samples_.clear ();
    observed_.clear ();
    observation_grid_.cells.clear ();
    const std::pair<const char*, double> positive[] = {{"sample spacing", spacing_},
                                                       {"observation radius", observation_radius_},
                                                       {"frontier band", frontier_band_},
                                                       {"match distance", match_distance_},
                                                       {"opening distance", opening_distance_}};
    for (const auto& p : positive)
      if (!(p.second > 0.0) || !std::isfinite (p.second))
      {
        PCL_ERROR ("[pcl_frontier::SurfaceGroundTruth::setWorld] Invalid %s %g m: it must be "
                   "positive.\n",
                   p.first, p.second);
        return (false);
      }
    if (!(min_opening_area_ >= 0.0) || !std::isfinite (min_opening_area_))
    {
      PCL_ERROR (
        "[pcl_frontier::SurfaceGroundTruth::setWorld] Invalid minimal opening area %g m^2: "
        "it must be >= 0.\n",
        min_opening_area_);
      return (false);
    }
    if (world.empty ())
    {
      PCL_ERROR ("[pcl_frontier::SurfaceGroundTruth::setWorld] The world has no triangle.\n");
      return (false);
    }
    // Each triangle draws its samples from a stream keyed by its corners and the seed, not from
    // one stream through the triangle list: the samples depend on the surface alone, not on the
    // triangles' order, their vertex order or zero-area slivers.
    const double per_area = 1.0 / (spacing_ * spacing_);
    for (const auto& t : world.triangles)
    {
      std::array<Eigen::Vector3f, 3> corner{world.vertices[t[0]], world.vertices[t[1]],
                                            world.vertices[t[2]]};
      const std::uint64_t key = triangleKey (corner, seed_);
      const Eigen::Vector3f a = corner[0];
      const Eigen::Vector3f e1 = corner[1] - a, e2 = corner[2] - a;
      const double expected = 0.5 * static_cast<double> (e1.cross (e2).norm ()) * per_area;
      const double whole = std::floor (expected);
      std::uint64_t draw = 0;
      const int count =
        static_cast<int> (whole) + (uniformAt (key, draw++) < expected - whole ? 1 : 0);
      for (int k = 0; k < count; ++k)
      {
        const double r1 = std::sqrt (uniformAt (key, draw++)), r2 = uniformAt (key, draw++);
        const float u = static_cast<float> (r1 * (1.0 - r2)), v = static_cast<float> (r1 * r2);
        pcl::PointXYZ p;
        p.getVector3fMap () = a + u * e1 + v * e2;
        samples_.push_back (p);
      }
    }
    observed_.assign (samples_.size (), 0);
    std::vector<int> all (samples_.size ());
    std::iota (all.begin (), all.end (), 0);
    buildGrid (samples_, all, observation_radius_, observation_grid_);
    return (true);
  }

  void
  SurfaceGroundTruth::observe (const pcl::PointCloud<pcl::PointXYZ>& world_points)
  {
    const float r2 = static_cast<float> (observation_radius_ * observation_radius_);
    for (const auto& point : world_points)
    {
      const Eigen::Vector3f p = point.getVector3fMap ();
      if (!p.allFinite ())
        continue;
      forNeighbours (observation_grid_, p,
                     [&] (int i)
                     {
                       if (!observed_[i] &&
                           (samples_[i].getVector3fMap () - p).squaredNorm () <= r2)
                         observed_[i] = 1;
                       return (true);
                     });
    }
  }

  double
  SurfaceGroundTruth::observedFraction () const
  {
    if (observed_.empty ())
      return (0.0);
    const auto n = std::count (observed_.begin (), observed_.end (), static_cast<std::uint8_t> (1));
    return (static_cast<double> (n) / static_cast<double> (observed_.size ()));
  }

  void
  SurfaceGroundTruth::unobservedPatches (std::vector<Opening>& patches,
                                         std::vector<std::uint8_t>& patch_borders,
                                         std::vector<std::uint8_t>& border) const
  {
    const std::size_t n = samples_.size ();
    const double link = 2.5 * spacing_;
    const float link2 = static_cast<float> (link * link);
    std::vector<int> all (n);
    std::iota (all.begin (), all.end (), 0);
    Grid grid;
    buildGrid (samples_, all, link, grid);

    DisjointSets sets (n);
    border.assign (n, 0);
    for (std::size_t i = 0; i < n; ++i)
    {
      if (observed_[i])
        continue;
      const Eigen::Vector3f p = samples_[i].getVector3fMap ();
      forNeighbours (grid, p,
                     [&] (int j)
                     {
                       if ((samples_[j].getVector3fMap () - p).squaredNorm () > link2)
                         return (true);
                       if (observed_[j])
                         border[i] = 1;
                       else if (j > static_cast<int> (i))
                         sets.unite (static_cast<int> (i), j);
                       return (true);
                     });
    }
    std::unordered_map<int, int> patch_of_root;
    for (std::size_t i = 0; i < n; ++i)
    {
      if (observed_[i])
        continue;
      const int root = sets.find (static_cast<int> (i));
      auto it = patch_of_root.find (root);
      if (it == patch_of_root.end ())
      {
        it = patch_of_root.emplace (root, static_cast<int> (patches.size ())).first;
        patches.emplace_back ();
        patch_borders.push_back (0);
      }
      patches[it->second].samples.push_back (static_cast<int> (i));
      patch_borders[it->second] |= border[i];
    }
  }

  void
  SurfaceGroundTruth::markTrueFrontiers (const std::vector<Opening>& openings,
                                         std::vector<std::uint8_t>& true_frontier) const
  {
    std::vector<int> opening_samples;
    for (const auto& opening : openings)
      opening_samples.insert (opening_samples.end (), opening.samples.begin (),
                              opening.samples.end ());
    Grid opening_grid;
    buildGrid (samples_, opening_samples, frontier_band_, opening_grid);
    const float band2 = static_cast<float> (frontier_band_ * frontier_band_);
    for (std::size_t i = 0; i < samples_.size (); ++i)
    {
      if (!observed_[i])
        continue;
      const Eigen::Vector3f p = samples_[i].getVector3fMap ();
      forNeighbours (opening_grid, p,
                     [&] (int j)
                     {
                       if ((samples_[j].getVector3fMap () - p).squaredNorm () <= band2)
                       {
                         true_frontier[i] = 1;
                         return (false);
                       }
                       return (true);
                     });
    }
  }

  void
  SurfaceGroundTruth::computeOpenings (std::vector<Opening>& openings,
                                       std::vector<std::uint8_t>& true_frontier) const
  {
    openings.clear ();
    true_frontier.assign (samples_.size (), 0);
    if (samples_.empty ())
      return;
    // Patches of unobserved samples, and which of their samples border observed surface.
    std::vector<Opening> patches;
    std::vector<std::uint8_t> patch_borders, border;
    unobservedPatches (patches, patch_borders, border);
    // The openings: the patches that border observed surface and are large enough.
    for (std::size_t k = 0; k < patches.size (); ++k)
    {
      Opening& patch = patches[k];
      patch.area = static_cast<double> (patch.samples.size ()) * spacing_ * spacing_;
      if (!patch_borders[k] || patch.area < min_opening_area_)
        continue;
      Eigen::Vector3d sum = Eigen::Vector3d::Zero ();
      int count = 0;
      for (const int i : patch.samples)
        if (border[i])
        {
          sum += samples_[i].getVector3fMap ().cast<double> ();
          ++count;
        }
      patch.border_centroid = (sum / std::max (count, 1)).cast<float> ();
      openings.push_back (std::move (patch));
    }
    // True frontiers: observed samples within the frontier band of an opening's sample.
    markTrueFrontiers (openings, true_frontier);
  }

  bool
  SurfaceGroundTruth::anyWithin (const Grid& grid, const pcl::PointCloud<pcl::PointXYZ>& points,
                                 const Eigen::Vector3f& p, float r2)
  {
    bool hit = false;
    forNeighbours (grid, p,
                   [&] (int j)
                   {
                     hit = (points[j].getVector3fMap () - p).squaredNorm () <= r2;
                     return (!hit);
                   });
    return (hit);
  }

  bool
  SurfaceGroundTruth::reachesOpening (const std::unordered_map<CellKey, std::vector<int> >& cells,
                                      const Grid& near, const pcl::PointCloud<pcl::PointXYZ>& cloud,
                                      float open2) const
  {
    for (const auto& cell : cells)
    {
      // Any reported point near this cell? Test the samples of the cell precisely.
      const auto& first = samples_[cell.second.front ()];
      bool any = false;
      forNeighbours (near, first.getVector3fMap (),
                     [&] (int)
                     {
                       any = true;
                       return (false);
                     });
      if (!any)
        continue;
      for (const int i : cell.second)
        if (anyWithin (near, cloud, samples_[i].getVector3fMap (), open2))
          return (true);
    }
    return (false);
  }

  FrontierEvaluation
  SurfaceGroundTruth::evaluate (const pcl::PointCloud<pcl::PointXYZ>& frontiers) const
  {
    pcl::PointCloud<pcl::PointXYZ>::Ptr copy (new pcl::PointCloud<pcl::PointXYZ> (frontiers));
    return (evaluate (std::vector<pcl::PointCloud<pcl::PointXYZ>::ConstPtr>{copy}).front ());
  }

  std::vector<FrontierEvaluation>
  SurfaceGroundTruth::evaluate (
    const std::vector<pcl::PointCloud<pcl::PointXYZ>::ConstPtr>& frontiers,
    std::vector<Opening>* openings_out) const
  {
    std::vector<Opening> openings;
    std::vector<std::uint8_t> true_frontier;
    computeOpenings (openings, true_frontier);
    std::vector<int> truth;
    for (std::size_t i = 0; i < true_frontier.size (); ++i)
      if (true_frontier[i])
        truth.push_back (static_cast<int> (i));
    Grid truth_grid;
    buildGrid (samples_, truth, match_distance_, truth_grid);
    const float match2 = static_cast<float> (match_distance_ * match_distance_);
    const float open2 = static_cast<float> (opening_distance_ * opening_distance_);
    const double nan = std::numeric_limits<double>::quiet_NaN ();

    // The opening samples grouped by cells of the opening distance.
    std::vector<std::unordered_map<CellKey, std::vector<int> > > opening_cells (openings.size ());
    for (std::size_t k = 0; k < openings.size (); ++k)
      for (const int i : openings[k].samples)
      {
        const auto& p = samples_[i];
        opening_cells[k][cellKey (cellOf (p.x, opening_distance_), cellOf (p.y, opening_distance_),
                                  cellOf (p.z, opening_distance_))]
          .push_back (i);
      }

    std::vector<FrontierEvaluation> results;
    for (const auto& cloud_ptr : frontiers)
    {
      const pcl::PointCloud<pcl::PointXYZ>& cloud = *cloud_ptr;
      FrontierEvaluation result;
      result.frontier_points = cloud.size ();
      result.true_frontier_samples = truth.size ();
      result.openings_total = openings.size ();
      std::vector<int> all (cloud.size ());
      std::iota (all.begin (), all.end (), 0);

      std::size_t correct = 0;
      for (const auto& point : cloud)
        correct += anyWithin (truth_grid, samples_, point.getVector3fMap (), match2) ? 1 : 0;
      result.precision =
        cloud.empty () ? nan : static_cast<double> (correct) / static_cast<double> (cloud.size ());

      Grid reported;
      buildGrid (cloud, all, match_distance_, reported);
      std::size_t recalled = 0;
      for (const int i : truth)
        recalled += anyWithin (reported, cloud, samples_[i].getVector3fMap (), match2) ? 1 : 0;
      result.recall =
        truth.empty () ? nan : static_cast<double> (recalled) / static_cast<double> (truth.size ());

      Grid near;
      buildGrid (cloud, all, opening_distance_, near);
      result.opening_found.assign (openings.size (), 0);
      for (std::size_t k = 0; k < openings.size (); ++k)
      {
        const bool found = reachesOpening (opening_cells[k], near, cloud, open2);
        result.opening_found[k] = found ? 1 : 0;
        result.openings_found += found ? 1 : 0;
      }
      results.push_back (std::move (result));
    }
    if (openings_out)
      *openings_out = std::move (openings);
    return (results);
  }
} // namespace pcl_frontier
