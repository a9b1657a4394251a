/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file test_shape_study.cpp
 *  \brief ShapeStudy: a small run of the chapter 3 study (one seed, coarse) separates the
 *  frontier of the plane, gives monotone ROC curves and plausible best thresholds; pooling,
 *  averaging and thread independence hold as documented.
 */
#include <pcl_frontier/evaluation/shape_study.h>

#include <pcl/console/print.h>

#include <gtest/gtest.h>

#include <cmath>

using pcl_frontier::ScoreMethod;
using pcl_frontier::Shape;
using pcl_frontier::ShapeStudy;
using pcl_frontier::ShapeStudyCell;

namespace
{
  /** One seed, r in {1.5, 3.5}, every shape, both scores: the small run of the issue. */
  const std::vector<ShapeStudyCell>&
  smallRun ()
  {
    static const std::vector<ShapeStudyCell> cells = []
    {
      ShapeStudy study;
      study.setRatios ({1.5, 3.5});
      study.setNumberOfSeeds (1);
      std::vector<ShapeStudyCell> result;
      EXPECT_TRUE (study.compute (result));
      return (result);
    }();
    return (cells);
  }

  const ShapeStudyCell&
  cellOf (Shape shape, double ratio, ScoreMethod method)
  {
    const ShapeStudyCell* cell = pcl_frontier::findStudyCell (smallRun (), shape, ratio, method);
    EXPECT_NE (cell, nullptr);
    static const ShapeStudyCell empty;
    return (cell ? *cell : empty);
  }

  class QuietPcl : public ::testing::Test
  {
    protected:
      void
      SetUp () override
      {
        level_ = pcl::console::getVerbosityLevel ();
        pcl::console::setVerbosityLevel (pcl::console::L_ALWAYS);
      }
      void
      TearDown () override
      {
        pcl::console::setVerbosityLevel (level_);
      }
      pcl::console::VERBOSITY_LEVEL level_ = pcl::console::L_INFO;
  };
} // namespace

TEST (ShapeStudy, OneCellPerShapeRatioAndMethodInOrder)
{
  const auto& cells = smallRun ();
  ASSERT_EQ (cells.size (), 4u * 2u * 2u);
  std::size_t k = 0;
  for (const Shape shape : pcl_frontier::allShapes ())
    for (const double r : {1.5, 3.5})
      for (const ScoreMethod method : {ScoreMethod::Plain, ScoreMethod::Projected})
      {
        EXPECT_EQ (cells[k].shape, shape);
        EXPECT_DOUBLE_EQ (cells[k].ratio, r);
        EXPECT_EQ (cells[k].method, method);
        EXPECT_EQ (cells[k].points, cells[k].roc.positives + cells[k].roc.negatives);
        EXPECT_GT (cells[k].roc.positives, 0u);
        ++k;
      }
}

TEST (ShapeStudy, PlaneFrontierIsSeparatedAtRatio3_5)
{
  EXPECT_GT (cellOf (Shape::Plane, 3.5, ScoreMethod::Plain).roc.auc, 0.9);
  EXPECT_GT (cellOf (Shape::Plane, 3.5, ScoreMethod::Projected).roc.auc, 0.9);
  // The method's figure 3.3: r = 1.5 classifies far worse than r = 3.5.
  EXPECT_LT (cellOf (Shape::Plane, 1.5, ScoreMethod::Plain).roc.auc,
             cellOf (Shape::Plane, 3.5, ScoreMethod::Plain).roc.auc);
}

