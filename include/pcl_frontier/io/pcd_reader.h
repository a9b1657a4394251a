/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file pcd_reader.h
 *  \brief A strict PCD reader: the file is checked before anything is
 *  allocated or copied, so a broken or hostile file gives one clear reason and never a crash.
 *
 *  PCL 1.13's pcl::PCDReader trusts the header: an unknown keyword or a missing DATA line
 *  dereferences a null pointer, a negative COUNT reads past its buffers, a header that
 *  announces more points than the file holds allocates the announced size first, and an ASCII
 *  body with a huge token asks std::string for an impossible size (test/fuzz_regressions/ holds
 *  one input of each). This reader parses the file itself and gives, for every file PCL
 *  writes, the pcl::PCLPointCloud2 that pcl::PCDReader gives (test/test_pcd_reader.cpp).
 */
#pragma once

#include <pcl/PCLPointCloud2.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>

namespace pcl_frontier
{
  namespace io
  {
    /** Read a PCD file (header of version 0.6 or 0.7; DATA ascii, binary or binary_compressed)
      * into \a cloud, with its VIEWPOINT as \a origin (w = 0) and \a orientation.
      *
      * Stricter than pcl::PCDReader where PCL guesses: every header line must be a known keyword
      * (VERSION, FIELDS or COLUMNS, SIZE, TYPE, COUNT, WIDTH, HEIGHT, VIEWPOINT, POINTS, DATA;
      * lines starting with # are comments); SIZE and TYPE must name a type PCL has (I or U with
      * 1, 2, 4 or 8 bytes, F with 4 or 8, B with 1); POINTS, when given, must be WIDTH x HEIGHT;
      * an ASCII point line must hold exactly the values the header announces, each in range of
      * its type; a compressed body must decompress to exactly WIDTH x HEIGHT points. Nothing is
      * allocated beyond what the file's size can fill (LZF expands at most 88-fold). Data after
      * the announced points is ignored, as PCL does. is_dense is false when a float value is NaN
      * or infinite, as in PCL.
      *
      * \return an empty string on success; otherwise a short phrase saying what is wrong, fit to
      * follow "not a valid PCD file: " (cloud is then left empty). */
    std::string
    readPcdFile (const std::string& file, pcl::PCLPointCloud2& cloud, Eigen::Vector4f& origin,
                 Eigen::Quaternionf& orientation);
  } // namespace io
} // namespace pcl_frontier
