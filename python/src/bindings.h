/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file bindings.h
 *  \brief The parts of the Python module pcl_frontier, each adding its functions and classes.
 */
#pragma once

#include <pybind11/pybind11.h>

namespace pcl_frontier_python
{
  /** \brief detect(), mean_vector(), goals() and the Goal class. */
  void
  addDetection (pybind11::module_& module);

  /** \brief FrontierMap and its Changes. */
  void
  addFrontierMap (pybind11::module_& module);

  /** \brief The submodule sim (the simulated lidar of pcl_frontier_sim), when it is built. */
  void
  addSimulation (pybind11::module_& module);
} // namespace pcl_frontier_python
