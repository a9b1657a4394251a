/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file cell_hash.hpp
 *  \brief The definitions of search::CellHash and of its index, detail::CellIndex: the build,
 *  the growth and the point-by-point searches. Included by src/search/cell_hash.cpp, which
 *  instantiates them for the point types of point_types.h, and by search/cell_hash.h when
 *  PCL_NO_PRECOMPILE is defined.
 */
#pragma once

#include <pcl_frontier/search/cell_hash.h>
#include <pcl_frontier/search/impl/cell_hash_block.hpp>
#include <pcl_frontier/common/thread_count.h>

#include <pcl/common/point_tests.h>

#include <algorithm>
#include <cstring>
#include <new>
#include <numeric>
#include <cmath>
#include <queue>
#include <utility>

template <typename PointT>
pcl_frontier::search::CellHash<PointT>::CellHash (double cell_size, bool sorted_results)
  : pcl::search::Search<PointT> ("CellHash", sorted_results)
{
  setNumberOfThreads (0);
  if (cell_size != 0.0)
    setCellSize (cell_size);
}

template <typename PointT>
void
pcl_frontier::search::CellHash<PointT>::setNumberOfThreads (unsigned int nr_threads)
{
  threads_ = threadCount (nr_threads);
}

template <typename PointT>
void
pcl_frontier::search::CellHash<PointT>::setCellSize (double cell_size)
{
  if (!(cell_size > 0.0) || !std::isfinite (cell_size))
  {
    PCL_ERROR ("[pcl_frontier::search::CellHash::setCellSize] Invalid cell size %g m: it must be "
               "positive and finite; keeping %g m (0: sized from the first query's radius).\n",
               cell_size, index_.cellSize ());
    return;
  }
  index_.setCellSize (cell_size);
  if (input_)
    setInputCloud (input_, indices_);
}

template <typename PointT>
std::size_t
pcl_frontier::search::CellHash<PointT>::memoryBytes () const
{
  std::lock_guard<std::mutex> lock (build_mutex_);
  return (index_.memoryBytes () + (blocking_ ? blocking_->memoryBytes () : 0));
}

template <typename PointT>
void
pcl_frontier::search::CellHash<PointT>::setInputCloud (const PointCloudConstPtr& cloud,
                                                       const IndicesConstPtr& indices)
{
  std::lock_guard<std::mutex> lock (build_mutex_);
  input_ = cloud;
  indices_ = indices;
  index_.reset (cloud, indices);
  blocking_.reset ();
  built_.store (true);
  if (!cloud)
    return;
  if (cloud->size () >= static_cast<std::size_t> (CellTable::kEmpty))
  {
    PCL_ERROR ("[pcl_frontier::search::CellHash::setInputCloud] The cloud has %zu points; at most "
               "%u can be indexed.\n",
               cloud->size (), CellTable::kEmpty - 1);
    return;
  }
  index_.setInputCount (cloud->size ());
  // Built by the first query, for the search that asks: the block path of a size outside its
  // range builds only its own grid (blockingIndex), not cells it would not use.
  built_.store (false);
}

template <typename PointT>
void
pcl_frontier::search::CellHash<PointT>::ensureIndex (double cell_size, double radius) const
{
  if (built_.load (std::memory_order_acquire))
    return;
  std::lock_guard<std::mutex> lock (build_mutex_);
  if (built_.load (std::memory_order_relaxed))
    return;
  // The index is logically part of the input given to setInputCloud; building it late changes
  // no answer, so a const query may do it (index_ is mutable).
  if (!(index_.cellSize () > 0.0))
    index_.setCellSize (cell_size > 0.0 && std::isfinite (cell_size) ? cell_size
                                                                     : kDefaultCellSize);
  else if (std::isfinite (radius) && index_.cellSize () < kMinCellSizeInRadii * radius)
  {
    PCL_WARN ("[pcl_frontier::search::CellHash] Cells of %g m for radius searches of %g m would "
              "scan %.0f cells a query; using cells of %g m (one radius) instead.\n",
              index_.cellSize (), radius,
              std::pow (2.0 * std::ceil (radius / index_.cellSize ()) + 1.0, 3.0), radius);
    index_.setCellSize (radius);
  }
  index_.build (threads_);
  built_.store (true, std::memory_order_release);
}

