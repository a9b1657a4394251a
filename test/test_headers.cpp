/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
// The translation unit that builds the test programs' precompiled headers (test/CMakeLists.txt).