TEST (ShapeStudy, EveryRocCurveIsMonotone)
{
  for (const auto& cell : smallRun ())
  {
    const auto& p = cell.roc.points;
    ASSERT_GE (p.size (), 2u);
    EXPECT_EQ (p.front ().tpr, 0.0);
    EXPECT_EQ (p.front ().fpr, 0.0);
    EXPECT_EQ (p.back ().tpr, 1.0);
    EXPECT_EQ (p.back ().fpr, 1.0);
    for (std::size_t i = 1; i < p.size (); ++i)
    {
      EXPECT_LT (p[i].threshold, p[i - 1].threshold) << pcl_frontier::shapeName (cell.shape);
      EXPECT_GE (p[i].tpr, p[i - 1].tpr);
      EXPECT_GE (p[i].fpr, p[i - 1].fpr);
    }
  }
}

TEST (ShapeStudy, BestThresholdAtRatio3_5IsPlausible)
{
  for (const Shape shape : pcl_frontier::allShapes ())
    for (const ScoreMethod method : {ScoreMethod::Plain, ScoreMethod::Projected})
    {
      const double t = cellOf (shape, 3.5, method).roc.best.threshold;
      EXPECT_GE (t, 0.15) << pcl_frontier::shapeName (shape) << " "
                          << pcl_frontier::scoreMethodName (method);
      EXPECT_LE (t, 0.30) << pcl_frontier::shapeName (shape) << " "
                          << pcl_frontier::scoreMethodName (method);
    }
}

TEST (ShapeStudy, ProjectionRemovesTheCreasesOfTheCubeAndTunnel)
{
  // The projected score ignores the bending of the surface, so the open box and the tunnel
  // (whose creases the plain score takes for frontiers) classify better with it.
  for (const Shape shape : {Shape::Cube, Shape::Tunnel})
    EXPECT_GT (cellOf (shape, 3.5, ScoreMethod::Projected).roc.auc,
               cellOf (shape, 3.5, ScoreMethod::Plain).roc.auc)
      << pcl_frontier::shapeName (shape);
}

TEST (ShapeStudy, NearOptimalBandHoldsTheBestThreshold)
{
  for (const auto& cell : smallRun ())
  {
    double low, high;
    pcl_frontier::nearOptimalThresholds (cell.roc, 0.01, low, high);
    EXPECT_LE (low, cell.roc.best.threshold);
    EXPECT_GE (high, cell.roc.best.threshold);
    double low0, high0; // a zero tolerance keeps the points with the best J only
    pcl_frontier::nearOptimalThresholds (cell.roc, 0.0, low0, high0);
    EXPECT_GE (low0, low);
    EXPECT_LE (high0, high);
    EXPECT_EQ (high0, cell.roc.best.threshold); // the best is the highest threshold on ties
  }
  double low, high;
  pcl_frontier::nearOptimalThresholds (pcl_frontier::RocCurve (), 0.01, low, high);
  EXPECT_TRUE (std::isnan (low) && std::isnan (high));
}

TEST (ShapeStudy, FewerDartsGiveSparserShapes)
{
  ShapeStudy study;
  study.setShapes ({Shape::Plane});
  study.setRatios ({3.0});
  study.setMethods ({ScoreMethod::Plain});
  study.setNumberOfSeeds (1);
  std::vector<ShapeStudyCell> dense, sparse;
  ASSERT_TRUE (study.compute (dense));
  study.setDartsPerArea (1.0);
  ASSERT_TRUE (study.compute (sparse));
  EXPECT_LT (sparse[0].points, dense[0].points);
  // Saturated dart throwing on the 3 x 3 m plane: about 0.66 points per MPD^2 (0.55 to 0.75:
  // random sequential adsorption saturates at 0.547 of the area covered by discs of radius
  // MPD / 2, i.e. 0.70 points per MPD^2, and 30 darts per MPD^2 come close to it).
  const double density = dense[0].points / (9.0 / (0.1 * 0.1));
  EXPECT_GT (density, 0.55);
  EXPECT_LT (density, 0.75);
}

