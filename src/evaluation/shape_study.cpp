/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/evaluation/shape_study.h>

#include <pcl_frontier/features/mean_vector_estimation.h>

#include <pcl/console/print.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace pcl_frontier
{
  namespace
  {
    using Point = pcl::PointXYZ;

    /** Scores of every point of \a cloud, searching \a tree (already built on \a cloud). */
    std::vector<float>
    scoreWithTree (const pcl::PointCloud<Point>::ConstPtr& cloud,
                   const pcl::search::KdTree<Point>::Ptr& tree, double radius, ScoreMethod method,
                   unsigned int nr_threads)
    {
      MeanVectorEstimation<Point> estimation (nr_threads);
      estimation.setInputCloud (cloud);
      estimation.setSearchMethod (tree);
      estimation.setRadiusSearch (radius);
      estimation.setPlaneProjection (method == ScoreMethod::Projected);
      pcl::PointCloud<FrontierScore> output;
      estimation.compute (output);
      std::vector<float> scores;
      if (output.size () != cloud->size ())
        return (scores);
      scores.reserve (output.size ());
      for (const auto& p : output)
        scores.push_back (p.score);
      return (scores);
    }
  } // namespace

  std::string
  scoreMethodName (ScoreMethod method)
  {
    return (method == ScoreMethod::Plain ? "plain" : "projected");
  }

  std::vector<float>
  computeShapeScores (const LabelledCloud& shape, double radius, ScoreMethod method,
                      unsigned int nr_threads)
  {
    if (!shape.cloud || shape.cloud->empty ())
    {
      PCL_ERROR ("[pcl_frontier::computeShapeScores] The shape has no points.\n");
      return {};
    }
    if (!(radius > 0.0) || !std::isfinite (radius))
    {
      PCL_ERROR ("[pcl_frontier::computeShapeScores] Invalid local neighbourhood radius LNR = %g "
                 "m: it must be positive and finite.\n",
                 radius);
      return {};
    }
    pcl::search::KdTree<Point>::Ptr tree (new pcl::search::KdTree<Point> (false));
    tree->setInputCloud (shape.cloud);
    return (scoreWithTree (shape.cloud, tree, radius, method, nr_threads));
  }

  std::vector<std::uint8_t>
  classifyScores (const std::vector<float>& scores, const std::vector<std::uint8_t>& truth,
                  double threshold)
  {
    std::vector<std::uint8_t> classes (std::min (scores.size (), truth.size ()));
    for (std::size_t i = 0; i < classes.size (); ++i)
    {
      const bool positive = scores[i] > threshold; // false for NaN
      classes[i] = static_cast<std::uint8_t> ((truth[i] ? 2 : 0) | (positive ? 1 : 0));
    }
    return (classes);
  }

  void
  nearOptimalThresholds (const RocCurve& curve, double tolerance, double& low, double& high)
  {
    low = high = std::numeric_limits<double>::quiet_NaN ();
    if (curve.points.empty ())
      return;
    const double best = curve.best.tpr - curve.best.fpr;
    for (const auto& p : curve.points)
      if (p.tpr - p.fpr >= best - tolerance && std::isfinite (p.threshold))
      {
        low = std::isnan (low) ? p.threshold : std::min (low, p.threshold);
        high = std::isnan (high) ? p.threshold : std::max (high, p.threshold);
      }
  }

  const ShapeStudyCell*
  findStudyCell (const std::vector<ShapeStudyCell>& cells, Shape shape, double ratio,
                 ScoreMethod method)
  {
    for (const auto& cell : cells)
      if (cell.shape == shape && cell.method == method && std::abs (cell.ratio - ratio) < 1e-9)
        return (&cell);
    return (nullptr);
  }

  ShapeStudySummary
  meanOverShapes (const std::vector<ShapeStudyCell>& cells, double ratio, ScoreMethod method)
  {
    ShapeStudySummary mean;
    for (const auto& cell : cells)
    {
      if (cell.method != method || std::abs (cell.ratio - ratio) >= 1e-9)
        continue;
      mean.auc += cell.roc.auc;
      mean.best_threshold += cell.roc.best.threshold;
      mean.tpr += cell.roc.best.tpr;
      mean.fpr += cell.roc.best.fpr;
      ++mean.shapes;
    }
    const double n = mean.shapes > 0 ? static_cast<double> (mean.shapes)
                                     : std::numeric_limits<double>::quiet_NaN ();
    mean.auc /= n;
    mean.best_threshold /= n;
    mean.tpr /= n;
    mean.fpr /= n;
    return (mean);
  }

  std::vector<double>
  ShapeStudy::publishedRatios ()
  {
    return (std::vector<double>{1.5, 2.12, 2.75, 3.38, 4.0});
  }

  bool
  ShapeStudy::checkParameters () const
  {
    const double mpd = min_point_distance_;
    if (!(mpd > 0.0) || !std::isfinite (mpd))
    {
      PCL_ERROR ("[pcl_frontier::ShapeStudy::compute] Invalid minimal point distance MPD = %g m: "
                 "it must be positive and finite.\n",
                 mpd);
      return (false);
    }
    if (!(darts_per_area_ > 0.0) || !std::isfinite (darts_per_area_))
    {
      PCL_ERROR ("[pcl_frontier::ShapeStudy::compute] Invalid number of darts per MPD^2 %g: it "
                 "must be positive.\n",
                 darts_per_area_);
      return (false);
    }
    if (!(noise_sigma_ >= 0.0) || !std::isfinite (noise_sigma_))
    {
      PCL_ERROR ("[pcl_frontier::ShapeStudy::compute] Invalid noise standard deviation %g m: it "
                 "must be >= 0.\n",
                 noise_sigma_);
      return (false);
    }
    if (ratios_.empty () || shapes_.empty () || methods_.empty () || seeds_ == 0)
    {
      PCL_ERROR ("[pcl_frontier::ShapeStudy::compute] Nothing to compute: %zu ratios, %zu shapes, "
                 "%zu methods, %u seeds (each must be at least 1).\n",
                 ratios_.size (), shapes_.size (), methods_.size (), seeds_);
      return (false);
    }
    for (const double r : ratios_)
      if (!(r > 1.0) || !std::isfinite (r))
      {
        PCL_ERROR ("[pcl_frontier::ShapeStudy::compute] Invalid ratio r = LNR / MPD = %g: it must "
                   "exceed 1 (LNR must be larger than MPD).\n",
                   r);
        return (false);
      }

    return (true);
  }

  bool
  ShapeStudy::poolSeeds (ShapeGenerator& generator, Shape shape, std::size_t total,
                         std::size_t& done, std::vector<std::vector<float> >& pooled_scores,
                         std::vector<std::uint8_t>& pooled_labels) const
  {
    const double mpd = min_point_distance_;
    char step[160];
    for (unsigned int s = 0; s < seeds_; ++s)
    {
      generator.setSeed (first_seed_ + s);
      const LabelledCloud sample = generator.generate (shape);
      if (sample.cloud->empty ())
      {
        PCL_ERROR ("[pcl_frontier::ShapeStudy::compute] The %s sampled at MPD = %g m has no "
                   "points.\n",
                   shapeName (shape).c_str (), mpd);
        return (false);
      }
      pooled_labels.insert (pooled_labels.end (), sample.frontier.begin (), sample.frontier.end ());
      pcl::search::KdTree<Point>::Ptr tree (new pcl::search::KdTree<Point> (false));
      tree->setInputCloud (sample.cloud);
      for (std::size_t ri = 0; ri < ratios_.size (); ++ri)
        for (std::size_t mi = 0; mi < methods_.size (); ++mi)
        {
          const std::vector<float> scores =
            scoreWithTree (sample.cloud, tree, ratios_[ri] * mpd, methods_[mi], threads_);
          if (scores.size () != sample.cloud->size ())
          {
            PCL_ERROR ("[pcl_frontier::ShapeStudy::compute] Scoring the %s failed at r = %g.\n",
                       shapeName (shape).c_str (), ratios_[ri]);
            return (false);
          }
          auto& pool = pooled_scores[ri * methods_.size () + mi];
          pool.insert (pool.end (), scores.begin (), scores.end ());
          ++done;
          if (progress_)
          {
            std::snprintf (step, sizeof (step), "%s seed %u/%u r %.3g %s",
                           shapeName (shape).c_str (), s + 1, seeds_, ratios_[ri],
                           scoreMethodName (methods_[mi]).c_str ());
            progress_ (done, total, step);
          }
        }
    }
    return (true);
  }

  bool
  ShapeStudy::compute (std::vector<ShapeStudyCell>& cells) const
  {
    cells.clear ();
    if (!checkParameters ())
      return (false);
    const double mpd = min_point_distance_;
    ShapeGenerator generator;
    generator.setMinPointDistance (mpd);
    generator.setNoiseStdDev (noise_sigma_);
    generator.setDartsPerArea (darts_per_area_);

    const std::size_t per_shape = ratios_.size () * methods_.size ();
    const std::size_t total = shapes_.size () * seeds_ * per_shape;
    std::size_t done = 0;
    for (const Shape shape : shapes_)
    {
      // Pooled scores and labels of every seed, one pool per (r, method).
      std::vector<std::vector<float> > pooled_scores (per_shape);
      std::vector<std::uint8_t> pooled_labels;
      if (!poolSeeds (generator, shape, total, done, pooled_scores, pooled_labels))
      {
        cells.clear ();
        return (false);
      }
      for (std::size_t ri = 0; ri < ratios_.size (); ++ri)
        for (std::size_t mi = 0; mi < methods_.size (); ++mi)
        {
          ShapeStudyCell cell;
          cell.shape = shape;
          cell.ratio = ratios_[ri];
          cell.method = methods_[mi];
          cell.points = pooled_labels.size ();
          cell.roc = computeRoc (pooled_scores[ri * methods_.size () + mi], pooled_labels);
          cells.push_back (std::move (cell));
        }
    }
    return (true);
  }
} // namespace pcl_frontier
