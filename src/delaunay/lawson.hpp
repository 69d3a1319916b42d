// Lawson's edge flips, which turn a triangulation into a (constrained) Delaunay one.
#pragma once

#include <cstdint>
#include <vector>

#include "planemesh/triangulation.hpp"

namespace planemesh {

// Flips every unconstrained edge that fails the incircle test, starting from the half-edges in
// `stack`, until all edges reachable that way are locally Delaunay. Returns the number of flips.
// Lawson flips terminate (each raises the triangulation's lifted surface), after at most one
// flip per pair of vertices; more is Error(kInternal).
std::uint64_t restore_delaunay(Triangulation& mesh, std::vector<HalfEdge>& stack);

}  // namespace planemesh
