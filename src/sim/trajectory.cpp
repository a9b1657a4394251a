/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/sim/trajectory.h>
#include <pcl_frontier/common/parse.h>

#include <pcl/console/print.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>

namespace pcl_frontier
{
  namespace
  {
    bool
    parseFields (const std::string& line, std::vector<double>& values)
    {
      values.clear ();
      std::stringstream stream (line);
      std::string field;
      while (std::getline (stream, field, ','))
      {
        // White space may follow a number (a CR line end, aligned columns).
        field.erase (field.find_last_not_of (" \t\r") + 1);
        double value = 0.0;
        if (!parse::parseNumber (field, value))
          return (false);
        values.push_back (value);
      }
      return (true);
    }

    /** The polyline of an edge, oriented from node \a from. */
    std::vector<Eigen::Vector3f>
    oriented (const CentreLine::Edge& edge, int from)
    {
      std::vector<Eigen::Vector3f> points = edge.points;
      if (edge.from != from)
        std::reverse (points.begin (), points.end ());
      return (points);
    }
  } // namespace

  bool
  loadTrajectory (const std::string& file, PoseVector& poses)
  {
    poses.clear ();
    std::ifstream in (file);
    if (!in)
    {
      PCL_ERROR ("[pcl_frontier::loadTrajectory] Cannot read the trajectory file '%s'.\n",
                 file.c_str ());
      return (false);
    }
    std::string line;
    std::vector<double> v;
    int number = 0;
    bool first = true;
    while (std::getline (in, line))
    {
      ++number;
      const auto start = line.find_first_not_of (" \t\r");
      if (start == std::string::npos || line[start] == '#')
        continue;
      const bool numeric = parseFields (line, v);
      if (!numeric && first)
      {
        first = false;
        continue; // a header line
      }
      first = false;
      if (!numeric || v.size () != 7)
      {
        PCL_ERROR ("[pcl_frontier::loadTrajectory] %s:%d: expected x,y,z,qw,qx,qy,qz (7 numbers), "
                   "got '%s'.\n",
                   file.c_str (), number, line.c_str ());
        poses.clear ();
        return (false);
      }
      Eigen::Quaternionf q (static_cast<float> (v[3]), static_cast<float> (v[4]),
                            static_cast<float> (v[5]), static_cast<float> (v[6]));
      if (!(q.norm () > 1e-6f))
      {
        PCL_ERROR ("[pcl_frontier::loadTrajectory] %s:%d: the quaternion is zero.\n", file.c_str (),
                   number);
        poses.clear ();
        return (false);
      }
      q.normalize ();
      Eigen::Affine3f pose = Eigen::Affine3f::Identity ();
      pose.linear () = q.toRotationMatrix ();
      pose.translation () = Eigen::Vector3f (static_cast<float> (v[0]), static_cast<float> (v[1]),
                                             static_cast<float> (v[2]));
      poses.push_back (pose);
    }
    if (poses.empty ())
    {
      PCL_ERROR ("[pcl_frontier::loadTrajectory] '%s' holds no pose.\n", file.c_str ());
      return (false);
    }
    return (true);
  }

  bool
  saveTrajectory (const std::string& file, const PoseVector& poses)
  {
    std::ofstream out (file);
    if (!out)
    {
      PCL_ERROR ("[pcl_frontier::saveTrajectory] Cannot write '%s'.\n", file.c_str ());
      return (false);
    }
    out.precision (9);
    for (const auto& pose : poses)
    {
      const Eigen::Quaternionf q (pose.rotation ());
      const Eigen::Vector3f t = pose.translation ();
      out << t.x () << "," << t.y () << "," << t.z () << "," << q.w () << "," << q.x () << ","
          << q.y () << "," << q.z () << "\n";
    }
    return (static_cast<bool> (out));
  }