template <typename PointT>
void
pcl_frontier::search::CellHash<PointT>::ensureSizedIndex () const
{
  if (built_.load (std::memory_order_acquire))
    return;
  double given = 0.0;
  {
    std::lock_guard<std::mutex> lock (build_mutex_);
    given = index_.cellSize ();
  }
  if (given > 0.0)
    ensureIndex (given);
}

template <typename PointT>
const pcl_frontier::search::detail::CellIndex<PointT>&
pcl_frontier::search::CellHash<PointT>::blockingIndex (double radius) const
{
  double given = 0.0;
  {
    std::lock_guard<std::mutex> lock (build_mutex_); // a first query may be sizing the cells
    given = index_.cellSize ();
  }
  if (!(given > 0.0) ||
      (given >= kBlockCellSizeMinInRadii * radius && given <= kBlockCellSizeMaxInRadii * radius))
  {
    ensureIndex (kBlockCellSizeInRadii * radius);
    return (index_);
  }
  // The grid of the block path is built from the points the index holds, whether or not the
  // index itself is built yet (it then is for point-by-point queries only).
  std::lock_guard<std::mutex> lock (build_mutex_);
  const double cell = kBlockCellSizeInRadii * radius;
  if (blocking_ && blocking_->cellSize () == cell)
    return (*blocking_);
  auto grid = std::make_shared<detail::CellIndex<PointT> > ();
  grid->buildGridOf (index_, cell, threads_);
  blocking_ = grid;
  return (*blocking_);
}

template <typename PointT>
void
pcl_frontier::search::CellHash<PointT>::addPoints (const pcl::Indices& indices)
{
  if (!input_)
  {
    PCL_ERROR ("[pcl_frontier::search::CellHash::addPoints] No input cloud given.\n");
    return;
  }
  ensureIndex (kDefaultCellSize);
  std::lock_guard<std::mutex> lock (build_mutex_);
  blocking_.reset ();
  index_.addPoints (indices);
}

template <typename PointT>
pcl::Indices
pcl_frontier::search::CellHash<PointT>::addAppendedPoints ()
{
  pcl::Indices appended;
  if (!input_)
    return (appended);
  ensureIndex (kDefaultCellSize);
  appended = index_.takeAppendedPoints ();
  addPoints (appended);
  return (appended);
}

template <typename PointT>
int
pcl_frontier::search::CellHash<PointT>::radiusSearch (const PointT& point, double radius,
                                                      pcl::Indices& k_indices,
                                                      std::vector<float>& k_sqr_distances,
                                                      unsigned int max_nn) const
{
  k_indices.clear ();
  k_sqr_distances.clear ();
  ensureIndex (radius, radius);
  return (index_.radiusSearch (point, radius, k_indices, k_sqr_distances, max_nn, sorted_results_));
}

template <typename PointT>
int
pcl_frontier::search::CellHash<PointT>::nearestKSearch (const PointT& point, int k,
                                                        pcl::Indices& k_indices,
                                                        std::vector<float>& k_sqr_distances) const
{
  k_indices.clear ();
  k_sqr_distances.clear ();
  ensureIndex (kDefaultCellSize);
  return (index_.nearestKSearch (point, k, k_indices, k_sqr_distances));
}

// ---------------------------------------------------------------------------------------------
// detail::CellIndex: the build, the growth and the point-by-point searches.

template <typename PointT>
void
pcl_frontier::search::detail::CellIndex<PointT>::setCellSize (double cell_size)
{
  cell_size_ = cell_size;
  inverse_cell_size_ = 1.0 / cell_size;
}

template <typename PointT>
void
pcl_frontier::search::detail::CellIndex<PointT>::reset (const PointCloudConstPtr& cloud,
                                                        const IndicesConstPtr& indices)
{
  input_ = cloud;
  indices_ = indices;
  cells_ = CellTable ();
  cell_records_.clear ();
  entries_.release ();
  indexed_ = 0;
  free_entries_ = 0;
  seen_ = 0;
  out_of_grid_ = 0;
  grown_ = false;
}

