// The frame the stages of generate() run in: the domain moved so that the lower left corner of
// its vertices' bounding box is the origin, and divided by its extent, so that it fits the unit
// square. Every length the stages compute is then near 1, whatever the input's unit and however
// far from the origin it lies: no squared length or product of them leaves the double range, and
// no far-off coordinate leaves a node only a few bits.
//
// The frame is a function of the input's own doubles (a corner and an extent made of vertex
// coordinates), so a domain translated by an exactly representable offset, or scaled by a factor
// that maps its coordinates onto doubles exactly, lands on the same local domain bit for bit:
// the subtraction and the correctly rounded division then see the same real numbers. The
// stages, which are deterministic, make the same mesh, and only the final map back to the
// input's coordinates differs.
#pragma once

#include <optional>

#include "planemesh/discretize.hpp"
#include "planemesh/domain.hpp"
#include "planemesh/mesh.hpp"
#include "planemesh/pipeline.hpp"
#include "planemesh/recover.hpp"

namespace planemesh::detail {

struct LocalFrame {
  Point origin{};
  double unit = 1.0;

  [[nodiscard]] Point to_local(Point p) const {
    return {(p.x - origin.x) / unit, (p.y - origin.y) / unit};
  }
  [[nodiscard]] Point to_input(Point q) const {
    return {q.x * unit + origin.x, q.y * unit + origin.y};
  }
  [[nodiscard]] double length_to_local(double length) const { return length / unit; }
  [[nodiscard]] double area_to_local(double area) const { return area / unit / unit; }
};

// The frame of a domain with its vertices, or nothing when their extent is zero or not finite.
[[nodiscard]] std::optional<LocalFrame> frame_of(const Domain& domain);

// Error(kDegenerate) when the domain's extent spans too few doubles at its coordinates for a
// mesh to be represented there, naming the bounding box and the spacing of doubles.
void check_resolution(const Domain& domain);

// The exponent of a power of two that brings the domain's largest vertex coordinate near 1 when
// that coordinate lies beyond 2^+-400, where the squares of lengths and the products the
// predicates form approach the ends of the double range; 0 otherwise.
[[nodiscard]] int extreme_exponent(const Domain& domain);

// The domain scaled by 2^exponent, or nothing when that is not exact for every coordinate.
[[nodiscard]] std::optional<Domain> scaled_exactly(const Domain& domain, int exponent);

// The domain in the frame: vertices, arc centres and radii, spline control points, region seeds
// and area bounds.
[[nodiscard]] Domain to_local(const Domain& domain, const LocalFrame& frame);

// The options' lengths and areas in the frame.
[[nodiscard]] MeshOptions to_local(const MeshOptions& options, const LocalFrame& frame);

// Whether the map into the frame is an exact similarity for every coordinate of the domain (the
// extent a power of two, every subtraction and division exact): then every predicate decides in
// the frame as in the input, and the local domain needs no validation of its own.
[[nodiscard]] bool exact_in_frame(const Domain& domain, const LocalFrame& frame);

// Whether two subdivisions of the same graph have the same faces (everything but their areas).
[[nodiscard]] bool same_faces(const Subdivision& a, const Subdivision& b);

// Copies of stage data in the input's coordinates, for observers.
[[nodiscard]] Discretization to_input(const Discretization& nodes, const LocalFrame& frame);
[[nodiscard]] BoundaryTriangulation to_input(const BoundaryTriangulation& triangulation,
                                             const LocalFrame& frame);

// Moves the mesh's points into the input's coordinates; the points of domain vertices take their
// input positions exactly (`local_domain` and `domain` list the same vertices).
void move_to_input(Mesh& mesh, const LocalFrame& frame, const Domain& local_domain,
                   const Domain& domain);

// Whether every triangle of the mesh is strictly counter-clockwise by the exact test. Points
// beyond about 1e+-150, whose products leave the double range, are tested scaled by a power of
// two, which keeps every sign; false also when such scaling is not exact (coordinates spanning
// more than the double exponents allow).
[[nodiscard]] bool all_counter_clockwise(const Mesh& mesh);

}  // namespace planemesh::detail
