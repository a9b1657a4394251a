/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/sim/trajectory.h>
#include <pcl_frontier/common/parse.h>

#include <pcl/console/print.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>

namespace pcl_frontier
{
  namespace
  {
    /** The polyline of an edge, oriented from node \a from. */
    std::vector<Eigen::Vector3f>
    oriented (const CentreLine::Edge& edge, int from)
    {
      std::vector<Eigen::Vector3f> points = edge.points;
      if (edge.from != from)
        std::reverse (points.begin (), points.end ());
      return (points);
    }
    /** The edges at each node of a centre line. */
    struct Adjacency
    {
        const CentreLine& line;
        std::vector<std::vector<int> > edges_at;

        explicit Adjacency (const CentreLine& centre_line)
          : line (centre_line), edges_at (centre_line.nodes.size ())
        {
          for (std::size_t e = 0; e < line.edges.size (); ++e)
          {
            edges_at[line.edges[e].from].push_back (static_cast<int> (e));
            edges_at[line.edges[e].to].push_back (static_cast<int> (e));
          }
        }

        /** The node at the other end of edge \a e from \a node. */
        int
        other (int e, int node) const
        {
          const auto& edge = line.edges[e];
          return (edge.from == node ? edge.to : edge.from);
        }
    };

    /** The longest path from node 0 (a tree: depth-first distances), as nodes. */
    std::vector<int>
    longestPathFromStart (const Adjacency& adjacency)
    {
      const CentreLine& centre_line = adjacency.line;
      const int n = static_cast<int> (centre_line.nodes.size ());
      std::vector<double> distance (n, -1.0);
      std::vector<int> parent (n, -1);
      std::vector<int> stack{0};
      distance[0] = 0.0;
      while (!stack.empty ())
      {
        const int node = stack.back ();
        stack.pop_back ();
        for (const int e : adjacency.edges_at[node])
        {
          const int next = adjacency.other (e, node);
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
      std::vector<int> nodes;
      for (int node = far; node >= 0; node = parent[node])
        nodes.insert (nodes.begin (), node);
      return (nodes);
    }

    /** The main route (the longest path from node 0 when the line names none) as one polyline. */
    std::vector<Eigen::Vector3f>
    mainRoutePiece (const Adjacency& adjacency)
    {
      std::vector<int> nodes = adjacency.line.main_route;
      if (nodes.size () < 2)
        nodes = longestPathFromStart (adjacency);
      std::vector<Eigen::Vector3f> piece;
      for (std::size_t i = 0; i + 1 < nodes.size (); ++i)
        for (const int e : adjacency.edges_at[nodes[i]])
          if (adjacency.other (e, nodes[i]) == nodes[i + 1])
          {
            const auto points = oriented (adjacency.line.edges[e], nodes[i]);
            piece.insert (piece.end (), points.begin () + (piece.empty () ? 0 : 1), points.end ());
            break;
          }
      return (piece);
    }

    /** Every edge, depth first from node 0: one polyline up to each dead end, then a jump back. */
    std::vector<std::vector<Eigen::Vector3f> >
    depthFirstPieces (const Adjacency& adjacency)
    {
      std::vector<std::vector<Eigen::Vector3f> > pieces;
      std::vector<std::uint8_t> visited (adjacency.line.edges.size (), 0);
      std::vector<Eigen::Vector3f> piece;
      std::function<void (int)> visit = [&] (int node)
      {
        for (const int e : adjacency.edges_at[node])
        {
          if (visited[e])
            continue;
          visited[e] = 1;
          const auto points = oriented (adjacency.line.edges[e], node);
          piece.insert (piece.end (), points.begin () + (piece.empty () ? 0 : 1), points.end ());
          visit (adjacency.other (e, node));
          if (!piece.empty ())
          {
            pieces.push_back (piece); // reached a dead end: jump back
            piece.clear ();
          }
        }
      };
      visit (0);
      return (pieces);
    }

    /** A pose every \a step metres of arc along \a piece, facing along it. */
    void
    addPosesAlong (const std::vector<Eigen::Vector3f>& piece, double step, PoseVector& poses)
    {
      if (piece.size () < 2)
        return;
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
      const bool numeric = parse::parseNumberList (line, v);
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
    const Adjacency adjacency (centre_line);
    // The pieces to drive, each a polyline; scans every `step` metres of arc within a piece.
    std::vector<std::vector<Eigen::Vector3f> > pieces;
    if (route == Route::MainRoute)
      pieces.push_back (mainRoutePiece (adjacency));
    else
      pieces = depthFirstPieces (adjacency);
    for (const auto& piece : pieces)
      addPosesAlong (piece, step, poses);
    return (poses);
  }
} // namespace pcl_frontier
