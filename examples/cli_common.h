/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file cli_common.h
 *  \brief What the command-line tools share: strict option parsing, the detector's options,
 *  loading a PCD map with clear one-line errors, and writing a PCD without leaving a partial
 *  file behind.
 */
#pragma once

#include <pcl_frontier/frontier_detection.h>

#include <pcl/PCLPointCloud2.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace pcl_frontier_cli
{
  /** Print one error line to stderr (printf format, no trailing newline needed). */
  void
  fail (const char* format, ...);

  /** The arguments that are neither options nor option values, in order. Every option of the
    * tools takes one value, except the switches -h and --help. */
  std::vector<std::string>
  positionalArguments (int argc, char** argv);

  /** Parse "-name value" as a number; false (after one error line) when the value is present
    * but is not a number. \a value is left alone when the option is absent. */
  bool
  parseNumber (int argc, char** argv, const char* name, double& value);

  /** The detector's options, shared by every CLI that detects frontiers. */
  struct DetectionOptions
  {
    pcl_frontier::FrontierParameters parameters;
    /** none, count, plane_distance, plane_projection, or a comma-separated chain. */
    std::string filter_names = "none";
    double count_threshold = 0.0; // 0: derived from LNR and MPD
    double plane_distance_threshold = 0.05;
    double projected_threshold = 0.20;
    unsigned int threads = 0;
    /** Neighbour search: cell_hash (default, the fast path) or kdtree (PCL's KdTreeFLANN);
      * the results are identical. */
    std::string search = "cell_hash";
  };

  /** Read -radius -mpd -thresh -filter -count_thresh -plane_dist -projected_thresh -threads
    * -search. */
  bool
  parseDetectionOptions (int argc, char** argv, DetectionOptions& options);

  /** Print the help lines of the options parseDetectionOptions reads, with their defaults;
    * \a default_filter is the tool's default for -filter. */
  void
  printDetectionOptionsHelp (const char* default_filter);

  /** Set the parameters and the filter chain of \a detector; false on an unknown filter name. */
  bool
  configureDetector (const DetectionOptions& options,
                     pcl_frontier::FrontierDetection<pcl::PointXYZ>& detector);

  /** A map as read from a PCD file: all its fields, and its x y z as floats relative to a
    * local origin. */
  struct LoadedCloud
  {
    /** Every field of the file, untouched (its x y z in the file's frame and type). */
    pcl::PCLPointCloud2 blob;
    /** x y z - local_origin, as floats: what the library works on. */
    pcl::PointCloud<pcl::PointXYZ>::Ptr xyz;
    /** Where xyz's origin lies in the file's frame, in metres: zero for float x y z; for double
      * x y z (SIZE 8, UTM-scale maps) the first finite point rounded to whole metres, so that
      * float keeps sub-micrometre resolution near the map. */
    Eigen::Vector3d local_origin = Eigen::Vector3d::Zero ();
    /** The file's sensor origin and orientation, written back with every output. */
    Eigen::Vector4f origin = Eigen::Vector4f::Zero ();
    Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity ();
  };

  /** Load \a file (ascii, binary or binary_compressed; organized or not) that has x y z fields
    * of type float or double; false after one error line naming the file and what is wrong.
    * The file is read by readPcdFile (pcd_reader.h), never by pcl::PCDReader, which trusts
    * the header. */
  bool
  loadCloud (const std::string& file, LoadedCloud& cloud);

  /** Write \a blob as binary PCD to \a file through a temporary file in the same folder and a
    * rename, so that no partial file is ever left; false after one error line. */
  bool
  saveCloud (const std::string& file, const pcl::PCLPointCloud2& blob, const LoadedCloud& frame);

  /** The x y z fields of \a cloud's blob alone, in the file's own type and frame, for outputs
    * that give every input point. */
  pcl::PCLPointCloud2
  xyzFields (const LoadedCloud& cloud);

  /** Write \a text to \a file through a temporary file and a rename; false after one error
    * line. */
  bool
  saveText (const std::string& file, const std::string& text);
} // namespace pcl_frontier_cli
