/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file analysis_common.h
 *  \brief What the analysis programs share: their inputs (a simulated organized scan or a PCD
 *  file, the synthetic shape sets of `pcl_frontier_eval --organized shapes`) and the
 *  "AUC / AP" cell of their tables.
 */
#pragma once

#include <pcl_frontier/evaluation/organized_study.h>
#include <pcl_frontier/evaluation/roc.h>
#include <pcl_frontier/sim/scene_generator.h>
#include <pcl_frontier/sim/shape_generator.h>

#include <pcl/io/pcd_io.h>

#include <cstdio>
#include <string>
#include <vector>

namespace analysis
{
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;

  /** Seeds pooled per shape set: 1 to kShapeSeeds. */
  constexpr unsigned int kShapeSeeds = 5;
  /** MPD and LNR of the shape sets, m. */
  constexpr double kShapeMpd = 0.1, kShapeLnr = 0.35;

  /** The scan \a name: "sim:SEED" or "sim:FAMILY:SEED[:SENSOR]" (pcl_frontier::simulateScanSpec,
    * as `pcl_frontier_eval --organized`) or a PCD file; false when it cannot be read. */
  inline bool
  loadScan (const std::string& name, Cloud& scan)
  {
    if (name.rfind ("sim:", 0) != 0)
      return (pcl::io::loadPCDFile (name, scan) >= 0);
    return (pcl_frontier::simulateScanSpec (name, scan));
  }

  /** OrganizedStudy's result on the scan \a name (see loadScan), into \a scan and \a result;
    * without \a boundary_sweep PCL's boundary test runs at one angle only. False on failure. */
  inline bool
  studyScan (const std::string& name, Cloud::Ptr& scan, pcl_frontier::OrganizedStudyResult& result,
             bool boundary_sweep = true)
  {
    scan.reset (new Cloud);
    if (!loadScan (name, *scan))
      return (false);
    pcl_frontier::OrganizedStudy study;
    if (!boundary_sweep)
      study.setBoundaryAngles ({1.2});
    return (study.compute (scan, result));
  }

  /** \a name without its folder and its ".pcd", for a table column. */
  inline std::string
  shortName (const std::string& name)
  {
    std::string out = name.substr (name.find_last_of ('/') + 1);
    if (out.size () > 4 && out.substr (out.size () - 4) == ".pcd")
      out.resize (out.size () - 4);
    return (out);
  }

  /** One synthetic shape at MPD kShapeMpd with Gaussian noise \a noise (m) and \a seed. */
  inline pcl_frontier::LabelledCloud
  shapeCloud (pcl_frontier::Shape shape, double noise, unsigned int seed)
  {
    pcl_frontier::ShapeGenerator generator;
    generator.setMinPointDistance (kShapeMpd);
    generator.setNoiseStdDev (noise);
    generator.setSeed (seed);
    return (generator.generate (shape));
  }

  /** The row name of a shape set: the shape, and the noise when there is one. */
  inline std::string
  shapeSetName (pcl_frontier::Shape shape, double noise)
  {
    return (pcl_frontier::shapeName (shape) + (noise > 0.0 ? " (noise 0.01 m)" : ""));
  }

  /** "AUC / AP" of \a curve, 5 decimals each. */
  inline std::string
  aucAp (const pcl_frontier::RocCurve& curve)
  {
    char text[64];
    std::snprintf (text, sizeof (text), "%.5f / %.5f", curve.auc, curve.average_precision);
    return (text);
  }
} // namespace analysis
