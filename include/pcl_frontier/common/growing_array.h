/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file growing_array.h
 *  \brief GrowingArray: a contiguous array of plain records that grows without copying them,
 *  and the page hints (huge pages, prefaulting) of large arrays. The system calls are in
 *  src/common/growing_array.cpp.
 */
#pragma once

#include <pcl/pcl_macros.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>
#include <type_traits>
#include <utility>

namespace pcl_frontier
{
  /** \brief Ask Linux to back the memory pages that hold [data, data + bytes) with transparent
    * huge pages, so that a first write faults in 2 MiB at once instead of 4 KiB (a fault costs
    * microseconds, more on a busy virtual machine). For ranges of 2 MiB or more; a hint that
    * changes no content, nothing elsewhere. Call it before the range is first written. The
    * advice covers whole pages, so a mapping advised whole stays one mapping (mremap needs
    * that). */
  PCL_EXPORTS void
  adviseHugePages (void* data, std::size_t bytes);

  /** \brief Ask Linux to fault in the memory pages of [data, data + bytes) for writing now, in
    * one call per thread instead of one trap per page at the first write (Linux 5.14 and later;
    * elsewhere, or when refused, nothing happens and the first writes fault as usual). The
    * range is split between \a threads threads at 2 MiB boundaries. Changes no content. */
  PCL_EXPORTS void
  prefaultPages (void* data, std::size_t bytes, unsigned int threads);

  namespace detail
  {
    /** \brief The storage of a GrowingArray (src/common/growing_array.cpp): grow the block
      * \a data of \a mapped_bytes (null and 0 for none) to hold at least \a bytes, whole pages,
      * keeping its content; \a bytes becomes the new block's size. Throws std::bad_alloc when
      * the system refuses, leaving the old block as it was. */
    PCL_EXPORTS void*
    growStorage (void* data, std::size_t mapped_bytes, std::size_t& bytes);

    /** \brief Give the whole pages of the block past its first \a used_bytes back to the system,
      * keeping the address space; whether any was (Linux only). */
    PCL_EXPORTS bool
    releasePagesBeyond (void* data, std::size_t used_bytes, std::size_t mapped_bytes);

    /** \brief Give a block of growStorage back to the system. */
    PCL_EXPORTS void
    freeStorage (void* data, std::size_t mapped_bytes);

    /** \brief \a bytes rounded up to whole memory pages. */
    PCL_EXPORTS std::size_t
    roundToPages (std::size_t bytes);
  } // namespace detail

  /** \brief Give \a v room for \a n elements in fresh memory whose pages are advised for huge
    * pages (adviseHugePages) and faulted in (prefaultPages) before the first write, when its
    * capacity is below \a n; the old content is dropped (v is then empty). For the large arrays
    * a call fills once: the first write to a fresh 4 KiB page costs a trap each. */
  template <typename Vector>
  inline void
  reserveFreshPages (Vector& v, std::size_t n, unsigned int threads)
  {
    if (v.capacity () >= n)
      return;
    Vector fresh;
    fresh.reserve (n);
    adviseHugePages (fresh.data (), n * sizeof (typename Vector::value_type));
    prefaultPages (fresh.data (), n * sizeof (typename Vector::value_type), threads);
    v.swap (fresh);
  }

  /** \brief Grow the capacity of \a v to at least \a n elements, keeping its content, in fresh
    * memory advised for huge pages (adviseHugePages) whose first \a prefault elements are faulted
    * in (prefaultPages) before the content is copied there: a vector's growth copies it into
    * fresh memory, which otherwise traps once per 4 KiB page it writes. Nothing when the capacity
    * is already \a n or more. */
  template <typename Vector>
  inline void
  growInFreshPages (Vector& v, std::size_t n, std::size_t prefault, unsigned int threads)
  {
    if (v.capacity () >= n)
      return;
    Vector fresh;
    fresh.reserve (n);
    const std::size_t element = sizeof (typename Vector::value_type);
    adviseHugePages (fresh.data (), n * element);
    prefaultPages (fresh.data (), std::min (n, std::max (prefault, v.size ())) * element, threads);
    fresh.insert (fresh.end (), v.begin (), v.end ());
    v.swap (fresh);
  }

