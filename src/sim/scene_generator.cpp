/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/sim/scene_generator.h>
#include <pcl_frontier/common/parse.h>

#include "sim/sim_random.h"

#include <pcl/console/print.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>

namespace pcl_frontier
{
  namespace
  {
    /** Builds a scene from furniture-sized parts, drawing sizes and albedos from one stream. */
    class SceneBuilder
    {
      public:
        explicit SceneBuilder (std::uint32_t seed) : random_ (seed)
        {
        }

        double
        uniform (double a, double b)
        {
          return (random_.uniform (a, b));
        }

        bool
        chance (double p)
        {
          return (random_.uniform () < p);
        }

        /** An albedo: dark (0.02 to 0.07) with probability \a dark, else in [low, high]. */
        float
        albedo (double low, double high, double dark = 0.0)
        {
          return (static_cast<float> (chance (dark) ? uniform (0.02, 0.07) : uniform (low, high)));
        }

        void
        box (double x0, double y0, double z0, double x1, double y1, double z1, float albedo)
        {
          SceneBox b;
          b.min_pt = Eigen::Vector3f (static_cast<float> (std::min (x0, x1)),
                                      static_cast<float> (std::min (y0, y1)),
                                      static_cast<float> (std::min (z0, z1)));
          b.max_pt = Eigen::Vector3f (static_cast<float> (std::max (x0, x1)),
                                      static_cast<float> (std::max (y0, y1)),
                                      static_cast<float> (std::max (z0, z1)));
          b.albedo = albedo;
          scene_.boxes.push_back (b);
        }

        void
        cylinder (double x, double z, double radius, double y_top, double y_bottom, float albedo)
        {
          SceneCylinder c;
          c.x = static_cast<float> (x);
          c.z = static_cast<float> (z);
          c.radius = static_cast<float> (radius);
          c.y_min = static_cast<float> (std::min (y_top, y_bottom));
          c.y_max = static_cast<float> (std::max (y_top, y_bottom));
          c.albedo = albedo;
          scene_.cylinders.push_back (c);
        }

        /** Floor at y = floor_y, walls at x = +-width / 2 and z = depth, ceiling 2.4-2.8 m up. */
        void
        room (double width, double depth, double floor_y)
        {
          const double ceiling = floor_y - uniform (2.4, 2.8), x = 0.5 * width;
          box (-x, floor_y, 0.0, x, floor_y + 0.05, depth, albedo (0.25, 0.6));
          box (-x, ceiling, depth, x, floor_y, depth + 0.1, albedo (0.5, 0.9));
          const float side = albedo (0.5, 0.9);
          box (-x - 0.1, ceiling, 0.0, -x, floor_y, depth, side);
          box (x, ceiling, 0.0, x + 0.1, floor_y, depth, side);
          box (-x, ceiling - 0.05, 0.0, x, ceiling, depth, albedo (0.6, 0.9));
        }

        /** Objects on a table top: boxes, mugs and bottles. */
        void
        objects (double x0, double z0, double w, double d, double top_y, int count)
        {
          for (int o = 0; o < count; ++o)
          {
            const double kind = uniform (0.0, 1.0);
            const float a = albedo (0.15, 0.85, 0.15);
            if (kind < 0.45)
            {
              const double bw = uniform (0.06, 0.3), bd = uniform (0.06, 0.3);
              const double x = uniform (x0, x0 + w - bw), z = uniform (z0, z0 + d - bd);
              box (x, top_y - uniform (0.04, 0.3), z, x + bw, top_y, z + bd, a);
            }
            else
            {
              const bool bottle = kind > 0.75;
              const double r = bottle ? uniform (0.03, 0.045) : uniform (0.035, 0.06);
              const double h = bottle ? uniform (0.2, 0.32) : uniform (0.08, 0.14);
              cylinder (uniform (x0 + r, x0 + w - r), uniform (z0 + r, z0 + d - r), r, top_y - h,
                        top_y, a);
            }
          }
        }

        /** A table top 3 cm thick on four thin legs, with \a count objects on it. */
        void
        table (double x0, double z0, double w, double d, double top_y, double floor_y, int count)
        {
          const float a = albedo (0.2, 0.8);
          box (x0, top_y, z0, x0 + w, top_y + 0.03, z0 + d, a);
          const double leg = uniform (0.025, 0.05);
          for (const double lx : {x0 + 0.03, x0 + w - 0.03 - leg})
            for (const double lz : {z0 + 0.03, z0 + d - 0.03 - leg})
              box (lx, top_y + 0.03, lz, lx + leg, floor_y, lz + leg, a);
          objects (x0, z0, w, d, top_y, count);
        }

