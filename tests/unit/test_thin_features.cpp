// Thin features as a tested family, and small input angles everywhere.
//
// ThinFeature: triangles, quadrilaterals and polygons of aspect ratio 1e-3 to 1e-300, needles, a
// spike out of a boundary, two nearly coincident edges (a notch) and a hole inside a sliver, each
// at four rotations (0, 0.3 rad, 90 and 45 degrees) and two offsets (0 and 1e6), meshed by
// generate() with its defaults. Each must end, within 2 s and 200 MB, in one of two ways:
//   * a valid mesh: topology and orientation by the library's exact checkers, every input edge a
//     chain of mesh segments from its first vertex to its last, the mesh boundary made of those
//     segments only, their nodes on their edges within rounding, the triangle areas adding up to
//     the domain's (within what rounding explains), and every triangle below 30 degrees forced by
//     a small input angle in the independent checker's sense (it touches the angle's apex, or it
//     has vertices on both of its edges); where the feature is wide enough for the checker's
//     tolerance (below), the independent checker passes the mesh at --min-angle 30 too;
//   * a planemesh::Error that is not kInternal, not the time limit, and whose message names the
//     offending edges or vertices (an error that only reports a limit reached, without naming
//     what in the domain needs it, does not count); kInvalidDomain only for a domain that
//     validation refuses too.
// The memory budget goes to the library as RunLimits::max_nodes, the time budget as
// RunLimits::time_limit_seconds, so that it can refuse or stop instead of running on.
// The thin dimension of every shape lies at the origin, so that at rotations 0 and 90 degrees
// without offset every aspect ratio is exact in doubles; rotated by 0.3 rad or 45 degrees, or
// moved to 1e6, the narrowest ones round into other domains (collinear, coincident vertices,
// crossing edges, slivers a few ulps wide): what is tested is the domain the doubles hold.
//
// StarPolygons: random star-shaped polygons of 200 to 600 vertices, many of them at small angles,
// with a circular hole (bench/star_polygons.hpp), meshed at 30 degrees: the independent checker
// must pass them, e1_min_angle (no triangle below 30 degrees that a small input angle does not
// force) included. bench/run_small_angles.sh runs several hundred of them with a new seed each
// time and compares with Triangle.
//
// ThinIssueTriangle: the triangle (0, 0), (0, -h), (-8, 0) for h = 1.5e-303, 1e-200 and 1e-20,
// which used to hang, is meshed in under a second.
//
// Every run happens in a forked child (run_isolated): a hang that the library's time limit does
// not catch fails the test after a watchdog instead of blocking the suite, a crash fails one
// case, and the child's peak resident set is its own (see reset_peak_memory).
#include <gtest/gtest.h>

#include <malloc.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../../bench/star_polygons.hpp"
#include "planemesh/check.hpp"
#include "planemesh/error.hpp"
#include "planemesh/io/domain_readers.hpp"
#include "planemesh/io/triangle_format.hpp"
#include "planemesh/monitor.hpp"
#include "planemesh/pipeline.hpp"
#include "planemesh/repair.hpp"
#include "support/test_support.hpp"

namespace planemesh {
namespace {

constexpr bool kSanitized = testing::kAddressSanitizer;

// The budget of every thin case. The sanitizer build runs about ten times slower and its
// allocator keeps freed memory in quarantine, so there the time bound is ten times longer and
// the memory bound is not checked.
constexpr double kSecondsBudget = kSanitized ? 20.0 : 2.0;
constexpr std::size_t kMemoryBudget = std::size_t{200} << 20;
// The node count that fits the memory budget at the library's own measure of peak memory per
// node: with it as RunLimits::max_nodes, the library can refuse a mesh it knows will not fit
// instead of running into the time limit.
constexpr std::size_t kNodeBudget = kMemoryBudget / SizeEstimate::kBytesPerNode;
// A child still running this long after the library's time limit is hung.
constexpr double kWatchdogSeconds = 6.0 * kSecondsBudget + 10.0;

using Real = long double;
constexpr Real kRealEps = std::numeric_limits<Real>::epsilon();

// --- domains --------------------------------------------------------------------------------

// A straight-edged domain as Triangle's .poly holds it: the text goes to the library's reader
// and, unchanged, to the independent checker. Loop 0 is the outer boundary, the others holes,
// each with a point inside in `holes`.
struct Poly {
  std::vector<std::vector<Point>> loops;
  std::vector<Point> holes;

  [[nodiscard]] std::string text() const {
    std::size_t n = 0;
    for (const auto& loop : loops) n += loop.size();
    std::string out = std::to_string(n) + " 2 0 0\n";
    char line[128];
    std::size_t id = 1;
    for (const auto& loop : loops) {
      for (const Point& p : loop) {
        std::snprintf(line, sizeof line, "%zu %.17g %.17g\n", id++, p.x, p.y);
        out += line;
      }
    }
    out += std::to_string(n) + " 0\n";
    std::size_t first = 1;
    id = 1;
    for (const auto& loop : loops) {
      for (std::size_t i = 0; i < loop.size(); ++i) {
        std::snprintf(line, sizeof line, "%zu %zu %zu\n", id++, first + i,
                      first + (i + 1) % loop.size());
        out += line;
      }
      first += loop.size();
    }
    out += std::to_string(holes.size()) + "\n";
    for (std::size_t i = 0; i < holes.size(); ++i) {
      std::snprintf(line, sizeof line, "%zu %.17g %.17g\n", i + 1, holes[i].x, holes[i].y);
      out += line;
    }
    return out;
  }

  [[nodiscard]] Domain domain() const {
    return io::domain_from_poly(io::parse_poly(text(), "thin.poly")).domain;
  }
};

// Twice a signed area accumulated in long double with a bound on its rounding error: each term
// is a cross product of differences of doubles, each difference, product and the subtraction
// rounded once (relative error eps each, 4 eps with slack), summed with Neumaier's compensation
// (error at most 2 eps of the sum of magnitudes). Then |value - exact| <= error.
struct TwiceArea {
  Real sum = 0;
  Real compensation = 0;
  Real magnitude = 0;
  Real term_error = 0;