  /** \brief Before PCL's initCompute, which makes the indices 0 .. n - 1 when none are set
    * (\a fake true, or \a indices null): room for them in fresh, prefaulted pages
    * (reserveFreshPages), so that PCL's fill does not trap on every 4 KiB page. Indices the user
    * set (fake false) are left alone. */
  template <typename IndicesPtr>
  inline void
  reserveWholeCloudIndices (IndicesPtr& indices, bool& fake, std::size_t n, unsigned int threads)
  {
    if (indices && !fake)
      return;
    if (!indices)
    {
      indices.reset (new typename IndicesPtr::element_type);
      fake = true;
    }
    if (indices->size () == n)
      return;
    indices->clear ();
    reserveFreshPages (*indices, n, threads);
  }

  /** \brief A contiguous array of trivially copyable records, for the per-point arrays of a map
    * that only grows (IncrementalFrontiers' scores, CellHash's entries, PointCloudMap's chain
    * links).
    *
    * A std::vector grows by allocating a larger block and copying every record into it: the
    * copy writes the whole array to fresh memory, whose pages the kernel must then fault in one
    * by one. On Linux, GrowingArray keeps its records
    * in an anonymous memory mapping and grows it with mremap, which moves the page table and
    * neither copies nor touches the records already written; only pages written for the first
    * time are faulted in. From 2 MiB on, the mapping starts at a 2 MiB boundary and ends at
    * one, so that all of it can be backed by huge pages. Elsewhere it uses std::realloc (which
    * may copy).
    *
    * Capacity beyond size() is address space only: its pages are never written until the array
    * reaches them, so memoryBytes() counts the pages written, not the capacity.
    *
    * New records of resize() are zero-filled (value-initialised for the plain records this
    * class holds). Iterators and pointers are invalidated by every growth.
    * \tparam T a trivially copyable, trivially destructible record
    * \ingroup common
    * \beyondmethod{the project's own}
    */
  template <typename T>
  class GrowingArray
  {
      static_assert (std::is_trivially_copyable<T>::value &&
                       std::is_trivially_destructible<T>::value,
                     "GrowingArray holds plain records only");

    public:
      using value_type = T;
      using iterator = T*;
      using const_iterator = const T*;

      GrowingArray () = default;

      GrowingArray (const GrowingArray& other)
      {
        *this = other;
      }

      GrowingArray (GrowingArray&& other) noexcept
      {
        swap (other);
      }

      GrowingArray&
      operator= (const GrowingArray& other)
      {
        if (this != &other)
        {
          resize (0);
          resize (other.size_);
          if (other.size_ > 0)
            std::memcpy (data_, other.data_, other.size_ * sizeof (T));
        }
        return (*this);
      }

      GrowingArray&
      operator= (GrowingArray&& other) noexcept
      {
        if (this != &other)
        {
          release ();
          swap (other);
        }
        return (*this);
      }

      ~GrowingArray ()
      {
        release ();
      }

      /** \brief Number of records. */
      inline std::size_t
      size () const
      {
        return (size_);
      }

      /** \brief Whether the array holds no record. */
      inline bool
      empty () const
      {
        return (size_ == 0);
      }

      /** \brief Number of records the storage holds before it must grow. */
      inline std::size_t
      capacity () const
      {
        return (capacity_);
      }

      inline T*
      data ()
      {
        return (data_);
      }

      inline const T*
      data () const
      {
        return (data_);
      }

      inline T&
      operator[] (std::size_t i)
      {
        return (data_[i]);
      }

      inline const T&
      operator[] (std::size_t i) const
      {
        return (data_[i]);
      }

      inline iterator
      begin ()
      {
        return (data_);
      }

