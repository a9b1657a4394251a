/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/common/cell_table.h>
#include <pcl_frontier/common/growing_array.h>

#include <utility>

namespace
{
  // From this size on a new table's pages are faulted in by one call (16 pages of 4 KiB).
  constexpr std::size_t kFreshPagesBytes = std::size_t (64) << 10;
} // namespace

void
pcl_frontier::CellTable::clear ()
{
  for (auto& slot : slots_)
    slot.value = kEmpty;
  size_ = 0;
}

void
pcl_frontier::CellTable::reserve (std::size_t cells)
{
  std::size_t capacity = slots_.empty () ? 16 : slots_.size ();
  while (cells * 4 > capacity * 3)
    capacity *= 2;
  if (capacity != slots_.size ())
    rehash (capacity);
}

void
pcl_frontier::CellTable::rehash (std::size_t capacity)
{
  std::vector<Slot> old;
  // A large table in fresh pages faulted in at once (a trap per 4 KiB page costs more).
  if (capacity * sizeof (Slot) >= kFreshPagesBytes)
    reserveFreshPages (old, capacity, 1);
  old.resize (capacity);
  std::swap (old, slots_);
  mask_ = capacity - 1;
  for (const auto& s : old)
  {
    if (s.value == kEmpty)
      continue;
    std::size_t slot = hash (s.cell) & mask_;
    while (slots_[slot].value != kEmpty)
      slot = (slot + 1) & mask_;
    slots_[slot] = s;
  }
}

std::uint32_t&
pcl_frontier::CellTable::insert (const CellCoordinates& cell)
{
  if (slots_.empty () || (size_ + 1) * 4 > slots_.size () * 3)
    rehash (slots_.empty () ? 16 : slots_.size () * 2);
  std::size_t slot = hash (cell) & mask_;
  while (true)
  {
    Slot& s = slots_[slot];
    if (s.value == kEmpty)
    {
      s.cell = cell;
      ++size_;
      return (s.value);
    }
    if (s.cell == cell)
      return (s.value);
    slot = (slot + 1) & mask_;
  }
}
