/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file module.cpp
 *  \brief The Python module pcl_frontier: numpy arrays in, numpy arrays out (doc/python.md).
 */
#include "bindings.h"

PYBIND11_MODULE (pcl_frontier, m)
{
  m.doc () = "Exploration frontiers on sparse point-cloud maps (the mean-vector method): "
             "(N, 3) float32 or float64 arrays in, numpy arrays out.";
  m.attr ("__version__") = PCL_FRONTIER_VERSION;
  pcl_frontier_python::addDetection (m);
  pcl_frontier_python::addFrontierMap (m);
  pcl_frontier_python::addSimulation (m);
}