TEST (ShapeStudy, PlainAndProjectedAgreeOnThePlane)
{
  // score^2 = projected^2 + (plane distance / LNR)^2 and a flat plane has no plane distance.
  pcl_frontier::ShapeGenerator generator;
  const auto plane = generator.generate (Shape::Plane);
  const auto plain = pcl_frontier::computeShapeScores (plane, 0.35, ScoreMethod::Plain, 1);
  const auto projected = pcl_frontier::computeShapeScores (plane, 0.35, ScoreMethod::Projected, 1);
  ASSERT_EQ (plain.size (), plane.cloud->size ());
  ASSERT_EQ (projected.size (), plain.size ());
  for (std::size_t i = 0; i < plain.size (); ++i)
    EXPECT_NEAR (plain[i], projected[i], 1e-5);
}

TEST (ShapeStudy, PoolsTheSeedsIntoOneRoc)
{
  ShapeStudy study;
  study.setShapes ({Shape::Sphere});
  study.setRatios ({2.75});
  study.setMethods ({ScoreMethod::Plain});
  study.setNumberOfSeeds (2);
  study.setFirstSeed (7);
  std::vector<ShapeStudyCell> cells;
  ASSERT_TRUE (study.compute (cells));
  ASSERT_EQ (cells.size (), 1u);

  // Reference: the scores and labels of seeds 7 and 8, concatenated.
  std::vector<float> scores;
  std::vector<std::uint8_t> labels;
  pcl_frontier::ShapeGenerator generator;
  for (const std::uint32_t seed : {7u, 8u})
  {
    generator.setSeed (seed);
    const auto sphere = generator.generate (Shape::Sphere);
    const auto s = pcl_frontier::computeShapeScores (sphere, 0.275, ScoreMethod::Plain, 1);
    scores.insert (scores.end (), s.begin (), s.end ());
    labels.insert (labels.end (), sphere.frontier.begin (), sphere.frontier.end ());
  }
  const auto reference = pcl_frontier::computeRoc (scores, labels);
  EXPECT_EQ (cells[0].points, scores.size ());
  EXPECT_EQ (cells[0].roc.positives, reference.positives);
  EXPECT_EQ (cells[0].roc.points.size (), reference.points.size ());
  EXPECT_DOUBLE_EQ (cells[0].roc.auc, reference.auc);
  EXPECT_DOUBLE_EQ (cells[0].roc.best.threshold, reference.best.threshold);
}

TEST (ShapeStudy, ClassifyingAtTheBestThresholdGivesItsRates)
{
  pcl_frontier::ShapeGenerator generator;
  const auto tunnel = generator.generate (Shape::Tunnel);
  const auto scores = pcl_frontier::computeShapeScores (tunnel, 0.3, ScoreMethod::Projected, 1);
  const auto roc = pcl_frontier::computeRoc (scores, tunnel.frontier);
  const auto classes = pcl_frontier::classifyScores (scores, tunnel.frontier, roc.best.threshold);
  std::size_t counts[4] = {0, 0, 0, 0}; // TN, FP, FN, TP
  for (const auto c : classes)
    ++counts[c];
  EXPECT_EQ (counts[2] + counts[3], roc.positives);
  EXPECT_EQ (counts[0] + counts[1], roc.negatives);
  EXPECT_DOUBLE_EQ (static_cast<double> (counts[3]) / roc.positives, roc.best.tpr);
  EXPECT_DOUBLE_EQ (static_cast<double> (counts[1]) / roc.negatives, roc.best.fpr);
}

