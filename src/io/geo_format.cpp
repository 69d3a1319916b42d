// The .geo reader: runs the script (geo_interpreter) and turns the entities it defines into a
// domain.
//
// The vertices are the points that end a curve or are embedded in a surface, in tag order. Each
// curve becomes one edge in its own direction, its shape computed from its points: Gmsh's arcs
// are rebuilt from start, centre (and axis point) and end as Gmsh defines them, BSplines as
// clamped uniform B-splines, Catmull-Rom splines as exact cubic Bezier chains. Which side of an
// edge is filled follows from the surfaces: each loop's orientation is found from its signed
// area (Gmsh does not require outer loops to run counter-clockwise), which tells on which side
// of each of its curves the surface lies; an edge with a surface on its right only is turned
// round so the surface is on its left, and one with surfaces on both sides is kBoth. Each surface
// then gets a region seed (geo_seed) with its physical group's tag and name.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <set>

#include "domain/format.hpp"
#include "io/geo_model.hpp"
#include "io/geo_seed.hpp"
#include "io/text_scanner.hpp"
#include "planemesh/io/domain_readers.hpp"

namespace planemesh::io {

namespace {

using geo::CurveKind;
using geo::GeoCurve;
using geo::GeoModel;
using geo::GeoPhysical;
using geo::SourcePosition;

// An end point may be off the start's circle by this much (relative) before a warning; Gmsh
// itself refuses only beyond 10%.
constexpr double kRadiusWarning = 1e-6;
constexpr double kRadiusLimit = 0.1;

Point operator-(Point a, Point b) {
  return {a.x - b.x, a.y - b.y};
}
double cross(Point a, Point b) {
  return a.x * b.y - a.y * b.x;
}
double dot(Point a, Point b) {
  return a.x * b.x + a.y * b.y;
}

EdgeShape reversed(EdgeShape shape) {
  if (auto* arc = std::get_if<CircularArcShape>(&shape)) arc->bulge = -arc->bulge;
  if (auto* ellipse = std::get_if<EllipticArcShape>(&shape)) {
    std::swap(ellipse->start_angle, ellipse->end_angle);
  }
  if (auto* spline = std::get_if<BSplineShape>(&shape)) std::swap(spline->t_start, spline->t_end);
  return shape;
}

std::string tag_list_text(const std::vector<int>& tags) {
  constexpr std::size_t kShown = 20;
  std::string text;
  for (std::size_t i = 0; i < std::min(tags.size(), kShown); ++i) {
    text += (i == 0 ? "" : ", ") + std::to_string(tags[i]);
  }
  if (tags.size() > kShown) text += ", ... (" + std::to_string(tags.size()) + " in all)";
  return text;
}

// The first physical group (by tag) each entity belongs to; a warning for entities in several.
std::map<int, int> membership(const std::map<int, GeoPhysical>& groups, const char* what,
                              Diagnostics& diagnostics) {
  std::map<int, int> group_of;
  std::vector<int> repeated;
  for (const auto& [tag, group] : groups) {
    for (const int member : group.members) {
      if (!group_of.emplace(member, tag).second && group_of[member] != tag) {
        repeated.push_back(member);
      }
    }
  }
  if (!repeated.empty()) {
    std::sort(repeated.begin(), repeated.end());
    repeated.erase(std::unique(repeated.begin(), repeated.end()), repeated.end());
    diagnostics.push_back({Diagnostic::Level::kWarning,
                           std::string(what) + " " + tag_list_text(repeated) +
                               " belong to several physical groups: each takes the one with "
                               "the smallest tag"});
  }
  return group_of;
}

class DomainBuilder {
 public:
  DomainBuilder(const GeoModel& model, std::string_view source) : model_(model), source_(source) {}

  GeoDomain build() {
    result_.diagnostics = model_.diagnostics;
    add_vertices();
    for (const auto& [tag, curve] : model_.curves) add_shape(tag, curve);
    if (!off_circle_.empty()) {
      warn("the end points of Circle " + tag_list_text(off_circle_) +
           " are at different distances from the centre: each arc runs through both end points "
           "with the sweep seen from the centre");
    }
    for (const auto& [tag, surface] : model_.surfaces) {
      for (std::size_t i = 0; i < surface.loops.size(); ++i) orient(tag, surface.loops[i], i == 0);
    }
    add_edges();
    add_regions();
    note_source_lines();
    return std::move(result_);
  }