      inline iterator
      end ()
      {
        return (data_ + size_);
      }

      inline const_iterator
      begin () const
      {
        return (data_);
      }

      inline const_iterator
      end () const
      {
        return (data_ + size_);
      }

      /** \brief Make room for at least \a n records without changing size(). Growth doubles the
        * capacity (address space only, see the class comment). Throws std::bad_alloc when the
        * system refuses. */
      void
      reserve (std::size_t n)
      {
        if (n <= capacity_)
          return;
        const std::size_t target = std::max (n, 2 * capacity_);
        std::size_t bytes = target * sizeof (T);
        data_ = static_cast<T*> (detail::growStorage (data_, mapped_bytes_, bytes));
        mapped_bytes_ = bytes;
        capacity_ = bytes / sizeof (T);
      }

      /** \brief Set the number of records to \a n; records added are zero-filled. */
      void
      resize (std::size_t n)
      {
        reserve (n);
        if (n > size_)
          std::memset (static_cast<void*> (data_ + size_), 0, (n - size_) * sizeof (T));
        size_ = n;
        written_ = std::max (written_, size_);
      }

      /** \brief Set the number of records to \a n without writing the new ones, for a caller
        * that writes every record of [size(), n) itself before reading it (no zero-fill first,
        * so each new page is written once). */
      void
      resizeForOverwrite (std::size_t n)
      {
        reserve (n);
        size_ = n;
        written_ = std::max (written_, size_);
      }

      /** \brief Append one record. */
      inline void
      push_back (const T& value)
      {
        if (size_ == capacity_)
          reserve (size_ + 1);
        data_[size_++] = value;
        written_ = std::max (written_, size_);
      }

      /** \brief Append \a count records copied from \a first. */
      void
      append (const T* first, std::size_t count)
      {
        const std::size_t at = size_;
        reserve (size_ + count);
        if (count > 0)
          std::memcpy (static_cast<void*> (data_ + at), first, count * sizeof (T));
        size_ += count;
        written_ = std::max (written_, size_);
      }

      /** \brief Remove every record, keeping the storage. */
      inline void
      clear ()
      {
        size_ = 0;
      }

      /** \brief Give the whole pages past the last record back to the system, keeping the
        * address space (Linux: madvise MADV_DONTNEED; elsewhere nothing is given back). A later
        * growth writes them afresh (one page fault each). For an array that shrank and will not
        * soon grow back over all of it; memoryBytes() then counts the records' pages only. */
      void
      releaseUnusedPages ()
      {
        if (detail::releasePagesBeyond (data_, size_ * sizeof (T), mapped_bytes_))
          written_ = size_;
      }

      /** \brief Remove every record and give the storage back to the system. */
      void
      release ()
      {
        if (data_)
          detail::freeStorage (data_, mapped_bytes_);
        data_ = nullptr;
        size_ = capacity_ = written_ = mapped_bytes_ = 0;
      }

      /** \brief Exchange the contents of two arrays (no record is copied). */
      void
      swap (GrowingArray& other) noexcept
      {
        std::swap (data_, other.data_);
        std::swap (size_, other.size_);
        std::swap (capacity_, other.capacity_);
        std::swap (written_, other.written_);
        std::swap (mapped_bytes_, other.mapped_bytes_);
      }

      /** \brief Bytes of memory the array holds: the pages up to the furthest record ever
        * written since the storage was allocated (the capacity beyond them is address space the
        * system has not backed). */
      inline std::size_t
      memoryBytes () const
      {
        return (std::min (mapped_bytes_, detail::roundToPages (written_ * sizeof (T))));
      }

    private:
      T* data_ = nullptr;
      std::size_t size_ = 0;
      std::size_t capacity_ = 0;
      /** \brief The furthest size() since the storage was allocated (its written pages). */
      std::size_t written_ = 0;
      std::size_t mapped_bytes_ = 0;
  };
} // namespace pcl_frontier
