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

  // The runs keep the items of a cell in increasing order.
  explicit SparseCells(std::vector<std::pair<Key, std::uint32_t>> entries) {
    std::sort(entries.begin(), entries.end());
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
    slots_.assign(capacity, {kEmpty, kNoCell});
    for (std::uint32_t c = 0; c < cells_.size(); ++c) {
      std::size_t at = slot_of(cells_[c].key);
      while (slots_[at].key != kEmpty) at = (at + 1) & mask_;
      slots_[at] = {cells_[c].key, c};
    }
  }

  // The index in cells() of the cell with this key, or kNoCell when it holds no item.
  [[nodiscard]] std::uint32_t find(Key key) const {
    for (std::size_t at = slot_of(key);; at = (at + 1) & mask_) {
      if (slots_[at].key == key) return slots_[at].cell;
      if (slots_[at].key == kEmpty) return kNoCell;
    }
  }

  [[nodiscard]] const std::vector<Cell>& cells() const { return cells_; }
  [[nodiscard]] std::uint32_t item(std::uint32_t at) const { return items_[at]; }

 private:
  static constexpr Key kEmpty = std::numeric_limits<Key>::max();
  struct Slot {
    Key key;
    std::uint32_t cell;
  };

  // Fibonacci hashing: the top bits of the product spread neighbouring keys over the table.
  [[nodiscard]] std::size_t slot_of(Key key) const {
    return shift_ >= 64 ? 0 : static_cast<std::size_t>((key * 0x9e3779b97f4a7c15ull) >> shift_);
  }

  std::vector<Cell> cells_;           // occupied cells, by key
  std::vector<std::uint32_t> items_;  // the items of each cell, in a run
  std::vector<Slot> slots_{{kEmpty, kNoCell}};
  std::size_t mask_ = 0;
  int shift_ = 64;
};

}  // namespace planemesh::detail
