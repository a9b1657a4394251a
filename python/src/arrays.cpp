/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file arrays.cpp
 *  \brief numpy conversions, pose and filter parsing and the PCL_ERROR capture of the module.
 */
#include "arrays.h"

#include <pcl_frontier/filters/filter_chain.h>
#include <pcl_frontier/search/cell_hash.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <limits>
#include <mutex>
#include <sstream>

namespace pcl_frontier_python
{
  namespace
  {
    py::array
    asArray (const py::handle& object)
    {
      return (py::module_::import ("numpy").attr ("asarray") (object));
    }

    std::string
    shapeText (const py::array& array)
    {
      std::string text = "(";
      for (py::ssize_t d = 0; d < array.ndim (); ++d)
        text += (d ? ", " : "") + std::to_string (array.shape (d));
      return (text + (array.ndim () == 1 ? ",)" : ")"));
    }

    std::string
    dtypeText (const py::array& array)
    {
      return (py::str (array.dtype ()).cast<std::string> ());
    }

    template <typename T>
    void
    copyRows (const py::array& array, pcl::PointCloud<pcl::PointXYZ>& cloud)
    {
      const auto rows = array.unchecked<T, 2> ();
      py::gil_scoped_release release;
      bool dense = true;
      for (py::ssize_t i = 0; i < rows.shape (0); ++i)
      {
        pcl::PointXYZ& p = cloud[i];
        p.x = static_cast<float> (rows (i, 0));
        p.y = static_cast<float> (rows (i, 1));
        p.z = static_cast<float> (rows (i, 2));
        dense = dense && std::isfinite (p.x) && std::isfinite (p.y) && std::isfinite (p.z);
      }
      cloud.is_dense = dense;
    }

    /** The text PCL printed: colour escapes removed, lines joined by "; ". */
    std::string
    cleanMessage (const std::string& raw)
    {
      std::string text;
      for (std::size_t i = 0; i < raw.size (); ++i)
      {
        if (raw[i] == '\033')
        {
          while (i < raw.size () && raw[i] != 'm')
            ++i;
          continue;
        }
        text += raw[i] == '\n' ? ';' : raw[i];
      }
      while (!text.empty () && (text.back () == ';' || text.back () == ' '))
        text.pop_back ();
      for (std::size_t at = text.find (';'); at != std::string::npos; at = text.find (';', at + 2))
        text.insert (at + 1, " ");
      return (text);
    }
  } // namespace

  pcl::PointCloud<pcl::PointXYZ>::Ptr
  toCloud (const py::handle& points, const char* what)
  {
    const py::array array = asArray (points);
    if (array.ndim () != 2 || array.shape (1) != 3)
      throw py::value_error (std::string (what) + ": expected an (N, 3) array, got shape " +
                             shapeText (array));
    auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ> > ();
    cloud->resize (array.shape (0));
    if (py::isinstance<py::array_t<float> > (array))
      copyRows<float> (array, *cloud);
    else if (py::isinstance<py::array_t<double> > (array))
      copyRows<double> (array, *cloud);
    else
      throw py::value_error (std::string (what) +
                             ": expected float32 or float64 values, got dtype " +
                             dtypeText (array));
    return (cloud);
  }

  py::array_t<std::int64_t>
  toIndexArray (const pcl::Indices& indices)
  {
    return (toArray (std::vector<std::int64_t> (indices.begin (), indices.end ())));
  }

  pcl::Indices
  toIndices (const py::handle& indices, const char* what)
  {
    const py::array array = asArray (indices);
    if (array.ndim () != 1)
      throw py::value_error (std::string (what) + ": expected a 1-D index array, got shape " +
                             shapeText (array));
    if (array.size () == 0)
      return (pcl::Indices ());
    const char kind = array.dtype ().kind ();
    if (kind != 'i' && kind != 'u')
      throw py::value_error (std::string (what) + ": expected integer indices, got dtype " +
                             dtypeText (array));
    const auto values = array.attr ("astype") ("int64").cast<py::array_t<std::int64_t> > ();
    const auto view = values.unchecked<1> ();
    pcl::Indices result (view.shape (0));
    for (py::ssize_t i = 0; i < view.shape (0); ++i)
    {
      if (view (i) > std::numeric_limits<pcl::index_t>::max () ||
          view (i) < std::numeric_limits<pcl::index_t>::min ())
        throw py::value_error (std::string (what) + ": index " + std::to_string (view (i)) +
                               " is out of range");
      result[i] = static_cast<pcl::index_t> (view (i));
    }
    return (result);
  }

  namespace
  {
    Eigen::VectorXd
    toVector (const py::handle& object, py::ssize_t size, const std::string& what)
    {
      const auto array = asArray (object).attr ("astype") ("float64").cast<py::array_t<double> > ();
      if (array.ndim () != 1 || array.shape (0) != size)
        throw py::value_error (what + ": expected shape (" + std::to_string (size) +
                               ",), got shape " + shapeText (array));
      const auto view = array.unchecked<1> ();
      Eigen::VectorXd v (size);
      for (py::ssize_t i = 0; i < size; ++i)
        v[i] = view (i);
      if (!v.allFinite ())
        throw py::value_error (what + ": the values must be finite");
      return (v);
    }
  } // namespace

  Eigen::Vector3f
  toPoint (const py::handle& point, const char* what)
  {
    return (toVector (point, 3, what).cast<float> ());
  }