  PoseVector
  centreLineTrajectory (const CentreLine& centre_line, double step, Route route)
  {
    PoseVector poses;
    if (!(step > 0.0) || !std::isfinite (step))
    {
      PCL_ERROR ("[pcl_frontier::centreLineTrajectory] Invalid step %g m: it must be positive.\n",
                 step);
      return (poses);
    }
    if (centre_line.edges.empty ())
    {
      PCL_ERROR ("[pcl_frontier::centreLineTrajectory] The centre line has no edge (a mesh loaded "
                 "from a file has none: give a trajectory file).\n");
      return (poses);
    }
    const int n = static_cast<int> (centre_line.nodes.size ());
    std::vector<std::vector<int> > adjacent (n);
    for (std::size_t e = 0; e < centre_line.edges.size (); ++e)
    {
      adjacent[centre_line.edges[e].from].push_back (static_cast<int> (e));
      adjacent[centre_line.edges[e].to].push_back (static_cast<int> (e));
    }
    auto other = [&] (int e, int node)
    {
      const auto& edge = centre_line.edges[e];
      return (edge.from == node ? edge.to : edge.from);
    };

    // The pieces to drive, each a polyline; scans every `step` metres of arc within a piece.
    std::vector<std::vector<Eigen::Vector3f> > pieces;
    if (route == Route::MainRoute)
    {
      std::vector<int> nodes = centre_line.main_route;
      if (nodes.size () < 2)
      {
        // The longest path from node 0 (a tree: depth-first distances).
        std::vector<double> distance (n, -1.0);
        std::vector<int> parent (n, -1);
        std::vector<int> stack{0};
        distance[0] = 0.0;
        while (!stack.empty ())
        {
          const int node = stack.back ();
          stack.pop_back ();
          for (const int e : adjacent[node])
          {
            const int next = other (e, node);
            if (distance[next] >= 0.0)
              continue;
            double length = 0.0;
            const auto& pts = centre_line.edges[e].points;
            for (std::size_t i = 1; i < pts.size (); ++i)
              length += (pts[i] - pts[i - 1]).norm ();
            distance[next] = distance[node] + length;
            parent[next] = node;
            stack.push_back (next);
          }
        }
        int far = 0;
        for (int i = 0; i < n; ++i)
          if (distance[i] > distance[far])
            far = i;
        nodes.clear ();
        for (int node = far; node >= 0; node = parent[node])
          nodes.insert (nodes.begin (), node);
      }
      std::vector<Eigen::Vector3f> piece;
      for (std::size_t i = 0; i + 1 < nodes.size (); ++i)
        for (const int e : adjacent[nodes[i]])
          if (other (e, nodes[i]) == nodes[i + 1])
          {
            const auto points = oriented (centre_line.edges[e], nodes[i]);
            piece.insert (piece.end (), points.begin () + (piece.empty () ? 0 : 1), points.end ());
            break;
          }
      pieces.push_back (piece);
    }
    else
    {
      std::vector<std::uint8_t> visited (centre_line.edges.size (), 0);
      std::vector<Eigen::Vector3f> piece;
      std::function<void (int)> visit = [&] (int node)
      {
        for (const int e : adjacent[node])
        {
          if (visited[e])
            continue;
          visited[e] = 1;
          const auto points = oriented (centre_line.edges[e], node);
          piece.insert (piece.end (), points.begin () + (piece.empty () ? 0 : 1), points.end ());
          visit (other (e, node));
          if (!piece.empty ())
          {
            pieces.push_back (piece); // reached a dead end: jump back
            piece.clear ();
          }
        }
      };
      visit (0);
    }

    for (const auto& piece : pieces)
    {
      if (piece.size () < 2)
        continue;
      double carried = 0.0; // arc length until the next pose
      for (std::size_t i = 0; i + 1 < piece.size (); ++i)
      {
        const Eigen::Vector3f a = piece[i], b = piece[i + 1];
        const double length = (b - a).norm ();
        if (length <= 0.0)
          continue;
        const Eigen::Vector3f direction = (b - a) / static_cast<float> (length);
        const float yaw = std::atan2 (direction.y (), direction.x ());
        double s = carried;
        while (s <= length)
        {
          Eigen::Affine3f pose = Eigen::Affine3f::Identity ();
          pose.linear () = Eigen::AngleAxisf (yaw, Eigen::Vector3f::UnitZ ()).toRotationMatrix ();
          pose.translation () = a + direction * static_cast<float> (s);
          poses.push_back (pose);
          s += step;
        }
        carried = s - length;
      }
    }
    return (poses);
  }
} // namespace pcl_frontier
