/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file arrays.h
 *  \brief What the Python module's functions share: numpy arrays to and from PCL clouds and
 *  index lists, the structured record of a point's scores, and the library's PCL_ERROR text
 *  turned into a ValueError.
 */
#pragma once

#include <pcl_frontier/common/point_types.h>
#include <pcl_frontier/filters/frontier_defaults.h>
#include <pcl_frontier/filters/frontier_detection.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/types.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Geometry>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace pcl_frontier_python
{
  namespace py = pybind11;

  /** \brief The structured record of detect()'s scores, one per input row (numpy dtype
    * [score f4, neighbours u4, direction (3,) f4, projected_score f4, confidence f4]; registered
    * by addDetection ()). */
  struct ScoreRecord
  {
      float score;
      std::uint32_t neighbours;
      float direction[3];
      float projected_score;
      float confidence;
  };

  /** \brief The structured record of detect (..., confidence=False)'s scores: the plain
    * FrontierScore (numpy dtype [score f4, neighbours u4, direction (3,) f4]). */
  struct PlainScoreRecord
  {
      float score;
      std::uint32_t neighbours;
      float direction[3];
  };

  /** \brief An (N, 3) float32 or float64 array, C- or Fortran-ordered, as a cloud of N points
    * (NaN rows kept, is_dense false then). ValueError naming \a what and the shape or dtype of
    * anything else. */
  pcl::PointCloud<pcl::PointXYZ>::Ptr
  toCloud (const py::handle& points, const char* what);

  /** \brief A vector handed to numpy without a copy: the array owns it (a capsule as its base). */
  template <typename T>
  py::array_t<T>
  toArray (std::vector<T>&& values)
  {
    auto* owned = new std::vector<T> (std::move (values));
    py::capsule owner (owned,
                       [] (void* p)
                       {
                         delete static_cast<std::vector<T>*> (p);
                       });
    return (py::array_t<T> (owned->size (), owned->data (), owner));
  }

  /** \brief pcl::Indices as an int64 array. */
  py::array_t<std::int64_t>
  toIndexArray (const pcl::Indices& indices);

  /** \brief A 1-D integer array as pcl::Indices; ValueError naming \a what on another dtype or
    * shape, or on an index beyond pcl::index_t (the library checks the rest). */
  pcl::Indices
  toIndices (const py::handle& indices, const char* what);

  /** \brief A finite 3-vector (any sequence of 3 numbers); ValueError naming \a what otherwise. */
  Eigen::Vector3f
  toPoint (const py::handle& point, const char* what);

  /** \brief A pose as a 4x4 array, or as (position (3,), quaternion (x, y, z, w)); ValueError
    * on anything else, on a non-finite value, a last row other than (0, 0, 0, 1), a linear part
    * that is not a rotation, or a quaternion whose norm is not 1. */
  Eigen::Affine3f
  toPose (const py::handle& pose, const char* what);

  /** \brief The filter names of the CLIs (none, count, plane_distance, plane_projection) from a
    * string (comma-separated) or a sequence of strings. */
  std::vector<std::string>
  toFilterNames (const py::handle& filters);

  /** \brief The false-positive filters of a detector, named as the CLIs' -filter, with the
    * CLIs' thresholds (-count_thresh, -plane_dist, -projected_thresh). */
  struct FilterOptions
  {
      /** \brief none, count, plane_distance, plane_projection, in chain order. */
      std::vector<std::string> names;
      /** \brief Largest neighbour count of a frontier (0: derived from LNR and MPD). */
      double count_threshold = pcl_frontier::FrontierDefaults::count_threshold;
      /** \brief Largest distance of P_t from its fitted plane, metres. */
      double plane_distance = pcl_frontier::FrontierDefaults::plane_distance_threshold;
      /** \brief Threshold on the projected score. */
      double projected_threshold = pcl_frontier::FrontierDefaults::projected_threshold;
  };

  /** \brief Set MPD, LNR, T, the threads, the CLIs' default search (a CellHash) and the filter
    * chain of \a detector, then check them with the library (ValueError with its message). */
  void
  configureDetector (pcl_frontier::FrontierDetection<pcl::PointXYZ>& detector, double mpd,
                     double radius, double threshold, const FilterOptions& filters,
                     unsigned int threads);

  /** \brief A thread count (>= 0; 0 = all cores); ValueError otherwise. */
  unsigned int
  toThreads (int threads);

  /** \brief Run \a check, which reports through PCL_ERROR and returns false on an invalid
    * parameter, with the C stderr stream captured; on false, raise a ValueError with the text
    * it printed (or \a fallback when it printed none). Serialised by a mutex; the GIL must be
    * held, so that no Python code prints meanwhile. */
  void
  checkOrRaise (const std::function<bool ()>& check, const std::string& fallback);
} // namespace pcl_frontier_python