  void add_term(Real t) {
    const Real s = sum + t;
    compensation += std::abs(sum) >= std::abs(t) ? (sum - s) + t : (t - s) + sum;
    sum = s;
    magnitude += std::abs(t);
  }
  // (b - a) x (c - a)
  void add_cross(Point a, Point b, Point c) {
    const Real l = (Real(b.x) - a.x) * (Real(c.y) - a.y);
    const Real r = (Real(b.y) - a.y) * (Real(c.x) - a.x);
    add_term(l - r);
    term_error +=
        4 * kRealEps * (std::abs(l) + std::abs(r)) + 4 * std::numeric_limits<Real>::denorm_min();
  }
  [[nodiscard]] Real value() const { return sum + compensation; }
  [[nodiscard]] Real error() const { return term_error + 2 * kRealEps * magnitude; }
};

// The domain's area: the outer loop's minus the holes', each a shoelace about its first vertex.
struct AreaWithError {
  Real value = 0;
  Real error = 0;
};
AreaWithError domain_area(const Poly& poly) {
  AreaWithError area;
  for (std::size_t k = 0; k < poly.loops.size(); ++k) {
    const auto& loop = poly.loops[k];
    TwiceArea twice;
    for (std::size_t i = 1; i + 1 < loop.size(); ++i)
      twice.add_cross(loop[0], loop[i], loop[i + 1]);
    const Real a = std::abs(twice.value()) / 2;
    area.value += k == 0 ? a : -a;
    area.error += twice.error() / 2;
  }
  return area;
}

Real distance(Point a, Point b) {
  return std::hypot(Real(b.x) - a.x, Real(b.y) - a.y);
}

// The distance of v from the line through p and q, in long double.
Real distance_to_line(Point v, Point p, Point q) {
  const Real dx = Real(q.x) - p.x;
  const Real dy = Real(q.y) - p.y;
  const Real cross = dx * (Real(v.y) - p.y) - dy * (Real(v.x) - p.x);
  return std::abs(cross) / std::hypot(dx, dy);
}

// The angle at a between b and c, in degrees, in long double.
Real angle_degrees(Point a, Point b, Point c) {
  const Real ux = Real(b.x) - a.x, uy = Real(b.y) - a.y;
  const Real vx = Real(c.x) - a.x, vy = Real(c.y) - a.y;
  return std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy) * 180 /
         std::numbers::pi_v<Real>;
}

// ulp of the largest coordinate magnitude of the domain.
double coordinate_ulp(const Poly& poly) {
  double largest = 0.0;
  for (const auto& loop : poly.loops)
    for (const Point& p : loop) largest = std::max({largest, std::abs(p.x), std::abs(p.y)});
  return std::nextafter(largest, std::numeric_limits<double>::infinity()) - largest;
}

// --- running generate() in a child ------------------------------------------------------------

// Peak memory: the child hands the free memory of its heap back to the system (malloc_trim: the
// pages the parent freed after earlier cases are resident, and a run that reused them would not
// grow the resident set), resets its peak resident set (Linux: "5" into /proc/self/clear_refs
// sets VmHWM to the present VmRSS), reads VmRSS, meshes, and reads VmHWM. The difference is the
// memory the run touched beyond what the process held before, whatever allocated it (malloc,
// mmap, the large arrays), and is the child's alone: the parent's earlier cases do not count,
// as they would in one process whose ru_maxrss only grows. Where the reset is refused, the
// growth is unknown and not checked.
std::optional<std::size_t> status_kib(const char* field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::string key = std::string(field) + ":";
  while (std::getline(in, line)) {
    if (line.rfind(key, 0) == 0) return std::stoull(line.substr(key.size()));
  }
  return std::nullopt;
}

bool reset_peak_memory() {
  std::ofstream out("/proc/self/clear_refs");
  out << "5";
  out.flush();
  return static_cast<bool>(out);
}

struct RunOutcome {
  enum class Kind : std::uint8_t { kMesh, kError, kOtherException, kCrashed, kHung };
  Kind kind = Kind::kCrashed;
  ErrorCode code = ErrorCode::kInternal;
  std::string message;
  Mesh mesh;
  std::size_t left_small_angle = 0;
  std::size_t segment_splits = 0;
  // Per edge of the repaired domain: whether a filled face lies on either side of it.
  std::vector<std::uint8_t> edge_bounds_filled_face;
  std::vector<std::string> warnings;
  double cpu_seconds = 0.0;
  double wall_seconds = 0.0;
  std::optional<std::size_t> peak_growth_bytes;
  int signal = 0;
};

// A flat byte buffer for the child's report.
struct Bytes {
  std::string data;
  std::size_t at = 0;

