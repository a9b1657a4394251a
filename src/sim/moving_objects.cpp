/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/sim/moving_objects.h>

#include <cmath>
#include <limits>

namespace pcl_frontier
{
  namespace
  {
    /** The smallest of \a s that lies in (0, best): keep it in \a best. */
    inline void
    keepNearest (float s, float& best)
    {
      if (s > 0.0f && s < best)
        best = s;
    }

    /** The first hit of the ray with the vertical cylinder of \a person based at \a base
      * (side and both caps), within (0, best); kept in \a best. */
    void
    intersectCylinder (const WalkingPerson& person, const Eigen::Vector3f& base,
                       const Eigen::Vector3f& origin, const Eigen::Vector3f& direction, float& best)
    {
      const float r = person.radius, bottom = base.z (), top = base.z () + person.height;
      const float ox = origin.x () - base.x (), oy = origin.y () - base.y ();
      const float dx = direction.x (), dy = direction.y (), dz = direction.z ();
      const float a = dx * dx + dy * dy;
      if (a > 0.0f)
      {
        const float b = ox * dx + oy * dy, c = ox * ox + oy * oy - r * r;
        const float disc = b * b - a * c;
        if (disc >= 0.0f)
        {
          const float root = std::sqrt (disc);
          for (const float s : {(-b - root) / a, (-b + root) / a})
          {
            const float z = origin.z () + s * dz;
            if (z >= bottom && z <= top)
              keepNearest (s, best);
          }
        }
      }
      if (dz == 0.0f)
        return;
      for (const float cap : {bottom, top})
      {
        const float s = (cap - origin.z ()) / dz;
        const float x = ox + s * dx, y = oy + s * dy;
        if (x * x + y * y <= r * r)
          keepNearest (s, best);
      }
    }

    /** The hit of the ray with the panel of \a door, within (0, best); kept in \a best. */
    void
    intersectPanel (const Door& door, const Eigen::Vector3f& origin,
                    const Eigen::Vector3f& direction, float& best)
    {
      const float facing = door.normal.dot (direction);
      if (std::abs (facing) < 1e-9f)
        return;
      const float s = door.normal.dot (door.centre - origin) / facing;
      if (!(s > 0.0f && s < best))
        return;
      const Eigen::Vector3f offset = origin + s * direction - door.centre;
      if (std::abs (door.across ().dot (offset)) <= 0.5f * door.width &&
          std::abs (offset.z ()) <= 0.5f * door.height)
        best = s;
    }
  } // namespace

  float
  WalkingPerson::pathLength () const
  {
    float length = 0.0f;
    for (std::size_t k = 1; k < path.size (); ++k)
      length += (path[k] - path[k - 1]).norm ();
    return (length);
  }

  Eigen::Vector3f
  WalkingPerson::position (double t) const
  {
    if (path.empty ())
      return (Eigen::Vector3f::Zero ());
    const double length = pathLength ();
    if (!(length > 0.0))
      return (path.front ());
    double s = std::fmod (start_offset + speed * t, 2.0 * length);
    if (s < 0.0)
      s += 2.0 * length;
    if (s > length)
      s = 2.0 * length - s;
    for (std::size_t k = 1; k < path.size (); ++k)
    {
      const double segment = (path[k] - path[k - 1]).norm ();
      if (s <= segment && segment > 0.0)
        return (path[k - 1] + static_cast<float> (s / segment) * (path[k] - path[k - 1]));
      s -= segment;
    }
    return (path.back ());
  }

  Eigen::Vector3f
  Door::across () const
  {
    return (Eigen::Vector3f::UnitZ ().cross (normal).normalized ());
  }

  bool
  MovingObjects::intersect (const Eigen::Vector3f& origin, const Eigen::Vector3f& direction,
                            float max_distance, double t, float& distance) const
  {
    float best = std::nextafter (max_distance, std::numeric_limits<float>::infinity ());
    const float limit = best;
    for (const WalkingPerson& person : people)
      intersectCylinder (person, person.position (t), origin, direction, best);
    for (const Door& door : doors)
      if (door.closed (t))
        intersectPanel (door, origin, direction, best);
    if (!(best < limit))
      return (false);
    distance = best;
    return (true);
  }

  bool
  MovingObjects::covers (const Eigen::Vector3f& point, double t, float margin) const
  {
    for (const WalkingPerson& person : people)
    {
      const Eigen::Vector3f base = person.position (t);
      const float reach = person.radius + margin;
      if ((point - base).head<2> ().squaredNorm () <= reach * reach &&
          point.z () >= base.z () - margin && point.z () <= base.z () + person.height + margin)
        return (true);
    }
    for (const Door& door : doors)
    {
      if (!door.closed (t))
        continue;
      const Eigen::Vector3f offset = point - door.centre;
      if (std::abs (door.normal.dot (offset)) <= margin &&
          std::abs (door.across ().dot (offset)) <= 0.5f * door.width + margin &&
          std::abs (offset.z ()) <= 0.5f * door.height + margin)
        return (true);
    }
    return (false);
  }
} // namespace pcl_frontier
