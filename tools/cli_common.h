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

#include <pcl_frontier/common/parse.h>
#include <pcl_frontier/filters/frontier_defaults.h>
#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/io/cloud_io.h>

#include <pcl/PCLPointCloud2.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>

#include <condition_variable>
#include <map>
#include <mutex>
#include <string>
#include <thread>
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

  /** Parse "-name value" as a number (NaN and infinities pass, for the library's checks to
    * name); false (after one error line) when the value is present but is not a number.
    * \a value is left alone when the option is absent. */
  bool
  parseNumber (int argc, char** argv, const char* name, double& value);

  /** The neighbour searches of the tools' -search and --search. */
  enum class SearchKind
  {
    /** pcl_frontier::search::CellHash, the block-wise fast path. */
    CellHash,
    /** PCL's KdTreeFLANN; the same results. */
    KdTree
  };

  /** The names of the searches, as -search and --search take them. */
  constexpr pcl_frontier::parse::EnumName<SearchKind> kSearchNames[] = {
    {SearchKind::CellHash, "cell_hash"}, {SearchKind::KdTree, "kdtree"}};

  /** The detector's options, shared by every CLI that detects frontiers; the method's defaults
    * are pcl_frontier::FrontierDefaults'. */
  struct DetectionOptions
  {
      /** -mpd, -radius, -thresh: MPD and LNR in metres, T. */
      pcl_frontier::FrontierParameters parameters;
      /** -filter: none, count, plane_distance, plane_projection, hole, or a comma-separated
        * chain. */
      std::string filter_names = pcl_frontier::FrontierDefaults::filter_chain;
      /** -count_thresh: T_points, in points (0: derived from LNR and MPD). */
      double count_threshold = pcl_frontier::FrontierDefaults::count_threshold;
      /** -plane_dist: T_f, in metres. */
      double plane_distance_threshold = pcl_frontier::FrontierDefaults::plane_distance_threshold;
      /** -projected_thresh: T_p. */
      double projected_threshold = pcl_frontier::FrontierDefaults::projected_threshold;
      /** -threads: OpenMP threads (0: all cores). */
      unsigned int threads = 0;
      /** -search: cell_hash (default, the fast path) or kdtree (PCL's KdTreeFLANN); the
        * results are identical. */
      SearchKind search = SearchKind::CellHash;
      /** -voxel: the leaf size of a pcl::VoxelGrid applied to the input before detection, in
        * metres; 0 (the default) detects on the input's own points. */
      double voxel_leaf = 0.0;
      /** -score: the deciding score, plain (the method's ||P_t - P_m|| / LNR against T),
        * or confidence (pcl_frontier::kFrontierDecisionNames). */
      pcl_frontier::FrontierDecision score = pcl_frontier::FrontierDefaults::decision;
      /** -score_thresh: the threshold of the confidence decision. */
      double score_threshold = pcl_frontier::FrontierDefaults::confidence_threshold;
  };

  /** Read -radius -mpd -thresh -filter -count_thresh -plane_dist -projected_thresh -threads
    * -search -voxel -score -score_thresh. */
  bool
  parseDetectionOptions (int argc, char** argv, DetectionOptions& options);

  /** Print the help lines of the options parseDetectionOptions reads, with their defaults;
    * \a default_filter is the tool's default for -filter. */
  void
  printDetectionOptionsHelp (const char* default_filter);

  /** Print " (filter: F, LNR R m, MPD M m, T T" of \a options, for a tool's summary line. */
  void
  printDetectionSettings (const DetectionOptions& options);

  /** Set the parameters and the filter chain of \a detector; false on an unknown filter name. */
  bool
  configureDetector (const DetectionOptions& options,
                     pcl_frontier::FrontierDetection<pcl::PointXYZ>& detector);

  using pcl_frontier::io::LoadedCloud;

  /** Load \a file with pcl_frontier::io::loadCloud; false after its error line. */
  bool
  loadCloud (const std::string& file, LoadedCloud& cloud);

  /** Write \a blob with pcl_frontier::io::saveCloud; false after its error line. */
  bool
  saveCloud (const std::string& file, const pcl::PCLPointCloud2& blob, const LoadedCloud& frame);

  /** Replace \a cloud by pcl::VoxelGrid at \a leaf metres of its points: xyz becomes the voxel
    * centroids, blob their x y z alone in the file's type and frame (the other fields are
    * dropped). False after one error line when the leaf is too small for the cloud's extent. */
  bool
  voxelise (double leaf, LoadedCloud& cloud);

  /** Measure the spacing of \a detector's input on a sample (its own search, which the detection
    * then reuses) and print a warning on stderr when the data or the parameters do not fit the
    * method, naming the measured values and the options that fix it; the detector's own
    * PCL_WARN is turned off. Changes no result. */
  void
  warnIfUnfitData (const DetectionOptions& options,
                   pcl_frontier::FrontierDetection<pcl::PointXYZ>& detector);

  /** Load \a file into \a input (voxelised with -voxel), configure \a detector with \a options,
    * give it the cloud and warn when the data do not fit; false after one error line at the
    * first step that fails. */
  bool
  prepareDetection (const std::string& file, const DetectionOptions& options, LoadedCloud& input,
                    pcl_frontier::FrontierDetection<pcl::PointXYZ>& detector);

  /** While alive, says on stderr every 10 s (the first time after 3 s) how long \a what has run,
    * so that a long run is never silent; a short one prints nothing. */
  class Progress
  {
    public:
      explicit Progress (std::string what);
      ~Progress ();
      Progress (const Progress&) = delete;
      Progress&
      operator= (const Progress&) = delete;

    private:
      std::mutex mutex_;
      std::condition_variable done_signal_;
      bool done_ = false;
      std::thread thread_;
  };

  using pcl_frontier::io::xyzFields;

  /** Write \a text with pcl_frontier::io::saveText; false after its error line. */
  bool
  saveText (const std::string& file, const std::string& text);

  /** Options of the form --name value, by name. */
  using OptionMap = std::map<std::string, std::string>;

  /** Read option \a name of \a options as a finite number into \a value (unchanged when
    * absent); false after one error line naming the option and the text. */
  bool
  number (const OptionMap& options, const std::string& name, double& value);

  /** The same for a whole number in [\a low, \a high]. */
  bool
  integer (const OptionMap& options, const std::string& name, double low, double high,
           double& value);

  /** \a value with 6 significant digits ("nan" for NaN), for CSV files. */
  std::string
  formatNumber (double value);

  /** Draw \a target (a PNG) with gnuplot: \a data goes to a hidden file in \a dir that
    * \a plot (the script after the terminal and output lines) reads as DATA. False, with
    * nothing written, when gnuplot fails; the temporary files are removed either way. */
  bool
  gnuplotPng (const std::string& dir, const std::string& target, const std::string& size,
              const std::string& data, const std::string& plot);
} // namespace pcl_frontier_cli