        /** A chair: seat on four thin legs and a backrest on the far side. */
        void
        chair (double x, double z, double floor_y)
        {
          const float a = albedo (0.15, 0.7, 0.2);
          const double s = 0.45, seat_y = floor_y - 0.45;
          box (x, seat_y, z, x + s, seat_y + 0.04, z + s, a);
          for (const double lx : {x + 0.02, x + s - 0.05})
            for (const double lz : {z + 0.02, z + s - 0.05})
              box (lx, seat_y + 0.04, lz, lx + 0.03, floor_y, lz + 0.03, a);
          box (x, seat_y - 0.45, z + s - 0.03, x + s, seat_y, z + s, a);
        }

        /** A standing person of \a height: two legs, torso, neck and head as cylinders. */
        void
        person (double x, double z, double floor_y, double height)
        {
          const float clothes = albedo (0.25, 0.7, 0.35), trousers = albedo (0.15, 0.6, 0.4);
          const float skin = albedo (0.3, 0.7);
          const double hip = floor_y - 0.47 * height, shoulder = floor_y - 0.82 * height;
          for (const double dx : {-0.09, 0.09})
            cylinder (x + dx, z, 0.07, hip, floor_y, trousers);
          cylinder (x, z, uniform (0.16, 0.22), shoulder, hip, clothes);
          cylinder (x, z, 0.05, floor_y - 0.87 * height, shoulder, skin);
          cylinder (x, z, 0.09, floor_y - height, floor_y - 0.87 * height, skin);
        }

        /** A shelving unit: four thin posts and boards every 0.35 to 0.45 m with boxes on them. */
        void
        shelf (double x0, double z0, double w, double d, double floor_y)
        {
          const float a = albedo (0.2, 0.8);
          const double height = uniform (1.4, 2.0), post = 0.03;
          for (const double px : {x0, x0 + w - post})
            for (const double pz : {z0, z0 + d - post})
              box (px, floor_y - height, pz, px + post, floor_y, pz + post, a);
          for (double y = floor_y - 0.1; y > floor_y - height; y -= uniform (0.35, 0.45))
          {
            box (x0, y - 0.02, z0, x0 + w, y, z0 + d, a);
            for (double x = x0 + 0.05; x < x0 + w - 0.15; x += uniform (0.1, 0.4))
            {
              const double bw = std::min (uniform (0.1, 0.35), x0 + w - 0.05 - x);
              box (x, y - 0.02 - uniform (0.1, 0.3), z0 + 0.02, x + bw, y - 0.02,
                   z0 + d - uniform (0.02, 0.15), albedo (0.15, 0.85, 0.15));
              x += bw;
            }
          }
        }

        /** The scene, seen from a camera pitched down by a random angle in [low, high] degrees. */
        OrganizedScene
        scene (double low, double high)
        {
          scene_.camera_pitch_deg = static_cast<float> (uniform (low, high));
          return (scene_);
        }

      private:
        sim_detail::Random random_;
        OrganizedScene scene_;
    };

    double
    cameraFloor (SceneBuilder& b)
    {
      return (b.uniform (0.9, 1.4));
    }

    void
    roomScene (SceneBuilder& b)
    {
      const double floor_y = cameraFloor (b), depth = b.uniform (2.5, 4.0);
      b.room (b.uniform (3.5, 5.0), depth, floor_y);
      const double tz = b.uniform (1.0, 1.8), tx = b.uniform (-0.7, 0.1), tw = b.uniform (0.8, 1.4);
      const double td = b.uniform (0.6, 0.9);
      b.table (tx, tz, tw, td, floor_y - b.uniform (0.7, 0.78), floor_y,
               3 + static_cast<int> (b.uniform (0.0, 4.0)));
      b.chair (tx + b.uniform (0.0, tw - 0.45), tz + td + 0.05, floor_y);
      if (b.chance (0.5))
        b.chair (tx - 0.55, tz + b.uniform (0.0, td - 0.45), floor_y);
      const double cx = b.uniform (1.0, 1.6), cz = b.uniform (1.5, depth - 0.6);
      b.box (cx, floor_y - b.uniform (0.6, 1.2), cz, cx + 0.6, floor_y, cz + b.uniform (0.4, 0.9),
             b.albedo (0.2, 0.8));
    }

