// The guaranteed mode's work list: triangles that fail the bounds, skinny ones before those that
// are only too large, each kind last in, first out. The next triangle refined is then usually one
// the last insertion created, whose surroundings are still in cache; worst-first order from a heap
// jumps across the mesh and spends its time waiting for memory. Entries may go stale (the triangle
// was changed, deleted or reused): the caller re-assesses what it pops.
#pragma once

#include <cstdint>
#include <vector>

#include "planemesh/ids.hpp"

namespace planemesh {

class BadTriangles {
 public:
  void push(TriangleId t, bool skinny) {
    if (t >= queued_.size()) queued_.resize(t + t / 2 + 64, 0);
    if (queued_[t]) return;
    queued_[t] = 1;
    (skinny ? skinny_ : large_).push_back(t);
  }

  // The next entry, or kInvalid when there is none.
  TriangleId pop() {
    std::vector<TriangleId>& from = skinny_.empty() ? large_ : skinny_;
    if (from.empty()) return kInvalid;
    const TriangleId t = from.back();
    from.pop_back();
    queued_[t] = 0;
    return t;
  }

 private:
  std::vector<TriangleId> skinny_;
  std::vector<TriangleId> large_;
  std::vector<std::uint8_t> queued_;  // per triangle id
};

}  // namespace planemesh