 private:
  struct CurveData {
    EdgeShape shape;
    std::optional<Curve> curve;
    std::set<int> left;   // surfaces on the left of the curve (in its own direction)
    std::set<int> right;  // and on its right
  };

  [[noreturn]] void fail(SourcePosition at, const std::string& message) const {
    throw Error(ErrorCode::kParse, geo::location(source_, at) + message);
  }
  void warn(const std::string& message) {
    result_.diagnostics.push_back(
        {Diagnostic::Level::kWarning, std::string(source_) + ": " + message});
  }

  [[nodiscard]] Point xy(int tag) const {
    const auto& p = model_.points.at(tag).xyz;
    return {p[0], p[1]};
  }

  void add_vertices();
  void check_planar(const std::set<int>& used) const;
  void add_shape(int tag, const GeoCurve& curve);
  EdgeShape circle_shape(int tag, const GeoCurve& curve);
  EdgeShape ellipse_shape(int tag, const GeoCurve& curve) const;
  void orient(int surface, int loop, bool outer);
  void add_edges();

  // Each vertex, edge and region at the line of the statement that made its point, curve or
  // surface.
  void note_source_lines() {
    SourcePositions& source = result_.domain.source;
    source.file = std::string(source_);
    const auto line_of = [](const auto& entities, int tag) -> std::size_t {
      const auto it = entities.find(tag);
      return it == entities.end() ? 0 : it->second.at.line;
    };
    for (const int tag : result_.vertex_tags)
      source.vertex_lines.push_back(line_of(model_.points, tag));
    for (const int tag : result_.edge_tags)
      source.edge_lines.push_back(line_of(model_.curves, tag));
    for (const int tag : result_.region_surface_tags)
      source.region_lines.push_back(line_of(model_.surfaces, tag));
  }
  void add_regions();