  template <class T>
  void put(const T& value) {
    data.append(reinterpret_cast<const char*>(&value), sizeof value);
  }
  template <class T>
  void put_vector(const std::vector<T>& values) {
    put(values.size());
    if (!values.empty())
      data.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
  }
  void put_string(const std::string& s) {
    put(s.size());
    data += s;
  }
  template <class T>
  T get() {
    T value;
    std::memcpy(&value, data.data() + at, sizeof value);
    at += sizeof value;
    return value;
  }
  template <class T>
  std::vector<T> get_vector() {
    const auto n = get<std::size_t>();
    std::vector<T> values(n);
    if (n > 0) std::memcpy(values.data(), data.data() + at, n * sizeof(T));
    at += n * sizeof(T);
    return values;
  }
  std::string get_string() {
    const auto n = get<std::size_t>();
    std::string s = data.substr(at, n);
    at += n;
    return s;
  }
};

struct SegmentRecord {
  VertexId a;
  VertexId b;
  std::uint32_t edge;
  double s_a;
  double s_b;
};

std::string child_report(const Domain& domain, const MeshOptions& options) {
  Bytes out;
  malloc_trim(0);
  const bool reset = reset_peak_memory();
  const std::optional<std::size_t> before = status_kib("VmRSS");
  const double cpu_start = testing::thread_cpu_seconds();
  const auto wall_start = std::chrono::steady_clock::now();
  RunOutcome::Kind kind = RunOutcome::Kind::kMesh;
  ErrorCode code = ErrorCode::kInternal;
  std::string message;
  MeshResult result;
  try {
    result = generate(domain, options);
  } catch (const Error& error) {
    kind = RunOutcome::Kind::kError;
    code = error.code();
    message = error.what();
  } catch (const std::exception& error) {
    kind = RunOutcome::Kind::kOtherException;
    message = error.what();
  }
  const double cpu = testing::thread_cpu_seconds() - cpu_start;
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const std::optional<std::size_t> peak = status_kib("VmHWM");
  out.put(kind);
  out.put(code);
  out.put_string(message);
  out.put(cpu);
  out.put(wall);
  const bool known = reset && before && peak;
  out.put(known);
  out.put(known && *peak > *before ? (*peak - *before) * 1024 : std::size_t{0});
  out.put_vector(result.mesh.points);
  out.put_vector(result.mesh.triangles);
  std::vector<SegmentRecord> segments;
  for (const MeshSegment& s : result.mesh.segments)
    segments.push_back({s.a, s.b, s.edge, s.s_a, s.s_b});
  out.put_vector(segments);
  out.put(result.refinement.left_small_angle);
  out.put(result.refinement.segment_splits);
  std::vector<std::uint8_t> bounds(result.faces.edge_faces.size());
  for (EdgeId e = 0; e < bounds.size(); ++e)
    bounds[e] = result.faces.filled(e, Side::kLeft) || result.faces.filled(e, Side::kRight);
  out.put_vector(bounds);
  out.put(result.diagnostics.size());
  for (const Diagnostic& d : result.diagnostics) out.put_string(d.message);
  return out.data;
}

RunOutcome run_isolated(const Domain& domain, const MeshOptions& options) {
  RunOutcome run;
  int fds[2];
  if (pipe(fds) != 0) {
    ADD_FAILURE() << "pipe: " << std::strerror(errno);
    return run;
  }
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) {
    ADD_FAILURE() << "fork: " << std::strerror(errno);
    return run;
  }
  if (pid == 0) {
    close(fds[0]);
    const std::string report = child_report(domain, options);
    std::size_t written = 0;
    while (written < report.size()) {
      const ssize_t n = write(fds[1], report.data() + written, report.size() - written);
      if (n <= 0) _exit(3);
      written += static_cast<std::size_t>(n);
    }
    close(fds[1]);
    _exit(0);
  }
  close(fds[1]);
  Bytes in;
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(kWatchdogSeconds);
  bool hung = false;
  char buffer[1 << 16];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      hung = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = poll(&p, 1, static_cast<int>(left.count()));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) {
      hung = ready == 0;
      break;
    }
    const ssize_t n = read(fds[0], buffer, sizeof buffer);
    if (n <= 0) break;
    in.data.append(buffer, static_cast<std::size_t>(n));
  }
  close(fds[0]);
  if (hung) kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  if (hung) {
    run.kind = RunOutcome::Kind::kHung;
    run.wall_seconds = kWatchdogSeconds;
    return run;
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || in.data.empty()) {
    run.kind = RunOutcome::Kind::kCrashed;
    run.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
    return run;
  }
  run.kind = in.get<RunOutcome::Kind>();
  run.code = in.get<ErrorCode>();
  run.message = in.get_string();
  run.cpu_seconds = in.get<double>();
  run.wall_seconds = in.get<double>();
  const bool known = in.get<bool>();
  const auto growth = in.get<std::size_t>();
  if (known) run.peak_growth_bytes = growth;
  run.mesh.points = in.get_vector<Point>();
  run.mesh.triangles = in.get_vector<std::array<VertexId, 3>>();
  for (const SegmentRecord& s : in.get_vector<SegmentRecord>()) {
    MeshSegment segment;
    segment.a = s.a;
    segment.b = s.b;
    segment.edge = s.edge;
    segment.s_a = s.s_a;
    segment.s_b = s.s_b;
    run.mesh.segments.push_back(segment);
  }
  run.left_small_angle = in.get<std::size_t>();
  run.segment_splits = in.get<std::size_t>();
  run.edge_bounds_filled_face = in.get_vector<std::uint8_t>();
  const auto diagnostics = in.get<std::size_t>();
  for (std::size_t i = 0; i < diagnostics; ++i) run.warnings.push_back(in.get_string());
  return run;
}

// --- checks -------------------------------------------------------------------------------------

// The directed edges of a mesh's triangles, sorted, each with its half-edge 3 t + k.
class HalfEdgeIndex {
 public:
  explicit HalfEdgeIndex(const Mesh& mesh) {
    entries_.reserve(3 * mesh.triangles.size());
    for (TriangleId t = 0; t < mesh.triangles.size(); ++t) {
      for (int k = 0; k < 3; ++k) {
        entries_.push_back({mesh.triangles[t][(k + 1) % 3], mesh.triangles[t][(k + 2) % 3],
                            3 * t + static_cast<HalfEdge>(k)});
      }
    }
    std::sort(entries_.begin(), entries_.end(), [](const Entry& x, const Entry& y) {
      return x.a < y.a || (x.a == y.a && x.b < y.b);
    });
    for (std::size_t i = 1; i < entries_.size(); ++i)
      repeated_ += entries_[i].a == entries_[i - 1].a && entries_[i].b == entries_[i - 1].b;
  }
  [[nodiscard]] std::optional<HalfEdge> find(VertexId a, VertexId b) const {
    const auto it = std::lower_bound(
        entries_.begin(), entries_.end(), Entry{a, b, 0},
        [](const Entry& x, const Entry& y) { return x.a < y.a || (x.a == y.a && x.b < y.b); });
    if (it == entries_.end() || it->a != a || it->b != b) return std::nullopt;
    return it->h;
  }
  // Directed edges that two triangles share: the two lie on the same side of the edge.
  [[nodiscard]] std::size_t repeated() const { return repeated_; }

  struct Entry {
    VertexId a;
    VertexId b;
    HalfEdge h;
  };
  [[nodiscard]] const std::vector<Entry>& entries() const { return entries_; }

 private:
  std::vector<Entry> entries_;
  std::size_t repeated_ = 0;
};

