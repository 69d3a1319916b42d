// Insertion orders. A Hilbert curve keeps consecutive points close, so that walking from the last
// created triangle finds the next one in a step or two and the working set stays in cache. The
// keys are 16 bits per axis over the bounding box, sorted by a stable two-pass radix sort.
#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "core/random.hpp"
#include "planemesh/delaunay.hpp"
#include "planemesh/large_array.hpp"

namespace planemesh {

namespace {

constexpr int kHilbertBits = 16;
constexpr double kHilbertCells = 65536.0;

// Position along the Hilbert curve of cell (x, y), one quadrant (two key bits) per level from
// the top. At each level the sub-square is mirrored when (rx, ry) = (1, 0) and its axes are
// swapped whenever ry = 0, so that the curve stays continuous. Both moves act on all the lower
// bits and commute, so all that the levels above did is one of four states (mirrored?,
// swapped?), and four levels at a time can be read from a table of 4 states x 16 x 16 nibble
// pairs: a sixth of the time of a level-by-level loop.
struct HilbertStep {
  std::uint8_t key;    // eight key bits for four levels
  std::uint8_t state;  // bit 0: mirrored, bit 1: swapped, for the levels below
};

constexpr std::array<HilbertStep, 4 * 256> make_hilbert_table() {
  std::array<HilbertStep, 4 * 256> table{};
  for (std::uint32_t state = 0; state < 4; ++state) {
    for (std::uint32_t nibbles = 0; nibbles < 256; ++nibbles) {
      std::uint32_t x = nibbles >> 4;
      std::uint32_t y = nibbles & 15u;
      if (state & 1u) {
        x ^= 15u;
        y ^= 15u;
      }
      if (state & 2u) std::swap(x, y);
      std::uint32_t key = 0;
      std::uint32_t next = state;
      for (int level = 3; level >= 0; --level) {
        const std::uint32_t rx = (x >> level) & 1u;
        const std::uint32_t ry = (y >> level) & 1u;
        key = (key << 2) | ((3u * rx) ^ ry);
        if (rx == 1 && ry == 0) {
          x ^= 15u;
          y ^= 15u;
          next ^= 1u;
        }
        if (ry == 0) {
          std::swap(x, y);
          next ^= 2u;
        }
      }
      table[state * 256 + nibbles] = {static_cast<std::uint8_t>(key),
                                      static_cast<std::uint8_t>(next)};
    }
  }
  return table;
}

constexpr std::array<HilbertStep, 4 * 256> kHilbertTable = make_hilbert_table();

std::uint32_t hilbert_key(std::uint32_t x, std::uint32_t y) {
  std::uint32_t key = 0;
  std::uint32_t state = 0;
  for (int shift = kHilbertBits - 4; shift >= 0; shift -= 4) {
    const std::uint32_t nibbles = (((x >> shift) & 15u) << 4) | ((y >> shift) & 15u);
    const HilbertStep step = kHilbertTable[state * 256 + nibbles];
    key = (key << 8) | step.key;
    state = step.state;
  }
  return key;
}

std::uint32_t cell(double value, double low, double scale) {
  const double c = (value - low) * scale;
  return static_cast<std::uint32_t>(std::clamp(c, 0.0, kHilbertCells - 1.0));
}

// Sorts ids along the Hilbert curve of their points' bounding box; at[i] is the point of ids[i],
// so that every read is sequential.
void hilbert_sort(std::span<const Point> at, std::span<VertexId> ids) {
  if (ids.size() < 2) return;
  Point low = at[0];
  Point high = low;
  for (const Point& p : at) {
    low.x = std::min(low.x, p.x);
    low.y = std::min(low.y, p.y);
    high.x = std::max(high.x, p.x);
    high.y = std::max(high.y, p.y);
  }
  const double extent = std::max(high.x - low.x, high.y - low.y);
  const double scale = extent > 0 ? kHilbertCells / extent : 0.0;

  struct Keyed {
    std::uint32_t key;
    VertexId id;
  };
  // Huge pages: on a virtual machine a page fault costs microseconds, and 4 KiB pages would make
  // the faults of these two arrays a quarter of the sort's time.
  LargeArray<Keyed> items(ids.size());
  LargeArray<Keyed> buffer(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) {
    items[i] = {hilbert_key(cell(at[i].x, low.x, scale), cell(at[i].y, low.y, scale)), ids[i]};
  }
  for (int shift = 0; shift < 32; shift += 16) {
    std::vector<std::uint32_t> counts(65537, 0);
    for (const auto& item : items) ++counts[((item.key >> shift) & 0xffffu) + 1];
    for (std::size_t i = 1; i < counts.size(); ++i) counts[i] += counts[i - 1];
    for (const auto& item : items) buffer[counts[(item.key >> shift) & 0xffffu]++] = item;
    items.swap(buffer);
  }
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = items[i].id;
}

}  // namespace

std::vector<VertexId> insertion_order(std::span<const Point> points, InsertionOrder order,
                                      std::uint64_t seed) {
  std::vector<VertexId> ids(points.size());
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<VertexId>(i);
  switch (order) {
    case InsertionOrder::kHilbert:
      hilbert_sort(points, ids);
      break;
    case InsertionOrder::kRandom: {
      SplitMix64 rng(seed);
      shuffle(std::span<VertexId>(ids), rng);
      break;
    }
    case InsertionOrder::kBrio: {
      SplitMix64 rng(seed);
      shuffle(std::span<VertexId>(ids), rng);
      // One gather in the shuffled order, after which each round reads its points in sequence.
      LargeArray<Point> shuffled(ids.size());
      for (std::size_t i = 0; i < ids.size(); ++i) shuffled[i] = points[ids[i]];
      // Rounds: the last holds seven eighths of the points, the one before seven eighths of the
      // rest, ... down to a first round small enough to need no order at all. Each round sweeps
      // the whole mesh, and the triangles it meets were made by all earlier rounds, each in its
      // own stretch of memory: halving rounds (17 at 4M points) made BRIO slower than pure Hilbert
      // order at 4M points; eighths (7 rounds) keep the randomness that avoids Hilbert order's
      // quadratic cases and made insertion about 10 % faster at 1M and 4M points.
      constexpr std::size_t kFirstRound = 64;
      std::size_t end = ids.size();
      while (end > kFirstRound) {
        const std::size_t begin = end / 8;
        hilbert_sort(std::span<const Point>(shuffled).subspan(begin, end - begin),
                     std::span<VertexId>(ids).subspan(begin, end - begin));
        end = begin;
      }
      break;
    }
  }
  return ids;
}

}  // namespace planemesh