  Eigen::Affine3f
  toPose (const py::handle& pose, const char* what)
  {
    const std::string name (what);
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity ();
    if ((py::isinstance<py::tuple> (pose) || py::isinstance<py::list> (pose)) &&
        py::len (pose) == 2)
    {
      const py::sequence parts = py::reinterpret_borrow<py::sequence> (pose);
      const Eigen::VectorXd t = toVector (parts[0], 3, name + " position");
      const Eigen::VectorXd q = toVector (parts[1], 4, name + " quaternion (x, y, z, w)");
      if (std::abs (q.norm () - 1.0) > 1e-3)
        throw py::value_error (name + ": the quaternion (x, y, z, w) must have norm 1, got " +
                               std::to_string (q.norm ()));
      m.topLeftCorner<3, 3> () =
        Eigen::Quaterniond (q[3], q[0], q[1], q[2]).normalized ().toRotationMatrix ();
      m.topRightCorner<3, 1> () = t;
    }
    else
    {
      const auto array = asArray (pose);
      if (array.ndim () != 2 || array.shape (0) != 4 || array.shape (1) != 4)
        throw py::value_error (name +
                               ": expected a 4x4 matrix or (position, quaternion), got shape " +
                               shapeText (array));
      const Eigen::VectorXd flat = toVector (array.attr ("reshape") (16), 16, name);
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
          m (r, c) = flat[4 * r + c];
      if (!m.row (3).isApprox (Eigen::RowVector4d (0, 0, 0, 1), 1e-9))
        throw py::value_error (name + ": the last row of a 4x4 pose must be (0, 0, 0, 1)");
      const Eigen::Matrix3d r = m.topLeftCorner<3, 3> ();
      if (!(r.transpose () * r).isIdentity (1e-4) || r.determinant () < 0.0)
        throw py::value_error (name + ": the upper-left 3x3 block of a pose must be a rotation");
    }
    return (Eigen::Affine3f (m.cast<float> ()));
  }

  std::vector<std::string>
  toFilterNames (const py::handle& filters)
  {
    std::vector<std::string> names;
    if (filters.is_none ())
      return (names);
    if (py::isinstance<py::str> (filters))
    {
      names = pcl_frontier::splitFilterChain (filters.cast<std::string> ());
    }
    else
    {
      for (const auto& item : filters)
      {
        if (!py::isinstance<py::str> (item))
          throw py::value_error ("filters: expected filter names, got " +
                                 py::repr (item).cast<std::string> ());
        names.push_back (item.cast<std::string> ());
      }
    }
    std::vector<pcl_frontier::FrontierFilter<pcl::PointXYZ>::Ptr> checked;
    const std::string error =
      pcl_frontier::makeFalsePositiveFilters<pcl::PointXYZ> (names, checked);
    if (!error.empty ())
      throw py::value_error ("filters: " + error);
    return (names);
  }

  unsigned int
  toThreads (int threads)
  {
    if (threads < 0)
      throw py::value_error ("threads: " + std::to_string (threads) +
                             " is not a thread count (0 = all cores)");
    return (static_cast<unsigned int> (threads));
  }

  void
  configureDetector (pcl_frontier::FrontierDetection<pcl::PointXYZ>& detector, double mpd,
                     double radius, double threshold, const FilterOptions& filters,
                     unsigned int threads)
  {
    using Point = pcl::PointXYZ;
    detector.setMinPointDistance (mpd);
    detector.setRadiusSearch (radius);
    detector.setThreshold (threshold);
    detector.setNumberOfThreads (threads);
    if (std::isfinite (radius) && radius > 0.0)
      detector.setSearchMethod (pcl::make_shared<pcl_frontier::search::CellHash<Point> > (
        pcl_frontier::search::kBlockCellSizeInRadii * radius));
    pcl_frontier::FilterChainThresholds thresholds;
    thresholds.count_threshold = filters.count_threshold;
    thresholds.plane_distance_threshold = filters.plane_distance;
    thresholds.projected_threshold = filters.projected_threshold;
    std::vector<pcl_frontier::FrontierFilter<Point>::Ptr> chain;
    const std::string error =
      pcl_frontier::makeFalsePositiveFilters<Point> (filters.names, chain, thresholds);
    if (!error.empty ())
      throw py::value_error ("filters: " + error);
    detector.setFalsePositiveFilters (chain);
    checkOrRaise (
      [&]
      {
        return (detector.checkParameters ());
      },
      "FrontierDetection: invalid parameters");
  }

  void
  checkOrRaise (const std::function<bool ()>& check, const std::string& fallback)
  {
    static std::mutex mutex;
    bool valid = false;
    std::string printed;
    {
      std::lock_guard<std::mutex> lock (mutex);
      std::fflush (stderr);
      char* buffer = nullptr;
      std::size_t size = 0;
      FILE* const saved = stderr;
      FILE* const stream = open_memstream (&buffer, &size);
      // glibc's stderr is a variable, and pcl::console::print reads it at each call.
      if (stream)
        stderr = stream;
      std::exception_ptr failure;
      try
      {
        valid = check ();
      }
      catch (...)
      {
        failure = std::current_exception ();
      }
      if (stream)
      {
        stderr = saved;
        std::fclose (stream);
        printed.assign (buffer, size);
        std::free (buffer);
      }
      if (failure)
        std::rethrow_exception (failure);
    }
    if (!valid)
    {
      const std::string message = cleanMessage (printed);
      throw py::value_error (message.empty () ? fallback : message);
    }
  }
} // namespace pcl_frontier_python