template <typename PointT>
std::size_t
pcl_frontier::search::detail::CellIndex<PointT>::memoryBytes () const
{
  return (cells_.memoryBytes () + cell_records_.capacity () * sizeof (CellRecord) +
          entries_.memoryBytes ());
}

template <typename PointT>
struct pcl_frontier::search::detail::CellIndex<PointT>::BuildChunk
{
    /** \brief The chunk's cells: coordinates -> number in the chunk, and by number. */
    CellTable table;
    std::vector<CellCoordinates> cells;
    /** \brief Per chunk cell: its points, and where its next entry goes. */
    std::vector<std::uint32_t> counts;
    std::vector<std::uint32_t> next;
    /** \brief The chunk's points beyond the 32-bit grid. */
    std::size_t out_of_grid = 0;
    /** \brief The chunk's points [first, end) of the points to index. */
    std::size_t first = 0;
    std::size_t end = 0;
};

template <typename PointT>
pcl::index_t
pcl_frontier::search::detail::CellIndex<PointT>::pointIndex (std::size_t k) const
{
  return (indices_ ? (*indices_)[k] : static_cast<pcl::index_t> (k));
}

template <typename PointT>
void
pcl_frontier::search::detail::CellIndex<PointT>::build (unsigned int threads)
{
  // A counting sort by cell, in chunks of consecutive points, one chunk per thread: each chunk
  // numbers its cells in a table of its own; the chunks' cells, merged in chunk order, get
  // their numbers by first appearance in the whole input, and each chunk writes its entries
  // after those of the chunks before it. So the index is the one a single pass builds, with
  // the entries of a cell in index order, for every thread count.
  const std::size_t n = indices_ ? indices_->size () : input_count_;
  const std::size_t count = std::max<std::size_t> (1, std::min<std::size_t> (threads, n / 16384));
  std::vector<BuildChunk> chunks (count);
  for (std::size_t t = 0; t < count; ++t)
  {
    chunks[t].first = n * t / count;
    chunks[t].end = n * (t + 1) / count;
  }
  GrowingArray<std::uint32_t> local; // per point: its cell's number in its chunk
  local.resizeForOverwrite (n);
  countChunkCells (chunks, local, threads);
  std::vector<std::vector<std::uint32_t> > global (count);
  numberCells (chunks, global, threads);
  const std::uint32_t entries = placeCells (chunks, global);
  entries_.resizeForOverwrite (entries);
  writeEntries (chunks, local, threads);
  cell_records_.shrink_to_fit ();
  indexed_ = entries;
  seen_ = indices_ ? 0 : input_count_;
}

template <typename PointT>
void
pcl_frontier::search::detail::CellIndex<PointT>::countChunkCells (
  std::vector<BuildChunk>& chunks, GrowingArray<std::uint32_t>& local, unsigned int threads) const
{
  bool out_of_memory = false;
#pragma omp parallel for num_threads(threads) schedule(static, 1)
  for (std::ptrdiff_t t = 0; t < static_cast<std::ptrdiff_t> (chunks.size ()); ++t)
  {
    try
    {
      BuildChunk& chunk = chunks[t];
      countCellsOf (chunk.first, chunk.end, chunk, local);
      chunk.table = CellTable ();
    }
    catch (const std::bad_alloc&)
    {
#pragma omp atomic write
      out_of_memory = true;
    }
  }
  if (out_of_memory)
    throw std::bad_alloc ();
}

