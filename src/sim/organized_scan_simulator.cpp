/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/sim/organized_scan_simulator.h>

#include "sim/sim_random.h"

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

    /** Entry distance of the ray origin + t * direction (t > 0) into \a box; +inf when it
      * misses. \a axis receives the axis of the entry face. */
    float
    rayBox (const Eigen::Vector3f& origin, const Eigen::Vector3f& direction, const SceneBox& box,
            int& axis)
    {
      float t_near = 0.0f, t_far = std::numeric_limits<float>::infinity ();
      axis = 2;
      for (int a = 0; a < 3; ++a)
      {
        const float low = box.min_pt[a] - origin[a], high = box.max_pt[a] - origin[a];
        if (direction[a] == 0.0f)
        {
          if (low > 0.0f || high < 0.0f)
            return (std::numeric_limits<float>::infinity ());
          continue;
        }
        float t0 = low / direction[a], t1 = high / direction[a];
        if (t0 > t1)
          std::swap (t0, t1);
        if (t0 > t_near)
          axis = a;
        t_near = std::max (t_near, t0);
        t_far = std::min (t_far, t1);
        if (t_near > t_far)
          return (std::numeric_limits<float>::infinity ());
      }
      return (t_near > 0.0f ? t_near : std::numeric_limits<float>::infinity ());
    }

    /** Entry distance of the ray origin + t * direction (t > 0) into the solid \a cylinder;
      * +inf when it misses or the origin is inside. \a normal receives the unit normal there. */
    float
    rayCylinder (const Eigen::Vector3f& origin, const Eigen::Vector3f& direction,
                 const SceneCylinder& cylinder, Eigen::Vector3f& normal)
    {
      const float inf = std::numeric_limits<float>::infinity ();
      const float cx = cylinder.x - origin.x (), cz = cylinder.z - origin.z ();
      const float y_min = cylinder.y_min - origin.y (), y_max = cylinder.y_max - origin.y ();
      const float r = cylinder.radius;
      const float c = cx * cx + cz * cz - r * r;
      if (!(r > 0.0f) || c <= 0.0f)
        return (inf);
      float best = inf;
      const float a = direction.x () * direction.x () + direction.z () * direction.z ();
      const float b = -2.0f * (direction.x () * cx + direction.z () * cz);
      const float disc = b * b - 4.0f * a * c;
      if (a > 0.0f && disc >= 0.0f)
      {
        const float t = (-b - std::sqrt (disc)) / (2.0f * a);
        const float y = t * direction.y ();
        if (t > 0.0f && y >= y_min && y <= y_max)
        {
          best = t;
          normal = Eigen::Vector3f (t * direction.x () - cx, 0.0f, t * direction.z () - cz) / r;
        }
      }
      if (direction.y () != 0.0f)
        for (const float cap : {y_min, y_max})
        {
          const float t = cap / direction.y ();
          const float dx = t * direction.x () - cx, dz = t * direction.z () - cz;
          if (t > 0.0f && t < best && dx * dx + dz * dz <= r * r)
          {
            best = t;
            normal = Eigen::Vector3f::UnitY ();
          }
        }
      return (best);
    }

    /** The nearest surface a ray meets. */
    struct Hit
    {
        float t = std::numeric_limits<float>::infinity ();
        /** |cos| of the angle between the ray and the surface normal. */
        float cos_incidence = 1.0f;
        float albedo = 1.0f;
    };

    Hit
    castRay (const Eigen::Vector3f& origin, const Eigen::Vector3f& direction,
             const OrganizedScene& scene)
    {
      Hit hit;
      Eigen::Vector3f normal = Eigen::Vector3f::UnitZ ();
      for (const auto& box : scene.boxes)
      {
        int axis = 2;
        const float t = rayBox (origin, direction, box, axis);
        if (t < hit.t)
        {
          hit.t = t;
          hit.albedo = box.albedo;
          normal = Eigen::Vector3f::Unit (axis);
        }
      }
      for (const auto& cylinder : scene.cylinders)
      {
        Eigen::Vector3f n = Eigen::Vector3f::UnitY ();
        const float t = rayCylinder (origin, direction, cylinder, n);
        if (t < hit.t)
        {
          hit.t = t;
          hit.albedo = cylinder.albedo;
          normal = n;
        }
      }
      hit.cos_incidence = std::abs (normal.dot (direction)) / direction.norm ();
      return (hit);
    }

    /** The random streams of the sensor models, one per effect. */
    enum Stream : std::uint64_t
    {
      kFlyingDraw = 0,
      kFlyingMix = 1,
      kDropout = 2,
      kNoise = 3
    };

    /** Mixed into the noise key for the noise floor's own stream. */
    constexpr std::uint64_t kFloorSalt = 0x6A09E667F3BCC909ull;

    std::uint64_t
    streamKey (std::uint32_t seed, std::uint64_t pixel, Stream stream)
    {
      return ((static_cast<std::uint64_t> (seed) << 40) ^ (pixel * 4 + stream));
    }

    /** A uniform variate in [0, 1) that depends only on \a key. */
    double
    hashedUniform (std::uint64_t key)
    {
      return (static_cast<double> (sim_detail::splitMix64 (key) >> 11) / 9007199254740992.0);
    }

    /** The ray of a camera-frame direction in the level scene frame, for a camera pitched down
      * by \a pitch_deg. */
    Eigen::Vector3f
    levelDirection (const Eigen::Vector3f& direction, float pitch_deg)
    {
      if (pitch_deg == 0.0f)
        return (direction);
      const float a = static_cast<float> (pitch_deg * M_PI / 180.0);
      const float c = std::cos (a), s = std::sin (a);
      return (Eigen::Vector3f (direction.x (), c * direction.y () + s * direction.z (),
                               -s * direction.y () + c * direction.z ()));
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
    if (width_ == 0 || height_ == 0 || !(focal_ > 0.0) || !(model_.max_depth > 0.0) ||
        !(noise_coefficient_ >= 0.0) || !model_.valid ())
    {
      PCL_ERROR (
        "[pcl_frontier::OrganizedScanSimulator::scan] Invalid parameters: image %u x %u, "
        "focal length %g px, noise coefficient %g, sensor model '%s' (%s: depths %g to "
        "%g m, incidence %g deg, dropout %g, flying %g, noise floor %g m, margins %g %g %g %g).\n",
        width_, height_, focal_, noise_coefficient_, depthSensorName (model_.type).c_str (),
        model_.valid () ? "valid" : "invalid", model_.min_depth, model_.max_depth,
        model_.max_incidence_deg, model_.dropout_probability, model_.flying_probability,
        model_.noise_floor, model_.margin_left, model_.margin_right, model_.margin_top,
        model_.margin_bottom);
      return;
    }
    cloud.resize (static_cast<std::size_t> (width_) * height_);
    cloud.width = width_;
    cloud.height = height_;
    cloud.is_dense = false;
    if (model_.type == DepthSensorType::Ideal)
      scanIdeal (cloud);
    else
      scanSensor (cloud);
  }

  void
  OrganizedScanSimulator::scanIdeal (pcl::PointCloud<pcl::PointXYZ>& cloud) const
  {
    std::mt19937 random (seed_);
    std::normal_distribution<float> gauss (0.0f, 1.0f);
    const float nan = std::numeric_limits<float>::quiet_NaN ();
    const double cx = 0.5 * (width_ - 1.0), cy = 0.5 * (height_ - 1.0);
    for (std::uint32_t v = 0; v < height_; ++v)
      for (std::uint32_t u = 0; u < width_; ++u)
      {
        const Eigen::Vector3f direction (static_cast<float> ((u - cx) / focal_),
                                         static_cast<float> ((v - cy) / focal_), 1.0f);
        const float t = castRay (Eigen::Vector3f::Zero (),
                                 levelDirection (direction, scene_.camera_pitch_deg), scene_)
                          .t;
        const float noise = gauss (random); // drawn for every pixel: the same seed, same noise
        pcl::PointXYZ& p = cloud (u, v);
        if (!(t <= static_cast<float> (model_.max_depth)))
        {
          p.x = p.y = p.z = nan;
          continue;
        }
        const float z = t + static_cast<float> (noise_coefficient_) * t * t * noise;
        p.getVector3fMap () = direction * z;
      }
  }

  float
  OrganizedScanSimulator::measure (float z, std::uint64_t pixel) const
  {
    const double noise = sim_detail::hashedNormal (streamKey (seed_, pixel, kNoise));
    double measured = z;
    if (model_.type == DepthSensorType::StructuredLight)
    {
      const double fb = model_.disparity_focal * model_.baseline;
      double disparity = fb / z + model_.disparity_noise * noise;
      // The floor is a depth noise, given to the disparity (its own stream, so that the other
      // effects' draws stay those of a model without it) so that depths stay on the levels.
      if (model_.noise_floor > 0.0)
        disparity += model_.noise_floor * fb / (static_cast<double> (z) * z) *
                     sim_detail::hashedNormal (
                       sim_detail::splitMix64 (streamKey (seed_, pixel, kNoise) ^ kFloorSalt));
      if (model_.disparity_step > 0.0)
        disparity = std::round (disparity / model_.disparity_step) * model_.disparity_step;
      if (!(disparity > 0.0))
        return (std::numeric_limits<float>::quiet_NaN ());
      measured = fb / disparity;
    }
    else
      measured = z + (model_.noise_constant + model_.noise_linear * z) * noise;
    if (model_.depth_resolution > 0.0)
      measured = std::round (measured / model_.depth_resolution) * model_.depth_resolution;
    if (!(measured >= model_.min_depth && measured <= model_.max_depth))
      return (std::numeric_limits<float>::quiet_NaN ());
    return (static_cast<float> (measured));
  }

  void
  OrganizedScanSimulator::scanSensor (pcl::PointCloud<pcl::PointXYZ>& cloud) const
  {
    const std::size_t w = width_, h = height_;
    const double cx = 0.5 * (width_ - 1.0), cy = 0.5 * (height_ - 1.0);
    const auto cameraDirection = [&] (std::size_t u, std::size_t v)
    {
      return (Eigen::Vector3f (static_cast<float> ((u - cx) / focal_),
                               static_cast<float> ((v - cy) / focal_), 1.0f));
    };
    const Eigen::Vector3f projector (-static_cast<float> (model_.baseline), 0.0f, 0.0f);
    const bool shadow = model_.type == DepthSensorType::StructuredLight && model_.projector_shadow;
    std::vector<Hit> hits (w * h);
    for (std::size_t v = 0; v < h; ++v)
      for (std::size_t u = 0; u < w; ++u)
      {
        const Eigen::Vector3f ray =
          levelDirection (cameraDirection (u, v), scene_.camera_pitch_deg);
        Hit& hit = hits[v * w + u];
        hit = castRay (Eigen::Vector3f::Zero (), ray, scene_);
        // The pitch turns about x, so the projector on the x axis is where it is in the scene.
        if (shadow && std::isfinite (hit.t) &&
            castRay (projector, hit.t * ray - projector, scene_).t < 1.0f - 1e-3f)
          hit.albedo = -1.0f; // unlit: no return, but the depth stays for the flying pixels
      }
    const float nan = std::numeric_limits<float>::quiet_NaN ();
    const double min_cos = std::cos (model_.max_incidence_deg * M_PI / 180.0);
    const auto u0 = static_cast<std::size_t> (std::ceil (model_.margin_left * w));
    const auto u1 = w - static_cast<std::size_t> (std::ceil (model_.margin_right * w));
    const auto v0 = static_cast<std::size_t> (std::ceil (model_.margin_top * h));
    const auto v1 = h - static_cast<std::size_t> (std::ceil (model_.margin_bottom * h));
    for (std::size_t v = 0; v < h; ++v)
      for (std::size_t u = 0; u < w; ++u)
      {
        const std::size_t pixel = v * w + u;
        const Hit& hit = hits[pixel];
        pcl::PointXYZ& p = cloud (static_cast<int> (u), static_cast<int> (v));
        p.x = p.y = p.z = nan;
        if (u < u0 || u >= u1 || v < v0 || v >= v1 || !std::isfinite (hit.t) ||
            hit.cos_incidence < min_cos || hit.albedo < model_.min_albedo || hit.albedo < 0.0f ||
            hashedUniform (streamKey (seed_, pixel, kDropout)) < model_.dropout_probability)
          continue;
        // Flying pixel: mixed with the 4-neighbour across the largest depth jump.
        float z = hit.t, jump = 0.0f;
        const std::size_t neighbours[4] = {u > 0 ? pixel - 1 : pixel, u + 1 < w ? pixel + 1 : pixel,
                                           v > 0 ? pixel - w : pixel,
                                           v + 1 < h ? pixel + w : pixel};
        for (const std::size_t n : neighbours)
        {
          const float dz = hits[n].t - hit.t;
          if (std::isfinite (dz) && std::abs (dz) > model_.flying_jump * hit.t &&
              std::abs (dz) > std::abs (jump))
            jump = dz;
        }
        if (jump != 0.0f &&
            hashedUniform (streamKey (seed_, pixel, kFlyingDraw)) < model_.flying_probability)
          z += static_cast<float> (hashedUniform (streamKey (seed_, pixel, kFlyingMix))) * jump;
        const float measured = measure (z, pixel);
        if (std::isfinite (measured))
          p.getVector3fMap () = cameraDirection (u, v) * measured;
      }
  }
} // namespace pcl_frontier
