/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/common/point_types.h>
#include <pcl_frontier/evaluation/impl/free_space_filter.hpp>

#include <pcl/impl/instantiate.hpp>

#ifndef PCL_NO_PRECOMPILE
PCL_INSTANTIATE (FreeSpaceTest, PCL_FRONTIER_XYZ_POINT_TYPES)
#endif