template <typename PointT>
void
pcl_frontier::search::detail::CellIndex<PointT>::countCellsOf (
  std::size_t first, std::size_t end, BuildChunk& chunk, GrowingArray<std::uint32_t>& local) const
{
  const PointCloud& cloud = *input_;
  // Consecutive points mostly share a cell (scans and maps are stored in sweep order): the
  // last cell's number is reused without a look-up.
  CellCoordinates last{0, 0, 0};
  std::uint32_t last_id = CellTable::kEmpty;
  for (std::size_t k = first; k < end; ++k)
  {
    local[k] = CellTable::kEmpty;
    const auto index = pointIndex (k);
    if (index < 0 || static_cast<std::size_t> (index) >= cloud.size ())
      continue;
    const PointT& p = cloud[index];
    CellCoordinates c;
    if (!pcl::isXYZFinite (p))
      continue;
    if (!CellTable::cellOf (p.x, p.y, p.z, inverse_cell_size_, c))
    {
      ++chunk.out_of_grid;
      continue;
    }
    if (last_id == CellTable::kEmpty || !(c == last))
    {
      // The inline look-up first; the table grows only for a cell seen for the first time.
      last_id = chunk.table.find (c);
      if (last_id == CellTable::kEmpty)
      {
        last_id = static_cast<std::uint32_t> (chunk.cells.size ());
        chunk.table.insert (c) = last_id;
        chunk.cells.push_back (c);
        chunk.counts.push_back (0);
      }
      last = c;
    }
    local[k] = last_id;
    ++chunk.counts[last_id];
  }
}

template <typename PointT>
void
pcl_frontier::search::detail::CellIndex<PointT>::numberCells (
  std::vector<BuildChunk>& chunks, std::vector<std::vector<std::uint32_t> >& global,
  unsigned int threads)
{
  // Room for the largest chunk's cells, at most the whole's, at once: fewer tables to fault in
  // than growth from empty gives, and the same final capacity for every thread count.
  std::size_t chunk_cells = 0;
  for (const BuildChunk& chunk : chunks)
    chunk_cells = std::max (chunk_cells, chunk.cells.size ());
  cells_.reserve (chunk_cells);
  if (cell_records_.empty ())
    reserveFreshPages (cell_records_, chunk_cells, threads);
  for (std::size_t t = 0; t < chunks.size (); ++t)
  {
    BuildChunk& chunk = chunks[t];
    out_of_grid_ += chunk.out_of_grid;
    global[t].resize (chunk.cells.size ());
    for (std::size_t c = 0; c < chunk.cells.size (); ++c)
    {
      std::uint32_t& id = cells_.insert (chunk.cells[c]);
      if (id == CellTable::kEmpty)
      {
        id = static_cast<std::uint32_t> (cell_records_.size ());
        cell_records_.push_back (CellRecord{0, 0, 0});
      }
      global[t][c] = id;
      cell_records_[id].count += chunk.counts[c];
    }
    std::vector<CellCoordinates> ().swap (chunk.cells);
  }
}

template <typename PointT>
std::uint32_t
pcl_frontier::search::detail::CellIndex<PointT>::placeCells (
  std::vector<BuildChunk>& chunks, const std::vector<std::vector<std::uint32_t> >& global)
{
  std::uint32_t begin = 0;
  for (auto& cell : cell_records_)
  {
    cell.begin = begin;
    cell.capacity = cell.count;
    begin += cell.count;
    cell.count = 0;
  }
  for (std::size_t t = 0; t < chunks.size (); ++t)
  {
    BuildChunk& chunk = chunks[t];
    chunk.next.resize (global[t].size ());
    for (std::size_t c = 0; c < global[t].size (); ++c)
    {
      CellRecord& cell = cell_records_[global[t][c]];
      chunk.next[c] = cell.begin + cell.count;
      cell.count += chunk.counts[c];
    }
  }
  return (begin);
}

template <typename PointT>
void
pcl_frontier::search::detail::CellIndex<PointT>::writeEntries (
  std::vector<BuildChunk>& chunks, const GrowingArray<std::uint32_t>& local, unsigned int threads)
{
  const PointCloud& cloud = *input_;
#pragma omp parallel for num_threads(threads) schedule(static, 1)
  for (std::ptrdiff_t t = 0; t < static_cast<std::ptrdiff_t> (chunks.size ()); ++t)
  {
    BuildChunk& chunk = chunks[t];
    std::vector<std::uint32_t>& next = chunk.next;
    for (std::size_t k = chunk.first; k < chunk.end; ++k)
    {
      if (local[k] == CellTable::kEmpty)
        continue;
      const auto index = pointIndex (k);
      const PointT& p = cloud[index];
      entries_[next[local[k]]++] = CellEntry{p.x, p.y, p.z, static_cast<std::uint32_t> (index)};
    }
  }
}