// The mesh as a Triangulation, neighbours linked and segments constrained, for the checkers.
Triangulation rebuilt(const Mesh& mesh, const HalfEdgeIndex& half_edges) {
  Triangulation out;
  out.reserve(mesh.points.size(), mesh.triangles.size());
  for (const Point& p : mesh.points) out.add_vertex(p);
  for (const auto& t : mesh.triangles) out.add_triangle(t[0], t[1], t[2]);
  for (const auto& e : half_edges.entries()) {
    if (e.a < e.b) {
      if (const auto twin = half_edges.find(e.b, e.a)) out.link(e.h, *twin);
    }
  }
  for (const MeshSegment& s : mesh.segments) {
    auto h = half_edges.find(s.a, s.b);
    if (!h) h = half_edges.find(s.b, s.a);
    if (h) out.set_constrained(*h, true);
  }
  out.rebuild_vertex_triangles();
  return out;
}

// The message of an error names the offending items: an edge or a vertex by its number.
bool names_an_item(const std::string& message) {
  static const std::regex item(R"(\b(edges?|vertex|vertices|segments?)\s+#?\d)", std::regex::icase);
  return std::regex_search(message, item);
}

std::string first_lines(const std::string& text, std::size_t count) {
  std::istringstream in(text);
  std::string line, out;
  for (std::size_t i = 0; i < count && std::getline(in, line); ++i) out += line + "\n";
  return out;
}

struct MeshFigures {
  std::size_t below_bound = 0;  // triangles with an angle below 30 degrees
  std::size_t exempt = 0;       // of those, forced by a small input angle
  std::size_t small_input_angles = 0;
  Real smallest_angle = 180;
};

