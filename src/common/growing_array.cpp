/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/common/growing_array.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace
{
  constexpr std::size_t kHugePage = std::size_t (2) << 20;

  std::size_t
  roundUp (std::size_t bytes, std::size_t unit)
  {
    return ((bytes + unit - 1) / unit * unit);
  }

#if defined(__linux__)
  /** A fresh mapping of \a bytes (a multiple of kHugePage) that starts at a huge-page boundary:
    * a larger one trimmed at both ends; MAP_FAILED when the system refuses. */
  void*
  mapAligned (std::size_t bytes)
  {
    void* const raw = ::mmap (nullptr, bytes + kHugePage, PROT_READ | PROT_WRITE,
                              MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (raw == MAP_FAILED)
      return (MAP_FAILED);
    const std::uintptr_t first = reinterpret_cast<std::uintptr_t> (raw);
    const std::uintptr_t begin = roundUp (first, kHugePage);
    if (begin > first)
      ::munmap (raw, begin - first);
    if (first + kHugePage > begin)
      ::munmap (reinterpret_cast<void*> (begin + bytes), first + kHugePage - begin);
    return (reinterpret_cast<void*> (begin));
  }
#endif
} // namespace

void
pcl_frontier::adviseHugePages (void* data, std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (!data || bytes < kHugePage)
    return;
  static const std::uintptr_t page = static_cast<std::uintptr_t> (::sysconf (_SC_PAGESIZE));
  const std::uintptr_t first = reinterpret_cast<std::uintptr_t> (data);
  const std::uintptr_t begin = first & ~(page - 1);
  const std::uintptr_t end = (first + bytes + page - 1) & ~(page - 1);
  ::madvise (reinterpret_cast<void*> (begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

void
pcl_frontier::prefaultPages (void* data, std::size_t bytes, unsigned int threads)
{
#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
  static const std::uintptr_t page = static_cast<std::uintptr_t> (::sysconf (_SC_PAGESIZE));
  constexpr std::uintptr_t huge = kHugePage;
  if (!data || bytes == 0)
    return;
  const std::uintptr_t begin = reinterpret_cast<std::uintptr_t> (data) & ~(page - 1);
  const std::uintptr_t end =
    (reinterpret_cast<std::uintptr_t> (data) + bytes + page - 1) & ~(page - 1);
  // Below a few huge pages one call does it (no thread team for a small array).
  const auto parts = static_cast<std::ptrdiff_t> (bytes < 4 * huge ? 1u : std::max (1u, threads));
#pragma omp parallel for num_threads(parts) schedule(static, 1)
  for (std::ptrdiff_t t = 0; t < parts; ++t)
  {
    const auto cut = [&] (std::ptrdiff_t k)
    {
      if (k == 0)
        return (begin);
      if (k == parts)
        return (end);
      const std::uintptr_t at = begin + (end - begin) / static_cast<std::uintptr_t> (parts) *
                                          static_cast<std::uintptr_t> (k);
      return (std::min (end, std::max (begin, at & ~(huge - 1))));
    };
    const std::uintptr_t lo = cut (t), hi = cut (t + 1);
    if (hi > lo)
      ::madvise (reinterpret_cast<void*> (lo), hi - lo, MADV_POPULATE_WRITE);
  }
#else
  (void)data;
  (void)bytes;
  (void)threads;
#endif
}

void*
pcl_frontier::detail::growStorage (void* data, std::size_t mapped_bytes, std::size_t& bytes)
{
  bytes = roundToPages (bytes);
  void* grown = nullptr;
#if defined(__linux__)
  // From 2 MiB on, whole huge pages at a huge-page boundary: an unaligned mapping keeps up to
  // 2 MiB at each end in small pages, each a separate fault. mremap moves the page table and
  // neither copies nor touches the records already written.
  void* const aligned =
    bytes >= kHugePage ? mapAligned (bytes = roundUp (bytes, kHugePage)) : nullptr;
  if (aligned == MAP_FAILED)
    throw std::bad_alloc ();
  if (!data)
    grown = aligned
              ? aligned
              : ::mmap (nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  else if (aligned)
    grown = ::mremap (data, mapped_bytes, bytes, MREMAP_MAYMOVE | MREMAP_FIXED, aligned);
  else
    grown = ::mremap (data, mapped_bytes, bytes, MREMAP_MAYMOVE);
  if (grown == MAP_FAILED)
  {
    if (aligned)
      ::munmap (aligned, bytes);
    throw std::bad_alloc ();
  }
#else
  (void)mapped_bytes;
  grown = std::realloc (data, bytes);
  if (!grown)
    throw std::bad_alloc ();
#endif
  adviseHugePages (grown, bytes);
  return (grown);
}

bool
pcl_frontier::detail::releasePagesBeyond (void* data, std::size_t used_bytes,
                                          std::size_t mapped_bytes)
{
#if defined(__linux__)
  const std::size_t keep = roundToPages (used_bytes);
  if (data && keep < mapped_bytes)
  {
    ::madvise (static_cast<char*> (data) + keep, mapped_bytes - keep, MADV_DONTNEED);
    return (true);
  }
#else
  (void)data;
  (void)used_bytes;
  (void)mapped_bytes;
#endif
  return (false);
}

void
pcl_frontier::detail::freeStorage (void* data, std::size_t mapped_bytes)
{
#if defined(__linux__)
  ::munmap (data, mapped_bytes);
#else
  (void)mapped_bytes;
  std::free (data);
#endif
}

std::size_t
pcl_frontier::detail::roundToPages (std::size_t bytes)
{
#if defined(__linux__)
  static const std::size_t page = static_cast<std::size_t> (::sysconf (_SC_PAGESIZE));
#else
  constexpr std::size_t page = 4096;
#endif
  return ((bytes + page - 1) / page * page);
}