template <typename PointT>
void
pcl_frontier::search::detail::CellIndex<PointT>::buildGridOf (const CellIndex& other,
                                                              double cell_size,
                                                              unsigned int threads)
{
  setCellSize (cell_size);
  input_ = other.input_;
  if (!other.grown_)
  {
    indices_ = other.indices_;
    input_count_ = other.input_count_;
  }
  else
  {
    auto indexed = pcl::make_shared<pcl::Indices> ();
    indexed->reserve (other.indexed_);
    for (const auto& record : other.cell_records_)
      for (std::uint32_t k = record.begin; k < record.begin + record.count; ++k)
        indexed->push_back (static_cast<pcl::index_t> (other.entries_[k].index));
    std::sort (indexed->begin (), indexed->end ());
    indices_ = indexed;
    input_count_ = input_->size ();
  }
  build (threads);
}

template <typename PointT>
void
pcl_frontier::search::detail::CellIndex<PointT>::addPoint (std::uint32_t index)
{
  const PointT& p = (*input_)[index];
  CellCoordinates c;
  if (!pcl::isXYZFinite (p))
    return;
  if (!CellTable::cellOf (p.x, p.y, p.z, inverse_cell_size_, c))
  {
    ++out_of_grid_;
    return;
  }
  std::uint32_t& id = cells_.insert (c);
  if (id == CellTable::kEmpty)
  {
    id = static_cast<std::uint32_t> (cell_records_.size ());
    cell_records_.push_back (CellRecord{static_cast<std::uint32_t> (entries_.size ()), 0, 4});
    growEntries (4);
  }
  CellRecord& cell = cell_records_[id];
  if (cell.count == cell.capacity)
  {
    // Move the cell to the end with half as much room again; its old place becomes free space.
    const std::uint32_t capacity = std::max<std::uint32_t> (4, cell.capacity + cell.capacity / 2);
    const auto begin = static_cast<std::uint32_t> (entries_.size ());
    growEntries (capacity);
    std::copy (entries_.begin () + cell.begin, entries_.begin () + cell.begin + cell.count,
               entries_.begin () + begin);
    free_entries_ += cell.capacity;
    cell.begin = begin;
    cell.capacity = capacity;
  }
  entries_[cell.begin + cell.count++] = CellEntry{p.x, p.y, p.z, index};
  ++indexed_;
}

template <typename PointT>
void
pcl_frontier::search::detail::CellIndex<PointT>::growEntries (std::size_t extra)
{
  // The entries grow in place (GrowingArray): the capacity is address space, the entries
  // written so far are neither copied nor touched again.
  entries_.resize (entries_.size () + extra);
}

template <typename PointT>
void
pcl_frontier::search::detail::CellIndex<PointT>::compact ()
{
  // In place: the cells in the order of their places in entries_, each slid down to the end of
  // the one before. A cell never moves up, so nothing unread is overwritten, and no page is
  // written for the first time (a fresh array would fault on every page of it). No room is kept:
  // most cells of a map never grow again, and one that does moves once, to the end.
  std::vector<std::uint32_t> order (cell_records_.size ());
  std::iota (order.begin (), order.end (), 0u);
  std::sort (order.begin (), order.end (),
             [this] (std::uint32_t a, std::uint32_t b)
             {
               return (cell_records_[a].begin < cell_records_[b].begin);
             });
  std::uint32_t end = 0;
  for (const auto id : order)
  {
    CellRecord& cell = cell_records_[id];
    if (cell.begin != end)
      std::memmove (entries_.data () + end, entries_.data () + cell.begin,
                    cell.count * sizeof (CellEntry));
    cell.begin = end;
    cell.capacity = cell.count;
    end += cell.count;
  }
  entries_.resize (end);
  // The freed quarter goes back to the system; the map's growth writes it again page by page.
  entries_.releaseUnusedPages ();
  free_entries_ = 0;
}

