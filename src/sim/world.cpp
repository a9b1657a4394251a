/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/sim/world.h>

#include <pcl/PCLPointField.h>
#include <pcl/console/print.h>
#include <pcl/conversions.h>
#include <pcl/io/vtk_lib_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>

#include <fstream>

namespace pcl_frontier
{
  float
  passageLength (const CentreLine::Edge& edge)
  {
    double length = 0.0;
    for (std::size_t i = 1; i < edge.points.size (); ++i)
      length += static_cast<double> ((edge.points[i] - edge.points[i - 1]).norm ());
    return (static_cast<float> (length));
  }

  float
  passageLength (const CentreLine& centre_line)
  {
    double length = 0.0;
    for (const auto& edge : centre_line.edges)
      length += static_cast<double> (passageLength (edge));
    return (static_cast<float> (length));
  }

  double
  World::area () const
  {
    double total = 0.0;
    for (const auto& t : triangles)
      total +=
        0.5 * static_cast<double> (
                (vertices[t[1]] - vertices[t[0]]).cross (vertices[t[2]] - vertices[t[0]]).norm ());
    return (total);
  }

  void
  World::getBounds (Eigen::Vector3f& min_pt, Eigen::Vector3f& max_pt) const
  {
    if (vertices.empty ())
    {
      min_pt.setZero ();
      max_pt.setZero ();
      return;
    }
    min_pt = max_pt = vertices.front ();
    for (const auto& v : vertices)
    {
      min_pt = min_pt.cwiseMin (v);
      max_pt = max_pt.cwiseMax (v);
    }
  }

  void
  World::toPolygonMesh (pcl::PolygonMesh& mesh) const
  {
    pcl::PointCloud<pcl::PointXYZ> cloud;
    cloud.resize (vertices.size ());
    for (std::size_t i = 0; i < vertices.size (); ++i)
      cloud[i].getVector3fMap () = vertices[i];
    pcl::toPCLPointCloud2 (cloud, mesh.cloud);
    mesh.polygons.resize (triangles.size ());
    for (std::size_t i = 0; i < triangles.size (); ++i)
      mesh.polygons[i].vertices.assign (triangles[i].begin (), triangles[i].end ());
  }

  bool
  World::fromPolygonMesh (const pcl::PolygonMesh& mesh)
  {
    vertices.clear ();
    triangles.clear ();
    centre_line = CentreLine ();
    bool has_x = false, has_y = false, has_z = false;
    for (const auto& field : mesh.cloud.fields)
    {
      has_x |= field.name == "x";
      has_y |= field.name == "y";
      has_z |= field.name == "z";
    }
    if (!(has_x && has_y && has_z))
    {
      PCL_ERROR ("[pcl_frontier::World::fromPolygonMesh] The mesh has no x y z vertex fields.\n");
      return (false);
    }
    pcl::PointCloud<pcl::PointXYZ> cloud;
    pcl::fromPCLPointCloud2 (mesh.cloud, cloud);
    vertices.resize (cloud.size ());
    for (std::size_t i = 0; i < cloud.size (); ++i)
      vertices[i] = cloud[i].getVector3fMap ();
    const auto n = static_cast<std::uint32_t> (vertices.size ());
    for (const auto& polygon : mesh.polygons)
    {
      const auto& v = polygon.vertices;
      if (v.size () < 3)
        continue;
      bool in_range = true;
      for (const auto index : v)
        in_range &= index >= 0 && static_cast<std::uint32_t> (index) < n;
      if (!in_range)
        continue;
      for (std::size_t k = 1; k + 1 < v.size (); ++k)
        triangles.push_back (Triangle{static_cast<std::uint32_t> (v[0]),
                                      static_cast<std::uint32_t> (v[k]),
                                      static_cast<std::uint32_t> (v[k + 1])});
    }
    if (triangles.empty ())
    {
      PCL_ERROR ("[pcl_frontier::World::fromPolygonMesh] The mesh has no triangle.\n");
      return (false);
    }
    return (true);
  }

  bool
  loadWorld (const std::string& file, World& world)
  {
    world = World ();
    if (!std::ifstream (file).good ())
    {
      PCL_ERROR ("[pcl_frontier::loadWorld] Cannot read the mesh file '%s'.\n", file.c_str ());
      return (false);
    }
    pcl::PolygonMesh mesh;
    if (pcl::io::loadPolygonFile (file, mesh) == 0 || mesh.polygons.empty ())
    {
      PCL_ERROR ("[pcl_frontier::loadWorld] '%s' is not a PLY, OBJ, STL or VTK mesh with "
                 "polygons.\n",
                 file.c_str ());
      return (false);
    }
    if (!world.fromPolygonMesh (mesh))
    {
      PCL_ERROR ("[pcl_frontier::loadWorld] '%s' holds no usable triangle.\n", file.c_str ());
      world = World ();
      return (false);
    }
    world.name = file;
    return (true);
  }
} // namespace pcl_frontier
