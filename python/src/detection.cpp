/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file detection.cpp
 *  \brief detect(), mean_vector() and goals() of the Python module: FrontierDetection,
 *  MeanVectorEstimation and FrontierClustering on numpy arrays.
 */
#include "arrays.h"
#include "bindings.h"

#include <pcl_frontier/exploration/frontier_clustering.h>
#include <pcl_frontier/features/frontier_confidence.h>
#include <pcl_frontier/features/mean_vector_estimation.h>
#include <pcl_frontier/search/cell_hash.h>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstddef>
#include <new>

namespace pcl_frontier_python
{
  namespace
  {
    using Point = pcl::PointXYZ;

    /** One exploration goal: a FrontierCluster with its rank. */
    struct Goal
    {
        std::int64_t rank = 0;
        pcl_frontier::FrontierCluster cluster;
    };

    /** The structured record of a goal (goals (..., as_array=True)). */
    struct GoalRecord
    {
        std::int64_t rank;
        std::int64_t size;
        std::int64_t nearest_index;
        float goal[3];
        float direction[3];
        float centroid[3];
        float heading;
        float utility;
        float distance;
        float coherence;
    };

    /** One record per point of detect()'s result: the plain score, the projected score and
      * the confidence. */
    std::vector<ScoreRecord>
    toRecords (const pcl::PointCloud<pcl_frontier::FrontierScore>& scores,
               const std::vector<pcl_frontier::NeighbourhoodScores>& neighbourhoods)
    {
      std::vector<ScoreRecord> records (scores.size ());
      for (std::size_t i = 0; i < records.size (); ++i)
      {
        const pcl_frontier::FrontierScore& s = scores[i];
        records[i] = {s.score,
                      s.neighbours,
                      {s.direction_x, s.direction_y, s.direction_z},
                      neighbourhoods[i].projected_score,
                      neighbourhoods[i].confidence};
      }
      return (records);
    }

    /** FrontierDetection whose scores can be taken over without a copy (they are a
      * FrontierFilter member). */
    class Detector : public pcl_frontier::FrontierDetection<Point>
    {
      public:
        /** The scores of the last filter () call, moved out (the detector's are empty then). */
        pcl::PointCloud<pcl_frontier::FrontierScore>
        takeScores ()
        {
          return (std::move (scores_));
        }
    };

    // PlainScoreRecord is FrontierScore's layout, so that numpy can view the library's scores.
    static_assert (sizeof (PlainScoreRecord) == sizeof (pcl_frontier::FrontierScore) &&
                     offsetof (PlainScoreRecord, neighbours) ==
                       offsetof (pcl_frontier::FrontierScore, neighbours) &&
                     offsetof (PlainScoreRecord, direction) ==
                       offsetof (pcl_frontier::FrontierScore, direction_x),
                   "PlainScoreRecord must match pcl_frontier::FrontierScore");

    /** The detector's scores as a PLAIN_SCORE_DTYPE array that owns them (no copy). */
    py::array
    toPlainArray (Detector& detector)
    {
      auto* scores = new pcl::PointCloud<pcl_frontier::FrontierScore> (detector.takeScores ());
      py::capsule owner (scores,
                         [] (void* p)
                         {
                           delete static_cast<pcl::PointCloud<pcl_frontier::FrontierScore>*> (p);
                         });
      static const pcl_frontier::FrontierScore empty{};
      const void* data = scores->empty () ? &empty : scores->data ();
      return (py::array_t<PlainScoreRecord> (scores->size (),
                                             static_cast<const PlainScoreRecord*> (data), owner));
    }

