// The occupied cells of a sparse grid and the items in each, for the grids that repair and
// validation use to compare only what lies close together. The (cell key, item) entries are
// sorted once into runs of one cell each, in flat arrays, and the cells are found by key in an
// open-addressing table: a boundary of a million edges occupies about a million cells, and a
// node-based map would cost an allocation per cell and a pointer chase per look-up.
#pragma once

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace planemesh::detail {

class SparseCells {
 public:
  using Key = std::uint64_t;  // below 2^48: row * columns + column
  struct Cell {
    Key key;
    std::uint32_t begin;  // run of the cell's items
    std::uint32_t end;
  };
  static constexpr std::uint32_t kNoCell = std::numeric_limits<std::uint32_t>::max();

  SparseCells() = default;

  // The entries must come in increasing order of item; the runs keep that order.
  explicit SparseCells(std::vector<std::pair<Key, std::uint32_t>> entries) {
    sort_by_key(entries);
    items_.reserve(entries.size());
    for (const auto& [key, item] : entries) {
      if (cells_.empty() || cells_.back().key != key) {
        const auto at = static_cast<std::uint32_t>(items_.size());
        cells_.push_back({key, at, at});
      }
      items_.push_back(item);
      ++cells_.back().end;
    }
    const std::size_t capacity = std::bit_ceil(2 * cells_.size() + 2);
    mask_ = capacity - 1;
    shift_ = 64 - std::countr_zero(capacity);
    slots_.assign(capacity, kNoCell);
    for (std::uint32_t c = 0; c < cells_.size(); ++c) {
      std::size_t at = slot_of(cells_[c].key);
      while (slots_[at] != kNoCell) at = (at + 1) & mask_;
      slots_[at] = c;
    }
  }

  // The index in cells() of the cell with this key, or kNoCell when it holds no item.
  [[nodiscard]] std::uint32_t find(Key key) const {
    for (std::size_t at = slot_of(key);; at = (at + 1) & mask_) {
      const std::uint32_t cell = slots_[at];
      if (cell == kNoCell || cells_[cell].key == key) return cell;
    }
  }

  [[nodiscard]] const std::vector<Cell>& cells() const { return cells_; }
  [[nodiscard]] std::uint32_t item(std::uint32_t at) const { return items_[at]; }

 private:
  using Entry = std::pair<Key, std::uint32_t>;
  static constexpr int kDigitBits = 11;
  static constexpr std::size_t kFewEntries = 4096;

  // A stable sort by key: least significant digit first, one counting pass per digit of the
  // largest key, so that a million entries cost a few sequential passes instead of a comparison
  // sort. Few entries are sorted by comparison, by key and then item, which is the same order.
  static void sort_by_key(std::vector<Entry>& entries) {
    if (entries.size() < kFewEntries) {
      std::sort(entries.begin(), entries.end());
      return;
    }
    Key largest = 0;
    for (const Entry& e : entries) largest = std::max(largest, e.first);
    std::vector<Entry> sorted(entries.size());
    std::vector<std::uint32_t> start(std::size_t{1} << kDigitBits);
    const Key digit_mask = (Key{1} << kDigitBits) - 1;
    const auto bits = static_cast<int>(std::bit_width(largest));
    for (int shift = 0; shift < bits; shift += kDigitBits) {
      std::fill(start.begin(), start.end(), 0u);
      for (const Entry& e : entries) ++start[(e.first >> shift) & digit_mask];
      std::uint32_t sum = 0;
      for (std::uint32_t& s : start) sum += std::exchange(s, sum);
      for (const Entry& e : entries) sorted[start[(e.first >> shift) & digit_mask]++] = e;
      entries.swap(sorted);
    }
  }

  // Fibonacci hashing: the top bits of the product spread neighbouring keys over the table.
  [[nodiscard]] std::size_t slot_of(Key key) const {
    return shift_ >= 64 ? 0 : static_cast<std::size_t>((key * 0x9e3779b97f4a7c15ull) >> shift_);
  }

  std::vector<Cell> cells_;           // occupied cells, by key
  std::vector<std::uint32_t> items_;  // the items of each cell, in a run
  // Cell indices, kNoCell where empty: four bytes a slot keep the table of a million cells small.
  std::vector<std::uint32_t> slots_{kNoCell};
  std::size_t mask_ = 0;
  int shift_ = 64;
};

}  // namespace planemesh::detail
