/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file scene_generator.h
 *  \brief SceneGenerator: seeded cluttered indoor scenes for OrganizedScanSimulator, in families
 *  distinct enough to leave one out (part of the pcl_frontier::sim library).
 */
#pragma once

#include <pcl_frontier/sim/organized_scan_simulator.h>

#include <cstdint>
#include <string>
#include <vector>

namespace pcl_frontier
{
  /** \brief The scene families of SceneGenerator. Every scene is level (x right, y down, z
    * forward, metres) with the camera at the origin, 0.9 to 1.4 m above the floor, pitched down
    * by a family's range of angles (OrganizedScene::camera_pitch_deg). */
  enum class SceneFamily
  {
    /** OrganizedScanSimulator::tableScene: a floor, a back wall ending inside the view, a table
      * with boxes on it, one box on the floor (all boxes, albedo 0.5). */
    Table,
    /** A room (floor, side and back walls, ceiling) with a table on thin legs carrying boxes,
      * mugs and bottles, one or two chairs and a cabinet: like the development Kinect frames. */
    Room,
    /** An office: two or three desks with dark monitors, chairs, a shelf, a waste bin. */
    Office,
    /** Two to four people (legs, torso and head as cylinders, some in dark clothes) standing in
      * a room, with a table. */
    People,
    /** A close table top 0.35 to 0.55 m below the camera, 0.3 to 1.5 m ahead, crowded with
      * boxes and cylinders, seen 30 to 45 degrees down (the development frames' view, a stereo
      * rig's table top). */
    TableTop,
    /** A store room: shelving units on thin posts with boxes on the boards, crates on the floor. */
    Shelves,
    /** A corridor whose end is beyond the range, with door openings, a bench and a person. */
    Corridor
  };

  /** \brief Lower-case name of a family: table, room, office, people, tabletop, shelves,
    * corridor. */
  std::string
  sceneFamilyName (SceneFamily family);

  /** \brief Parse a lower-case family name; false when it names no family. */
  bool
  parseSceneFamily (const std::string& name, SceneFamily& family);

  /** \brief All families, Table first. */
  std::vector<SceneFamily>
  allSceneFamilies ();

  /** \brief SceneGenerator builds a random scene of a SceneFamily: walls, floor, furniture
    * (boxes, table tops on thin legs), people-sized cylinders and objects on table tops, each
    * surface with an albedo (walls 0.5 to 0.9, furniture 0.15 to 0.8, dark objects such as
    * monitors and clothes 0.02 to 0.07, below a Kinect's DepthSensorModel::min_albedo). The
    * same family and seed give the same scene.
    * \ingroup sim
    * \beyondmethod{the project's own}
    */
  class SceneGenerator
  {
    public:
      /** \brief Set the random seed (default 1). */
      inline void
      setSeed (std::uint32_t seed)
      {
        seed_ = seed;
      }

      /** \brief Get the random seed. */
      inline std::uint32_t
      getSeed () const
      {
        return (seed_);
      }

      /** \brief The scene of \a family for the current seed. */
      OrganizedScene
      generate (SceneFamily family) const;

    private:
      std::uint32_t seed_ = 1;
  };

  /** \brief Simulate the organized scan named by \a spec at 640 x 480 pixels, focal 525 px:
    * "sim:SEED" (OrganizedScanSimulator::tableScene with the Ideal model, as before sensor
    * models existed) or "sim:FAMILY:SEED[:SENSOR]" (SceneGenerator's family, SENSOR one of
    * ideal, kinect, tof, default kinect). False with a PCL_ERROR naming the spec when it is
    * malformed. */
  bool
  simulateScanSpec (const std::string& spec, pcl::PointCloud<pcl::PointXYZ>& cloud);
} // namespace pcl_frontier