    py::tuple
    detect (const py::handle& points, double mpd, double radius, double threshold,
            const py::handle& filters, int threads, double count_threshold, double plane_distance,
            double projected_threshold, bool confidence)
    {
      const FilterOptions options{toFilterNames (filters), count_threshold, plane_distance,
                                  projected_threshold};
      const unsigned int nr_threads = toThreads (threads);
      const auto cloud = toCloud (points, "points");
      Detector detector;
      detector.setInputCloud (cloud);
      configureDetector (detector, mpd, radius, threshold, options, nr_threads);
      pcl::Indices frontiers;
      std::vector<pcl_frontier::NeighbourhoodScores> neighbourhoods;
      std::vector<ScoreRecord> records;
      {
        py::gil_scoped_release release;
        if (!cloud->empty ())
        {
          detector.filter (frontiers);
          if (confidence)
            pcl_frontier::computeNeighbourhoodScores<Point> (cloud, radius, nr_threads,
                                                             neighbourhoods);
          // After a successful check the library fails only when memory runs out.
          if (detector.getScores ().size () != cloud->size () ||
              (confidence && neighbourhoods.size () != cloud->size ()))
            throw std::bad_alloc ();
        }
        if (confidence)
          records = toRecords (detector.getScores (), neighbourhoods);
      }
      if (confidence)
        return (py::make_tuple (toIndexArray (frontiers), toArray (std::move (records))));
      return (py::make_tuple (toIndexArray (frontiers), toPlainArray (detector)));
    }

    py::tuple
    meanVector (const py::handle& points, double radius, int threads)
    {
      const unsigned int nr_threads = toThreads (threads);
      const auto cloud = toCloud (points, "points");
      pcl_frontier::MeanVectorEstimation<Point> estimation (nr_threads);
      estimation.setRadiusSearch (radius);
      if (std::isfinite (radius) && radius > 0.0) // the CLIs' search; the same scores as a KdTree
        estimation.setSearchMethod (pcl::make_shared<pcl_frontier::search::CellHash<Point> > (
          pcl_frontier::search::kBlockCellSizeInRadii * radius));
      // The library's own check, on one point: its PCL_ERROR becomes the ValueError.
      checkOrRaise (
        [&]
        {
          auto probe = pcl::make_shared<pcl::PointCloud<Point> > (1, 1, Point (0, 0, 0));
          estimation.setInputCloud (probe);
          pcl::PointCloud<pcl_frontier::FrontierScore> out;
          estimation.compute (out);
          return (out.size () == 1);
        },
        "MeanVectorEstimation: invalid parameters");
      std::vector<float> scores (cloud->size ()), directions (3 * cloud->size ());
      {
        py::gil_scoped_release release;
        pcl::PointCloud<pcl_frontier::FrontierScore> out;
        if (!cloud->empty ())
        {
          estimation.setInputCloud (cloud);
          estimation.compute (out);
          if (out.size () != cloud->size ())
            throw std::bad_alloc ();
        }
        for (std::size_t i = 0; i < out.size (); ++i)
        {
          scores[i] = out[i].score;
          directions[3 * i] = out[i].direction_x;
          directions[3 * i + 1] = out[i].direction_y;
          directions[3 * i + 2] = out[i].direction_z;
        }
      }
      const auto n = static_cast<py::ssize_t> (cloud->size ());
      return (py::make_tuple (toArray (std::move (scores)),
                              toArray (std::move (directions)).reshape ({n, py::ssize_t (3)})));
    }

    /** detect()'s score records as the library's FrontierScore cloud. */
    pcl::PointCloud<pcl_frontier::FrontierScore>::Ptr
    toScoreCloud (const py::handle& scores, std::size_t points)
    {
      const py::array array = py::module_::import ("numpy").attr ("asarray") (scores);
      const bool plain = py::isinstance<py::array_t<PlainScoreRecord> > (array);
      if ((!plain && !py::isinstance<py::array_t<ScoreRecord> > (array)) || array.ndim () != 1)
        throw py::value_error ("scores: expected the structured score array of detect(), got "
                               "dtype " +
                               py::str (array.dtype ()).cast<std::string> ());
      if (static_cast<std::size_t> (array.shape (0)) != points)
        throw py::value_error ("scores: expected one score per point (" + std::to_string (points) +
                               "), got " + std::to_string (array.shape (0)));
      auto cloud = pcl::make_shared<pcl::PointCloud<pcl_frontier::FrontierScore> > ();
      cloud->resize (points);
      const auto copy = [&] (auto view)
      {
        for (std::size_t i = 0; i < points; ++i)
        {
          const auto& r = view (i);
          (*cloud)[i] = {r.score, r.neighbours, r.direction[0], r.direction[1], r.direction[2]};
        }
      };
      if (plain)
        copy (array.cast<py::array_t<PlainScoreRecord> > ().unchecked<1> ());
      else
        copy (array.cast<py::array_t<ScoreRecord> > ().unchecked<1> ());
      return (cloud);
    }

