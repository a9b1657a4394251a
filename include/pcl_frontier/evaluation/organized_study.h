/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file organized_study.h
 *  \brief OrganizedStudy: every score of the project and PCL's NormalEstimationOMP +
 *  BoundaryEstimation on one organized depth scan, judged against the ground truth the scan
 *  carries by itself (part of the pcl_frontier::sim library).
 */
#pragma once

#include <pcl_frontier/evaluation/confidence_variants.h>
#include <pcl_frontier/evaluation/roc.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdint>
#include <string>
#include <vector>

namespace pcl_frontier
{
  /** \brief The ROC of one continuous score of the study. */
  struct OrganizedStudyScore
  {
      /** \brief Name: plain, projected, confidence, confidence_rim, confidence_gap, the parts
        * (missing_area, anisotropy, angular_gap), pcl_boundary. */
      std::string name;
      /** \brief Its ROC against the voxels' ground truth, with the average precision
        * (RocCurve::average_precision) beside the AUC. */
      RocCurve roc;
  };

  /** \brief One binary labelling of the study (a detector with a false-positive filter). */
  struct OrganizedStudyLabels
  {
      /** \brief Name of the detector and filter. */
      std::string name;
      /** \brief True and false positive rates of its labels. */
      double tpr = 0.0, fpr = 0.0;
      /** \brief The AUC of a single operating point, (1 + tpr - fpr) / 2. */
      double auc = 0.0;
      /** \brief Precision TP / (TP + FP) of its labels (NaN when it labels nothing). */
      double precision = 0.0;
      /** \brief 1 where it says frontier, per voxel. */
      std::vector<std::uint8_t> labels;
  };

  /** \brief Everything OrganizedStudy::compute measured on one scan. */
  struct OrganizedStudyResult
  {
      /** \brief Median pixel spacing of the scan, MPD and LNR used, in metres. */
      double pixel_spacing = 0.0, min_point_distance = 0.0, radius = 0.0;
      /** \brief The downsampled scan (pcl::VoxelGrid at MPD). */
      pcl::PointCloud<pcl::PointXYZ>::Ptr voxels;
      /** \brief Ground truth per voxel (1 = frontier). */
      std::vector<std::uint8_t> truth;
      /** \brief Width of the scan in pixels. */
      std::uint32_t image_width = 0;
      /** \brief Voxel of every pixel, -1 for no return. */
      pcl::Indices voxel_of_pixel;
      /** \brief The project's scores and the confidence's research variants, per voxel
        * (computeConfidenceVariantScores()). */
      std::vector<ConfidenceVariantScores> scores;
      /** \brief ROC of every continuous score; the last is PCL's BoundaryEstimation, whose curve
        * has one point per angle threshold of the sweep (the threshold in radians) and whose
        * average precision is the step sum over those points (averagePrecision). */
      std::vector<OrganizedStudyScore> rocs;
      /** \brief The final labels of the detector with each false-positive filter. */
      std::vector<OrganizedStudyLabels> labels;
      /** \brief Time of PCL's normals + boundary sweep and of the project's scores, in ms. */
      double pcl_ms = 0.0, project_ms = 0.0;
  };

  /** \brief OrganizedStudy measures the project on one organized depth scan (the real-data side
    * of doc/real_scans.md): OrganizedGroundTruth labels the pixels and downsamples them with
    * pcl::VoxelGrid at MPD (default: twice the median pixel spacing), LNR = r MPD (default
    * r = 3.5), then on the same voxels:
    * - the ROC of the plain score, the projected score, the frontier confidence, its
    *   rim-localised form (rimConfidence()), its form with the angular gap (gapConfidence())
    *   and the parts missing_area, anisotropy and angular_gap;
    * - the final labels of FrontierDetection (T = 0.22) with no filter, NeighbourCountFilter,
    *   DensityRelativeCountFilter, PlaneDistanceFilter, PlaneProjectionFilter, and of the
    *   confidence decision (threshold 0.5) alone and with NeighbourCountFilter;
    * - PCL's peer: pcl::NormalEstimationOMP (radius LNR) and pcl::BoundaryEstimation (radius
    *   LNR) swept over its angle threshold, one ROC point per threshold.
    * Every score and the sweep get the ROC AUC and the average precision (area under the
    * precision-recall curve, one step per threshold).
    * \ingroup evaluation
    * \beyondmethod{the project's own}
    */
  class OrganizedStudy
  {
    public:
      /** \brief Set MPD in metres; 0 (the default) uses twice the scan's median pixel
        * spacing. */
      inline void
      setMinPointDistance (double mpd)
      {
        mpd_ = mpd;
      }

      /** \brief Set r = LNR / MPD (default 3.5). */
      inline void
      setRatio (double ratio)
      {
        ratio_ = ratio;
      }

      /** \brief Set the number of OpenMP threads (default 0: all cores). */
      inline void
      setNumberOfThreads (unsigned int threads)
      {
        threads_ = threads;
      }

      /** \brief Set the angle thresholds of BoundaryEstimation's sweep, in radians (default
        * 0.05 to 3.10 in steps of 0.05). */
      inline void
      setBoundaryAngles (const std::vector<double>& angles)
      {
        angles_ = angles;
      }

      /** \brief Set the depth jump ratio of the ground truth (default 0.05). */
      inline void
      setDepthJumpRatio (double ratio)
      {
        depth_jump_ratio_ = ratio;
      }

      /** \brief Run the study on \a scan; false (and a PCL_ERROR) when the scan is not organized,
        * has no frontier or no interior voxel, or a parameter is invalid. */
      bool
      compute (const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& scan,
               OrganizedStudyResult& result) const;

      /** \brief Classify the pixels for a picture: 0 no return, 1 true negative, 2 true
        * positive, 3 false positive, 4 false negative, from per-voxel \a predicted labels. */
      static std::vector<std::uint8_t>
      classifyPixels (const OrganizedStudyResult& result,
                      const std::vector<std::uint8_t>& predicted);

    private:
      double mpd_ = 0.0;
      double ratio_ = 3.5;
      unsigned int threads_ = 0;
      double depth_jump_ratio_ = 0.05;
      std::vector<double> angles_;
  };
} // namespace pcl_frontier
