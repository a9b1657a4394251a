/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file cell_table.h
 *  \brief CellTable: a compact open-addressing hash table from integer cell coordinates to one
 *  32-bit value, shared by PointCloudMap (4 MPD cells) and search::CellHash (cells of 1 or 2 LNR).
 */
#pragma once

#include <pcl/pcl_macros.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace pcl_frontier
{
  /** \brief Integer coordinates of a cube cell of a regular grid: floor (coordinate / cell size). */
  struct CellCoordinates
  {
      std::int32_t x = 0;
      std::int32_t y = 0;
      std::int32_t z = 0;

      inline bool
      operator== (const CellCoordinates& other) const
      {
        return (x == other.x && y == other.y && z == other.z);
      }
  };

  /** \brief CellTable maps the integer coordinates of the occupied cells of a grid to one 32-bit
    * value each (a point index, a cell number), with linear probing in a power-of-two table kept
    * at most 3/4 full: 16 bytes per slot, about 21 to 43 bytes per occupied cell.
    *
    * The value 0xffffffff (kEmpty) is reserved: it marks an empty slot and is what find() returns
    * for a cell that is not in the table.
    * \ingroup common
    * \beyondmethod{based on open addressing with linear probing}
    */
  class PCL_EXPORTS CellTable
  {
    public:
      /** \brief The reserved value: no entry. */
      static constexpr std::uint32_t kEmpty = std::numeric_limits<std::uint32_t>::max ();

      /** \brief The cell of a coordinate for a given inverse cell size: floor (value * inverse);
        * false when the cell index does not fit into 32 bits (or the value is not finite). */
      static inline bool
      cellIndex (double value, double inverse_cell_size, std::int32_t& index)
      {
        // floor (c) fits into 32 bits exactly when c is in [-2^31, 2^31); there, floor is the
        // truncation minus one for a negative non-integer (fewer instructions than std::floor).
        const double c = value * inverse_cell_size;
        if (!(c >= -2147483648.0 && c < 2147483648.0))
          return (false);
        const auto truncated = static_cast<std::int64_t> (c);
        index = static_cast<std::int32_t> (truncated - (static_cast<double> (truncated) > c));
        return (true);
      }

      /** \brief The cell of a point (x, y, z); false when a coordinate is out of range. */
      static inline bool
      cellOf (double x, double y, double z, double inverse_cell_size, CellCoordinates& cell)
      {
        return (cellIndex (x, inverse_cell_size, cell.x) &&
                cellIndex (y, inverse_cell_size, cell.y) &&
                cellIndex (z, inverse_cell_size, cell.z));
      }

      /** \brief Remove every entry (the capacity is kept). */
      void
      clear ();

      /** \brief Make room for \a cells entries without rehashing. */
      void
      reserve (std::size_t cells);

      /** \brief Number of occupied cells. */
      inline std::size_t
      size () const
      {
        return (size_);
      }

      /** \brief Bytes held by the table. */
      inline std::size_t
      memoryBytes () const
      {
        return (slots_.capacity () * sizeof (Slot));
      }

      /** \brief The value of \a cell, or kEmpty when the cell has no entry. */
      inline std::uint32_t
      find (const CellCoordinates& cell) const
      {
        if (slots_.empty ())
          return (kEmpty);
        std::size_t slot = hash (cell) & mask_;
        while (true)
        {
          const Slot& s = slots_[slot];
          if (s.value == kEmpty)
            return (kEmpty);
          if (s.cell == cell)
            return (s.value);
          slot = (slot + 1) & mask_;
        }
      }

      /** \brief Ask the processor to bring the slot where a look-up of \a cell starts into the
        * cache (a hint: it changes no result). A loop that knows its next look-ups issues them
        * ahead, so that their cache misses overlap with its work on the current ones. */
      inline void
      prefetch (const CellCoordinates& cell) const
      {
#if defined(__GNUC__) && defined(__x86_64__)
        // An asm statement, not __builtin_prefetch, which GCC may drop as dead code here.
        if (!slots_.empty ())
        {
          const Slot* const slot = slots_.data () + (hash (cell) & mask_);
          __asm__ volatile("prefetcht0 %0" : : "m"(*slot));
        }
#elif defined(__GNUC__)
        if (!slots_.empty ())
          __builtin_prefetch (slots_.data () + (hash (cell) & mask_));
#else
        (void)cell;
#endif
      }

      /** \brief Call f (cell, value) for every entry, in slot order. */
      template <typename F>
      void
      forEach (F&& f) const
      {
        for (const Slot& s : slots_)
          if (s.value != kEmpty)
            f (s.cell, s.value);
      }

      /** \brief The value slot of \a cell, created with the value kEmpty when the cell has no entry
        * yet; the caller then stores a value other than kEmpty into it. The reference is valid until
        * the next insert(). */
      std::uint32_t&
      insert (const CellCoordinates& cell);

    private:
      struct Slot
      {
          CellCoordinates cell;
          std::uint32_t value = kEmpty;
      };

      static inline std::size_t
      hash (const CellCoordinates& cell)
      {
        // Multiply-xorshift mixing of the three coordinates (splitmix64 finaliser).
        std::uint64_t h = static_cast<std::uint32_t> (cell.x) * 0x9E3779B97F4A7C15ull;
        h ^= static_cast<std::uint32_t> (cell.y) * 0xC2B2AE3D27D4EB4Full;
        h ^= static_cast<std::uint32_t> (cell.z) * 0x165667B19E3779F9ull;
        h ^= h >> 31;
        h *= 0xBF58476D1CE4E5B9ull;
        h ^= h >> 29;
        return (static_cast<std::size_t> (h));
      }

      void
      rehash (std::size_t capacity);

      std::vector<Slot> slots_;
      std::size_t mask_ = 0;
      std::size_t size_ = 0;
  };
} // namespace pcl_frontier