template <typename PointT>
void
pcl_frontier::search::detail::CellIndex<PointT>::addPoints (const pcl::Indices& indices)
{
  grown_ = true;
  for (const auto index : indices)
  {
    if (index < 0 || static_cast<std::size_t> (index) >= input_->size () ||
        static_cast<std::size_t> (index) >= static_cast<std::size_t> (CellTable::kEmpty))
    {
      PCL_ERROR ("[pcl_frontier::search::CellHash::addPoints] Index %d is out of range: the input "
                 "cloud has %zu points.\n",
                 static_cast<int> (index), input_->size ());
      continue;
    }
    addPoint (static_cast<std::uint32_t> (index));
  }
  if (free_entries_ > entries_.size () / 4)
    compact ();
}

template <typename PointT>
pcl::Indices
pcl_frontier::search::detail::CellIndex<PointT>::takeAppendedPoints ()
{
  pcl::Indices appended;
  for (std::size_t i = seen_; i < input_->size (); ++i)
    appended.push_back (static_cast<pcl::index_t> (i));
  seen_ = input_->size ();
  return (appended);
}

template <typename PointT>
bool
pcl_frontier::search::detail::CellIndex<PointT>::cellRange (const double lo[3], const double hi[3],
                                                            double radius, CellRange& range) const
{
  // The margin covers the float rounding of the distances that decide membership (relative
  // 1e-6 at most), so no cell holding a neighbour is missed.
  const double margin = radius * (1.0 + 1e-5);
  return (CellTable::cellIndex (lo[0] - margin, inverse_cell_size_, range.lo.x) &&
          CellTable::cellIndex (lo[1] - margin, inverse_cell_size_, range.lo.y) &&
          CellTable::cellIndex (lo[2] - margin, inverse_cell_size_, range.lo.z) &&
          CellTable::cellIndex (hi[0] + margin, inverse_cell_size_, range.hi.x) &&
          CellTable::cellIndex (hi[1] + margin, inverse_cell_size_, range.hi.y) &&
          CellTable::cellIndex (hi[2] + margin, inverse_cell_size_, range.hi.z));
}

template <typename PointT>
int
pcl_frontier::search::detail::CellIndex<PointT>::radiusSearch (const PointT& point, double radius,
                                                               pcl::Indices& k_indices,
                                                               std::vector<float>& k_sqr_distances,
                                                               unsigned int max_nn,
                                                               bool sorted) const
{
  if (!pcl::isXYZFinite (point) || indexed_ == 0 || !(radius >= 0.0))
    return (0);
  const double p[3] = {point.x, point.y, point.z};
  CellRange range;
  const float sqr_radius = static_cast<float> (radius * radius);
  const float qx = point.x, qy = point.y, qz = point.z;
  auto scan = [&] (const CellRecord& cell)
  {
    for (std::uint32_t k = cell.begin, end = cell.begin + cell.count; k < end; ++k)
    {
      const CellEntry& e = entries_[k];
      const float dx = qx - e.x, dy = qy - e.y, dz = qz - e.z;
      const float d = dx * dx + dy * dy + dz * dz; // FLANN's L2_Simple, term by term
      if (d < sqr_radius)
      {
        k_indices.push_back (static_cast<pcl::index_t> (e.index));
        k_sqr_distances.push_back (d);
      }
    }
  };
  if (cellRange (p, p, radius, range))
    forEachCell (range, scan);
  else
    for (const auto& cell : cell_records_)
      scan (cell);

  const bool truncate = max_nn > 0 && k_indices.size () > max_nn;
  if (truncate || sorted)
  {
    std::vector<std::pair<float, pcl::index_t> > order (k_indices.size ());
    for (std::size_t k = 0; k < order.size (); ++k)
      order[k] = {k_sqr_distances[k], k_indices[k]};
    const std::size_t keep = truncate ? max_nn : order.size ();
    std::partial_sort (order.begin (), order.begin () + keep, order.end ());
    order.resize (keep);
    k_indices.resize (keep);
    k_sqr_distances.resize (keep);
    for (std::size_t k = 0; k < keep; ++k)
    {
      k_sqr_distances[k] = order[k].first;
      k_indices[k] = order[k].second;
    }
  }
  return (static_cast<int> (k_indices.size ()));
}