// Everything the exact data of the mesh can show, at any scale. `label` prefixes the messages.
MeshFigures expect_valid_mesh(const std::string& label, const Poly& poly, const Domain& domain,
                              const RunOutcome& run) {
  const Mesh& mesh = run.mesh;
  MeshFigures figures;
  const HalfEdgeIndex half_edges(mesh);
  EXPECT_EQ(half_edges.repeated(), 0u)
      << label << ": directed edges in two triangles (triangles overlapping along an edge)";
  const Triangulation triangulation = rebuilt(mesh, half_edges);
  const auto problems = check_triangulation(triangulation, {.delaunay = DelaunayCheck::kNone});
  EXPECT_TRUE(problems.empty()) << label << ": " << problems.size() << " problems, e.g. "
                                << (problems.empty() ? "" : problems.front());
  if (mesh.triangles.empty()) {
    ADD_FAILURE() << label << ": an empty mesh";
    return figures;
  }

  // The stages mesh the repaired domain; the segments name its edges.
  const RepairResult repaired = repair_domain(domain);
  const Domain& d = repaired.domain;
  std::set<std::pair<VertexId, VertexId>> segment_edges;
  std::vector<std::vector<std::size_t>> on_edge(d.edges.size());
  std::vector<std::vector<std::uint32_t>> edges_at(mesh.points.size());
  bool segments_known = true;
  for (std::size_t i = 0; i < mesh.segments.size(); ++i) {
    const MeshSegment& s = mesh.segments[i];
    const bool is_edge = half_edges.find(s.a, s.b) || half_edges.find(s.b, s.a);
    EXPECT_TRUE(is_edge) << label << ": segment " << i << " (" << s.a << ", " << s.b
                         << ") is no edge of the mesh";
    segment_edges.insert({std::min(s.a, s.b), std::max(s.a, s.b)});
    if (s.edge >= d.edges.size()) {
      segments_known = false;
      continue;
    }
    on_edge[s.edge].push_back(i);
    edges_at[s.a].push_back(s.edge);
    edges_at[s.b].push_back(s.edge);
  }
  if (!segments_known) {
    ADD_FAILURE() << label << ": a segment names no edge of the repaired domain";
    return figures;
  }

  // The mesh boundary is made of segments only.
  std::size_t loose = 0;
  for (const auto& e : half_edges.entries()) {
    if (!half_edges.find(e.b, e.a) &&
        segment_edges.count({std::min(e.a, e.b), std::max(e.a, e.b)}) == 0)
      ++loose;
  }
  EXPECT_EQ(loose, 0u) << label << ": mesh boundary edges that are no segment";

  EXPECT_EQ(run.edge_bounds_filled_face.size(), d.edges.size())
      << label << ": the faces are not those of the repaired domain";
  // Every edge of the repaired domain that bounds a filled face (an edge that rounding left
  // outside every filled face, as a spike collapsed onto a line, needs none) is a chain of
  // segments from its first vertex to its last,
  // in order of the curve parameter, each node within rounding of the edge's line. The chains
  // bound the mesh, so the mesh's area is the domain's up to the area between the chains and
  // the edges, at most |ab| (d(a) + d(b)) / 2 per segment a b.
  const double ulp = coordinate_ulp(poly);
  Real deviation_area = 0;
  Real worst_deviation = 0;
  for (EdgeId e = 0; e < d.edges.size(); ++e) {
    const Point p = d.vertices[d.edges[e].first].position;
    const Point q = d.vertices[d.edges[e].second].position;
    auto pieces = on_edge[e];
    if (pieces.empty() && e < run.edge_bounds_filled_face.size() && !run.edge_bounds_filled_face[e])
      continue;
    if (pieces.empty()) {
      ADD_FAILURE() << label << ": domain edge " << e << " from (" << p.x << ", " << p.y << ") to ("
                    << q.x << ", " << q.y << ") has no segment in the mesh";
      continue;
    }
    // Oriented from s = 0 to s = 1.
    struct Piece {
      double s0, s1;
      VertexId v0, v1;
    };
    std::vector<Piece> chain;
    for (const std::size_t i : pieces) {
      const MeshSegment& s = mesh.segments[i];
      chain.push_back(s.s_a <= s.s_b ? Piece{s.s_a, s.s_b, s.a, s.b}
                                     : Piece{s.s_b, s.s_a, s.b, s.a});
    }
    std::sort(chain.begin(), chain.end(),
              [](const Piece& x, const Piece& y) { return x.s0 < y.s0; });
    bool ok = chain.front().s0 == 0.0 && chain.back().s1 == 1.0 &&
              mesh.points[chain.front().v0] == p && mesh.points[chain.back().v1] == q;
    for (std::size_t k = 0; k + 1 < chain.size(); ++k)
      ok = ok && chain[k].v1 == chain[k + 1].v0 && chain[k].s1 == chain[k + 1].s0;
    EXPECT_TRUE(ok) << label << ": the segments of domain edge " << e << " from (" << p.x << ", "
                    << p.y << ") to (" << q.x << ", " << q.y << ") do not chain from its first "
                    << "vertex to its last";
    for (const Piece& piece : chain) {
      const Point a = mesh.points[piece.v0];
      const Point b = mesh.points[piece.v1];
      const Real da = distance_to_line(a, p, q);
      const Real db = distance_to_line(b, p, q);
      worst_deviation = std::max({worst_deviation, da, db});
      deviation_area += distance(a, b) * (da + db) / 2;
    }
  }
  EXPECT_LE(worst_deviation, 64 * Real(ulp))
      << label << ": a segment node lies off its edge by " << static_cast<double>(worst_deviation)
      << ", more than 64 ulps of the largest coordinate (" << ulp << ")";

  TwiceArea twice;
  for (const auto& t : mesh.triangles)
    twice.add_cross(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]]);
  const AreaWithError expected = domain_area(poly);
  const Real area = twice.value() / 2;
  const Real tolerance = twice.error() / 2 + expected.error + deviation_area;
  EXPECT_LE(std::abs(area - expected.value), tolerance)
      << label << ": the triangles cover " << static_cast<double>(area) << ", the domain "
      << static_cast<double>(expected.value) << " (tolerance " << static_cast<double>(tolerance)
      << ", of which rounding of nodes off their edges " << static_cast<double>(deviation_area)
      << ")";

  // Small input angles, as the checker finds them: at a domain vertex between two consecutive
  // edges, below 30 degrees on the domain's side. Every vertex here has two edges; the angle
  // between them is on the domain's side when the mesh's triangles at the vertex add up to less
  // than 180 degrees.
  // The mesh node at each domain vertex: the first segment endpoint at its coordinates.
  std::vector<VertexId> node_of(d.vertices.size(), kInvalid);
  for (const MeshSegment& s : mesh.segments) {
    if (s.edge >= d.edges.size()) continue;
    for (const VertexId end : {d.edges[s.edge].first, d.edges[s.edge].second}) {
      for (const VertexId v : {s.a, s.b})
        if (node_of[end] == kInvalid && mesh.points[v] == d.vertices[end].position)
          node_of[end] = v;
    }
  }
  std::vector<Real> angle_sum(mesh.points.size(), 0);
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k)
      angle_sum[t[k]] += angle_degrees(mesh.points[t[k]], mesh.points[t[(k + 1) % 3]],
                                       mesh.points[t[(k + 2) % 3]]);
  }
  std::vector<std::vector<EdgeId>> incident(d.vertices.size());
  for (EdgeId e = 0; e < d.edges.size(); ++e) {
    incident[d.edges[e].first].push_back(e);
    incident[d.edges[e].second].push_back(e);
  }
  std::set<VertexId> apexes;                        // mesh nodes
  std::set<std::pair<EdgeId, EdgeId>> wedge_pairs;  // both orders
  for (VertexId v = 0; v < d.vertices.size(); ++v) {
    if (incident[v].size() != 2) continue;
    const auto other = [&](EdgeId e) {
      return d.vertices[d.edges[e].first == v ? d.edges[e].second : d.edges[e].first].position;
    };
    const Point at = d.vertices[v].position;
    if (angle_degrees(at, other(incident[v][0]), other(incident[v][1])) >= 30) continue;
    if (node_of[v] == kInvalid || angle_sum[node_of[v]] >= 180) continue;
    ++figures.small_input_angles;
    apexes.insert(node_of[v]);
    wedge_pairs.insert({incident[v][0], incident[v][1]});
    wedge_pairs.insert({incident[v][1], incident[v][0]});
  }
  std::vector<std::string> unforced;
  for (const auto& t : mesh.triangles) {
    Real smallest = 180;
    for (int k = 0; k < 3; ++k)
      smallest = std::min(smallest, angle_degrees(mesh.points[t[k]], mesh.points[t[(k + 1) % 3]],
                                                  mesh.points[t[(k + 2) % 3]]));
    figures.smallest_angle = std::min(figures.smallest_angle, smallest);
    if (smallest >= 30 - 1e-9L) continue;
    ++figures.below_bound;
    bool forced = false;
    for (int i = 0; i < 3 && !forced; ++i) {
      forced = apexes.count(t[i]) > 0;
      for (int j = 0; j < 3 && !forced; ++j) {
        if (i == j) continue;
        for (const std::uint32_t e1 : edges_at[t[i]])
          for (const std::uint32_t e2 : edges_at[t[j]])
            forced = forced || wedge_pairs.count({e1, e2}) > 0;
      }
    }
    if (forced) {
      ++figures.exempt;
    } else if (unforced.size() < 5) {
      char text[256];
      std::snprintf(text, sizeof text, "(%.17g, %.17g) (%.17g, %.17g) (%.17g, %.17g), %.3Lg deg",
                    mesh.points[t[0]].x, mesh.points[t[0]].y, mesh.points[t[1]].x,
                    mesh.points[t[1]].y, mesh.points[t[2]].x, mesh.points[t[2]].y, smallest);
      unforced.emplace_back(text);
    } else {
      unforced.emplace_back();
    }
  }
  if (!unforced.empty()) {
    std::string examples;
    for (const std::string& u : unforced)
      if (!u.empty()) examples += "\n  " + u;
    ADD_FAILURE() << label << ": " << unforced.size()
                  << " triangles below 30 degrees that no small input angle forces, e.g."
                  << examples;
  }
  return figures;
}

// The independent checker on the domain's .poly and the mesh, at --min-angle 30; its failing
// lines in the message.
void expect_checker_passes(const std::string& label, const std::string& poly_text,
                           const Mesh& mesh) {
  const auto shared = testing::shared_dir();
  if (!shared) {
    std::printf("[ %s ] the shared mesh checker is not available: skipped\n", label.c_str());
    return;
  }
  const auto dir = testing::scratch_dir("thin-" + label);
  {
    std::ofstream out(dir / "domain.poly");
    out << poly_text;
  }
  io::write_node(dir / "mesh.node", mesh);
  io::write_ele(dir / "mesh.ele", mesh);
  const auto check = testing::run_command(
      "python3 " + (*shared / "tools" / "meshcheck.py").string() + " --min-angle 30 --poly " +
      (dir / "domain.poly").string() + " " + (dir / "mesh.ele").string());
  std::string failing;
  std::istringstream lines(check.out);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("[FAIL]", 0) == 0 || line.rfind("       e.g.", 0) == 0) failing += line + "\n";
  }
  EXPECT_EQ(check.status, 0) << label << ": the independent checker fails the mesh:\n"
                             << failing << first_lines(check.err, 5);
  std::filesystem::remove_all(dir);
}

