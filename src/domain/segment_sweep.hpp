// A sweep line over straight segments (Shamos and Hoey's), decided by exact orientation tests:
// it finds every point that lies inside a segment in O((n + k) log n) time, and proves that no
// two segments cross or overlap, whatever their layout. A grid cannot do that for segments that
// run close together over their whole length (the teeth of a comb, the spikes of a star), where
// every cell holds many of them.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "planemesh/domain.hpp"
#include "planemesh/geometry.hpp"

namespace planemesh::detail {

// Ends of a segment, as indices into the points.
using SweepSegment = std::array<std::uint32_t, 2>;

struct SweepResult {
  // False when two segments cross properly or overlap along a line: the sweep stops at the first
  // such pair, and the caller must look for the pairs (and the points on segments) another way.
  bool complete = false;
  // When not complete: the two segments that cross or overlap.
  std::array<std::uint32_t, 2> conflict{};
  // Every (point, segment) with the point strictly inside the segment (not at the position of
  // either end), in increasing order; all of them when complete.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> points_on_segments;
};

// Points with a non-finite coordinate, and segments with such an end or with both ends at one
// position, are left out. Points may share a position; segments that meet only at their ends
// (at one position, whichever point is named) are fine.
SweepResult sweep_segments(std::span<const Point> points, std::span<const SweepSegment> segments);

// The sweep over some straight edges of a domain: the points are its vertices, and segments are
// named by their edge ids.
SweepResult sweep_edges(const Domain& domain, std::span<const EdgeId> edges);

}  // namespace planemesh::detail
