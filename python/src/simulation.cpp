/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file simulation.cpp
 *  \brief The submodule pcl_frontier.sim: a procedural world, its centre-line trajectory and the
 *  simulated lidar of pcl_frontier_sim, so that Python can feed a FrontierMap with scans.
 */
#include "bindings.h"

#ifdef PCL_FRONTIER_PYTHON_SIM
#include "arrays.h"

#include <pcl_frontier/sim/lidar_simulator.h>
#include <pcl_frontier/sim/trajectory.h>
#include <pcl_frontier/sim/world_generator.h>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

namespace pcl_frontier_python
{
  namespace
  {
    /** A world, the poses along its centre line and a lidar that scans it. */
    struct Simulator
    {
        pcl_frontier::World world;
        pcl_frontier::PoseVector trajectory;
        pcl_frontier::LidarSimulator lidar;

        Simulator (const std::string& scenario, std::uint32_t seed, const std::string& lidar_name,
                   double noise, double step, int threads)
        {
          pcl_frontier::WorldType type;
          if (!pcl_frontier::parseWorldType (scenario, type))
            throw py::value_error ("scenario: unknown world '" + scenario +
                                   "' (tunnel, cave, urban, mine, labyrinth)");
          pcl_frontier::BeamPattern pattern;
          if (!pcl_frontier::BeamPattern::fromName (lidar_name, pattern))
            throw py::value_error ("lidar: unknown lidar '" + lidar_name + "' (os1-64, vlp-16)");
          pcl_frontier::WorldGenerator generator;
          generator.setSeed (seed);
          checkOrRaise (
            [&]
            {
              world = generator.generate (type);
              return (!world.empty ());
            },
            "WorldGenerator: no world generated");
          checkOrRaise (
            [&]
            {
              if (!(step > 0.0))
                return (false);
              trajectory = pcl_frontier::centreLineTrajectory (world.centre_line, step);
              return (!trajectory.empty ());
            },
            "step: " + std::to_string (step) + " m gives no trajectory (it must be positive)");
          lidar.setBeamPattern (pattern);
          lidar.setRangeNoiseStdDev (noise);
          lidar.setSeed (seed);
          lidar.setNumberOfThreads (toThreads (threads));
          checkOrRaise (
            [&]
            {
              return (lidar.checkParameters ());
            },
            "LidarSimulator: invalid parameters");
          py::gil_scoped_release release;
          lidar.setWorld (world);
        }

        std::vector<Eigen::Matrix4f>
        poses () const
        {
          std::vector<Eigen::Matrix4f> result;
          for (const auto& pose : trajectory)
            result.push_back (pose.matrix ());
          return (result);
        }

        py::array_t<float>
        scan (const py::handle& pose)
        {
          const Eigen::Affine3f sensor_pose = toPose (pose, "pose");
          pcl::PointCloud<pcl::PointXYZ> cloud;
          bool scanned = false;
          {
            py::gil_scoped_release release;
            scanned = lidar.scan (sensor_pose, cloud);
          }
          if (!scanned)
            throw py::value_error ("LidarSimulator: the scan failed");
          std::vector<float> xyz;
          xyz.reserve (3 * cloud.size ());
          for (const auto& p : cloud)
            if (std::isfinite (p.x))
              xyz.insert (xyz.end (), {p.x, p.y, p.z});
          const auto rows = static_cast<py::ssize_t> (xyz.size () / 3);
          return (toArray (std::move (xyz)).reshape ({rows, py::ssize_t (3)}));
        }
    };
  } // namespace

  void
  addSimulation (py::module_& m)
  {
    using namespace pybind11::literals;
    py::module_ sim = m.def_submodule (
      "sim", "The simulator of pcl_frontier_sim: procedural worlds and a simulated lidar.");
    py::class_<Simulator> (
      sim, "Simulator",
      "A procedural world (tunnel, cave, urban, mine, labyrinth), poses every step metres "
      "along its centre line and a simulated lidar (os1-64 or vlp-16).")
      .def (py::init<const std::string&, std::uint32_t, const std::string&, double, double, int> (),
            "scenario"_a = "tunnel", "seed"_a = 1, "lidar"_a = "os1-64", "noise"_a = 0.02,
            "step"_a = 1.5, "threads"_a = 0)
      .def_property_readonly ("poses", &Simulator::poses,
                              "The sensor poses along the centre line, 4x4 float32 matrices.")
      .def ("scan", &Simulator::scan,
            "One lidar scan at pose (4x4 or (position, quaternion (x, y, z, w))): the hit "
            "points in the sensor frame, (N, 3) float32.",
            "pose"_a);
  }
} // namespace pcl_frontier_python

#else

namespace pcl_frontier_python
{
  void
  addSimulation (pybind11::module_&)
  {
  }
} // namespace pcl_frontier_python

#endif
