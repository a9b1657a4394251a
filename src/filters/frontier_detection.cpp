/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/filters/impl/frontier_detection.hpp>

#include <pcl/impl/instantiate.hpp>

#ifndef PCL_NO_PRECOMPILE
PCL_INSTANTIATE (FrontierFilter, PCL_FRONTIER_XYZ_POINT_TYPES)
PCL_INSTANTIATE (FrontierDetection, PCL_FRONTIER_XYZ_POINT_TYPES)
#endif