// The node budget bounds the run; the library's time limit is only a guard against a hang, at
// three times the processor-time budget, so that a machine busy with other work still gives the
// verdict that the node budget and the processor time give.
MeshOptions budget_options(double seconds) {
  MeshOptions options;
  options.limits.time_limit_seconds = 3.0 * seconds;
  options.limits.max_nodes = kNodeBudget;
  return options;
}

const char* kind_name(RunOutcome::Kind kind) {
  switch (kind) {
    case RunOutcome::Kind::kMesh:
      return "mesh";
    case RunOutcome::Kind::kError:
      return "error";
    case RunOutcome::Kind::kOtherException:
      return "exception";
    case RunOutcome::Kind::kCrashed:
      return "crashed";
    case RunOutcome::Kind::kHung:
      return "hung";
  }
  return "?";
}

// --- the thin family --------------------------------------------------------------------------

enum class Shape : std::uint8_t {
  kRightTriangle,   // (0, 0), (1, 0), (1, h): an angle of h radians
  kObtuseTriangle,  // (0, 0), (1, 0), (0.3, h): two small angles and one near 180 degrees
  kRectangle,       // 1 by h: no small angle at all
  kTrapezoid,       // 1 long at the bottom, 0.5 at the top, h high: two angles of about 4 h
  kPolygon,         // nine vertices, four along each long side, bent by fractions of h
  kNeedle,          // a rhombus 1 long and h wide: two angles of about 2 h
  kSpike,           // a unit square with a spike 1 long and h wide at its foot
  kNotch,           // a unit square with a notch 0.5 deep whose sides are h apart
  kHoleInSliver,    // a rhombus 1 by 2 h with a rhombus hole 0.6 by 0.8 h inside
};

const char* shape_name(Shape shape) {
  switch (shape) {
    case Shape::kRightTriangle:
      return "right_triangle";
    case Shape::kObtuseTriangle:
      return "obtuse_triangle";
    case Shape::kRectangle:
      return "rectangle";
    case Shape::kTrapezoid:
      return "trapezoid";
    case Shape::kPolygon:
      return "polygon";
    case Shape::kNeedle:
      return "needle";
    case Shape::kSpike:
      return "spike";
    case Shape::kNotch:
      return "notch";
    case Shape::kHoleInSliver:
      return "hole_in_sliver";
  }
  return "?";
}

struct LocalShape {
  std::vector<std::vector<Point>> loops;
  std::vector<Point> holes;
  double width = 0.0;  // of the thin feature
  double extent = 1.0;
};

LocalShape local_shape(Shape shape, double h) {
  const double half = h / 2;
  switch (shape) {
    case Shape::kRightTriangle:
      return {{{{0, 0}, {1, 0}, {1, h}}}, {}, h, 1};
    case Shape::kObtuseTriangle:
      return {{{{0, 0}, {1, 0}, {0.3, h}}}, {}, h, 1};
    case Shape::kRectangle:
      return {{{{0, 0}, {1, 0}, {1, h}, {0, h}}}, {}, h, 1};
    case Shape::kTrapezoid:
      return {{{{0, 0}, {1, 0}, {0.75, h}, {0.25, h}}}, {}, h, 1};
    case Shape::kPolygon:
      return {{{{0, 0},
                {0.21, -0.5 * h},
                {0.5, -0.25 * h},
                {0.77, -0.6 * h},
                {1, 0},
                {0.9, 0.5 * h},
                {0.62, 0.75 * h},
                {0.33, 0.4 * h},
                {0.12, 0.6 * h}}},
              {},
              0.5 * h,
              1};
    case Shape::kNeedle:
      return {{{{0, 0}, {0.5, -half}, {1, 0}, {0.5, half}}}, {}, h, 1};
    case Shape::kSpike:
      return {
          {{{-0.5, -1}, {0.5, -1}, {0.5, 0}, {half, 0}, {0, 1}, {-half, 0}, {-0.5, 0}}}, {}, h, 2};
    case Shape::kNotch:
      return {{{{-0.5, -1},
                {0.5, -1},
                {0.5, 0},
                {half, 0},
                {half, -0.5},
                {-half, -0.5},
                {-half, 0},
                {-0.5, 0}}},
              {},
              h,
              1};
    case Shape::kHoleInSliver:
      return {{{{0, 0}, {0.5, -h}, {1, 0}, {0.5, h}},
               {{0.2, 0}, {0.5, 0.4 * h}, {0.8, 0}, {0.5, -0.4 * h}}},
              {{0.5, 0}},
              0.4 * h,
              1};
  }
  return {};
}

struct Rotation {
  const char* name;
  double radians;
};
constexpr Rotation kRotations[] = {{"rot0", 0.0},
                                   {"rot0p3rad", 0.3},
                                   {"rot90", std::numbers::pi / 2},
                                   {"rot45", std::numbers::pi / 4}};

// Rotated about the origin, then moved; 90 degrees is the exact map (x, y) -> (-y, x).
Point placed(Point p, double radians, double offset) {
  Point q = p;
  if (radians == std::numbers::pi / 2) {
    q = {-p.y, p.x};
  } else if (radians != 0.0) {
    const double c = std::cos(radians), s = std::sin(radians);
    q = {c * p.x - s * p.y, s * p.x + c * p.y};
  }
  return {q.x + offset, q.y + offset};
}

struct ThinCase {
  Shape shape;
  int exponent;  // aspect ratio 10^-exponent
  int rotation;  // index into kRotations
  bool offset;   // by (1e6, 1e6)

