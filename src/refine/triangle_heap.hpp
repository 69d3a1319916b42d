// The indexed heap of §5.1: triangles by quality, worst (smallest key) on top. Indexed by
// triangle id, so a triangle that retriangulation changes or deletes is updated or removed in
// logarithmic time instead of leaving a stale entry behind.
#pragma once

#include <cstdint>
#include <vector>

#include "planemesh/ids.hpp"

namespace planemesh {

class TriangleHeap {
 public:
  [[nodiscard]] bool empty() const { return heap_.empty(); }
  [[nodiscard]] std::size_t size() const { return heap_.size(); }
  [[nodiscard]] TriangleId top() const { return heap_.front().triangle; }
  [[nodiscard]] double top_key() const { return heap_.front().key; }
  [[nodiscard]] bool contains(TriangleId t) const {
    return t < position_.size() && position_[t] != kAbsent;
  }

  // Inserts t or changes its key.
  void set(TriangleId t, double key);
  void remove(TriangleId t);
  void clear();

 private:
  struct Entry {
    double key;
    TriangleId triangle;
  };
  static constexpr std::uint32_t kAbsent = 0xffffffffu;

  // Ties go to the lower triangle id, so the order never depends on heap history alone.
  [[nodiscard]] static bool before(const Entry& a, const Entry& b) {
    return a.key < b.key || (a.key == b.key && a.triangle < b.triangle);
  }
  void place(std::size_t i, const Entry& e) {
    heap_[i] = e;
    position_[e.triangle] = static_cast<std::uint32_t>(i);
  }
  void sift_up(std::size_t i);
  void sift_down(std::size_t i);

  std::vector<Entry> heap_;
  std::vector<std::uint32_t> position_;  // per triangle id: its index in heap_, or kAbsent
};

}  // namespace planemesh