TEST (ShapeStudy, MeanRowAveragesTheShapes)
{
  const auto mean = pcl_frontier::meanOverShapes (smallRun (), 3.5, ScoreMethod::Plain);
  EXPECT_EQ (mean.shapes, 4u);
  double auc = 0.0, threshold = 0.0, tpr = 0.0, fpr = 0.0;
  for (const Shape shape : pcl_frontier::allShapes ())
  {
    const auto& roc = cellOf (shape, 3.5, ScoreMethod::Plain).roc;
    auc += roc.auc / 4.0;
    threshold += roc.best.threshold / 4.0;
    tpr += roc.best.tpr / 4.0;
    fpr += roc.best.fpr / 4.0;
  }
  EXPECT_NEAR (mean.auc, auc, 1e-12);
  EXPECT_NEAR (mean.best_threshold, threshold, 1e-12);
  EXPECT_NEAR (mean.tpr, tpr, 1e-12);
  EXPECT_NEAR (mean.fpr, fpr, 1e-12);
  EXPECT_EQ (pcl_frontier::meanOverShapes (smallRun (), 9.0, ScoreMethod::Plain).shapes, 0u);
  EXPECT_TRUE (
    std::isnan (pcl_frontier::meanOverShapes (smallRun (), 9.0, ScoreMethod::Plain).auc));
}

TEST (ShapeStudy, SameResultForEveryThreadCount)
{
  ShapeStudy study;
  study.setShapes ({Shape::Cube});
  study.setRatios ({2.12, 4.0});
  study.setNumberOfSeeds (1);
  std::vector<ShapeStudyCell> one, two;
  study.setNumberOfThreads (1);
  ASSERT_TRUE (study.compute (one));
  study.setNumberOfThreads (2);
  ASSERT_TRUE (study.compute (two));
  ASSERT_EQ (one.size (), two.size ());
  for (std::size_t i = 0; i < one.size (); ++i)
  {
    EXPECT_EQ (one[i].roc.auc, two[i].roc.auc);
    EXPECT_EQ (one[i].roc.best.threshold, two[i].roc.best.threshold);
    EXPECT_EQ (one[i].roc.points.size (), two[i].roc.points.size ());
  }
}

TEST (ShapeStudy, ReportsProgressUpToTheTotal)
{
  ShapeStudy study;
  study.setShapes ({Shape::Plane, Shape::Sphere});
  study.setRatios ({2.0, 3.0, 4.0});
  study.setNumberOfSeeds (2);
  std::size_t calls = 0, last_done = 0, last_total = 0;
  study.setProgressCallback (
    [&] (std::size_t done, std::size_t total, const std::string&)
    {
      EXPECT_EQ (done, last_done + 1);
      last_done = done;
      last_total = total;
      ++calls;
    });
  std::vector<ShapeStudyCell> cells;
  ASSERT_TRUE (study.compute (cells));
  EXPECT_EQ (last_total, 2u * 2u * 3u * 2u); // shapes x seeds x ratios x methods
  EXPECT_EQ (calls, last_total);
  EXPECT_EQ (last_done, last_total);
}

TEST_F (QuietPcl, InvalidParametersGiveNoCells)
{
  std::vector<ShapeStudyCell> cells (3);
  ShapeStudy study;
  study.setRatios ({1.0}); // LNR = MPD
  EXPECT_FALSE (study.compute (cells));
  EXPECT_TRUE (cells.empty ());

  study.setRatios ({3.0});
  study.setMinPointDistance (0.0);
  EXPECT_FALSE (study.compute (cells));
  study.setMinPointDistance (std::nan (""));
  EXPECT_FALSE (study.compute (cells));

  study.setMinPointDistance (0.1);
  study.setNumberOfSeeds (0);
  EXPECT_FALSE (study.compute (cells));

  study.setNumberOfSeeds (1);
  study.setNoiseStdDev (-0.01);
  EXPECT_FALSE (study.compute (cells));

  study.setNoiseStdDev (0.0);
  study.setDartsPerArea (0.0);
  EXPECT_FALSE (study.compute (cells));

  study.setDartsPerArea (30.0);
  study.setShapes ({});
  EXPECT_FALSE (study.compute (cells));
  EXPECT_TRUE (cells.empty ());

  pcl_frontier::ShapeGenerator generator;
  EXPECT_TRUE (
    pcl_frontier::computeShapeScores (generator.generate (Shape::Plane), -1.0, ScoreMethod::Plain)
      .empty ());
}
