/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/sim/organized_scan_simulator.h>

#include <pcl/console/print.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace pcl_frontier
{
  namespace
  {
    SceneBox
    makeBox (float x0, float y0, float z0, float x1, float y1, float z1)
    {
      SceneBox box;
      box.min_pt = Eigen::Vector3f (std::min (x0, x1), std::min (y0, y1), std::min (z0, z1));
      box.max_pt = Eigen::Vector3f (std::max (x0, x1), std::max (y0, y1), std::max (z0, z1));
      return (box);
    }

    /** Entry distance of the ray t * direction (t > 0) into \a box; +inf when it misses. */
    float
    rayBox (const Eigen::Vector3f& direction, const SceneBox& box)
    {
      float t_near = 0.0f, t_far = std::numeric_limits<float>::infinity ();
      for (int a = 0; a < 3; ++a)
      {
        if (direction[a] == 0.0f)
        {
          if (box.min_pt[a] > 0.0f || box.max_pt[a] < 0.0f)
            return (std::numeric_limits<float>::infinity ());
          continue;
        }
        float t0 = box.min_pt[a] / direction[a], t1 = box.max_pt[a] / direction[a];
        if (t0 > t1)
          std::swap (t0, t1);
        t_near = std::max (t_near, t0);
        t_far = std::min (t_far, t1);
        if (t_near > t_far)
          return (std::numeric_limits<float>::infinity ());
      }
      return (t_near > 0.0f ? t_near : std::numeric_limits<float>::infinity ());
    }
  } // namespace

  std::vector<SceneBox>
  OrganizedScanSimulator::tableScene (std::uint32_t seed)
  {
    std::mt19937 random (seed);
    auto uniform = [&random] (float a, float b)
    {
      return (std::uniform_real_distribution<float> (a, b) (random));
    };
    std::vector<SceneBox> boxes;
    const float floor_y = 1.0f;
    const float wall_z = uniform (3.0f, 4.5f);
    // Floor (ends before the wall on one side) and back wall (narrower than the view).
    boxes.push_back (makeBox (-3.0f, floor_y, 0.3f, 3.0f, floor_y + 0.05f, wall_z));
    const float wall_left = uniform (-2.2f, -1.0f), wall_right = uniform (0.8f, 2.0f);
    boxes.push_back (
      makeBox (wall_left, -2.0f, wall_z, wall_right, floor_y + 0.05f, wall_z + 0.1f));
    // Table: top slab and four legs.
    const float table_z = uniform (1.3f, 2.2f), table_x = uniform (-0.5f, 0.3f);
    const float table_w = uniform (0.8f, 1.2f), table_d = uniform (0.5f, 0.8f);
    const float top_y = floor_y - uniform (0.65f, 0.8f);
    boxes.push_back (
      makeBox (table_x, top_y, table_z, table_x + table_w, top_y + 0.04f, table_z + table_d));
    for (const float lx : {table_x + 0.02f, table_x + table_w - 0.06f})
      for (const float lz : {table_z + 0.02f, table_z + table_d - 0.06f})
        boxes.push_back (makeBox (lx, top_y + 0.04f, lz, lx + 0.04f, floor_y, lz + 0.04f));
    // Objects on the table.
    const int objects = 2 + static_cast<int> (random () % 3);
    for (int o = 0; o < objects; ++o)
    {
      const float w = uniform (0.06f, 0.25f), d = uniform (0.06f, 0.25f), h = uniform (0.05f, 0.3f);
      const float x = uniform (table_x, table_x + table_w - w);
      const float z = uniform (table_z, table_z + table_d - d);
      boxes.push_back (makeBox (x, top_y - h, z, x + w, top_y, z + d));
    }
    // One box on the floor.
    const float bw = uniform (0.3f, 0.6f), bh = uniform (0.2f, 0.5f);
    const float bx = uniform (-1.5f, -0.8f), bz = uniform (1.2f, 2.5f);
    boxes.push_back (makeBox (bx, floor_y - bh, bz, bx + bw, floor_y, bz + bw));
    return (boxes);
  }

  void
  OrganizedScanSimulator::scan (pcl::PointCloud<pcl::PointXYZ>& cloud) const
  {
    cloud.clear ();
    if (width_ == 0 || height_ == 0 || !(focal_ > 0.0) || !(max_depth_ > 0.0) ||
        !(noise_coefficient_ >= 0.0))
    {
      PCL_ERROR ("[pcl_frontier::OrganizedScanSimulator::scan] Invalid parameters: image %u x %u, "
                 "focal length %g px, maximal depth %g m, noise coefficient %g.\n",
                 width_, height_, focal_, max_depth_, noise_coefficient_);
      return;
    }
    cloud.resize (static_cast<std::size_t> (width_) * height_);
    cloud.width = width_;
    cloud.height = height_;
    cloud.is_dense = false;
    std::mt19937 random (seed_);
    std::normal_distribution<float> gauss (0.0f, 1.0f);
    const float nan = std::numeric_limits<float>::quiet_NaN ();
    const double cx = 0.5 * (width_ - 1.0), cy = 0.5 * (height_ - 1.0);
    for (std::uint32_t v = 0; v < height_; ++v)
      for (std::uint32_t u = 0; u < width_; ++u)
      {
        const Eigen::Vector3f direction (static_cast<float> ((u - cx) / focal_),
                                         static_cast<float> ((v - cy) / focal_), 1.0f);
        float t = std::numeric_limits<float>::infinity ();
        for (const auto& box : boxes_)
          t = std::min (t, rayBox (direction, box));
        const float noise = gauss (random); // drawn for every pixel: the same seed, same noise
        pcl::PointXYZ& p = cloud (u, v);
        if (!(t <= static_cast<float> (max_depth_)))
        {
          p.x = p.y = p.z = nan;
          continue;
        }
        const float z = t + static_cast<float> (noise_coefficient_) * t * t * noise;
        p.getVector3fMap () = direction * z;
      }
  }
} // namespace pcl_frontier
