/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file cloud_io.h
 *  \brief Loading a PCD map of float or double coordinates (the latter around a local origin)
 *  and writing PCD and text files without ever leaving a partial file.
 */
#pragma once

#include <pcl/PCLPointCloud2.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>

#include <string>

namespace pcl_frontier
{
  namespace io
  {
    /** \brief A map as read from a PCD file: all its fields, and its x y z as floats relative
      * to a local origin. */
    struct LoadedCloud
    {
        /** \brief Every field of the file, untouched (its x y z in the file's frame and type). */
        pcl::PCLPointCloud2 blob;
        /** \brief x y z - local_origin, as floats, in metres: what the library works on. */
        pcl::PointCloud<pcl::PointXYZ>::Ptr xyz;
        /** \brief Where xyz's origin lies in the file's frame, in metres: zero for float x y z;
          * for double x y z (SIZE 8, UTM-scale maps) the first finite point rounded to whole
          * metres, so that float keeps sub-micrometre resolution near the map. */
        Eigen::Vector3d local_origin = Eigen::Vector3d::Zero ();
        /** \brief The file's sensor origin (VIEWPOINT, metres), written back with every output;
          * zero by default. */
        Eigen::Vector4f origin = Eigen::Vector4f::Zero ();
        /** \brief The file's sensor orientation, written back with every output; identity by
          * default. */
        Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity ();
    };

    /** \brief Load \a file (ascii, binary or binary_compressed; organized or not) that has x y z
      * fields of type float or double. The file is read by readPcdFile (io/pcd_reader.h), never
      * by pcl::PCDReader, which trusts the header.
      * \return an empty string on success, else one line naming the file and what is wrong */
    std::string
    loadCloud (const std::string& file, LoadedCloud& cloud);

    /** \brief Write \a blob as binary PCD to \a file, with \a frame's origin and orientation,
      * through a temporary file in the same folder and a rename, so that no partial file is
      * ever left.
      * \return an empty string on success, else one error line */
    std::string
    saveCloud (const std::string& file, const pcl::PCLPointCloud2& blob, const LoadedCloud& frame);

    /** \brief The x y z fields of \a cloud's blob alone, in the file's own type and frame, for
      * outputs that give every input point. */
    pcl::PCLPointCloud2
    xyzFields (const LoadedCloud& cloud);

    /** \brief Write \a text to \a file through a temporary file and a rename.
      * \return an empty string on success, else one error line */
    std::string
    saveText (const std::string& file, const std::string& text);
  } // namespace io
} // namespace pcl_frontier