  const GeoModel& model_;
  std::string_view source_;
  GeoDomain result_;
  std::map<int, VertexId> vertex_of_;
  std::map<int, CurveData> curves_;
  std::vector<int> off_circle_;
};

void DomainBuilder::add_vertices() {
  std::set<int> vertices;
  std::set<int> used;
  for (const auto& [tag, curve] : model_.curves) {
    vertices.insert(curve.points.front());
    vertices.insert(curve.points.back());
    used.insert(curve.points.begin(), curve.points.end());
  }
  for (const auto& [tag, surface] : model_.surfaces) {
    vertices.insert(surface.embedded_points.begin(), surface.embedded_points.end());
  }
  used.insert(vertices.begin(), vertices.end());
  check_planar(used);
  double coarsest = 0.0;
  std::size_t unsized = 0;
  for (const int tag : vertices) {
    coarsest = std::max(coarsest, model_.points.at(tag).lc);
    unsized += model_.points.at(tag).lc > 0.0 ? 0 : 1;
  }
  const double default_weight = coarsest > 0.0 ? 1.0 / coarsest : 1.0;
  if (coarsest > 0.0 && unsized > 0) {
    warn("vertices without a size lc (" + std::to_string(unsized) +
         ") take the coarsest size given, " + planemesh::detail::format_number(coarsest));
  }
  const std::map<int, int> physical =
      membership(model_.physical_points, "points", result_.diagnostics);
  for (const int tag : vertices) {
    const double lc = model_.points.at(tag).lc;
    vertex_of_[tag] = result_.domain.add_vertex(xy(tag), lc > 0.0 ? 1.0 / lc : default_weight);
    result_.vertex_tags.push_back(tag);
    const auto group = physical.find(tag);
    result_.vertex_markers.push_back(group == physical.end() ? 0 : group->second);
  }
  const std::size_t unused = model_.points.size() - used.size();
  if (unused > 0) {
    result_.diagnostics.push_back(
        {Diagnostic::Level::kNote,
         std::string(source_) + ": " + std::to_string(unused) +
             " point(s) belong to no curve and are embedded in no surface: they are not domain "
             "vertices"});
  }
}

void DomainBuilder::check_planar(const std::set<int>& used) const {
  double scale = 0.0;
  for (const int tag : used) {
    const auto& p = model_.points.at(tag).xyz;
    scale = std::max({scale, std::fabs(p[0]), std::fabs(p[1])});
  }
  for (const int tag : used) {
    const geo::GeoPoint& point = model_.points.at(tag);
    if (std::fabs(point.xyz[2]) > 1e-9 * scale) {
      fail(point.at, "point " + std::to_string(tag) +
                         " lies at z = " + planemesh::detail::format_number(point.xyz[2]) +
                         " once the script has run: a domain lies in the plane z = 0");
    }
  }
}

void DomainBuilder::add_shape(int tag, const GeoCurve& curve) {
  CurveData data;
  std::vector<Point> points;
  for (const int point : curve.points) points.push_back(xy(point));
  const std::size_t n = points.size();
  switch (curve.kind) {
    case CurveKind::kLine:
      break;
    case CurveKind::kCircle:
      data.shape = circle_shape(tag, curve);
      break;
    case CurveKind::kEllipse:
      data.shape = ellipse_shape(tag, curve);
      break;
    case CurveKind::kBSpline: {
      const int degree = static_cast<int>(std::min<std::size_t>(3, n - 1));
      std::vector<double> knots = clamped_uniform_knots(degree, n);
      const double end = knots.back();
      data.shape = BSplineShape{degree, points, std::move(knots), 0.0, end};
      break;
    }
    case CurveKind::kSpline: {
      if (n == 2) break;
      // Catmull-Rom tangents (P[i+1] - P[i-1]) / 2, with reflected points beyond the ends, make
      // piece i the Bezier curve P[i], P[i] + T[i]/3, P[i+1] - T[i+1]/3, P[i+1]; triple knots
      // join the pieces into one cubic B-spline.
      const auto at = [&](std::ptrdiff_t i) {
        if (i < 0) return Point{2 * points[0].x - points[1].x, 2 * points[0].y - points[1].y};
        if (i >= static_cast<std::ptrdiff_t>(n)) {
          return Point{2 * points[n - 1].x - points[n - 2].x,
                       2 * points[n - 1].y - points[n - 2].y};
        }
        return points[static_cast<std::size_t>(i)];
      };
      BSplineShape spline;
      spline.degree = 3;
      spline.control_points = {points[0]};
      spline.knots = {0.0, 0.0, 0.0, 0.0};
      for (std::size_t i = 0; i + 1 < n; ++i) {
        const auto k = static_cast<std::ptrdiff_t>(i);
        const Point before = at(k - 1), from = at(k), to = at(k + 1), after = at(k + 2);
        spline.control_points.push_back(
            {from.x + (to.x - before.x) / 6.0, from.y + (to.y - before.y) / 6.0});
        spline.control_points.push_back(
            {to.x - (after.x - from.x) / 6.0, to.y - (after.y - from.y) / 6.0});
        spline.control_points.push_back(to);
        const double knot = static_cast<double>(i + 1);
        spline.knots.insert(spline.knots.end(), i + 2 < n ? 3 : 4, knot);
      }
      spline.t_end = static_cast<double>(n - 1);
      data.shape = std::move(spline);
      break;
    }
  }
  if (const auto problem = check_curve(points.front(), points.back(), data.shape)) {
    fail(curve.at, "curve " + std::to_string(tag) + " cannot be built: " + problem->message);
  }
  data.curve.emplace(points.front(), points.back(), data.shape);
  curves_[tag] = std::move(data);
}

EdgeShape DomainBuilder::circle_shape(int tag, const GeoCurve& curve) {
  const Point centre = xy(curve.points[1]);
  const Point from = xy(curve.points[0]) - centre;
  const Point to = xy(curve.points[2]) - centre;
  const double r0 = std::hypot(from.x, from.y);
  const double r1 = std::hypot(to.x, to.y);
  const std::string name = "Circle(" + std::to_string(tag) + ")";
  if (r0 == 0.0 || r1 == 0.0) fail(curve.at, name + " has an end point at its centre");
  const double mismatch = std::fabs(r0 - r1) / std::max(r0, r1);
  if (mismatch > kRadiusLimit) {
    fail(curve.at, name + ": the end points are not on one circle about the centre (radii " +
                       planemesh::detail::format_number(r0) + " and " +
                       planemesh::detail::format_number(r1) + ")");
  }
  if (mismatch > kRadiusWarning) off_circle_.push_back(tag);
  const double c = cross(from, to);
  // Less than a half turn, the short way round; a half turn runs counter-clockwise, as in Gmsh.
  const double sweep =
      c == 0.0 ? (dot(from, to) < 0.0 ? std::numbers::pi : 0.0) : std::atan2(c, dot(from, to));
  if (sweep == 0.0) fail(curve.at, name + ": both end points lie in one direction from the centre");
  return CircularArcShape{std::tan(sweep / 4.0)};
}

// Gmsh's ellipse arc: centre c, one axis through the axis point, through both end points; the
// semi-axes a (along that axis) and b solve x^2/a^2 + y^2/b^2 = 1 at both end points in the
// axis frame. The arc runs the short way round, as Gmsh's does.
EdgeShape DomainBuilder::ellipse_shape(int tag, const GeoCurve& curve) const {
  const Point centre = xy(curve.points[1]);
  const Point axis = xy(curve.points[2]) - centre;
  const Point from = xy(curve.points[0]) - centre;
  const Point to = xy(curve.points[3]) - centre;
  const std::string name = "Ellipse(" + std::to_string(tag) + ")";
  const double length = std::hypot(axis.x, axis.y);
  if (length == 0.0) fail(curve.at, name + ": the axis point is the centre");
  const Point u{axis.x / length, axis.y / length};
  const Point v{-u.y, u.x};
  const double x1 = dot(from, u), y1 = dot(from, v), x3 = dot(to, u), y3 = dot(to, v);
  const double det = x1 * x1 * y3 * y3 - y1 * y1 * x3 * x3;
  const double scale = std::max(dot(from, from), dot(to, to));
  const double p = (y3 * y3 - y1 * y1) / det;  // 1/a^2
  const double q = (x1 * x1 - x3 * x3) / det;  // 1/b^2
  if (!(std::fabs(det) > 1e-12 * scale * scale) || !(p > 0.0) || !(q > 0.0)) {
    fail(curve.at, name +
                       ": no ellipse with that centre and axis passes through both end "
                       "points (or more than one does)");
  }
  const double a = 1.0 / std::sqrt(p);
  const double b = 1.0 / std::sqrt(q);
  const double start = std::atan2(y1 / b, x1 / a);
  double end = std::atan2(y3 / b, x3 / a);
  const double c = cross(from, to);
  if (c == 0.0 && dot(from, to) > 0.0) {
    fail(curve.at, name + ": both end points lie in one direction from the centre");
  }
  const double turn = 2.0 * std::numbers::pi;
  if (c >= 0.0) {
    while (end <= start) end += turn;
  } else {
    while (end >= start) end -= turn;
  }
  return EllipticArcShape{centre, a, b, std::atan2(u.y, u.x), start, end};
}

void DomainBuilder::orient(int surface, int loop_tag, bool outer) {
  const geo::GeoLoop& loop = model_.loops.at(loop_tag);
  const Point origin = xy(curve_start(model_.curves.at(std::abs(loop.curves[0])), loop.curves[0]));
  double area = 0.0;
  double size = 0.0;  // a bound on the loop's reach from the origin, for the zero-area test
  for (const int c : loop.curves) {
    area += (c > 0 ? 1.0 : -1.0) * curves_.at(std::abs(c)).curve->area_integral(origin);
    for (const int point : model_.curves.at(std::abs(c)).points) {
      const Point p = xy(point) - origin;
      size = std::max({size, 2.0 * std::fabs(p.x), 2.0 * std::fabs(p.y)});
    }
  }
  if (!(std::fabs(area) > 1e-14 * size * size)) {
    fail(loop.at, "curve loop " + std::to_string(loop_tag) + " of surface " +
                      std::to_string(surface) + " encloses no area");
  }
  // The surface lies on the left of a counter-clockwise outer loop and on the right of a
  // counter-clockwise hole.
  const bool left_of_loop = (area > 0.0) == outer;
  for (const int c : loop.curves) {
    CurveData& data = curves_.at(std::abs(c));
    ((c > 0) == left_of_loop ? data.left : data.right).insert(surface);
  }
}

void DomainBuilder::add_edges() {
  std::set<int> embedded;
  for (const auto& [tag, surface] : model_.surfaces) {
    embedded.insert(surface.embedded_curves.begin(), surface.embedded_curves.end());
  }
  const std::map<int, int> physical =
      membership(model_.physical_curves, "curves", result_.diagnostics);
  std::vector<int> free;
  for (auto& [tag, data] : curves_) {
    for (const std::set<int>* side : {&data.left, &data.right}) {
      if (side->size() > 1) {
        fail(model_.curves.at(tag).at,
             "curve " + std::to_string(tag) + " has surfaces " + std::to_string(*side->begin()) +
                 " and " + std::to_string(*side->rbegin()) + " on the same side: they overlap");
      }
    }
    const GeoCurve& curve = model_.curves.at(tag);
    const bool reverse = data.left.empty() && !data.right.empty();
    FilledSide filled = FilledSide::kLeft;
    if (!data.left.empty() && !data.right.empty()) {
      filled = FilledSide::kBoth;
    } else if (data.left.empty() && data.right.empty()) {
      filled = embedded.contains(tag) ? FilledSide::kBoth : FilledSide::kUnspecified;
      if (!embedded.contains(tag)) free.push_back(tag);
    }
    VertexId first = vertex_of_.at(curve.points.front());
    VertexId second = vertex_of_.at(curve.points.back());
    if (reverse) std::swap(first, second);
    const EdgeId edge =
        result_.domain.add_edge(first, second, reverse ? reversed(data.shape) : data.shape, filled);
    const auto group = physical.find(tag);
    result_.domain.edges[edge].marker = group == physical.end() ? tag : group->second;
    if (group != physical.end()) {
      result_.domain.edges[edge].name = model_.physical_curves.at(group->second).name;
    }
    result_.edge_tags.push_back(tag);
    result_.edge_reversed.push_back(reverse);
  }
  if (!free.empty()) {
    warn("curves " + tag_list_text(free) +
         " bound no surface and are embedded in none: they are edges with no say on which side "
         "is filled (Gmsh would mesh them only as lines)");
  }
}

void DomainBuilder::add_regions() {
  if (model_.surfaces.empty()) return;
  std::vector<geo::FlatCurve> flat;
  std::map<int, std::size_t> flat_of;
  for (const auto& [tag, data] : curves_) {
    flat_of[tag] = flat.size();
    flat.push_back(geo::flatten_for_seeds(*data.curve));
  }
  // Embedded points are obstacles too, as polylines of one zero-length piece: a seed on a
  // vertex would name no face.
  for (const auto& [tag, surface] : model_.surfaces) {
    for (const int point : surface.embedded_points) {
      const Point p = xy(point);
      flat.push_back({{p, p}, 0.0, {p, p}});
    }
  }
  const std::map<int, int> physical =
      membership(model_.physical_surfaces, "surfaces", result_.diagnostics);
  for (const auto& [tag, surface] : model_.surfaces) {
    std::vector<const geo::FlatCurve*> boundary;
    for (const int loop : surface.loops) {
      for (const int c : model_.loops.at(loop).curves) {
        boundary.push_back(&flat[flat_of.at(std::abs(c))]);
      }
    }
    const std::optional<Point> seed = geo::interior_point(boundary, flat);
    if (!seed) {
      fail(surface.at, "found no point inside surface " + std::to_string(tag) +
                           " away from every curve: it has no interior");
    }
    Region region;
    region.seed = *seed;
    const auto group = physical.find(tag);
    region.attribute = group == physical.end() ? tag : group->second;
    if (group != physical.end()) region.name = model_.physical_surfaces.at(group->second).name;
    result_.domain.regions.push_back(std::move(region));
    result_.region_surface_tags.push_back(tag);
  }
}

}  // namespace

GeoDomain parse_geo(std::string_view text, std::string_view source_name) {
  const GeoModel model = geo::interpret_geo(text, source_name);
  if (model.curves.empty()) {
    // Gmsh runs such a script without complaint, but it bounds nothing: every later stage would
    // fail on the empty domain without saying which file was empty.
    geo::SourcePosition end;
    for (const char c : text) {
      if (c == '\n') {
        ++end.line;
        end.column = 1;
      } else {
        ++end.column;
      }
    }
    throw Error(ErrorCode::kParse, geo::location(source_name, end) +
                                       "unexpected end of file: the script defines no curves, so "
                                       "there is no domain to mesh");
  }
  return DomainBuilder(model, source_name).build();
}

GeoDomain read_geo(const std::filesystem::path& path) {
  const detail::FileText text = detail::read_file(path);
  return parse_geo(text.view(), path.string());
}

}  // namespace planemesh::io
