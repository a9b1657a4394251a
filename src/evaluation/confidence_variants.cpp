/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/evaluation/impl/confidence_variants.hpp>
#include <pcl_frontier/common/point_types.h>

#include <pcl/impl/instantiate.hpp>
#include <pcl/point_types.h>

#ifndef PCL_NO_PRECOMPILE
PCL_INSTANTIATE (computeConfidenceVariantScores, PCL_FRONTIER_XYZ_POINT_TYPES)
#endif