  [[nodiscard]] std::string name() const {
    return std::string(shape_name(shape)) + "_1em" + std::to_string(exponent) + "_" +
           kRotations[rotation].name + (offset ? "_off1e6" : "_off0");
  }
  [[nodiscard]] Poly poly(double* width = nullptr, double* extent = nullptr) const {
    // 1e-300 is written as 1e-300, not as 10^-300 computed in floating point.
    const double h = std::stod("1e-" + std::to_string(exponent));
    const LocalShape local = local_shape(shape, h);
    const double radians = kRotations[rotation].radians;
    const double off = offset ? 1e6 : 0.0;
    Poly poly;
    for (const auto& loop : local.loops) {
      std::vector<Point> placed_loop;
      for (const Point& p : loop) placed_loop.push_back(placed(p, radians, off));
      poly.loops.push_back(placed_loop);
    }
    for (const Point& p : local.holes) poly.holes.push_back(placed(p, radians, off));
    if (width) *width = local.width;
    if (extent) *extent = local.extent;
    return poly;
  }
};

void PrintTo(const ThinCase& c, std::ostream* os) {
  *os << c.name();
}

// Every shape at aspect ratios 1e-3, 1e-6, 1e-12, 1e-20, 1e-100, 1e-200 and 1e-300, four
// rotations and two offsets: 504 cases. The sanitizer build, some ten times slower, runs the
// ratios 1e-3, 1e-20 and 1e-300 at rotations 0 and 0.3 rad: 108 cases.
std::vector<ThinCase> thin_cases() {
  const std::vector<int> exponents =
      kSanitized ? std::vector<int>{3, 20, 300} : std::vector<int>{3, 6, 12, 20, 100, 200, 300};
  const int rotations = kSanitized ? 2 : 4;
  std::vector<ThinCase> cases;
  for (const Shape shape :
       {Shape::kRightTriangle, Shape::kObtuseTriangle, Shape::kRectangle, Shape::kTrapezoid,
        Shape::kPolygon, Shape::kNeedle, Shape::kSpike, Shape::kNotch, Shape::kHoleInSliver}) {
    for (const int exponent : exponents)
      for (int rotation = 0; rotation < rotations; ++rotation)
        for (const bool offset : {false, true})
          cases.push_back({shape, exponent, rotation, offset});
  }
  return cases;
}

// The checker counts a vertex within 32 ulps of the largest coordinate as on a segment; its
// segment and side tests tell the two sides of a feature apart only where they are much farther
// apart than that. In a wedge they are not near the apex: the sides' first nodes, about 1/200 of
// the extent from it (the default boundary size), must already be 100 tolerances apart, so the
// feature's width must be 2e4 tolerances, and at least 1e-10 of the extent.
bool checker_meaningful(const Poly& poly, double width, double extent) {
  return width >= 1e-10 * extent && width >= 2e4 * 32 * coordinate_ulp(poly);
}

// Meshes, checks and prints one line: the outcome, sizes, times and memory.
void expect_valid_mesh_or_named_error(const std::string& label, const Poly& poly, double width,
                                      double extent, double seconds_budget) {
  const std::string text = poly.text();
  Domain domain;
  try {
    domain = io::domain_from_poly(io::parse_poly(text, label + ".poly")).domain;
  } catch (const Error& error) {
    ADD_FAILURE() << label << ": the .poly text does not read back: " << error.what();
    return;
  }
  const RunOutcome run = run_isolated(domain, budget_options(seconds_budget));
  std::printf("[ %s ] %s: %.3f s processor, %.3f s wall, peak memory growth %s", label.c_str(),
              kind_name(run.kind), run.cpu_seconds, run.wall_seconds,
              run.peak_growth_bytes
                  ? (std::to_string(*run.peak_growth_bytes >> 20) + " MiB").c_str()
                  : "unknown");
  if (run.kind == RunOutcome::Kind::kMesh) {
    std::printf(", %zu vertices, %zu triangles, %zu segment splits, %zu reported forced",
                run.mesh.points.size(), run.mesh.triangles.size(), run.segment_splits,
                run.left_small_angle);
  }
  std::printf("\n");
  if (run.kind == RunOutcome::Kind::kError || run.kind == RunOutcome::Kind::kOtherException) {
    std::printf("[ %s ]   Error(%s): %s\n", label.c_str(),
                run.kind == RunOutcome::Kind::kError ? to_string(run.code) : "-",
                first_lines(run.message, 3).c_str());
  }

  switch (run.kind) {
    case RunOutcome::Kind::kHung:
      ADD_FAILURE() << label << ": no result after " << kWatchdogSeconds << " s; the time limit of "
                    << seconds_budget << " s did not stop the run";
      return;
    case RunOutcome::Kind::kCrashed:
      ADD_FAILURE() << label << ": the run crashed (signal " << run.signal << ")";
      return;
    case RunOutcome::Kind::kOtherException:
      ADD_FAILURE() << label << ": an exception that is no planemesh::Error: " << run.message;
      break;
    case RunOutcome::Kind::kError:
      EXPECT_NE(run.code, ErrorCode::kInternal) << label << ": internal error: " << run.message;
      EXPECT_EQ(run.message.find("time limit"), std::string::npos)
          << label << ": stopped by the time limit of " << seconds_budget << " s: " << run.message;
      EXPECT_TRUE(names_an_item(run.message))
          << label << ": Error(" << to_string(run.code)
          << ") names no edge or vertex of the domain: " << first_lines(run.message, 3);
      // The domain as the doubles hold it is invalid only if validation says so: a later stage
      // that gives up on a domain validation accepts must not call it invalid.
      if (run.code == ErrorCode::kInvalidDomain) {
        const DomainReport report = validate(repair_domain(domain).domain);
        EXPECT_FALSE(report.ok() && report.subdivision && !report.subdivision->subdomains().empty())
            << label << ": Error(invalid domain) for a domain that validation accepts: "
            << first_lines(run.message, 3);
      }
      break;
    case RunOutcome::Kind::kMesh: {
      const MeshFigures figures = expect_valid_mesh(label, poly, domain, run);
      std::printf(
          "[ %s ]   %zu triangles below 30 degrees, %zu of them forced by the %zu small "
          "input angles; smallest angle %.3Lg degrees\n",
          label.c_str(), figures.below_bound, figures.exempt, figures.small_input_angles,
          figures.smallest_angle);
      if (checker_meaningful(poly, width, extent)) {
        expect_checker_passes(label, text, run.mesh);
      } else {
        std::printf(
            "[ %s ]   too thin for the independent checker's tolerance: exact checks only\n",
            label.c_str());
      }
      break;
    }
  }
  EXPECT_LT(run.cpu_seconds, seconds_budget)
      << label << ": took " << run.cpu_seconds << " s of processor time";
  if (!kSanitized && run.peak_growth_bytes) {
    EXPECT_LT(*run.peak_growth_bytes, kMemoryBudget)
        << label << ": the resident set grew by " << (*run.peak_growth_bytes >> 20) << " MiB";
  }
}

