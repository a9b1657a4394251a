/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/common/point_types.h>
#include <pcl_frontier/filters/impl/hole_test.hpp>

#include <pcl/impl/instantiate.hpp>

#ifndef PCL_NO_PRECOMPILE
PCL_INSTANTIATE (HoleTest, PCL_FRONTIER_XYZ_POINT_TYPES)
#endif
