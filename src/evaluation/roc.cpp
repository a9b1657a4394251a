/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/evaluation/roc.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace pcl_frontier
{
  RocCurve
  computeRoc (const std::vector<float>& scores, const std::vector<std::uint8_t>& labels)
  {
    RocCurve curve;
    const std::size_t n = std::min (scores.size (), labels.size ());
    for (std::size_t i = 0; i < n; ++i)
      (labels[i] ? curve.positives : curve.negatives)++;
    if (curve.positives == 0 || curve.negatives == 0 || scores.size () != labels.size ())
    {
      curve.auc = std::numeric_limits<double>::quiet_NaN ();
      curve.average_precision = std::numeric_limits<double>::quiet_NaN ();
      return (curve);
    }

    // Sort by descending score; NaN last (never positive).
    const double lowest = -std::numeric_limits<double>::infinity ();
    auto value = [&] (std::size_t i)
    {
      return (std::isnan (scores[i]) ? lowest : static_cast<double> (scores[i]));
    };
    std::vector<std::size_t> order (n);
    std::iota (order.begin (), order.end (), 0);
    std::stable_sort (order.begin (), order.end (),
                      [&] (std::size_t a, std::size_t b)
                      {
                        return (value (a) > value (b));
                      });

    const double P = static_cast<double> (curve.positives);
    const double N = static_cast<double> (curve.negatives);
    const double top = value (order.front ());
    curve.points.push_back (RocPoint{std::isfinite (top) ? top : 0.0, 0.0, 0.0});
    std::size_t tp = 0, fp = 0;
    // Average precision: one step per distinct score (a tie group is one threshold), the
    // precision of the whole group times the recall it adds.
    curve.average_precision = 0.0;
    for (std::size_t k = 0; k < n;)
    {
      const double s = value (order[k]);
      if (!std::isfinite (s))
        break; // the NaN tail is never classified positive
      const std::size_t tp_before = tp;
      while (k < n && value (order[k]) == s)
        (labels[order[k++]] ? tp : fp)++;
      curve.average_precision += static_cast<double> (tp - tp_before) / P *
                                 (static_cast<double> (tp) / static_cast<double> (tp + fp));
      const double next = k < n ? value (order[k]) : lowest;
      const double threshold = std::isfinite (next) ? 0.5 * (s + next) : s - 1e-6;
      curve.points.push_back (RocPoint{threshold, tp / P, fp / N});
    }
    if (curve.points.back ().tpr < 1.0 || curve.points.back ().fpr < 1.0)
    {
      // The closing point labels everything positive (the NaN tail included).
      curve.average_precision += static_cast<double> (curve.positives - tp) / P * (P / (P + N));
      curve.points.push_back (RocPoint{lowest, 1.0, 1.0});
    }

    curve.auc = 0.0;
    curve.best = curve.points.front ();
    for (std::size_t i = 1; i < curve.points.size (); ++i)
    {
      const RocPoint& a = curve.points[i - 1];
      const RocPoint& b = curve.points[i];
      curve.auc += 0.5 * (b.fpr - a.fpr) * (a.tpr + b.tpr);
      if (b.tpr - b.fpr > curve.best.tpr - curve.best.fpr)
        curve.best = b;
    }
    return (curve);
  }

  std::vector<PrPoint>
  precisionRecall (const std::vector<RocPoint>& points, std::size_t positives,
                   std::size_t negatives)
  {
    std::vector<PrPoint> out;
    const double P = static_cast<double> (positives);
    const double N = static_cast<double> (negatives);
    for (const RocPoint& point : points)
    {
      const double tp = point.tpr * P, fp = point.fpr * N;
      if (!(tp + fp > 0.0))
        continue; // nothing labelled positive: precision undefined, recall 0
      out.push_back (PrPoint{point.threshold, point.tpr, tp / (tp + fp)});
    }
    return (out);
  }

  double
  averagePrecision (const std::vector<RocPoint>& points, std::size_t positives,
                    std::size_t negatives)
  {
    if (positives == 0 || negatives == 0)
      return (std::numeric_limits<double>::quiet_NaN ());
    double ap = 0.0, recall = 0.0;
    for (const PrPoint& point : precisionRecall (points, positives, negatives))
    {
      ap += (point.recall - recall) * point.precision;
      recall = point.recall;
    }
    return (ap);
  }

  RocCurve
  computeSweptRoc (std::vector<RocPoint> points, std::size_t positives, std::size_t negatives)
  {
    RocCurve curve;
    curve.positives = positives;
    curve.negatives = negatives;
    RocPoint origin, corner;
    origin.threshold = std::numeric_limits<double>::infinity ();
    corner.threshold = -std::numeric_limits<double>::infinity ();
    corner.tpr = corner.fpr = 1.0;
    points.push_back (origin);
    points.push_back (corner);
    std::sort (points.begin (), points.end (),
               [] (const RocPoint& a, const RocPoint& b)
               {
                 return (a.fpr < b.fpr || (a.fpr == b.fpr && a.tpr < b.tpr));
               });
    curve.points = points;
    double best_j = -1.0;
    for (std::size_t i = 0; i < points.size (); ++i)
    {
      if (i > 0)
        curve.auc +=
          0.5 * (points[i].fpr - points[i - 1].fpr) * (points[i].tpr + points[i - 1].tpr);
      const double j = points[i].tpr - points[i].fpr;
      if (j > best_j)
      {
        best_j = j;
        curve.best = points[i];
      }
    }
    curve.average_precision = averagePrecision (curve.points, positives, negatives);
    return (curve);
  }

  std::vector<RocPoint>
  thinRoc (const RocCurve& curve, std::size_t count)
  {
    const auto& p = curve.points;
    if (p.size () <= count || count < 3)
      return (p);
    std::vector<RocPoint> out;
    bool best_written = false;
    for (std::size_t k = 0; k < count; ++k)
    {
      const std::size_t i = k * (p.size () - 1) / (count - 1);
      const std::size_t prev = k == 0 ? 0 : (k - 1) * (p.size () - 1) / (count - 1);
      // Keep the best point where it falls between two kept ones.
      if (!best_written && k > 0 && curve.best.threshold < p[prev].threshold &&
          curve.best.threshold > p[i].threshold)
        out.push_back (curve.best);
      if (p[i].threshold == curve.best.threshold)
        best_written = true;
      out.push_back (p[i]);
    }
    return (out);
  }
} // namespace pcl_frontier
