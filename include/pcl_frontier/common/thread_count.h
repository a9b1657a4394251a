/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file thread_count.h
 *  \brief threadCount(): the OpenMP thread count that the classes' setNumberOfThreads() sets.
 */
#pragma once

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
} // namespace pcl_frontier