template <typename PointT>
int
pcl_frontier::search::detail::CellIndex<PointT>::nearestKSearch (
  const PointT& point, int k, pcl::Indices& k_indices, std::vector<float>& k_sqr_distances) const
{
  if (k <= 0 || indexed_ == 0 || !pcl::isXYZFinite (point))
    return (0);
  const std::size_t wanted = std::min<std::size_t> (static_cast<std::size_t> (k), indexed_);
  // Max-heap of the best candidates so far.
  std::priority_queue<std::pair<float, pcl::index_t> > best;
  const float qx = point.x, qy = point.y, qz = point.z;
  auto scan = [&] (const CellRecord& cell)
  {
    for (std::uint32_t j = cell.begin, end = cell.begin + cell.count; j < end; ++j)
    {
      const CellEntry& e = entries_[j];
      const float dx = qx - e.x, dy = qy - e.y, dz = qz - e.z;
      const float d = dx * dx + dy * dy + dz * dz;
      if (best.size () < wanted)
        best.emplace (d, static_cast<pcl::index_t> (e.index));
      else if (d < best.top ().first)
      {
        best.pop ();
        best.emplace (d, static_cast<pcl::index_t> (e.index));
      }
    }
  };
  CellCoordinates centre;
  bool done = !CellTable::cellOf (point.x, point.y, point.z, inverse_cell_size_, centre);
  if (done)
    for (const auto& cell : cell_records_)
      scan (cell);
  // Scan shells of cells around the query's cell: after shell R every point closer than
  // R * cell size has been seen.
  for (std::int64_t shell = 0; !done; ++shell)
  {
    const std::int64_t side = 2 * shell + 1;
    if (side * side * side > static_cast<std::int64_t> (cell_records_.size ()) ||
        std::abs (static_cast<std::int64_t> (centre.x)) + shell > 2147483647 ||
        std::abs (static_cast<std::int64_t> (centre.y)) + shell > 2147483647 ||
        std::abs (static_cast<std::int64_t> (centre.z)) + shell > 2147483647)
    {
      // Cheaper to look at every cell than at the shells.
      while (!best.empty ())
        best.pop ();
      for (const auto& cell : cell_records_)
        scan (cell);
      break;
    }
    for (std::int64_t dx = -shell; dx <= shell; ++dx)
      for (std::int64_t dy = -shell; dy <= shell; ++dy)
        for (std::int64_t dz = -shell; dz <= shell; ++dz)
        {
          if (std::max ({std::abs (dx), std::abs (dy), std::abs (dz)}) != shell)
            continue;
          const CellCoordinates c{static_cast<std::int32_t> (centre.x + dx),
                                  static_cast<std::int32_t> (centre.y + dy),
                                  static_cast<std::int32_t> (centre.z + dz)};
          const std::uint32_t id = cells_.find (c);
          if (id != CellTable::kEmpty)
            scan (cell_records_[id]);
        }
    const double covered = static_cast<double> (shell) * cell_size_ * (1.0 - 1e-5);
    done = best.size () == wanted && static_cast<double> (best.top ().first) <= covered * covered;
  }
  k_indices.resize (best.size ());
  k_sqr_distances.resize (best.size ());
  for (std::size_t j = best.size (); j-- > 0;)
  {
    k_sqr_distances[j] = best.top ().first;
    k_indices[j] = best.top ().second;
    best.pop ();
  }
  return (static_cast<int> (k_indices.size ()));
}

#define PCL_INSTANTIATE_CellHash(T)                                      \
  template class PCL_EXPORTS pcl_frontier::search::detail::CellIndex<T>; \
  template class PCL_EXPORTS pcl_frontier::search::CellHash<T>;