    py::object
    goals (const py::handle& points, const py::handle& frontier_indices, const py::handle& scores,
           const py::handle& robot, int min_size, double standoff, double tolerance,
           double size_weight, double distance_weight, bool as_array)
    {
      if (min_size < 0)
        throw py::value_error ("min_size: " + std::to_string (min_size) +
                               " is not a number of points");
      const auto cloud = toCloud (points, "points");
      pcl_frontier::FrontierClustering<Point> clustering;
      clustering.setInputCloud (cloud);
      clustering.setIndices (
        pcl::make_shared<pcl::Indices> (toIndices (frontier_indices, "frontier_indices")));
      clustering.setScores (toScoreCloud (scores, cloud->size ()));
      clustering.setRobotPosition (toPoint (robot, "robot"));
      clustering.setMinClusterSize (static_cast<unsigned int> (min_size));
      clustering.setStandOff (standoff);
      clustering.setClusterTolerance (tolerance);
      clustering.setSizeWeight (size_weight);
      clustering.setDistanceWeight (distance_weight);
      checkOrRaise (
        [&]
        {
          return (clustering.checkParameters ());
        },
        "FrontierClustering: invalid parameters");
      std::vector<pcl_frontier::FrontierCluster> clusters;
      {
        py::gil_scoped_release release;
        if (!clustering.getIndices ()->empty ())
          clustering.extract (clusters);
      }
      if (as_array)
      {
        std::vector<GoalRecord> records (clusters.size ());
        for (std::size_t k = 0; k < clusters.size (); ++k)
        {
          const auto& c = clusters[k];
          records[k] = {static_cast<std::int64_t> (k),
                        static_cast<std::int64_t> (c.size ()),
                        c.nearest_index,
                        {c.goal.x (), c.goal.y (), c.goal.z ()},
                        {c.direction.x (), c.direction.y (), c.direction.z ()},
                        {c.centroid.x (), c.centroid.y (), c.centroid.z ()},
                        c.heading,
                        c.utility,
                        c.distance,
                        c.coherence};
        }
        return (toArray (std::move (records)));
      }
      py::list result;
      for (std::size_t k = 0; k < clusters.size (); ++k)
        result.append (Goal{static_cast<std::int64_t> (k), std::move (clusters[k])});
      return (std::move (result));
    }
  } // namespace