    void
    officeScene (SceneBuilder& b)
    {
      const double floor_y = cameraFloor (b), depth = b.uniform (4.0, 5.5);
      const double width = b.uniform (4.0, 6.0);
      b.room (width, depth, floor_y);
      const int desks = 2 + static_cast<int> (b.uniform (0.0, 2.0));
      for (int k = 0; k < desks; ++k)
      {
        const double w = b.uniform (1.2, 1.6), d = b.uniform (0.6, 0.8);
        const double x = -0.5 * width + 0.2 + k * (width - 0.4) / desks;
        const double z = b.uniform (1.5, depth - d - 0.3), top_y = floor_y - 0.74;
        b.table (x, z, w, d, top_y, floor_y, 1 + static_cast<int> (b.uniform (0.0, 3.0)));
        const double mx = x + b.uniform (0.1, w - 0.6);
        b.box (mx, top_y - 0.45, z + d - 0.15, mx + 0.55, top_y - 0.12, z + d - 0.1,
               b.albedo (0.02, 0.07));
        b.cylinder (mx + 0.27, z + d - 0.12, 0.03, top_y - 0.12, top_y, b.albedo (0.1, 0.4));
        b.chair (x + b.uniform (0.1, w - 0.55), z - 0.5, floor_y);
      }
      b.shelf (-0.5 * width + 0.05, depth - 0.45, b.uniform (0.8, 1.5), 0.4, floor_y);
      b.cylinder (b.uniform (-1.0, 1.0), b.uniform (1.2, 2.0), 0.15, floor_y - 0.35, floor_y,
                  b.albedo (0.1, 0.8, 0.3));
    }

    void
    peopleScene (SceneBuilder& b)
    {
      const double floor_y = cameraFloor (b), depth = b.uniform (4.0, 5.5);
      b.room (b.uniform (4.0, 6.0), depth, floor_y);
      const int people = 2 + static_cast<int> (b.uniform (0.0, 3.0));
      for (int k = 0; k < people; ++k)
        b.person (b.uniform (-1.5, 1.5), b.uniform (1.4, depth - 0.5), floor_y,
                  b.uniform (1.5, 1.95));
      const double tx = b.uniform (0.5, 1.2), tz = b.uniform (2.0, 3.0);
      b.table (tx, tz, 0.9, 0.7, floor_y - 0.74, floor_y,
               2 + static_cast<int> (b.uniform (0.0, 3.0)));
    }

    void
    tableTopScene (SceneBuilder& b)
    {
      const double floor_y = b.uniform (1.1, 1.4), top_y = b.uniform (0.35, 0.55);
      const double wall = b.uniform (1.6, 2.6), z0 = b.uniform (0.3, 0.5);
      b.box (-3.0, floor_y, 0.0, 3.0, floor_y + 0.05, wall, b.albedo (0.25, 0.6));
      b.box (-3.0, floor_y - 2.6, wall, 3.0, floor_y, wall + 0.1, b.albedo (0.5, 0.9));
      const double w = b.uniform (1.2, 1.8), d = b.uniform (0.7, 1.0);
      b.table (-0.5 * w + b.uniform (-0.2, 0.2), z0, w, d, top_y, floor_y,
               6 + static_cast<int> (b.uniform (0.0, 7.0)));
    }

    void
    shelvesScene (SceneBuilder& b)
    {
      const double floor_y = cameraFloor (b), depth = b.uniform (3.5, 5.0);
      const double width = b.uniform (3.5, 5.0);
      b.room (width, depth, floor_y);
      double x = -0.5 * width + 0.05;
      while (x < 0.5 * width - 0.9)
      {
        const double w = b.uniform (0.8, 1.4);
        b.shelf (x, depth - 0.5, std::min (w, 0.5 * width - 0.05 - x), 0.45, floor_y);
        x += w + b.uniform (0.1, 0.5);
      }
      b.shelf (-0.5 * width + 0.05, b.uniform (1.2, 2.0), 0.4, b.uniform (0.8, 1.2), floor_y);
      const int crates = 2 + static_cast<int> (b.uniform (0.0, 3.0));
      for (int k = 0; k < crates; ++k)
      {
        const double cx = b.uniform (-1.0, 1.2), cz = b.uniform (1.3, depth - 1.2);
        const double s = b.uniform (0.3, 0.6);
        b.box (cx, floor_y - b.uniform (0.25, 0.6), cz, cx + s, floor_y, cz + s,
               b.albedo (0.2, 0.8, 0.1));
      }
    }

    void
    corridorScene (SceneBuilder& b)
    {
      const double floor_y = cameraFloor (b), half = 0.5 * b.uniform (1.6, 2.4);
      const double ceiling = floor_y - b.uniform (2.4, 2.8), length = 10.0;
      const float wall = b.albedo (0.5, 0.9);
      b.box (-half, floor_y, 0.0, half, floor_y + 0.05, length, b.albedo (0.25, 0.6));
      b.box (-half, ceiling - 0.05, 0.0, half, ceiling, length, b.albedo (0.6, 0.9));
      // Side walls in segments with door openings onto a room 1 m deeper.
      for (const double side : {-1.0, 1.0})
      {
        double z = 0.0;
        while (z < length)
        {
          const double segment = b.uniform (1.5, 3.5);
          b.box (side * half, ceiling, z, side * (half + 0.1), floor_y, z + segment, wall);
          z += segment;
          if (z >= length)
            break;
          const double door = b.uniform (0.8, 1.0);
          b.box (side * (half + 1.5), ceiling, z - 0.5, side * (half + 1.6), floor_y,
                 z + door + 0.5, b.albedo (0.5, 0.9));
          b.box (side * half, floor_y - 2.05, z, side * (half + 0.1), ceiling, z + door, wall);
          z += door;
        }
      }
      b.box (-half + 0.02, floor_y - 0.45, b.uniform (1.5, 3.0), -half + 0.42, floor_y - 0.4,
             b.uniform (3.5, 4.5), b.albedo (0.2, 0.7));
      b.person (b.uniform (-0.3 * half, 0.3 * half), b.uniform (2.0, 4.0), floor_y,
                b.uniform (1.55, 1.9));
    }
  } // namespace

