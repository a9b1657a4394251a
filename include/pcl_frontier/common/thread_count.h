/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file thread_count.h
 *  \brief threadCount(): the OpenMP thread count that the classes' setNumberOfThreads() sets;
 *  threadCountForWork(): the share of them a small per-scan step uses.
 */
#pragma once

#include <algorithm>
#include <cstddef>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace pcl_frontier
{
  /** \brief The number of OpenMP threads for a requested count: \a requested itself, or all cores
    * (omp_get_num_procs) for 0; always 1 when the code was built without OpenMP. */
  inline unsigned int
  threadCount (unsigned int requested)
  {
#ifdef _OPENMP
    return (requested == 0 ? static_cast<unsigned int> (omp_get_num_procs ()) : requested);
#else
    (void)requested;
    return (1);
#endif
  }

  /** \brief The fewest points a thread of a per-scan step (PointCloudMap::insert,
    * IncrementalFrontiers::update) is given: below it, starting and joining threads costs more
    * than they save. */
  constexpr std::size_t kMinPointsPerThread = 32768;

  /** \brief The threads for \a points points of work: \a threads, but at most one per
    * kMinPointsPerThread points, and at least one. */
  inline unsigned int
  threadCountForWork (unsigned int threads, std::size_t points)
  {
    const std::size_t wanted = std::max<std::size_t> (1, points / kMinPointsPerThread);
    return (static_cast<unsigned int> (std::min<std::size_t> (std::max (threads, 1u), wanted)));
  }
} // namespace pcl_frontier
