#include "refine/triangle_heap.hpp"

namespace planemesh {

void TriangleHeap::set(TriangleId t, double key) {
  if (t >= position_.size()) position_.resize(t + t / 2 + 64, kAbsent);
  const Entry e{key, t};
  if (position_[t] == kAbsent) {
    heap_.push_back(e);
    position_[t] = static_cast<std::uint32_t>(heap_.size() - 1);
    sift_up(heap_.size() - 1);
    return;
  }
  const std::size_t i = position_[t];
  const bool up = before(e, heap_[i]);
  heap_[i] = e;
  if (up) {
    sift_up(i);
  } else {
    sift_down(i);
  }
}

void TriangleHeap::remove(TriangleId t) {
  if (!contains(t)) return;
  const std::size_t i = position_[t];
  position_[t] = kAbsent;
  const Entry last = heap_.back();
  heap_.pop_back();
  if (i == heap_.size()) return;
  const bool up = before(last, heap_[i]);
  place(i, last);
  if (up) {
    sift_up(i);
  } else {
    sift_down(i);
  }
}

void TriangleHeap::clear() {
  for (const Entry& e : heap_) position_[e.triangle] = kAbsent;
  heap_.clear();
}

void TriangleHeap::sift_up(std::size_t i) {
  const Entry e = heap_[i];
  while (i > 0) {
    const std::size_t parent = (i - 1) / 2;
    if (!before(e, heap_[parent])) break;
    place(i, heap_[parent]);
    i = parent;
  }
  place(i, e);
}

void TriangleHeap::sift_down(std::size_t i) {
  const Entry e = heap_[i];
  const std::size_t n = heap_.size();
  for (;;) {
    std::size_t child = 2 * i + 1;
    if (child >= n) break;
    if (child + 1 < n && before(heap_[child + 1], heap_[child])) ++child;
    if (!before(heap_[child], e)) break;
    place(i, heap_[child]);
    i = child;
  }
  place(i, e);
}

}  // namespace planemesh