  namespace
  {
    constexpr parse::EnumName<SceneFamily> kSceneFamilyNames[] = {
      {SceneFamily::Table, "table"},       {SceneFamily::Room, "room"},
      {SceneFamily::Office, "office"},     {SceneFamily::People, "people"},
      {SceneFamily::TableTop, "tabletop"}, {SceneFamily::Shelves, "shelves"},
      {SceneFamily::Corridor, "corridor"}};
  } // namespace

  std::string
  sceneFamilyName (SceneFamily family)
  {
    return (parse::enumName (kSceneFamilyNames, family, "table"));
  }

  std::vector<SceneFamily>
  allSceneFamilies ()
  {
    return (std::vector<SceneFamily>{SceneFamily::Table, SceneFamily::Room, SceneFamily::Office,
                                     SceneFamily::People, SceneFamily::TableTop,
                                     SceneFamily::Shelves, SceneFamily::Corridor});
  }

  bool
  parseSceneFamily (const std::string& name, SceneFamily& family)
  {
    return (parse::enumFromName (kSceneFamilyNames, name, family));
  }

  OrganizedScene
  SceneGenerator::generate (SceneFamily family) const
  {
    if (family == SceneFamily::Table)
    {
      OrganizedScene scene;
      scene.boxes = OrganizedScanSimulator::tableScene (seed_);
      return (scene);
    }
    SceneBuilder builder (seed_);
    switch (family)
    {
      case SceneFamily::Office:
        officeScene (builder);
        return (builder.scene (5.0, 15.0));
      case SceneFamily::People:
        peopleScene (builder);
        return (builder.scene (0.0, 10.0));
      case SceneFamily::TableTop:
        tableTopScene (builder);
        return (builder.scene (30.0, 45.0));
      case SceneFamily::Shelves:
        shelvesScene (builder);
        return (builder.scene (0.0, 10.0));
      case SceneFamily::Corridor:
        corridorScene (builder);
        return (builder.scene (0.0, 5.0));
      default:
        roomScene (builder);
        return (builder.scene (10.0, 25.0));
    }
  }

  bool
  simulateScanSpec (const std::string& spec, pcl::PointCloud<pcl::PointXYZ>& cloud)
  {
    cloud.clear ();
    std::vector<std::string> parts;
    std::stringstream stream (spec);
    for (std::string part; std::getline (stream, part, ':');)
      parts.push_back (part);
    const auto parseSeed = [] (const std::string& text, std::uint32_t& seed)
    {
      char* end = nullptr;
      const unsigned long value = std::strtoul (text.c_str (), &end, 10);
      seed = static_cast<std::uint32_t> (value);
      return (!text.empty () && *end == '\0' && text[0] != '-' && value <= 0xFFFFFFFFul);
    };
    OrganizedScanSimulator simulator;
    simulator.setImageSize (640, 480);
    simulator.setFocalLength (525.0);
    std::uint32_t seed = 0;
    SceneFamily family = SceneFamily::Table;
    DepthSensorModel model = DepthSensorModel::kinect ();
    if (parts.size () == 2 && parts[0] == "sim" && parseSeed (parts[1], seed))
      simulator.setScene (OrganizedScanSimulator::tableScene (seed));
    else if ((parts.size () == 3 || parts.size () == 4) && parts[0] == "sim" &&
             parseSceneFamily (parts[1], family) && parseSeed (parts[2], seed) &&
             (parts.size () == 3 || parseDepthSensor (parts[3], model)))
    {
      SceneGenerator generator;
      generator.setSeed (seed);
      simulator.setScene (generator.generate (family));
      simulator.setSensorModel (model);
    }
    else
    {
      PCL_ERROR ("[pcl_frontier::simulateScanSpec] Invalid simulated scan '%s' (use sim:SEED or "
                 "sim:FAMILY:SEED[:SENSOR]).\n",
                 spec.c_str ());
      return (false);
    }
    simulator.setSeed (seed);
    simulator.scan (cloud);
    return (true);
  }
} // namespace pcl_frontier
