/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/filters/impl/frontier_filter.hpp>

#define PCL_INSTANTIATE_FrontierDetection(T) \
  template class PCL_EXPORTS pcl_frontier::FrontierDetection<T>;
