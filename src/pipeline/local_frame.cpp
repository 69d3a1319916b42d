#include "pipeline/local_frame.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>
#include <variant>

#include "planemesh/predicates.hpp"

namespace planemesh::detail {

namespace {

struct Box {
  double x0 = std::numeric_limits<double>::infinity();
  double y0 = std::numeric_limits<double>::infinity();
  double x1 = -std::numeric_limits<double>::infinity();
  double y1 = -std::numeric_limits<double>::infinity();
};

Box vertex_box(const Domain& domain) {
  Box box;
  for (const DomainVertex& v : domain.vertices) {
    box.x0 = std::min(box.x0, v.position.x);
    box.y0 = std::min(box.y0, v.position.y);
    box.x1 = std::max(box.x1, v.position.x);
    box.y1 = std::max(box.y1, v.position.y);
  }
  return box;
}

// Fewer consecutive doubles across the domain's extent leave its nodes on a grid too coarse for
// its triangles. A unit square offset by 1e12 (2^13 steps across) gives a mesh that passes the
// independent checker; offset by 1e13 (2^9 steps) the mesh is still valid by the exact test, but
// nodes rounded onto the grid lie within the checker's tolerance of edges they do not belong
// to; at 1e15 (2^3 steps) the boundary nodes no longer fit between the vertices.
constexpr double kMinimumStepsAcross = 4096.0;

// Beyond 2^+-400 the products of coordinate differences (2^+-800) and their error terms come
// near the ends of the double range.
constexpr int kSafeExponent = 400;

// The error of a - b in doubles (Knuth's two-difference): zero exactly when a - b is exact.
double difference_error(double a, double b) {
  const double x = a - b;
  const double b_virtual = a - x;
  const double a_virtual = x + b_virtual;
  return (a - a_virtual) + (b_virtual - b);
}

bool power_of_two(double value) {
  int exponent = 0;
  return std::frexp(value, &exponent) == 0.5;
}

template <class Visit>
void for_each_point(const Domain& domain, Visit visit) {
  for (const DomainVertex& v : domain.vertices) visit(v.position);
  for (const DomainEdge& e : domain.edges) {
    if (const auto* ellipse = std::get_if<EllipticArcShape>(&e.shape)) {
      visit(ellipse->center);
    } else if (const auto* spline = std::get_if<BSplineShape>(&e.shape)) {
      for (const Point p : spline->control_points) visit(p);
    }
  }
  for (const Region& r : domain.regions) visit(r.seed);
}

// The domain with every position mapped by `point` and every length by `length`, areas by it
// twice: vertices, arc centres and semi-axes, spline control points, region seeds and area
// bounds. A bulge is the tangent of a quarter of the swept angle: a similarity keeps it.
template <class MapPoint, class MapLength>
Domain mapped(const Domain& domain, MapPoint point, MapLength length) {
  Domain out = domain;
  for (DomainVertex& v : out.vertices) v.position = point(v.position);
  for (DomainEdge& e : out.edges) {
    if (auto* ellipse = std::get_if<EllipticArcShape>(&e.shape)) {
      ellipse->center = point(ellipse->center);
      ellipse->semi_axis_a = length(ellipse->semi_axis_a);
      ellipse->semi_axis_b = length(ellipse->semi_axis_b);
    } else if (auto* spline = std::get_if<BSplineShape>(&e.shape)) {
      for (Point& p : spline->control_points) p = point(p);
    }
  }
  for (Region& r : out.regions) {
    r.seed = point(r.seed);
    if (r.max_area) r.max_area = length(length(*r.max_area));
  }
  return out;
}

bool same_face(const Face& a, const Face& b) {
  return a.id == b.id && a.bounded == b.bounded && a.filled == b.filled && a.loops == b.loops &&
         a.isolated_vertices == b.isolated_vertices && a.seeds == b.seeds && a.region == b.region;
}

}  // namespace

std::optional<LocalFrame> frame_of(const Domain& domain) {
  const Box box = vertex_box(domain);
  const double unit = std::max(box.x1 - box.x0, box.y1 - box.y0);
  if (!(unit > 0.0) || !std::isfinite(unit) || !std::isfinite(box.x0) || !std::isfinite(box.y0))
    return std::nullopt;
  return LocalFrame{{box.x0, box.y0}, unit};
}

void check_resolution(const Domain& domain) {
  if (domain.vertices.empty()) return;
  const Box box = vertex_box(domain);
  const double magnitude =
      std::max({std::abs(box.x0), std::abs(box.y0), std::abs(box.x1), std::abs(box.y1)});
  if (!std::isfinite(magnitude) || magnitude == 0.0) return;
  const double spacing =
      std::nextafter(magnitude, std::numeric_limits<double>::infinity()) - magnitude;
  const double extent = std::max(box.x1 - box.x0, box.y1 - box.y0);
  if (extent >= kMinimumStepsAcross * spacing) return;
  std::ostringstream text;
  text.precision(17);
  text << "the domain's vertices span only " << extent << " (from (" << box.x0 << ", " << box.y0
       << ") to (" << box.x1 << ", " << box.y1 << ")), where consecutive doubles are " << spacing
       << " apart: fewer than " << kMinimumStepsAcross
       << " representable steps across it, too few for mesh nodes; move the domain nearer to "
          "the origin (subtract a common offset from its coordinates)";
  throw Error(ErrorCode::kDegenerate, text.str());
}

int extreme_exponent(const Domain& domain) {
  double magnitude = 0.0;
  for (const DomainVertex& v : domain.vertices)
    magnitude = std::max({magnitude, std::abs(v.position.x), std::abs(v.position.y)});
  if (!(magnitude > 0.0) || !std::isfinite(magnitude)) return 0;
  const int exponent = std::ilogb(magnitude);
  return std::abs(exponent) > kSafeExponent ? exponent : 0;
}

std::optional<Domain> scaled_exactly(const Domain& domain, int exponent) {
  bool exact = true;
  const auto scale = [&](double value) {
    const double scaled = std::ldexp(value, exponent);
    exact = exact && std::ldexp(scaled, -exponent) == value;
    return scaled;
  };
  Domain out = mapped(
      domain,
      [&](Point p) {
        return Point{scale(p.x), scale(p.y)};
      },
      scale);
  if (!exact) return std::nullopt;
  return out;
}

Domain to_local(const Domain& domain, const LocalFrame& frame) {
  return mapped(
      domain, [&](Point p) { return frame.to_local(p); },
      [&](double length) { return frame.length_to_local(length); });
}

MeshOptions to_local(const MeshOptions& options, const LocalFrame& frame) {
  MeshOptions local = options;
  if (local.discretize.size) local.discretize.size = frame.length_to_local(*local.discretize.size);
  if (local.discretize.max_chord_deviation) {
    local.discretize.max_chord_deviation =
        frame.length_to_local(*local.discretize.max_chord_deviation);
  }
  if (local.refine.max_area) local.refine.max_area = frame.area_to_local(*local.refine.max_area);
  if (local.improve.max_area) local.improve.max_area = frame.area_to_local(*local.improve.max_area);
  for (double& bound : local.improve.max_area_by_region) bound = frame.area_to_local(bound);
  return local;
}

bool exact_in_frame(const Domain& domain, const LocalFrame& frame) {
  if (!power_of_two(frame.unit)) return false;
  bool exact = true;
  const auto exact_length = [&](double length) {
    const double local = frame.length_to_local(length);
    return local * frame.unit == length && (local != 0.0) == (length != 0.0);
  };
  for_each_point(domain, [&](Point p) {
    exact = exact && difference_error(p.x, frame.origin.x) == 0.0 &&
            difference_error(p.y, frame.origin.y) == 0.0 && exact_length(p.x - frame.origin.x) &&
            exact_length(p.y - frame.origin.y);
  });
  for (const DomainEdge& e : domain.edges) {
    if (const auto* ellipse = std::get_if<EllipticArcShape>(&e.shape))
      exact = exact && exact_length(ellipse->semi_axis_a) && exact_length(ellipse->semi_axis_b);
  }
  return exact;
}

bool same_faces(const Subdivision& a, const Subdivision& b) {
  return a.edge_faces == b.edge_faces && a.faces.size() == b.faces.size() &&
         std::equal(a.faces.begin(), a.faces.end(), b.faces.begin(), same_face);
}

Discretization to_input(const Discretization& nodes, const LocalFrame& frame) {
  Discretization copy = nodes;
  for (BoundaryNode& n : copy.nodes) n.position = frame.to_input(n.position);
  return copy;
}

BoundaryTriangulation to_input(const BoundaryTriangulation& triangulation,
                               const LocalFrame& frame) {
  BoundaryTriangulation copy = triangulation;
  for (VertexId v = 0; v < copy.mesh.vertex_count(); ++v)
    copy.mesh.set_point(v, frame.to_input(copy.mesh.point(v)));
  return copy;
}

void move_to_input(Mesh& mesh, const LocalFrame& frame, const Domain& local_domain,
                   const Domain& domain) {
  const auto by_position = [](const std::pair<Point, Point>& a, const std::pair<Point, Point>& b) {
    return std::pair{a.first.x, a.first.y} < std::pair{b.first.x, b.first.y};
  };
  std::vector<std::pair<Point, Point>> vertices;
  vertices.reserve(domain.vertices.size());
  for (std::size_t v = 0; v < domain.vertices.size(); ++v)
    vertices.emplace_back(local_domain.vertices[v].position, domain.vertices[v].position);
  std::sort(vertices.begin(), vertices.end(), by_position);
  for (Point& p : mesh.points) {
    const std::pair<Point, Point> key{p, {}};
    const auto found = std::lower_bound(vertices.begin(), vertices.end(), key, by_position);
    p = found != vertices.end() && found->first == p ? found->second : frame.to_input(p);
  }
}

bool all_counter_clockwise(const Mesh& mesh) {
  double magnitude = 0.0;
  for (const Point p : mesh.points) magnitude = std::max({magnitude, std::abs(p.x), std::abs(p.y)});
  const int exponent = magnitude > 0.0 ? std::ilogb(magnitude) : 0;
  const bool scaled = std::abs(exponent) > kSafeExponent;
  std::vector<Point> points;
  if (scaled) {
    points.reserve(mesh.points.size());
    for (const Point p : mesh.points) {
      const Point q{std::ldexp(p.x, -exponent), std::ldexp(p.y, -exponent)};
      if (std::ldexp(q.x, exponent) != p.x || std::ldexp(q.y, exponent) != p.y) return false;
      points.push_back(q);
    }
  }
  const std::vector<Point>& tested = scaled ? points : mesh.points;
  return std::all_of(mesh.triangles.begin(), mesh.triangles.end(), [&](const auto& t) {
    return orient2d(tested[t[0]], tested[t[1]], tested[t[2]]) == Sign::kPositive;
  });
}

}  // namespace planemesh::detail
