/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file frontier_map.cpp
 *  \brief FrontierMap of the Python module: a PointCloudMap kept at MPD and its
 *  IncrementalFrontiers, fed with scans and poses as numpy arrays.
 */
#include "arrays.h"
#include "bindings.h"

#include <pcl_frontier/mapping/incremental_frontiers.h>
#include <pcl_frontier/mapping/point_cloud_map.h>

#include <memory>

namespace pcl_frontier_python
{
  namespace
  {
    using Point = pcl::PointXYZ;

    /** What one update() changed, as int64 index arrays. */
    struct Changes
    {
        py::array_t<std::int64_t> rescored;
        py::array_t<std::int64_t> became_frontier;
        py::array_t<std::int64_t> stopped_frontier;
    };

    /** The map and its frontiers; \a views counts the live arrays that view the map's points,
      * which an insert could move. */
    struct FrontierMap
    {
        pcl_frontier::PointCloudMap<Point> map;
        pcl_frontier::IncrementalFrontiers<Point> frontiers;
        std::shared_ptr<int> views = std::make_shared<int> (0);

        FrontierMap (double mpd, double radius, double threshold, const py::handle& filters,
                     int threads, double count_threshold, double plane_distance,
                     double projected_threshold)
        {
          const FilterOptions options{toFilterNames (filters), count_threshold, plane_distance,
                                      projected_threshold};
          const unsigned int nr_threads = toThreads (threads);
          configureDetector (*frontiers.getDetector (), mpd, radius, threshold, options,
                             nr_threads);
          checkOrRaise (
            [&]
            {
              map.setMinPointDistance (mpd);
              return (map.getMinPointDistance () == mpd);
            },
            "PointCloudMap: invalid minimal point distance");
          map.setNumberOfThreads (nr_threads);
          frontiers.setInputCloud (map.getCloud ());
        }

        py::array_t<std::int64_t>
        insert (const py::handle& scan, const py::handle& pose)
        {
          if (*views > 0)
            throw py::buffer_error (
              "FrontierMap.insert: " + std::to_string (*views) +
              " array(s) still view the map's points (FrontierMap.points), which inserting may "
              "move; delete them or keep a copy (points.copy ()) instead");
          const auto cloud = toCloud (scan, "scan");
          const bool world = pose.is_none ();
          const Eigen::Affine3f sensor_pose =
            world ? Eigen::Affine3f::Identity () : toPose (pose, "pose");
          pcl::Indices added;
          {
            py::gil_scoped_release release;
            added = world ? map.insert (*cloud) : map.insert (*cloud, sensor_pose);
          }
          return (toIndexArray (added));
        }

        Changes
        update ()
        {
          pcl_frontier::IncrementalFrontiers<Point>::Changes changes;
          {
            py::gil_scoped_release release;
            changes = frontiers.update ();
          }
          return {toIndexArray (changes.rescored), toIndexArray (changes.became_frontier),
                  toIndexArray (changes.stopped_frontier)};
        }
    };

    /** The map's points as a read-only (N, 3) float32 view of the library's cloud (the x, y, z
      * of each 16-byte pcl::PointXYZ); the array keeps the FrontierMap alive. */
    py::array
    pointsView (const py::object& self)
    {
      FrontierMap& owner = self.cast<FrontierMap&> ();
      const auto& cloud = *owner.map.getCloud ();
      struct View
      {
          py::object owner;
          std::shared_ptr<int> views;
      };
      auto* view = new View{self, owner.views};
      ++*owner.views;
      py::capsule base (view,
                        [] (void* p)
                        {
                          auto* v = static_cast<View*> (p);
                          --*v->views;
                          delete v;
                        });
      static const Point empty;
      const float* data = cloud.empty () ? &empty.x : &cloud[0].x;
      py::array array (
        py::dtype::of<float> (), {static_cast<py::ssize_t> (cloud.size ()), py::ssize_t (3)},
        {static_cast<py::ssize_t> (sizeof (Point)), py::ssize_t (sizeof (float))}, data, base);
      array.attr ("setflags") (py::arg ("write") = false);
      return (array);
    }
  } // namespace

  void
  addFrontierMap (py::module_& m)
  {
    using namespace pybind11::literals;
    py::class_<Changes> (m, "Changes", "What one FrontierMap.update () changed (int64 rows).")
      .def_readonly ("rescored", &Changes::rescored,
                     "the points that were rescored: the new ones and their LNR neighbours")
      .def_readonly ("became_frontier", &Changes::became_frontier,
                     "the points that are frontiers now and were not before")
      .def_readonly ("stopped_frontier", &Changes::stopped_frontier,
                     "the points that were frontiers and are not any more")
      .def ("__repr__",
            [] (const Changes& c)
            {
              return ("Changes(rescored=" + std::to_string (c.rescored.size ()) +
                      ", became_frontier=" + std::to_string (c.became_frontier.size ()) +
                      ", stopped_frontier=" + std::to_string (c.stopped_frontier.size ()) + ")");
            });

    using Defaults = pcl_frontier::FrontierDefaults;
    py::class_<FrontierMap> (
      m, "FrontierMap",
      "A point-cloud map kept at the minimal point distance MPD (PointCloudMap) and its frontier "
      "labels, updated incrementally (IncrementalFrontiers): insert scans, then update().")
      .def (py::init<double, double, double, const py::handle&, int, double, double, double> (),
            "mpd"_a = Defaults::min_point_distance, "radius"_a = Defaults::radius,
            "threshold"_a = Defaults::threshold, "filters"_a = Defaults::filter_chain,
            "threads"_a = 0, py::kw_only (), "count_threshold"_a = Defaults::count_threshold,
            "plane_distance"_a = Defaults::plane_distance_threshold,
            "projected_threshold"_a = Defaults::projected_threshold)
      .def ("insert", &FrontierMap::insert,
            "Insert a scan: (N, 3) points in the sensor frame and the sensor pose, a 4x4 matrix or "
            "(position, quaternion (x, y, z, w)); pose None: points already in the map frame. "
            "Returns the int64 rows of the points that were added.",
            "scan"_a, "pose"_a = py::none ())
      .def ("update", &FrontierMap::update,
            "Score the points added since the last update and rescore their neighbours.")
      .def_property_readonly ("points", &pointsView,
                              "The map's points: a read-only (N, 3) float32 view of the "
                              "library's memory (no copy). insert() refuses while one lives.")
      .def_property_readonly (
        "frontiers",
        [] (const FrontierMap& f)
        {
          return (toIndexArray (f.frontiers.getFrontiers ()));
        },
        "The rows of the frontier points as of the last update(), ascending (int64).")
      .def ("__len__",
            [] (const FrontierMap& f)
            {
              return (f.map.size ());
            });
  }
} // namespace pcl_frontier_python
