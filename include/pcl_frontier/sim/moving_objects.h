/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file moving_objects.h
 *  \brief MovingObjects: walking people (vertical cylinders) and doors (panels that open at a
 *  set time) that the lidar sees beside a World's static mesh (part of the pcl_frontier::sim
 *  library).
 */
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace pcl_frontier
{
  /** \brief A person: a vertical cylinder standing on the floor that walks back and forth along
    * a polyline at a constant speed. At time 0 it stands at the point \a start_offset metres
    * along the there-and-back walk (path start, to path end, back to the start). */
  struct WalkingPerson
  {
      /** \brief The walk, floor points in metres (the cylinder's base centre); one point: the
        * person stands still. */
      std::vector<Eigen::Vector3f> path;
      /** \brief Cylinder radius, in metres (default 0.25). */
      float radius = 0.25f;
      /** \brief Cylinder height above its base, in metres (default 1.75). */
      float height = 1.75f;
      /** \brief Walking speed, in metres per second (default 1.4). */
      float speed = 1.4f;
      /** \brief Where the walk stands at time 0, in metres along it (default 0). */
      float start_offset = 0.0f;

      /** \brief Length of the path, in metres. */
      float
      pathLength () const;

      /** \brief The base centre at time \a t (seconds). */
      Eigen::Vector3f
      position (double t) const;
  };

  /** \brief A door: a vertical rectangular panel, closed (seen by the lidar) before open_time and
    * gone from open_time on. */
  struct Door
  {
      /** \brief Centre of the panel, in metres. */
      Eigen::Vector3f centre = Eigen::Vector3f::Zero ();
      /** \brief Unit normal of the panel, horizontal (the passage's direction). */
      Eigen::Vector3f normal = Eigen::Vector3f::UnitX ();
      /** \brief Panel width (horizontal, across the passage), in metres (default 4). */
      float width = 4.0f;
      /** \brief Panel height, in metres (default 3). */
      float height = 3.0f;
      /** \brief Time from which the door is open, in seconds (default 0: always open). */
      double open_time = 0.0;

      /** \brief True when the door is closed at time \a t (seconds): t < open_time. */
      inline bool
      closed (double t) const
      {
        return (t < open_time);
      }

      /** \brief The panel's horizontal axis, across the passage: z x normal, unit. */
      Eigen::Vector3f
      across () const;
  };

  /** \brief MovingObjects: the people and doors of a world, cast against by LidarSimulator at
    * each scan's time beside the static mesh (the nearest hit wins). Analytic ray tests: a
    * vertical cylinder (side and caps) per person, a rectangle per closed door.
    * \ingroup sim
    * \beyondmethod{the project's own}
    */
  class MovingObjects
  {
    public:
      /** \brief The walking people. */
      std::vector<WalkingPerson> people;
      /** \brief The doors. */
      std::vector<Door> doors;

      /** \brief True when there are neither people nor doors. */
      inline bool
      empty () const
      {
        return (people.empty () && doors.empty ());
      }

      /** \brief The first hit of origin + s * direction (direction unit) with 0 < s <= \a
        * max_distance on a person or closed door at time \a t (seconds); false on a miss. */
      bool
      intersect (const Eigen::Vector3f& origin, const Eigen::Vector3f& direction,
                 float max_distance, double t, float& distance) const;

      /** \brief True when \a point lies within \a margin metres of a person's cylinder or of a
        * closed door's panel at time \a t (seconds). */
      bool
      covers (const Eigen::Vector3f& point, double t, float margin) const;
  };
} // namespace pcl_frontier
