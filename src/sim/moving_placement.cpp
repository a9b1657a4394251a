/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/sim/moving_placement.h>
#include <pcl_frontier/sim/trajectory.h>
#include <pcl_frontier/sim/triangle_bvh.h>

#include <pcl/console/print.h>

#include <cmath>

namespace pcl_frontier
{
  namespace
  {
    /** Spacing of the route's samples, in metres. */
    constexpr double kRouteStep = 0.1;
    /** How far a ray looks for the floor, ceiling or walls, in metres. */
    constexpr float kLook = 30.0f;
    /** The door's overlap with the passage's walls, floor and ceiling, in metres. */
    constexpr float kDoorOverlap = 0.3f;

    /** Distance along \a direction from \a from to the mesh; kLook on a miss. */
    float
    reach (const TriangleBvh& bvh, const Eigen::Vector3f& from, const Eigen::Vector3f& direction)
    {
      float distance = kLook;
      return (bvh.intersect (from, direction, kLook, distance) ? distance : kLook);
    }

    /** The route's sample nearest to \a distance metres along it; false beyond its end. */
    bool
    routeSample (const PoseVector& route, double distance, std::size_t& index)
    {
      index = static_cast<std::size_t> (std::lround (distance / kRouteStep));
      return (distance >= 0.0 && index < route.size ());
    }
  } // namespace

  bool
  placeMovingObjects (World& world, const MovingPlacement& placement)
  {
    if (placement.people == 0 && !placement.door)
      return (true);
    pcl::console::VERBOSITY_LEVEL level = pcl::console::getVerbosityLevel ();
    pcl::console::setVerbosityLevel (pcl::console::L_ALWAYS);
    const PoseVector route = centreLineTrajectory (world.centre_line, kRouteStep);
    pcl::console::setVerbosityLevel (level);
    if (route.size () < 2)
    {
      PCL_ERROR ("[pcl_frontier::placeMovingObjects] The world has no main route to place people "
                 "and doors on.\n");
      return (false);
    }
    TriangleBvh bvh;
    bvh.build (world);
    const Eigen::Vector3f down = -Eigen::Vector3f::UnitZ ();
    for (unsigned int k = 0; k < placement.people; ++k)
    {
      const double begin = placement.people_start + k * placement.people_spacing;
      std::size_t first = 0, last = 0;
      if (!routeSample (route, begin, first))
      {
        PCL_ERROR ("[pcl_frontier::placeMovingObjects] Person %u's stretch begins %g m along a "
                   "route of %g m.\n",
                   k, begin, kRouteStep * static_cast<double> (route.size () - 1));
        return (false);
      }
      if (!routeSample (route, begin + placement.people_stretch, last))
        last = route.size () - 1;
      WalkingPerson person = placement.person;
      person.path.clear ();
      for (std::size_t i = first; i <= last; ++i)
      {
        const Eigen::Vector3f above = route[i].translation ();
        const float drop = reach (bvh, above, down);
        if (!(drop < kLook))
        {
          PCL_ERROR ("[pcl_frontier::placeMovingObjects] No floor under the route at (%g, %g, "
                     "%g).\n",
                     above.x (), above.y (), above.z ());
          return (false);
        }
        person.path.push_back (above + drop * down);
      }
      world.moving.people.push_back (person);
    }
    if (!placement.door)
      return (true);
    std::size_t at = 0;
    if (!routeSample (route, placement.door_distance, at))
    {
      PCL_ERROR ("[pcl_frontier::placeMovingObjects] The door lies %g m along a route of %g m.\n",
                 placement.door_distance, kRouteStep * static_cast<double> (route.size () - 1));
      return (false);
    }
    const Eigen::Vector3f centre = route[at].translation ();
    Eigen::Vector3f along = route[at].linear () * Eigen::Vector3f::UnitX ();
    along.z () = 0.0f;
    Door door;
    door.normal = along.normalized (); // into the passage it closes, away from the start
    const Eigen::Vector3f side = door.across ();
    const float left = reach (bvh, centre, side), right = reach (bvh, centre, -side);
    const float up = reach (bvh, centre, Eigen::Vector3f::UnitZ ()),
                drop = reach (bvh, centre, down);
    door.width = left + right + 2.0f * kDoorOverlap;
    door.height = up + drop + 2.0f * kDoorOverlap;
    door.centre =
      centre + 0.5f * (left - right) * side + 0.5f * (up - drop) * Eigen::Vector3f::UnitZ ();
    door.open_time = placement.door_open_time;
    world.moving.doors.push_back (door);
    return (true);
  }
} // namespace pcl_frontier
