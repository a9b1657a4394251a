/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file shape_study.h
 *  \brief ShapeStudy: the method's chapter 3 study on synthetic incomplete shapes, one ROC per
 *  shape, ratio r = LNR / MPD and score (plain or plane-projected), pooled over several seeds
 *  (part of the pcl_frontier::sim library).
 */
#pragma once

#include <pcl_frontier/evaluation/roc.h>
#include <pcl_frontier/sim/shape_generator.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace pcl_frontier
{
  /** \brief Which frontier score a study cell evaluates. */
  enum class ScoreMethod
  {
    /** ||P_t - P_m|| / LNR (MeanVectorEstimation, the method's eq. 2.3). */
    Plain,
    /** The same score after projecting the neighbourhood and P_t onto the plane fitted to the
      * neighbourhood (MeanVectorEstimation::setPlaneProjection (true), section 3.3.2). */
    Projected
  };

  /** \brief Lower-case name of a score method: plain, projected. */
  std::string
  scoreMethodName (ScoreMethod method);

  /** \brief The result for one shape, one ratio r and one score method. */
  struct ShapeStudyCell
  {
      /** \brief The shape. */
      Shape shape = Shape::Plane;
      /** \brief r = LNR / MPD (dimensionless). */
      double ratio = 0.0;
      /** \brief The score evaluated. */
      ScoreMethod method = ScoreMethod::Plain;
      /** \brief The ROC of the score against LabelledCloud::frontier, over the points of every
        * seed pooled together (one curve, not an average of curves). */
      RocCurve roc;
      /** \brief Number of points pooled (all seeds). */
      std::size_t points = 0;
  };

  /** \brief Mean of the AUC, best threshold, TPR and FPR over the shapes of a study for one
    * ratio and method (the "mean" row of the method's table 3.2). */
  struct ShapeStudySummary
  {
      /** \brief Mean area under the ROC curves. */
      double auc = 0.0;
      /** \brief Mean of the best thresholds by Youden's J. */
      double best_threshold = 0.0;
      /** \brief Mean TPR at the best thresholds. */
      double tpr = 0.0;
      /** \brief Mean FPR at the best thresholds. */
      double fpr = 0.0;
      /** \brief Number of shapes averaged (0 when none matched: all values are then NaN). */
      std::size_t shapes = 0;
  };

  /** \brief The frontier score of every point of \a shape, in point order, with the local
    * neighbourhood radius \a radius (LNR, metres) and \a nr_threads OpenMP threads (0: all
    * cores). Empty (after a PCL_ERROR) when the radius is invalid or the cloud is empty. */
  std::vector<float>
  computeShapeScores (const LabelledCloud& shape, double radius, ScoreMethod method,
                      unsigned int nr_threads = 0);

  /** \brief Classify "score > threshold" against the ground truth: 0 = true negative,
    * 1 = false positive, 2 = false negative, 3 = true positive (bit 1: truth, bit 0: decision).
    * A NaN score is never positive. */
  std::vector<std::uint8_t>
  classifyScores (const std::vector<float>& scores, const std::vector<std::uint8_t>& truth,
                  double threshold);

  /** \brief The range [\a low, \a high] of the thresholds on \a curve whose Youden's J lies
    * within \a tolerance of the best J: how sharply the best threshold is determined. Both are
    * NaN for an empty curve. */
  void
  nearOptimalThresholds (const RocCurve& curve, double tolerance, double& low, double& high);

  /** \brief The cell of \a cells for \a shape, \a ratio (to within 1e-9) and \a method;
    * nullptr when there is none. */
  const ShapeStudyCell*
  findStudyCell (const std::vector<ShapeStudyCell>& cells, Shape shape, double ratio,
                 ScoreMethod method);

  /** \brief The mean over all shapes in \a cells of the cells for \a ratio and \a method. */
  ShapeStudySummary
  meanOverShapes (const std::vector<ShapeStudyCell>& cells, double ratio, ScoreMethod method);

  /** \brief ShapeStudy rebuilds the parameter study of the method's chapter 3: for every shape,
    * every ratio r = LNR / MPD and every score method it samples the shape with several seeds
    * (ShapeGenerator at MPD), scores every point with MeanVectorEstimation at LNR = r * MPD, and
    * computes the ROC of the score against the ground-truth frontier label, with its AUC and
    * the best threshold by Youden's J (computeRoc).
    *
    * The points of all seeds are pooled into one ROC per (shape, r, method): the best threshold
    * is that of the pooled sample, not a mean of per-seed thresholds.
    *
    * Seeds are first_seed, first_seed + 1, ...; the result depends only on the parameters, never
    * on the number of threads.
    *
    * \code
    * pcl_frontier::ShapeStudy study;
    * study.setRatios ({3.5});
    * study.setNumberOfSeeds (1);
    * std::vector<pcl_frontier::ShapeStudyCell> cells;
    * study.compute (cells);
    * \endcode
    * \ingroup evaluation
    * \methodsource
    */
  class ShapeStudy
  {
    public:
      /** \brief Called after every scored (shape, seed, r, method): steps done, steps in
        * total, and what was just done in words. */
      using ProgressCallback =
        std::function<void (std::size_t done, std::size_t total, const std::string& step)>;

      /** \brief The ratios of the method's tables 3.2 and 3.3: 1.5, 2.12, 2.75, 3.38, 4.0. */
      static std::vector<double>
      publishedRatios ();

      /** \brief Set the minimal point distance MPD of the sampled shapes, in metres
        * (default 0.1); LNR = r * MPD. */
      inline void
      setMinPointDistance (double min_point_distance)
      {
        min_point_distance_ = min_point_distance;
      }

      /** \brief Get MPD, in metres. */
      inline double
      getMinPointDistance () const
      {
        return (min_point_distance_);
      }

      /** \brief Set the ratios r = LNR / MPD to evaluate; each must exceed 1 (default:
        * publishedRatios ()). */
      inline void
      setRatios (const std::vector<double>& ratios)
      {
        ratios_ = ratios;
      }

      /** \brief Get the ratios r. */
      inline const std::vector<double>&
      getRatios () const
      {
        return (ratios_);
      }

      /** \brief Set the shapes to evaluate (default: allShapes ()). */
      inline void
      setShapes (const std::vector<Shape>& shapes)
      {
        shapes_ = shapes;
      }

      /** \brief Get the shapes. */
      inline const std::vector<Shape>&
      getShapes () const
      {
        return (shapes_);
      }

      /** \brief Set the score methods to evaluate (default: plain and projected). */
      inline void
      setMethods (const std::vector<ScoreMethod>& methods)
      {
        methods_ = methods;
      }

      /** \brief Get the score methods. */
      inline const std::vector<ScoreMethod>&
      getMethods () const
      {
        return (methods_);
      }

      /** \brief Set the number of seeds pooled per cell, at least 1 (default 10). */
      inline void
      setNumberOfSeeds (unsigned int seeds)
      {
        seeds_ = seeds;
      }

      /** \brief Get the number of seeds. */
      inline unsigned int
      getNumberOfSeeds () const
      {
        return (seeds_);
      }

      /** \brief Set the first seed (default 1); the seeds are first, first + 1, ... */
      inline void
      setFirstSeed (std::uint32_t seed)
      {
        first_seed_ = seed;
      }

      /** \brief Get the first seed. */
      inline std::uint32_t
      getFirstSeed () const
      {
        return (first_seed_);
      }

      /** \brief Set the standard deviation of the Gaussian noise of the sampled shapes, in
        * metres (default 0: none). */
      inline void
      setNoiseStdDev (double sigma)
      {
        noise_sigma_ = sigma;
      }

      /** \brief Get the noise standard deviation, in metres. */
      inline double
      getNoiseStdDev () const
      {
        return (noise_sigma_);
      }

      /** \brief Set the number of darts thrown per MPD^2 of surface (default 30, close to
        * saturation at about 0.66 points per MPD^2); fewer darts give sparser shapes. See
        * ShapeGenerator::setDartsPerArea. */
      inline void
      setDartsPerArea (double darts)
      {
        darts_per_area_ = darts;
      }

      /** \brief Get the number of darts per MPD^2. */
      inline double
      getDartsPerArea () const
      {
        return (darts_per_area_);
      }

      /** \brief Set the number of OpenMP threads of the scoring (0, the default: all cores). */
      inline void
      setNumberOfThreads (unsigned int nr_threads)
      {
        threads_ = nr_threads;
      }

      /** \brief Get the number of OpenMP threads (0: all cores). */
      inline unsigned int
      getNumberOfThreads () const
      {
        return (threads_);
      }

      /** \brief Set the progress callback (default: none). */
      inline void
      setProgressCallback (const ProgressCallback& callback)
      {
        progress_ = callback;
      }

      /** \brief Run the study. \a cells gets one entry per (shape, r, method), ordered by
        * shape, then r, then method, as set. Returns false, with a PCL_ERROR naming the bad
        * value and \a cells empty, when a parameter is invalid. */
      bool
      compute (std::vector<ShapeStudyCell>& cells) const;

    private:
      /** \brief True when MPD, the darts, the noise, the ratios and the counts are valid;
        * otherwise false, with a message. */
      bool
      checkParameters () const;

      /** \brief Sample \a shape once per seed and add its labels to \a pooled_labels and its
        * scores, per (ratio, method), to \a pooled_scores; counts the steps in \a done of
        * \a total for the progress callback. False, with a message, when a sample or a score
        * fails. */
      bool
      poolSeeds (ShapeGenerator& generator, Shape shape, std::size_t total, std::size_t& done,
                 std::vector<std::vector<float> >& pooled_scores,
                 std::vector<std::uint8_t>& pooled_labels) const;

      double min_point_distance_ = FrontierDefaults::min_point_distance;
      std::vector<double> ratios_ = publishedRatios ();
      std::vector<Shape> shapes_ = allShapes ();
      std::vector<ScoreMethod> methods_{ScoreMethod::Plain, ScoreMethod::Projected};
      unsigned int seeds_ = 10;
      std::uint32_t first_seed_ = 1;
      double noise_sigma_ = 0.0;
      double darts_per_area_ = 30.0;
      unsigned int threads_ = 0;
      ProgressCallback progress_;
  };
} // namespace pcl_frontier