  void
  addDetection (py::module_& m)
  {
    using namespace pybind11::literals;
    PYBIND11_NUMPY_DTYPE (ScoreRecord, score, neighbours, direction, projected_score, confidence);
    PYBIND11_NUMPY_DTYPE (PlainScoreRecord, score, neighbours, direction);
    PYBIND11_NUMPY_DTYPE (GoalRecord, rank, size, nearest_index, goal, direction, centroid, heading,
                          utility, distance, coherence);
    py::class_<Goal> (m, "Goal",
                      "One exploration goal: a cluster of connected frontier points, ranked by "
                      "utility (FrontierClustering). Positions in the map's frame, metres.")
      .def_readonly ("rank", &Goal::rank, "0 for the best goal")
      .def_property_readonly (
        "size",
        [] (const Goal& g)
        {
          return (g.cluster.size ());
        },
        "the number of frontier points (the expected reward)")
      .def_property_readonly (
        "goal",
        [] (const Goal& g)
        {
          return (g.cluster.goal);
        },
        "the goal position: the centroid moved by the stand-off along the direction")
      .def_property_readonly (
        "direction",
        [] (const Goal& g)
        {
          return (g.cluster.direction);
        },
        "the outward unit direction, into unexplored space (zero when undefined)")
      .def_property_readonly (
        "heading",
        [] (const Goal& g)
        {
          return (g.cluster.heading);
        },
        "the yaw of the direction, radians, atan2 (d_y, d_x)")
      .def_property_readonly (
        "centroid",
        [] (const Goal& g)
        {
          return (g.cluster.centroid);
        },
        "the centroid of the cluster's points")
      .def_property_readonly (
        "utility",
        [] (const Goal& g)
        {
          return (g.cluster.utility);
        },
        "size_weight * size - distance_weight * distance")
      .def_property_readonly (
        "distance",
        [] (const Goal& g)
        {
          return (g.cluster.distance);
        },
        "metres from the robot to the goal")
      .def_property_readonly (
        "coherence",
        [] (const Goal& g)
        {
          return (g.cluster.coherence);
        },
        "how well the points' directions agree, in [0, 1]")
      .def_property_readonly (
        "nearest_index",
        [] (const Goal& g)
        {
          return (g.cluster.nearest_index);
        },
        "the cluster's frontier point nearest to the centroid")
      .def_property_readonly (
        "indices",
        [] (const Goal& g)
        {
          return (toIndexArray (g.cluster.indices));
        },
        "the rows of the cluster's frontier points, ascending (int64)")
      .def ("__repr__",
            [] (const Goal& g)
            {
              const auto& c = g.cluster;
              return ("Goal(rank=" + std::to_string (g.rank) + ", size=" +
                      std::to_string (c.size ()) + ", goal=(" + std::to_string (c.goal.x ()) +
                      ", " + std::to_string (c.goal.y ()) + ", " + std::to_string (c.goal.z ()) +
                      "), utility=" + std::to_string (c.utility) + ")");
            });

    using Defaults = pcl_frontier::FrontierDefaults;
    m.def ("detect", &detect,
           "The frontier points of a map (FrontierDetection, the mean-vector method).\n\n"
           "points: (N, 3) float32 or float64 array (NaN rows are kept, never frontiers).\n"
           "Returns (indices, scores): the int64 rows of the frontier points, ascending, and one "
           "structured record per row (score, neighbours, direction (3,), projected_score, "
           "confidence; without the last two when confidence=False, which skips their "
           "second pass over the map).",
           "points"_a, "mpd"_a = Defaults::min_point_distance, "radius"_a = Defaults::radius,
           "threshold"_a = Defaults::threshold, "filters"_a = Defaults::filter_chain,
           "threads"_a = 0, py::kw_only (), "count_threshold"_a = Defaults::count_threshold,
           "plane_distance"_a = Defaults::plane_distance_threshold,
           "projected_threshold"_a = Defaults::projected_threshold, "confidence"_a = true);
    m.def ("mean_vector", &meanVector,
           "The mean-vector score ||P_t - P_m|| / LNR of every row (MeanVectorEstimation).\n\n"
           "Returns (scores, directions): float32 (N,) and float32 (N, 3), NaN and zero for a "
           "non-finite row.",
           "points"_a, "radius"_a = Defaults::radius, "threads"_a = 0);
    m.def ("goals", &goals,
           "Exploration goals from the frontier points (FrontierClustering), best first.\n\n"
           "frontier_indices and scores as detect() returns them. Returns a list of Goal, or with "
           "as_array=True a structured array (rank, size, nearest_index, goal (3,), direction "
           "(3,), centroid (3,), heading, utility, distance, coherence).",
           "points"_a, "frontier_indices"_a, "scores"_a, "robot"_a = py::make_tuple (0.0, 0.0, 0.0),
           "min_size"_a = 10, "standoff"_a = 1.0, py::kw_only (), "tolerance"_a = 0.4,
           "size_weight"_a = 1.0, "distance_weight"_a = 1.0, "as_array"_a = false);
    m.attr ("SCORE_DTYPE") = py::dtype::of<ScoreRecord> ();
    m.attr ("PLAIN_SCORE_DTYPE") = py::dtype::of<PlainScoreRecord> ();
    m.attr ("GOAL_DTYPE") = py::dtype::of<GoalRecord> ();
  }
} // namespace pcl_frontier_python
