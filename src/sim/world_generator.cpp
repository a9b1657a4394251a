/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/sim/world_generator.h>

#include "sim/sim_random.h"
#include <pcl_frontier/common/parse.h>

#include <pcl/console/print.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace pcl_frontier
{
  namespace
  {
    using sim_detail::Random;

    /** A tube along a polyline (points at sensor height), with a width and a height per point. */
    struct Passage
    {
        std::vector<Eigen::Vector3f> points;
        std::vector<float> width;
        std::vector<float> height;
    };

    /** Free space as a box. */
    struct Box
    {
        Eigen::Vector3f min_pt, max_pt;
    };

    /** What the implicit free-space function is made of. */
    struct FieldSpec
    {
        std::vector<Passage> passages;
        std::vector<Box> boxes;
        float exponent = 4.0f; ///< superellipse exponent of the cross-section
        float centre_fraction =
          0.4f; ///< height of the cross-section's centre over the floor, / height
        float sensor_height = 1.0f;
        float coarse_amplitude = 0.0f, coarse_wavelength = 1.0f;
        float fine_amplitude = 0.0f, fine_wavelength = 1.0f;
        std::uint32_t noise_seed = 1;
    };

    /** One segment of a passage, ready for evaluation. */
    struct Segment
    {
        Eigen::Vector3f a, b;
        float width_a, width_b, height_a, height_b;
    };

    std::uint32_t
    fmix32 (std::uint32_t h)
    {
      h ^= h >> 16;
      h *= 0x85EBCA6Bu;
      h ^= h >> 13;
      h *= 0xC2B2AE35u;
      h ^= h >> 16;
      return (h);
    }

    float
    lattice (int x, int y, int z, std::uint32_t seed)
    {
      std::uint32_t h = fmix32 (seed ^ 0x9E3779B9u);
      h = fmix32 (h ^ static_cast<std::uint32_t> (x) * 0x8DA6B343u);
      h = fmix32 (h ^ static_cast<std::uint32_t> (y) * 0xD8163841u);
      h = fmix32 (h ^ static_cast<std::uint32_t> (z) * 0xCB1AB31Fu);
      return (static_cast<float> (h) * (2.0f / 4294967296.0f) - 1.0f);
    }

    /** Smooth value noise in [-1, 1] with unit lattice spacing. */
    float
    valueNoise (const Eigen::Vector3f& p, std::uint32_t seed)
    {
      const float fx = std::floor (p.x ()), fy = std::floor (p.y ()), fz = std::floor (p.z ());
      const int x = static_cast<int> (fx), y = static_cast<int> (fy), z = static_cast<int> (fz);
      auto smooth = [] (float t)
      {
        return (t * t * (3.0f - 2.0f * t));
      };
      const float tx = smooth (p.x () - fx), ty = smooth (p.y () - fy), tz = smooth (p.z () - fz);
      auto lerp = [] (float a, float b, float t)
      {
        return (a + (b - a) * t);
      };
      float c[2][2];
      for (int dz = 0; dz < 2; ++dz)
        for (int dy = 0; dy < 2; ++dy)
          c[dz][dy] =
            lerp (lattice (x, y + dy, z + dz, seed), lattice (x + 1, y + dy, z + dz, seed), tx);
      return (lerp (lerp (c[0][0], c[0][1], ty), lerp (c[1][0], c[1][1], ty), tz));
    }

    /** The implicit function: negative in free space, positive in rock, about metric near the
      * surface. Segments are bucketed on a 2D grid for speed. */
    class Field
    {
      public:
        explicit Field (const FieldSpec& spec) : spec_ (spec)
        {
          float reach = 0.0f;
          for (const auto& passage : spec.passages)
            for (std::size_t i = 0; i + 1 < passage.points.size (); ++i)
            {
              segments_.push_back (Segment{passage.points[i], passage.points[i + 1],
                                           passage.width[i], passage.width[i + 1],
                                           passage.height[i], passage.height[i + 1]});
              reach = std::max ({reach, passage.width[i], passage.width[i + 1], passage.height[i],
                                 passage.height[i + 1]});
            }
          noise_ = spec.coarse_amplitude + spec.fine_amplitude;
          reach_ = reach + noise_ + 1.0f;
          min_pt_ = Eigen::Vector3f::Constant (std::numeric_limits<float>::max ());
          max_pt_ = -min_pt_;
          for (const auto& s : segments_)
          {
            min_pt_ = min_pt_.cwiseMin (s.a.cwiseMin (s.b) - Eigen::Vector3f::Constant (reach_));
            max_pt_ = max_pt_.cwiseMax (s.a.cwiseMax (s.b) + Eigen::Vector3f::Constant (reach_));
          }
          for (const auto& box : spec.boxes)
          {
            min_pt_ = min_pt_.cwiseMin (box.min_pt - Eigen::Vector3f::Constant (noise_ + 1.0f));
            max_pt_ = max_pt_.cwiseMax (box.max_pt + Eigen::Vector3f::Constant (noise_ + 1.0f));
          }
          for (std::size_t i = 0; i < segments_.size (); ++i)
          {
            const auto& s = segments_[i];
            const Eigen::Vector3f lo = s.a.cwiseMin (s.b) - Eigen::Vector3f::Constant (reach_);
            const Eigen::Vector3f hi = s.a.cwiseMax (s.b) + Eigen::Vector3f::Constant (reach_);
            for (int bx = bucket (lo.x ()); bx <= bucket (hi.x ()); ++bx)
              for (int by = bucket (lo.y ()); by <= bucket (hi.y ()); ++by)
                buckets_[key (bx, by)].push_back (static_cast<int> (i));
          }
        }

        bool
        empty () const
        {
          return (segments_.empty () && spec_.boxes.empty ());
        }

        const Eigen::Vector3f&
        minPoint () const
        {
          return (min_pt_);
        }

        const Eigen::Vector3f&
        maxPoint () const
        {
          return (max_pt_);
        }

        float
        operator() (const Eigen::Vector3f& p) const
        {
          float value = std::numeric_limits<float>::max ();
          const auto it = buckets_.find (key (bucket (p.x ()), bucket (p.y ())));
          if (it != buckets_.end ())
            for (const int index : it->second)
              value = std::min (value, segmentValue (segments_[index], p));
          for (const auto& box : spec_.boxes)
            value = std::min (value, boxValue (box, p));
          if (value > noise_ + 2.0f)
            return (std::min (value, 10.0f)); // far in the rock: noise cannot matter
          if (spec_.coarse_amplitude > 0.0f)
            value +=
              spec_.coarse_amplitude * valueNoise (p / spec_.coarse_wavelength, spec_.noise_seed);
          if (spec_.fine_amplitude > 0.0f)
            value += spec_.fine_amplitude *
                     valueNoise (p / spec_.fine_wavelength, spec_.noise_seed ^ 0x5BD1E995u);
          return (value);
        }

      private:
        static constexpr float kBucket = 4.0f;

        static int
        bucket (float v)
        {
          return (static_cast<int> (std::floor (v / kBucket)));
        }

        static std::int64_t
        key (int bx, int by)
        {
          // Shifted as unsigned: a left shift of a negative value is undefined (UBSan).
          return (static_cast<std::int64_t> (
            (static_cast<std::uint64_t> (static_cast<std::uint32_t> (bx)) << 32) |
            static_cast<std::uint32_t> (by)));
        }

        float
        segmentValue (const Segment& s, const Eigen::Vector3f& p) const
        {
          const Eigen::Vector2f d = (s.b - s.a).head<2> ();
          const float len2 = d.squaredNorm ();
          float t = len2 > 1e-12f ? d.dot ((p - s.a).head<2> ()) / len2 : 0.0f;
          t = std::clamp (t, 0.0f, 1.0f);
          const Eigen::Vector3f c = s.a + t * (s.b - s.a);
          const float width = s.width_a + t * (s.width_b - s.width_a);
          const float height = s.height_a + t * (s.height_b - s.height_a);
          const float floor_z = c.z () - spec_.sensor_height;
          const float half_width = 0.5f * width;
          const float centre_z = floor_z + spec_.centre_fraction * height;
          const float half_height = (1.0f - spec_.centre_fraction) * height;
          const float u = (p - c).head<2> ().norm () / half_width;
          const float v = std::abs (p.z () - centre_z) / half_height;
          const float e = spec_.exponent;
          const float radius = std::pow (std::pow (u, e) + std::pow (v, e), 1.0f / e);
          const float tube = (radius - 1.0f) * std::min (half_width, half_height);
          return (std::max (tube, floor_z - p.z ()));
        }

        static float
        boxValue (const Box& box, const Eigen::Vector3f& p)
        {
          const Eigen::Vector3f centre = 0.5f * (box.min_pt + box.max_pt);
          const Eigen::Vector3f half = 0.5f * (box.max_pt - box.min_pt);
          const Eigen::Vector3f q = (p - centre).cwiseAbs () - half;
          return (q.cwiseMax (0.0f).norm () + std::min (q.maxCoeff (), 0.0f));
        }

        const FieldSpec& spec_;
        std::vector<Segment> segments_;
        std::unordered_map<std::int64_t, std::vector<int> > buckets_;
        Eigen::Vector3f min_pt_, max_pt_;
        float reach_ = 0.0f, noise_ = 0.0f;
    };

    /** The sample lattice of extractSurface: \a n points along each axis, \a h apart. */
    struct SampleLattice
    {
        Eigen::Vector3f origin;
        float h;
        int nx, ny, nz;

        std::size_t
        count () const
        {
          return (static_cast<std::size_t> (nx) * ny * nz);
        }

        std::size_t
        id (int i, int j, int k) const
        {
          return ((static_cast<std::size_t> (k) * ny + j) * nx + i);
        }

        Eigen::Vector3f
        position (std::size_t index) const
        {
          const int i = static_cast<int> (index % nx);
          const int j = static_cast<int> ((index / nx) % ny);
          const int k = static_cast<int> (index / (static_cast<std::size_t> (nx) * ny));
          return (Eigen::Vector3f (origin + h * Eigen::Vector3f (static_cast<float> (i),
                                                                 static_cast<float> (j),
                                                                 static_cast<float> (k))));
        }
    };

    /** The field at every lattice point, rock on the lattice's border and never exactly zero. */
    std::vector<float>
    sampleField (const Field& field, const SampleLattice& lattice)
    {
      const Eigen::Vector3f origin = lattice.origin;
      const float h = lattice.h;
      const int nx = lattice.nx, ny = lattice.ny, nz = lattice.nz;
      std::vector<float> values (lattice.count ());
#pragma omp parallel for schedule(dynamic, 4)
      for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
          for (int i = 0; i < nx; ++i)
          {
            float v =
              field (origin + h * Eigen::Vector3f (static_cast<float> (i), static_cast<float> (j),
                                                   static_cast<float> (k)));
            if (i == 0 || j == 0 || k == 0 || i == nx - 1 || j == ny - 1 || k == nz - 1)
              v = std::max (v, h); // rock all around: a closed surface
            if (v == 0.0f)
              v = 1e-6f; // no vertex exactly on the level: no degenerate triangle
            values[lattice.id (i, j, k)] = v;
          }
      return (values);
    }

    /** Marching tetrahedra (six per cube, around the main diagonal, so that the face diagonals of
      * neighbouring cubes agree and the mesh is closed) on the zero level of sampled values. */
    class TetrahedronMesher
    {
      public:
        TetrahedronMesher (const SampleLattice& lattice, const std::vector<float>& values,
                           World& world)
          : lattice_ (lattice), values_ (values), world_ (world)
        {
        }

        /** Add the triangles of every cube the level crosses, cube by cube in lattice order. */
        void
        run ()
        {
          static const int corner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                           {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
          static const int tets[6][4] = {{0, 5, 1, 6}, {0, 1, 2, 6}, {0, 2, 3, 6},
                                         {0, 3, 7, 6}, {0, 7, 4, 6}, {0, 4, 5, 6}};
          for (int k = 0; k + 1 < lattice_.nz; ++k)
            for (int j = 0; j + 1 < lattice_.ny; ++j)
              for (int i = 0; i + 1 < lattice_.nx; ++i)
              {
                std::size_t ids[8];
                bool any_in = false, any_out = false;
                for (int c = 0; c < 8; ++c)
                {
                  ids[c] = lattice_.id (i + corner[c][0], j + corner[c][1], k + corner[c][2]);
                  (values_[ids[c]] < 0.0f ? any_in : any_out) = true;
                }
                if (!(any_in && any_out))
                  continue;
                for (const auto& tet : tets)
                  addTetrahedron (ids[tet[0]], ids[tet[1]], ids[tet[2]], ids[tet[3]]);
              }
        }

      private:
        /** The triangles of one tetrahedron of lattice points \a v0..v3. */
        void
        addTetrahedron (std::size_t v0, std::size_t v1, std::size_t v2, std::size_t v3)
        {
          const std::size_t corners[4] = {v0, v1, v2, v3};
          std::size_t in[4], out[4];
          int n_in = 0, n_out = 0;
          for (int c = 0; c < 4; ++c)
          {
            const std::size_t v = corners[c];
            if (values_[v] < 0.0f)
              in[n_in++] = v;
            else
              out[n_out++] = v;
          }
          if (n_in == 1)
            addTriangle (vertexOn (in[0], out[0]), vertexOn (in[0], out[1]),
                         vertexOn (in[0], out[2]));
          else if (n_in == 3)
            addTriangle (vertexOn (out[0], in[0]), vertexOn (out[0], in[1]),
                         vertexOn (out[0], in[2]));
          else if (n_in == 2)
          {
            const std::uint32_t a = vertexOn (in[0], out[0]), b = vertexOn (in[0], out[1]);
            const std::uint32_t c = vertexOn (in[1], out[1]), d = vertexOn (in[1], out[0]);
            addTriangle (a, b, c);
            addTriangle (a, c, d);
          }
        }

        /** The vertex where the level crosses the lattice edge \a a - \a b, made once. */
        std::uint32_t
        vertexOn (std::size_t a, std::size_t b)
        {
          if (a > b)
            std::swap (a, b);
          const std::uint64_t key = static_cast<std::uint64_t> (a) * lattice_.count () + b;
          const auto it = edge_vertex_.find (key);
          if (it != edge_vertex_.end ())
            return (it->second);
          const float fa = values_[a], fb = values_[b];
          const float t = fa / (fa - fb);
          world_.vertices.push_back (lattice_.position (a) +
                                     t * (lattice_.position (b) - lattice_.position (a)));
          const auto index = static_cast<std::uint32_t> (world_.vertices.size () - 1);
          edge_vertex_.emplace (key, index);
          return (index);
        }

        void
        addTriangle (std::uint32_t a, std::uint32_t b, std::uint32_t c)
        {
          // Slivers of (near) zero area are kept: dropping one would open the mesh along its
          // edges, and the ray test skips them anyway.
          if (a == b || b == c || a == c)
            return;
          world_.triangles.push_back (World::Triangle{a, b, c});
        }

        const SampleLattice& lattice_;
        const std::vector<float>& values_;
        World& world_;
        std::unordered_map<std::uint64_t, std::uint32_t> edge_vertex_;
    };

    /** The closed mesh of the zero level of \a field, sampled every \a cell metres. */
    void
    extractSurface (const Field& field, double cell, World& world)
    {
      const float h = static_cast<float> (cell);
      const Eigen::Vector3f origin = field.minPoint () - Eigen::Vector3f::Constant (2.0f * h);
      const Eigen::Vector3f extent =
        field.maxPoint () + Eigen::Vector3f::Constant (2.0f * h) - origin;
      const SampleLattice lattice{origin, h, static_cast<int> (std::ceil (extent.x () / h)) + 1,
                                  static_cast<int> (std::ceil (extent.y () / h)) + 1,
                                  static_cast<int> (std::ceil (extent.z () / h)) + 1};
      const std::vector<float> values = sampleField (field, lattice);
      TetrahedronMesher (lattice, values, world).run ();
    }

    /** Union-find over graph nodes, to keep a lattice connected while edges are dropped. */
    struct DisjointNodes
    {
        std::vector<int> parent;

        explicit DisjointNodes (std::size_t n) : parent (n)
        {
          for (std::size_t i = 0; i < n; ++i)
            parent[i] = static_cast<int> (i);
        }

        int
        find (int x)
        {
          while (parent[x] != x)
            x = parent[x] = parent[parent[x]];
          return (x);
        }

        void
        unite (int a, int b)
        {
          parent[find (a)] = find (b);
        }
    };

    /** Shortest distance in the xy plane between point p and segment ab. */
    float
    planarDistance (const Eigen::Vector3f& p, const Eigen::Vector3f& a, const Eigen::Vector3f& b)
    {
      const Eigen::Vector2f d = (b - a).head<2> ();
      const float len2 = d.squaredNorm ();
      const float t =
        len2 > 0.0f ? std::clamp (d.dot ((p - a).head<2> ()) / len2, 0.0f, 1.0f) : 0.0f;
      return (((a + t * (b - a)) - p).head<2> ().norm ());
    }

    /** Layout helper: the polylines placed so far, to keep new ones clear of them. */
    struct Layout
    {
        struct Placed
        {
            Eigen::Vector3f a, b;
            float width;
        };
        std::vector<Placed> placed;

        /** True when the polyline piece from \a root (the junction it grows from, exempt within
          * \a exempt metres) to \a q keeps \a gap metres of rock to every placed piece. */
        bool
        clear (const Eigen::Vector3f& root, const Eigen::Vector3f& p, const Eigen::Vector3f& q,
               float width, float gap, float exempt) const
        {
          for (int s = 0; s <= 10; ++s)
          {
            const Eigen::Vector3f x = p + (q - p) * (static_cast<float> (s) / 10.0f);
            if ((x - root).head<2> ().norm () < exempt)
              continue;
            for (const auto& other : placed)
              if (planarDistance (x, other.a, other.b) < 0.5f * (width + other.width) + gap)
                return (false);
          }
          return (true);
        }
    };

    /** Grows straight tunnels from the nodes of a centre line, each kept clear of the ones
      * placed before. */
    class TunnelGrower
    {
      public:
        TunnelGrower (Random& random, FieldSpec& spec, CentreLine& line)
          : random_ (random), spec_ (spec), line_ (line)
        {
        }

        /** A tunnel of \a length and \a width from node \a from, about along \a heading (up to
          * 30 tries, each swinging wider); its node, or -1 when none keeps clear. */
        int
        grow (int from, float heading, float length, float width, float& out_heading)
        {
          for (int attempt = 0; attempt < 30; ++attempt)
          {
            const float h = heading + static_cast<float> (random_.uniform (-0.45, 0.45)) *
                                        (1.0f + 0.1f * static_cast<float> (attempt));
            const float dz = static_cast<float> (random_.uniform (-0.5, 0.5));
            const Eigen::Vector3f p = line_.nodes[from];
            const Eigen::Vector3f q =
              p + Eigen::Vector3f (length * std::cos (h), length * std::sin (h), dz);
            if (!layout_.clear (p, p, q, width, 3.0f, 0.5f * width + 7.5f))
              continue;
            out_heading = h;
            return (addEdge (from, q, width));
          }
          return (-1);
        }

      private:
        int
        addEdge (int from, const Eigen::Vector3f& to_point, float width)
        {
          line_.nodes.push_back (to_point);
          const int to = static_cast<int> (line_.nodes.size () - 1);
          CentreLine::Edge edge;
          edge.from = from;
          edge.to = to;
          edge.points = {line_.nodes[from], to_point};
          line_.edges.push_back (edge);
          const float height = std::clamp (0.75f * width, 2.6f, 5.0f);
          spec_.passages.push_back (Passage{edge.points, {width, width}, {height, height}});
          layout_.placed.push_back (Layout::Placed{line_.nodes[from], to_point, width});
          return (to);
        }

        Random& random_;
        FieldSpec& spec_;
        CentreLine& line_;
        Layout layout_;
    };

    /** The tunnel network's trunk: six straight tunnels with bends between them, from node 0;
      * its nodes and the heading each was reached along. */
    void
    growTrunk (Random& random, TunnelGrower& grower, std::vector<int>& trunk,
               std::vector<float>& trunk_heading)
    {
      const float trunk_width = static_cast<float> (random.uniform (3.5, 6.0));
      trunk = {0};
      trunk_heading = {0.0f};
      float heading = 0.0f;
      for (int k = 0; k < 6; ++k)
      {
        const float width =
          std::clamp (trunk_width * static_cast<float> (random.uniform (0.85, 1.15)), 2.0f, 8.0f);
        float out = heading;
        const int node = grower.grow (trunk.back (), heading,
                                      static_cast<float> (random.uniform (9.0, 14.0)), width, out);
        if (node < 0)
          break;
        heading = out;
        trunk.push_back (node);
        trunk_heading.push_back (heading);
      }
    }

    /** Branches off the trunk's inner nodes, one or two tunnels long, some with a sub-branch. */
    void
    growBranches (Random& random, TunnelGrower& grower, const std::vector<int>& trunk,
                  const std::vector<float>& trunk_heading)
    {
      for (std::size_t t = 1; t + 1 < trunk.size (); ++t)
      {
        if (random.uniform () < 0.35)
          continue;
        const float side = random.uniform () < 0.5 ? -1.0f : 1.0f;
        float branch_heading =
          trunk_heading[t] + side * static_cast<float> (random.uniform (1.1, 1.9));
        const float width = static_cast<float> (random.uniform (2.0, 8.0));
        int node = trunk[t];
        const int pieces = random.uniform () < 0.5 ? 1 : 2;
        for (int piece = 0; piece < pieces; ++piece)
        {
          float out = branch_heading;
          const int next = grower.grow (
            node, branch_heading, static_cast<float> (random.uniform (8.0, 13.0)), width, out);
          if (next < 0)
            break;
          if (piece == 0 && pieces == 2 && random.uniform () < 0.6)
          {
            float sub_out = 0.0f;
            const float sub_side = random.uniform () < 0.5 ? -1.0f : 1.0f;
            grower.grow (next, out + sub_side * static_cast<float> (random.uniform (1.0, 1.6)),
                         static_cast<float> (random.uniform (7.0, 10.0)),
                         static_cast<float> (random.uniform (2.0, 5.0)), sub_out);
          }
          node = next;
          branch_heading = out;
        }
      }
    }

    void
    buildTunnelNetwork (Random& random, float sensor_height, FieldSpec& spec, CentreLine& line)
    {
      TunnelGrower grower (random, spec, line);
      line.nodes.push_back (Eigen::Vector3f (0.0f, 0.0f, sensor_height));
      std::vector<int> trunk;
      std::vector<float> trunk_heading;
      growTrunk (random, grower, trunk, trunk_heading);
      line.main_route = trunk;
      growBranches (random, grower, trunk, trunk_heading);
      spec.exponent = 4.0f;
      spec.centre_fraction = 0.4f;
      spec.coarse_amplitude = 0.12f;
      spec.coarse_wavelength = 1.6f;
      spec.fine_amplitude = 0.04f;
      spec.fine_wavelength = 0.5f;
    }

    /** A curved passage growing from \a start: a random walk of the heading, 1 m a step. */
    Passage
    growCave (Random& random, const Eigen::Vector3f& start, float heading, float length,
              float mean_width, const Layout& layout, float exempt_from_start)
    {
      Passage passage;
      Eigen::Vector3f p = start;
      float curvature = 0.0f, slope = 0.0f;
      const float phase_w1 = static_cast<float> (random.uniform (0.0, 2.0 * M_PI));
      const float phase_w2 = static_cast<float> (random.uniform (0.0, 2.0 * M_PI));
      const float phase_h = static_cast<float> (random.uniform (0.0, 2.0 * M_PI));
      for (int s = 0; static_cast<float> (s) <= length; ++s)
      {
        const float arc = static_cast<float> (s);
        const float width =
          std::clamp (mean_width + 1.6f * std::sin (2.0f * float (M_PI) * arc / 23.0f + phase_w1) +
                        0.9f * std::sin (2.0f * float (M_PI) * arc / 9.0f + phase_w2),
                      3.0f, 8.0f);
        const float height = std::clamp (
          4.0f + 1.0f * std::sin (2.0f * float (M_PI) * arc / 17.0f + phase_h), 3.0f, 6.0f);
        if (s > 0)
        {
          curvature = std::clamp (curvature + static_cast<float> (random.uniform (-0.04, 0.04)),
                                  -0.11f, 0.11f);
          slope =
            std::clamp (slope + static_cast<float> (random.uniform (-0.03, 0.03)), -0.08f, 0.08f);
          heading += curvature;
          const Eigen::Vector3f q =
            p + Eigen::Vector3f (std::cos (heading), std::sin (heading), slope);
          if (!layout.clear (start, p, q, width, 2.5f, exempt_from_start))
            break;
          p = q;
        }
        passage.points.push_back (p);
        passage.width.push_back (width);
        passage.height.push_back (height);
      }
      return (passage);
    }

    /** Mark the pieces of \a passage as placed in \a layout. */
    void
    place (const Passage& passage, Layout& layout)
    {
      for (std::size_t i = 0; i + 1 < passage.points.size (); ++i)
        layout.placed.push_back (Layout::Placed{passage.points[i], passage.points[i + 1],
                                                std::max (passage.width[i], passage.width[i + 1])});
    }

    /** Two branches from the cave's trunk, at about a third and two thirds of its length; those
      * long enough are kept, with the trunk point each leaves from. */
    void
    growCaveBranches (Random& random, const Passage& trunk, Layout& layout, FieldSpec& spec,
                      std::vector<int>& junctions, std::vector<Passage>& branches)
    {
      const int n = static_cast<int> (trunk.points.size ());
      for (const double fraction : {0.33, 0.66})
      {
        const int j =
          std::clamp (static_cast<int> (fraction * n + random.uniform (-4.0, 4.0)), 2, n - 3);
        const Eigen::Vector3f dir = trunk.points[j + 1] - trunk.points[j - 1];
        const float trunk_heading = std::atan2 (dir.y (), dir.x ());
        const float side = random.uniform () < 0.5 ? -1.0f : 1.0f;
        Passage branch =
          growCave (random, trunk.points[j],
                    trunk_heading + side * static_cast<float> (random.uniform (1.0, 1.5)),
                    static_cast<float> (random.uniform (16.0, 24.0)), 4.0f, layout,
                    0.5f * trunk.width[j] + 7.5f);
        if (branch.points.size () < 6)
          continue;
        place (branch, layout);
        junctions.push_back (j);
        branches.push_back (branch);
        spec.passages.push_back (branch);
      }
    }

    /** The cave's graph: the trunk split at the junctions, and the branches. */
    void
    caveGraph (const Passage& trunk, const std::vector<int>& junctions,
               const std::vector<Passage>& branches, CentreLine& line)
    {
      std::vector<int> order (junctions.size ());
      for (std::size_t i = 0; i < order.size (); ++i)
        order[i] = static_cast<int> (i);
      std::sort (order.begin (), order.end (),
                 [&] (int a, int b)
                 {
                   return (junctions[a] < junctions[b]);
                 });
      line.nodes.push_back (trunk.points.front ());
      line.main_route.push_back (0);
      std::vector<int> junction_node (junctions.size ());
      int previous_index = 0, previous_node = 0;
      auto addEdge = [&] (int from, const std::vector<Eigen::Vector3f>& points)
      {
        line.nodes.push_back (points.back ());
        CentreLine::Edge edge;
        edge.from = from;
        edge.to = static_cast<int> (line.nodes.size () - 1);
        edge.points = points;
        line.edges.push_back (edge);
        return (edge.to);
      };
      for (const int b : order)
      {
        if (junctions[b] == previous_index)
        {
          junction_node[b] = previous_node;
          continue;
        }
        previous_node = addEdge (
          previous_node, std::vector<Eigen::Vector3f> (trunk.points.begin () + previous_index,
                                                       trunk.points.begin () + junctions[b] + 1));
        previous_index = junctions[b];
        junction_node[b] = previous_node;
        line.main_route.push_back (previous_node);
      }
      line.main_route.push_back (
        addEdge (previous_node, std::vector<Eigen::Vector3f> (
                                  trunk.points.begin () + previous_index, trunk.points.end ())));
      for (std::size_t b = 0; b < branches.size (); ++b)
        addEdge (junction_node[b], branches[b].points);
    }

    void
    buildCave (Random& random, float sensor_height, FieldSpec& spec, CentreLine& line)
    {
      Layout layout;
      const Passage trunk =
        growCave (random, Eigen::Vector3f (0.0f, 0.0f, sensor_height), 0.0f,
                  static_cast<float> (random.uniform (65.0, 75.0)), 5.5f, layout, 0.0f);
      spec.passages.push_back (trunk);
      place (trunk, layout);
      std::vector<int> junctions;
      std::vector<Passage> branches;
      growCaveBranches (random, trunk, layout, spec, junctions, branches);
      caveGraph (trunk, junctions, branches, line);
      spec.exponent = 2.0f;
      spec.centre_fraction = 0.45f;
      spec.coarse_amplitude = 0.45f;
      spec.coarse_wavelength = 3.0f;
      spec.fine_amplitude = 0.12f;
      spec.fine_wavelength = 0.9f;
    }

    /** The urban world's floor plan: corridors, rooms and doorways as boxes of air. */
    struct UrbanPlan
    {
        static constexpr float wall = 0.4f, height = 3.0f, door_width = 1.0f, door_height = 2.1f;
        float sensor_height;
        FieldSpec& spec;

        void
        box (float x0, float y0, float z0, float x1, float y1, float z1)
        {
          spec.boxes.push_back (Box{Eigen::Vector3f (x0, y0, z0), Eigen::Vector3f (x1, y1, z1)});
        }
    };

    /** A room's doorway: where it leaves its corridor, and the path into the room. */
    struct Door
    {
        float along;
        std::vector<Eigen::Vector3f> path; // from the corridor's centre line into the room
    };

    /** Rooms along a side: [lo, hi] along the corridor, the side's wall at `face` (a coordinate
      * across), rooms extending by `sign` across. `along_x`: corridor 1 (along x) or 2 (along y).
      * Adds each room's doorway to \a doors. */
    void
    addRooms (Random& random, UrbanPlan& plan, bool along_x, float lo, float hi, float face,
              float sign, float centre_across, std::vector<Door>& doors)
    {
      const float wall = plan.wall, height = plan.height;
      const float door_width = plan.door_width, door_height = plan.door_height;
      const float sensor_height = plan.sensor_height;
      auto box = [&plan] (float x0, float y0, float z0, float x1, float y1, float z1)
      {
        plan.box (x0, y0, z0, x1, y1, z1);
      };
      float start = lo;
      float previous_end = -1.0f;
      float previous_mid = 0.0f;
      while (hi - start >= 3.0f)
      {
        float room = static_cast<float> (random.uniform (4.0, 7.0));
        if (hi - (start + room) < 3.0f)
          room = hi - start;
        const float depth = static_cast<float> (random.uniform (4.0, 6.0));
        const float a0 = start, a1 = start + room;
        const float c0 = face + sign * wall, c1 = face + sign * (wall + depth);
        const float across_lo = std::min (c0, c1), across_hi = std::max (c0, c1);
        if (along_x)
          box (a0, across_lo, 0.0f, a1, across_hi, height);
        else
          box (across_lo, a0, 0.0f, across_hi, a1, height);
        // The doorway to the corridor.
        const float door = static_cast<float> (random.uniform (a0 + 0.9, a1 - 0.9));
        const float d_lo = std::min (face - sign * 0.1f, face + sign * (wall + 0.1f));
        const float d_hi = std::max (face - sign * 0.1f, face + sign * (wall + 0.1f));
        if (along_x)
          box (door - 0.5f * door_width, d_lo, 0.0f, door + 0.5f * door_width, d_hi, door_height);
        else
          box (d_lo, door - 0.5f * door_width, 0.0f, d_hi, door + 0.5f * door_width, door_height);
        const float room_mid = 0.5f * (a0 + a1), room_across = 0.5f * (c0 + c1);
        Door d;
        d.along = door;
        auto point = [&] (float along, float across)
        {
          return (along_x ? Eigen::Vector3f (along, across, sensor_height)
                          : Eigen::Vector3f (across, along, sensor_height));
        };
        d.path = {point (door, centre_across), point (door, face + sign * 0.5f * wall),
                  point (room_mid, room_across)};
        doors.push_back (d);
        // Sometimes a doorway to the previous room as well.
        if (previous_end >= 0.0f && random.uniform () < 0.35)
        {
          const float across = room_across + static_cast<float> (random.uniform (-1.0, 1.0));
          (void)previous_mid;
          if (along_x)
            box (previous_end - 0.1f, across - 0.5f * door_width, 0.0f, a0 + 0.1f,
                 across + 0.5f * door_width, door_height);
          else
            box (across - 0.5f * door_width, previous_end - 0.1f, 0.0f, across + 0.5f * door_width,
                 a0 + 0.1f, door_height);
        }
        previous_end = a1;
        previous_mid = room_mid;
        start = a1 + wall;
      }
    }

    /** The centre line along one corridor, from node \a from at \a from_point to \a to_point,
      * with a node at every doorway and an edge into every room; the corridor's last node. */
    int
    chainDoors (CentreLine& line, int from, const Eigen::Vector3f& from_point,
                const Eigen::Vector3f& to_point, std::vector<Door>& doors, bool along_x)
    {
      std::sort (doors.begin (), doors.end (),
                 [] (const Door& a, const Door& b)
                 {
                   return (a.along < b.along);
                 });
      int node = from;
      Eigen::Vector3f previous = from_point;
      std::vector<std::pair<int, const Door*> > rooms;
      for (const auto& door : doors)
      {
        const float along_from = along_x ? from_point.x () : from_point.y ();
        const float along_to = along_x ? to_point.x () : to_point.y ();
        if (door.along <= along_from + 0.2f || door.along >= along_to - 0.2f)
        {
          rooms.emplace_back (door.along <= along_from + 0.2f ? from : -1, &door);
          continue;
        }
        const Eigen::Vector3f p = door.path.front ();
        if ((p - previous).norm () > 0.2f)
        {
          line.nodes.push_back (p);
          line.edges.push_back (
            CentreLine::Edge{node, static_cast<int> (line.nodes.size () - 1), {previous, p}});
          node = static_cast<int> (line.nodes.size () - 1);
          line.main_route.push_back (node);
          previous = p;
        }
        rooms.emplace_back (node, &door);
      }
      line.nodes.push_back (to_point);
      line.edges.push_back (
        CentreLine::Edge{node, static_cast<int> (line.nodes.size () - 1), {previous, to_point}});
      const int last = static_cast<int> (line.nodes.size () - 1);
      line.main_route.push_back (last);
      for (auto& room : rooms)
      {
        const int root = room.first < 0 ? last : room.first;
        std::vector<Eigen::Vector3f> path = room.second->path;
        path.front () = line.nodes[root];
        line.nodes.push_back (path.back ());
        line.edges.push_back (
          CentreLine::Edge{root, static_cast<int> (line.nodes.size () - 1), path});
      }
      return (last);
    }

    void
    buildUrban (Random& random, float sensor_height, FieldSpec& spec, CentreLine& line)
    {
      UrbanPlan plan{sensor_height, spec};
      const float wall = plan.wall, height = plan.height;
      const float half = 1.2f;                  // corridor half width
      const float x_end = 37.0f, y_end = 17.0f; // corridor 1 along x to x_end, corridor 2 along y
      plan.box (-1.0f, -half, 0.0f, x_end, half, height);
      plan.box (x_end - 2.0f * half, -half, 0.0f, x_end, y_end, height);

      std::vector<Door> doors1, doors2;
      // North and south of corridor 1, east of corridor 2.
      addRooms (random, plan, true, -1.0f, x_end - 2.0f * half - wall, half, 1.0f, 0.0f, doors1);
      addRooms (random, plan, true, -1.0f, x_end, -half, -1.0f, 0.0f, doors1);
      addRooms (random, plan, false, half + wall, y_end, x_end, 1.0f, x_end - half, doors2);

      // The centre line: corridor 1 from node 0, then corridor 2, with an edge into every room.
      const Eigen::Vector3f start (-0.2f, 0.0f, sensor_height);
      const Eigen::Vector3f corner (x_end - half, 0.0f, sensor_height);
      const Eigen::Vector3f end (x_end - half, y_end - 0.8f, sensor_height);
      line.nodes.push_back (start);
      line.main_route.push_back (0);
      const int corner_node = chainDoors (line, 0, start, corner, doors1, true);
      chainDoors (line, corner_node, corner, end, doors2, false);
      spec.coarse_amplitude = 0.0f;
      spec.fine_amplitude = 0.0f;
    }

    /** The lattice worlds' graph: nodes, candidate edges (node pairs) and what to keep. */
    struct LatticeGraph
    {
        std::vector<Eigen::Vector3f> nodes;
        std::vector<std::pair<int, int> > edges;
    };

    /** True when the edges \a keep of \a graph (1 = kept) connect all of its nodes. */
    bool
    connected (const LatticeGraph& graph, const std::vector<std::uint8_t>& keep)
    {
      DisjointNodes sets (graph.nodes.size ());
      for (std::size_t e = 0; e < graph.edges.size (); ++e)
        if (keep[e])
          sets.unite (graph.edges[e].first, graph.edges[e].second);
      for (std::size_t i = 1; i < graph.nodes.size (); ++i)
        if (sets.find (static_cast<int> (i)) != sets.find (0))
          return (false);
      return (true);
    }

    /** Drop \a count random edges of \a graph, never a protected one, keeping it connected. */
    std::vector<std::uint8_t>
    dropEdges (Random& random, const LatticeGraph& graph,
               const std::vector<std::uint8_t>& protected_edge, int count)
    {
      std::vector<std::uint8_t> keep (graph.edges.size (), 1);
      for (int dropped = 0, attempt = 0; dropped < count && attempt < 100; ++attempt)
      {
        const auto e = std::min (
          graph.edges.size () - 1,
          static_cast<std::size_t> (random.uniform () * static_cast<double> (graph.edges.size ())));
        if (!keep[e] || protected_edge[e])
          continue;
        keep[e] = 0;
        if (connected (graph, keep))
          ++dropped;
        else
          keep[e] = 1;
      }
      return (keep);
    }

    /** The main route: the shortest path (by length) from node 0 to the node farthest from it. */
    std::vector<int>
    farthestRoute (const CentreLine& line)
    {
      const int n = static_cast<int> (line.nodes.size ());
      std::vector<double> distance (n, std::numeric_limits<double>::infinity ());
      std::vector<int> parent (n, -1);
      std::vector<std::uint8_t> done (n, 0);
      distance[0] = 0.0;
      for (int round = 0; round < n; ++round)
      {
        int best = -1;
        for (int i = 0; i < n; ++i)
          if (!done[i] && std::isfinite (distance[i]) && (best < 0 || distance[i] < distance[best]))
            best = i;
        if (best < 0)
          break;
        done[best] = 1;
        for (const auto& edge : line.edges)
          if (edge.from == best || edge.to == best)
          {
            const int next = edge.from == best ? edge.to : edge.from;
            const double d = distance[best] + static_cast<double> (passageLength (edge));
            if (d < distance[next])
            {
              distance[next] = d;
              parent[next] = best;
            }
          }
      }
      int far = 0;
      for (int i = 0; i < n; ++i)
        if (std::isfinite (distance[i]) && distance[i] > distance[far])
          far = i;
      std::vector<int> route;
      for (int node = far; node >= 0; node = parent[node])
        route.insert (route.begin (), node);
      return (route);
    }

    /** Add an edge of \a line and its passage (constant width and height) to \a spec. */
    void
    addStraightPassage (int from, int to, float width, float height, FieldSpec& spec,
                        CentreLine& line)
    {
      const std::vector<Eigen::Vector3f> points{line.nodes[from], line.nodes[to]};
      line.edges.push_back (CentreLine::Edge{from, to, points});
      spec.passages.push_back (Passage{points, {width, width}, {height, height}});
    }

    /** The mine's lattice of drifts: three rows and three columns of crossings. */
    constexpr int kMineColumns = 3, kMineRows = 3;

    /** The node of the mine's crossing in row \a r, column \a c (node 0 is the portal). */
    int
    mineNode (int r, int c)
    {
      return (1 + r * kMineColumns + c);
    }

    /** The mine's crossings, jittered, on a slight grade, and its candidate drifts: the portal
      * drift, the rows, the columns. The portal, row 0 and the last column are protected (an
      * outer ring the far corner is always reachable along). */
    LatticeGraph
    mineLattice (Random& random, float sensor_height, std::vector<std::uint8_t>& protected_edge)
    {
      const int columns = kMineColumns, rows = kMineRows;
      const float pitch_x = static_cast<float> (random.uniform (14.0, 16.0));
      const float pitch_y = static_cast<float> (random.uniform (12.0, 14.0));
      const float grade = static_cast<float> (random.uniform (-0.03, 0.03));
      LatticeGraph graph;
      graph.nodes.push_back (Eigen::Vector3f (-10.0f, 0.0f, sensor_height - 10.0f * grade));
      for (int r = 0; r < rows; ++r)
        for (int c = 0; c < columns; ++c)
        {
          const float x = pitch_x * static_cast<float> (c) +
                          (c > 0 ? static_cast<float> (random.uniform (-0.6, 0.6)) : 0.0f);
          const float y = pitch_y * static_cast<float> (r) +
                          (r > 0 ? static_cast<float> (random.uniform (-0.6, 0.6)) : 0.0f);
          graph.nodes.push_back (Eigen::Vector3f (x, y, sensor_height + grade * x));
        }
      graph.edges.emplace_back (0, mineNode (0, 0));
      protected_edge.push_back (1);
      for (int r = 0; r < rows; ++r)
        for (int c = 0; c + 1 < columns; ++c)
        {
          graph.edges.emplace_back (mineNode (r, c), mineNode (r, c + 1));
          protected_edge.push_back (r == 0 ? 1 : 0);
        }
      for (int c = 0; c < columns; ++c)
        for (int r = 0; r + 1 < rows; ++r)
        {
          graph.edges.emplace_back (mineNode (r, c), mineNode (r + 1, c));
          protected_edge.push_back (c == columns - 1 ? 1 : 0);
        }
      return (graph);
    }

    /** The mine's drifts: the kept edges whole; of the dropped ones the first is missing (solid
      * rock), the second collapsed in its middle. */
    void
    addMineDrifts (Random& random, const LatticeGraph& graph, const std::vector<std::uint8_t>& keep,
                   FieldSpec& spec, CentreLine& line)
    {
      int dropped = 0;
      for (std::size_t e = 0; e < graph.edges.size (); ++e)
      {
        const float width = static_cast<float> (random.uniform (4.0, 5.0));
        const float height = static_cast<float> (random.uniform (3.4, 3.8));
        const auto [a, b] = graph.edges[e];
        if (keep[e])
        {
          addStraightPassage (a, b, width, height, spec, line);
          continue;
        }
        if (dropped++ == 0)
          continue;
        // Short enough that the two stubs' round ends keep rock between them.
        const float reach = static_cast<float> (random.uniform (0.18, 0.22));
        for (const auto& [from, to] : {std::make_pair (a, b), std::make_pair (b, a)})
        {
          line.nodes.push_back (line.nodes[from] + reach * (line.nodes[to] - line.nodes[from]));
          addStraightPassage (from, static_cast<int> (line.nodes.size () - 1), width, height, spec,
                              line);
        }
      }
    }

    /** Three dead-end stubs leave outer drifts: from the top row (+y), the first column's far
      * rows (-x) and the bottom row's inner nodes (-y). */
    void
    addMineStubs (Random& random, FieldSpec& spec, CentreLine& line)
    {
      const int rows = kMineRows;
      const std::pair<int, Eigen::Vector2f> candidates[] = {
        {mineNode (rows - 1, 1), Eigen::Vector2f (0.0f, 1.0f)},
        {mineNode (rows - 1, 2), Eigen::Vector2f (0.0f, 1.0f)},
        {mineNode (1, 0), Eigen::Vector2f (-1.0f, 0.0f)},
        {mineNode (rows - 1, 0), Eigen::Vector2f (-1.0f, 0.0f)},
        {mineNode (0, 1), Eigen::Vector2f (0.0f, -1.0f)},
        {mineNode (0, 2), Eigen::Vector2f (0.0f, -1.0f)}};
      for (int pair = 0; pair < 3; ++pair)
      {
        const auto& pick = candidates[2 * pair + (random.uniform () < 0.5 ? 0 : 1)];
        const float length = static_cast<float> (random.uniform (6.0, 9.0));
        const Eigen::Vector3f from = line.nodes[pick.first];
        line.nodes.push_back (
          from + Eigen::Vector3f (length * pick.second.x (), length * pick.second.y (), 0.0f));
        addStraightPassage (pick.first, static_cast<int> (line.nodes.size () - 1),
                            static_cast<float> (random.uniform (3.6, 4.2)),
                            static_cast<float> (random.uniform (3.3, 3.6)), spec, line);
      }
    }

    void
    buildMine (Random& random, float sensor_height, FieldSpec& spec, CentreLine& line)
    {
      std::vector<std::uint8_t> protected_edge;
      const LatticeGraph graph = mineLattice (random, sensor_height, protected_edge);
      // Two drifts go.
      const std::vector<std::uint8_t> keep = dropEdges (random, graph, protected_edge, 2);
      line.nodes = graph.nodes;
      addMineDrifts (random, graph, keep, spec, line);
      addMineStubs (random, spec, line);
      line.main_route = farthestRoute (line);
      spec.exponent = 6.0f;
      spec.centre_fraction = 0.4f;
      spec.coarse_amplitude = 0.08f;
      spec.coarse_wavelength = 1.5f;
      spec.fine_amplitude = 0.03f;
      spec.fine_wavelength = 0.4f;
    }

    /** A curved tunnel from \a a to \a b, a point a metre: sideways swings of up to about
      * 3 m, width and height varying along it. */
    Passage
    curvedPassage (Random& random, const Eigen::Vector3f& a, const Eigen::Vector3f& b)
    {
      const float swing1 = static_cast<float> (random.uniform (-3.0, 3.0));
      const float swing2 = static_cast<float> (random.uniform (-1.5, 1.5));
      const float phase_w1 = static_cast<float> (random.uniform (0.0, 2.0 * M_PI));
      const float phase_w2 = static_cast<float> (random.uniform (0.0, 2.0 * M_PI));
      const float phase_h = static_cast<float> (random.uniform (0.0, 2.0 * M_PI));
      const float mean_width = static_cast<float> (random.uniform (4.3, 5.5));
      const Eigen::Vector3f d = b - a;
      const Eigen::Vector3f side = Eigen::Vector3f (-d.y (), d.x (), 0.0f).normalized ();
      const int steps = std::max (2, static_cast<int> (std::ceil (d.head<2> ().norm ())));
      const float pi = static_cast<float> (M_PI);
      Passage passage;
      for (int s = 0; s <= steps; ++s)
      {
        const float t = static_cast<float> (s) / static_cast<float> (steps);
        const float arc = t * d.head<2> ().norm ();
        const float offset = swing1 * std::sin (pi * t) + swing2 * std::sin (2.0f * pi * t);
        passage.points.push_back (a + t * d + offset * side);
        passage.width.push_back (
          std::clamp (mean_width + 1.2f * std::sin (2.0f * pi * arc / 17.0f + phase_w1) +
                        0.6f * std::sin (2.0f * pi * arc / 7.0f + phase_w2),
                      3.8f, 7.0f));
        passage.height.push_back (
          std::clamp (4.1f + 0.7f * std::sin (2.0f * pi * arc / 13.0f + phase_h), 3.4f, 5.0f));
      }
      return (passage);
    }

    void
    buildLabyrinth (Random& random, float sensor_height, FieldSpec& spec, CentreLine& line)
    {
      const int side = 3;
      const float pitch = static_cast<float> (random.uniform (15.0, 17.0));
      LatticeGraph graph;
      for (int r = 0; r < side; ++r)
        for (int c = 0; c < side; ++c)
        {
          const bool start = r == 0 && c == 0;
          const float jx = start ? 0.0f : static_cast<float> (random.uniform (-3.0, 3.0));
          const float jy = start ? 0.0f : static_cast<float> (random.uniform (-3.0, 3.0));
          const float jz = start ? 0.0f : static_cast<float> (random.uniform (-0.6, 0.6));
          graph.nodes.push_back (Eigen::Vector3f (pitch * static_cast<float> (c) + jx,
                                                  pitch * static_cast<float> (r) + jy,
                                                  sensor_height + jz));
        }
      for (int r = 0; r < side; ++r)
        for (int c = 0; c < side; ++c)
        {
          if (c + 1 < side)
            graph.edges.emplace_back (r * side + c, r * side + c + 1);
          if (r + 1 < side)
            graph.edges.emplace_back (r * side + c, (r + 1) * side + c);
        }
      // Twelve lattice edges on nine nodes: dropping two leaves two independent loops.
      const std::vector<std::uint8_t> keep =
        dropEdges (random, graph, std::vector<std::uint8_t> (graph.edges.size (), 0), 2);
      line.nodes = graph.nodes;
      auto add = [&] (int from, int to)
      {
        Passage passage = curvedPassage (random, line.nodes[from], line.nodes[to]);
        line.edges.push_back (CentreLine::Edge{from, to, passage.points});
        spec.passages.push_back (std::move (passage));
      };
      for (std::size_t e = 0; e < graph.edges.size (); ++e)
        if (keep[e])
          add (graph.edges[e].first, graph.edges[e].second);
      // Three curved dead ends leave the outer nodes away from the lattice's centre, from
      // different nodes (never the start).
      const Eigen::Vector3f centre = graph.nodes[side * side / 2];
      const int outer[] = {1, 2, 5, 8, 7, 6, 3};
      const int first = static_cast<int> (random.uniform () * 3.0);
      for (int k = 0; k < 3; ++k)
      {
        const int node = outer[std::min (6, first + 2 * k)];
        const Eigen::Vector3f p = line.nodes[node];
        const float heading = std::atan2 (p.y () - centre.y (), p.x () - centre.x ()) +
                              static_cast<float> (random.uniform (-0.35, 0.35));
        const float length = static_cast<float> (random.uniform (10.0, 14.0));
        line.nodes.push_back (
          p + Eigen::Vector3f (length * std::cos (heading), length * std::sin (heading),
                               static_cast<float> (random.uniform (-0.5, 0.5))));
        add (node, static_cast<int> (line.nodes.size () - 1));
      }
      line.main_route = farthestRoute (line);
      spec.exponent = 3.0f;
      spec.centre_fraction = 0.35f;
      spec.coarse_amplitude = 0.3f;
      spec.coarse_wavelength = 3.0f;
      spec.fine_amplitude = 0.08f;
      spec.fine_wavelength = 0.9f;
    }

    World
    makeWorld (FieldSpec& spec, CentreLine line, double cell, const std::string& name)
    {
      World world;
      world.name = name;
      Field field (spec);
      if (field.empty ())
        return (world);
      extractSurface (field, cell, world);
      world.centre_line = std::move (line);
      return (world);
    }

    constexpr parse::EnumName<WorldType> kWorldTypeNames[] = {{WorldType::Tunnel, "tunnel"},
                                                              {WorldType::Cave, "cave"},
                                                              {WorldType::Urban, "urban"},
                                                              {WorldType::Mine, "mine"},
                                                              {WorldType::Labyrinth, "labyrinth"}};
  } // namespace

  std::string
  worldTypeName (WorldType type)
  {
    return (parse::enumName (kWorldTypeNames, type, "unknown"));
  }

  bool
  parseWorldType (const std::string& name, WorldType& type)
  {
    return (parse::enumFromName (kWorldTypeNames, name, type));
  }

  World
  WorldGenerator::generate (WorldType type) const
  {
    if (!(cell_size_ >= 0.0) || !std::isfinite (cell_size_) ||
        (cell_size_ > 0.0 && cell_size_ < 0.02))
    {
      PCL_ERROR ("[pcl_frontier::WorldGenerator::generate] Invalid cell size %g m: it must be 0 "
                 "(per world type) or at least 0.02 m.\n",
                 cell_size_);
      return (World ());
    }
    if (!(sensor_height_ > 0.2 && sensor_height_ < 2.5))
    {
      PCL_ERROR ("[pcl_frontier::WorldGenerator::generate] Invalid sensor height %g m: it must lie "
                 "in (0.2, 2.5) m.\n",
                 sensor_height_);
      return (World ());
    }
    Random random (seed_);
    FieldSpec spec;
    spec.sensor_height = static_cast<float> (sensor_height_);
    spec.noise_seed = seed_ * 2654435761u + 17u;
    CentreLine line;
    double cell = cell_size_;
    switch (type)
    {
      case WorldType::Tunnel:
        buildTunnelNetwork (random, spec.sensor_height, spec, line);
        cell = cell > 0.0 ? cell : 0.25;
        break;
      case WorldType::Cave:
        buildCave (random, spec.sensor_height, spec, line);
        cell = cell > 0.0 ? cell : 0.25;
        break;
      case WorldType::Urban:
        buildUrban (random, spec.sensor_height, spec, line);
        cell = cell > 0.0 ? cell : 0.15;
        break;
      case WorldType::Mine:
        buildMine (random, spec.sensor_height, spec, line);
        cell = cell > 0.0 ? cell : 0.25;
        break;
      case WorldType::Labyrinth:
        buildLabyrinth (random, spec.sensor_height, spec, line);
        cell = cell > 0.0 ? cell : 0.25;
        break;
    }
    return (makeWorld (spec, line, cell, worldTypeName (type)));
  }

  World
  WorldGenerator::generateTunnels (const CentreLine& centre_line,
                                   const std::vector<float>& widths) const
  {
    if (widths.size () != centre_line.edges.size () || centre_line.edges.empty ())
    {
      PCL_ERROR ("[pcl_frontier::WorldGenerator::generateTunnels] %zu widths for %zu edges: give "
                 "one width per edge.\n",
                 widths.size (), centre_line.edges.size ());
      return (World ());
    }
    for (const float w : widths)
      if (!(w >= 1.0f && w <= 20.0f))
      {
        PCL_ERROR ("[pcl_frontier::WorldGenerator::generateTunnels] Invalid tunnel width %g m: it "
                   "must lie in [1, 20] m.\n",
                   static_cast<double> (w));
        return (World ());
      }
    for (const auto& edge : centre_line.edges)
      if (edge.points.size () < 2)
      {
        PCL_ERROR (
          "[pcl_frontier::WorldGenerator::generateTunnels] An edge has %zu points: it needs "
          "at least two.\n",
          edge.points.size ());
        return (World ());
      }
    FieldSpec spec;
    spec.sensor_height = static_cast<float> (sensor_height_);
    spec.noise_seed = seed_ * 2654435761u + 17u;
    for (std::size_t e = 0; e < widths.size (); ++e)
    {
      const float height = std::clamp (0.75f * widths[e], 2.6f, 5.0f);
      const auto& points = centre_line.edges[e].points;
      spec.passages.push_back (Passage{points, std::vector<float> (points.size (), widths[e]),
                                       std::vector<float> (points.size (), height)});
    }
    spec.exponent = 4.0f;
    spec.centre_fraction = 0.4f;
    spec.coarse_amplitude = 0.12f;
    spec.coarse_wavelength = 1.6f;
    spec.fine_amplitude = 0.04f;
    spec.fine_wavelength = 0.5f;
    return (makeWorld (spec, centre_line, cell_size_ > 0.0 ? cell_size_ : 0.25, "tunnels"));
  }
} // namespace pcl_frontier