// The cases of the family that the library does not handle yet, one a line with the reason
// after a tab (tests/data/thin_features_open.txt): they are skipped with that reason, so the
// suite shows what is open, and a case that starts to pass is taken off the list by hand.
const std::map<std::string, std::string>& open_cases() {
  static const std::map<std::string, std::string> cases = [] {
    std::map<std::string, std::string> read;
    std::ifstream in(testing::source_dir() / "tests" / "data" / "thin_features_open.txt");
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      const auto tab = line.find('\t');
      read[line.substr(0, tab)] = tab == std::string::npos ? "" : line.substr(tab + 1);
    }
    return read;
  }();
  return cases;
}

class ThinFeature : public ::testing::TestWithParam<ThinCase> {};

TEST_P(ThinFeature, ValidMeshOrNamedErrorWithinBudget) {
  const ThinCase& c = GetParam();
  if (const auto open = open_cases().find(c.name()); open != open_cases().end())
    GTEST_SKIP() << "open: " << open->second;
  double width = 0.0, extent = 1.0;
  const Poly poly = c.poly(&width, &extent);
  expect_valid_mesh_or_named_error(c.name(), poly, width, extent, kSecondsBudget);
}

INSTANTIATE_TEST_SUITE_P(Family, ThinFeature, ::testing::ValuesIn(thin_cases()),
                         [](const ::testing::TestParamInfo<ThinCase>& info) {
                           return info.param.name();
                         });

// The triangle (0, 0), (0, -h), (-8, 0) used to hang; it must be meshed in under a second.
class ThinIssueTriangle : public ::testing::TestWithParam<const char*> {};

TEST_P(ThinIssueTriangle, MeshedInUnderASecond) {
  const double h = std::stod(GetParam());
  Poly poly;
  poly.loops = {{{0, 0}, {0, -h}, {-8, 0}}};
  std::string label = std::string("issue_triangle_h") + GetParam();
  std::replace(label.begin(), label.end(), '.', 'p');
  std::replace(label.begin(), label.end(), '-', 'm');
  const double budget = kSanitized ? 10.0 : 1.0;
  const Domain domain = poly.domain();
  const RunOutcome run = run_isolated(domain, budget_options(2 * budget));
  std::printf("[ %s ] %s: %.3f s processor, %zu triangles, %zu reported forced\n", label.c_str(),
              kind_name(run.kind), run.cpu_seconds, run.mesh.triangles.size(),
              run.left_small_angle);
  ASSERT_EQ(run.kind, RunOutcome::Kind::kMesh) << label << ": " << run.message;
  EXPECT_LT(run.cpu_seconds, budget) << label;
  const MeshFigures figures = expect_valid_mesh(label, poly, domain, run);
  EXPECT_EQ(figures.small_input_angles, 1u) << label;
}

INSTANTIATE_TEST_SUITE_P(Issue, ThinIssueTriangle, ::testing::Values("1.5e-303", "1e-200", "1e-20"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '.', 'p');
                           std::replace(name.begin(), name.end(), '-', 'm');
                           return "h" + name;
                         });

// --- small input angles everywhere -----------------------------------------------------------

// Fixed seeds; the sanitizer build meshes a few of them (each is some 40,000 triangles).
constexpr int kStarSeeds = kSanitized ? 4 : 24;

class StarPolygons : public ::testing::TestWithParam<int> {};

TEST_P(StarPolygons, NoTriangleBelowThirtyDegreesUnlessASmallInputAngleForcesIt) {
  const auto star = bench::star_polygon(static_cast<std::uint64_t>(GetParam()));
  const std::string label = "star_" + std::to_string(GetParam());
  Poly poly;
  std::vector<Point> outer, hole;
  for (const auto& p : star.outer) outer.push_back({p.x, p.y});
  for (const auto& p : star.hole) hole.push_back({p.x, p.y});
  poly.loops = {outer, hole};
  poly.holes = {{0, 0}};
  // The generator's own text is what the benchmark meshes; it must be the same domain.
  const std::string text = bench::star_poly_text(star);
  const Domain domain = io::domain_from_poly(io::parse_poly(text, label + ".poly")).domain;
  ASSERT_EQ(domain, poly.domain()) << label;
  int below30 = 0, below5 = 0;
  for (const double a : bench::star_angles(star)) {
    below30 += a < 30.0;
    below5 += a < 5.0;
  }
  // The family is what it claims to be.
  EXPECT_GE(below30, 20) << label;
  const RunOutcome run = run_isolated(domain, budget_options(kSanitized ? 300.0 : 30.0));
  std::printf(
      "[ %s ] %zu + %zu vertices, %d angles below 30 degrees, %d below 5; %s: %.3f s "
      "processor, %zu vertices, %zu triangles, %zu reported forced\n",
      label.c_str(), star.outer.size(), star.hole.size(), below30, below5, kind_name(run.kind),
      run.cpu_seconds, run.mesh.points.size(), run.mesh.triangles.size(), run.left_small_angle);
  ASSERT_EQ(run.kind, RunOutcome::Kind::kMesh) << label << ": " << run.message;
  const MeshFigures figures = expect_valid_mesh(label, poly, domain, run);
  std::printf(
      "[ %s ]   %zu triangles below 30 degrees, %zu of them forced by the %zu small input "
      "angles\n",
      label.c_str(), figures.below_bound, figures.exempt, figures.small_input_angles);
  EXPECT_EQ(figures.small_input_angles, static_cast<std::size_t>(below30)) << label;
  expect_checker_passes(label, text, run.mesh);
}

INSTANTIATE_TEST_SUITE_P(Seeded, StarPolygons, ::testing::Range(1, kStarSeeds + 1),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return "seed" + std::to_string(info.param);
                         });

}  // namespace
}  // namespace planemesh
