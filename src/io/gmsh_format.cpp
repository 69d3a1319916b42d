// Writer and reader of Gmsh's MSH format.
//
// Writing: an Emitter writes every field either as text (fields separated by spaces, records
// ended by line breaks) or as the raw bytes of the field's declared type (int, size_t, double),
// so that each 4.1 section is written by one piece of code for both encodings; in 2.2 only the
// grouping of binary elements differs. Raw values are in the machine's byte order, which the
// binary header's integer 1 announces to readers.
//
// Reading: an MshCursor walks the bytes held whole in memory. Text is read as whitespace-
// separated fields regardless of line breaks (writers differ in how they break lines); in binary
// sections the same field calls read raw values, byte-swapped when the header's integer 1 came
// out reversed. Counts are checked against the bytes left before anything is reserved. Regions
// and markers are resolved once the whole file is read, since a file may list its physical
// names and entities after its elements.
#include "planemesh/io/gmsh_format.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/mesh_checks.hpp"
#include "io/mesh_neighbors.hpp"
#include "io/text_scanner.hpp"
#include "planemesh/error.hpp"
#include "planemesh/predicates.hpp"

namespace planemesh::io {

namespace {

using detail::FieldName;

constexpr int kLine = 1;
constexpr int kTriangle = 2;
constexpr int kLine3 = 8;
constexpr int kTriangle6 = 9;
constexpr int kPoint = 15;

// Gmsh's 6-node triangle lists the corners, then the nodes on edges (0, 1), (1, 2), (2, 0): the
// mesh's mid-side nodes 2, 0, 1 (mesh.hpp). Its 3-node line lists the ends, then the middle.
constexpr std::array<std::size_t, 3> kGmshMidsideOrder{2, 0, 1};

// ---------------------------------------------------------------------------------------------
// Writing

[[noreturn]] void fail_mesh(const std::string& message) {
  throw Error(ErrorCode::kInvalidInput, "cannot write the mesh: " + message);
}

class Emitter {
 public:
  Emitter(std::string& out, bool binary) : out_(out), binary_(binary) {}
  void size(std::uint64_t value) { binary_ ? raw(value) : text(value); }
  void integer(std::int32_t value) { binary_ ? raw(value) : text(value); }
  void real(double value) { binary_ ? raw(value) : text(value); }
  void end_record() {
    if (!binary_) out_ += '\n';
  }

 private:
  template <typename T>
  void raw(T value) {
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    out_.append(bytes, sizeof(T));
  }
  template <typename T>
  void text(T value) {
    if (!out_.empty() && out_.back() != '\n') out_ += ' ';
    char buffer[32];
    const char* end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
    out_.append(buffer, static_cast<std::size_t>(end - buffer));
  }

  std::string& out_;
  bool binary_;
};

// The distinct ids of one kind (sub-domains or segment markers), each an entity and a physical
// group: entity tag i + 1 for ids[i], physical tag id + offset.
struct IdGroups {
  std::vector<int> ids;
  std::int64_t offset = 0;

  [[nodiscard]] std::uint32_t index_of(int id) const {
    return static_cast<std::uint32_t>(std::lower_bound(ids.begin(), ids.end(), id) - ids.begin());
  }
  [[nodiscard]] int physical(std::size_t index) const {
    return static_cast<int>(ids[index] + offset);
  }
};

IdGroups group_ids(std::vector<int> values, const char* kind) {
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  IdGroups groups{std::move(values), 0};
  if (groups.ids.empty()) return groups;
  if (groups.ids.front() <= 0) groups.offset = 1 - std::int64_t{groups.ids.front()};
  if (groups.ids.back() + groups.offset > INT_MAX) {
    fail_mesh(std::string("the ") + kind + " from " + std::to_string(groups.ids.front()) + " to " +
              std::to_string(groups.ids.back()) +
              " span more values than Gmsh's positive physical tags hold");
  }
  return groups;
}

// Where every item of the mesh goes in the file.
struct Layout {
  IdGroups surfaces;  // by region id
  IdGroups curves;    // by segment marker
  std::vector<std::uint32_t> triangle_surface;
  std::vector<std::uint32_t> segment_curve;
};

Layout layout_of(const Mesh& mesh) {
  Layout layout;
  // At least one surface, so that every node has an entity to be classified on.
  std::vector<int> regions = mesh.triangle_regions;
  if (regions.empty()) regions.push_back(0);
  layout.surfaces = group_ids(regions, "region ids");
  std::vector<int> markers;
  markers.reserve(mesh.segments.size());
  for (const MeshSegment& s : mesh.segments) markers.push_back(s.marker);
  layout.curves = group_ids(markers, "segment markers");
  layout.triangle_surface.reserve(mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const int region = mesh.triangle_regions.empty() ? 0 : mesh.triangle_regions[t];
    layout.triangle_surface.push_back(layout.surfaces.index_of(region));
  }
  layout.segment_curve.reserve(mesh.segments.size());
  for (const MeshSegment& s : mesh.segments) {
    layout.segment_curve.push_back(layout.curves.index_of(s.marker));
  }
  return layout;
}

void check_counts(const Mesh& mesh) {
  // Every tag must fit the 32-bit ints of 2.2 files and of 4.1 entity references.
  const std::uint64_t elements = std::uint64_t{mesh.triangles.size()} + mesh.segments.size();
  if (mesh.points.size() > std::uint64_t{INT_MAX} || elements > std::uint64_t{INT_MAX}) {
    fail_mesh(std::to_string(mesh.points.size()) + " nodes and " + std::to_string(elements) +
              " elements exceed the 2147483647 tags of a Gmsh file");
  }
}

void put_physical_names(std::string& out, const Layout& layout) {
  out += "$PhysicalNames\n";
  out += std::to_string(layout.curves.ids.size() + layout.surfaces.ids.size()) + "\n";
  for (std::size_t i = 0; i < layout.curves.ids.size(); ++i) {
    out += "1 " + std::to_string(layout.curves.physical(i)) + " \"marker_" +
           std::to_string(layout.curves.ids[i]) + "\"\n";
  }
  for (std::size_t i = 0; i < layout.surfaces.ids.size(); ++i) {
    out += "2 " + std::to_string(layout.surfaces.physical(i)) + " \"region_" +
           std::to_string(layout.surfaces.ids[i]) + "\"\n";
  }
  out += "$EndPhysicalNames\n";
}

// Ends a section: binary data is followed by a line break, so that the closing keyword starts a
// line of its own as Gmsh writes it.
void end_section(std::string& out, bool binary, const char* keyword) {
  if (binary) out += '\n';
  out += keyword;
  out += '\n';
}

// The nodes of an element in Gmsh's order; kInvalid pads those of a first-order mesh.
std::array<VertexId, 6> triangle_nodes(const Mesh& mesh, std::size_t t) {
  const auto& c = mesh.triangles[t];
  if (mesh.order() == 1) return {c[0], c[1], c[2], kInvalid, kInvalid, kInvalid};
  const auto& m = mesh.midside_nodes[t];
  return {
      c[0], c[1], c[2], m[kGmshMidsideOrder[0]], m[kGmshMidsideOrder[1]], m[kGmshMidsideOrder[2]]};
}

std::array<VertexId, 3> segment_nodes(const Mesh& mesh, std::size_t s) {
  const MeshSegment& segment = mesh.segments[s];
  return {segment.a, segment.b, mesh.order() == 1 ? kInvalid : segment.midside};
}

// 4.1: the node classification and entity boxes. Entity keys are 0 .. curves - 1 for the
// curves and curves + i for surface i.
struct Classification {
  std::vector<std::uint32_t> node_entity;
  std::vector<BoundingBox> boxes;
};

Classification classify(const Mesh& mesh, const Layout& layout) {
  const auto curves = static_cast<std::uint32_t>(layout.curves.ids.size());
  const std::size_t entities = curves + layout.surfaces.ids.size();
  Classification c;
  c.node_entity.assign(mesh.points.size(), kInvalid);
  for (std::size_t s = 0; s < mesh.segments.size(); ++s) {
    for (const VertexId v : segment_nodes(mesh, s)) {
      if (v != kInvalid && c.node_entity[v] == kInvalid) c.node_entity[v] = layout.segment_curve[s];
    }
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (const VertexId v : triangle_nodes(mesh, t)) {
      if (v != kInvalid && c.node_entity[v] == kInvalid) {
        c.node_entity[v] = curves + layout.triangle_surface[t];
      }
    }
  }
  for (std::uint32_t& e : c.node_entity) {
    if (e == kInvalid) e = curves;
  }

  constexpr double kInf = std::numeric_limits<double>::infinity();
  c.boxes.assign(entities, BoundingBox{{kInf, kInf}, {-kInf, -kInf}});
  const auto extend = [&](std::size_t entity, const Point& p) {
    BoundingBox& box = c.boxes[entity];
    box.min = {std::min(box.min.x, p.x), std::min(box.min.y, p.y)};
    box.max = {std::max(box.max.x, p.x), std::max(box.max.y, p.y)};
  };
  for (std::size_t s = 0; s < mesh.segments.size(); ++s) {
    for (const VertexId v : segment_nodes(mesh, s)) {
      if (v != kInvalid) extend(layout.segment_curve[s], mesh.points[v]);
    }
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (const VertexId v : triangle_nodes(mesh, t)) {
      if (v != kInvalid) extend(curves + layout.triangle_surface[t], mesh.points[v]);
    }
  }
  for (std::size_t v = 0; v < mesh.points.size(); ++v) extend(c.node_entity[v], mesh.points[v]);
  for (BoundingBox& box : c.boxes) {
    if (box.min.x > box.max.x) box = {};
  }
  return c;
}

// Item ids grouped by a key in 0 .. keys - 1, increasing ids within each group (counting sort).
struct Groups {
  std::vector<std::size_t> start;  // group k is items[start[k] .. start[k + 1])
  std::vector<std::uint32_t> items;
};

Groups group_by(const std::vector<std::uint32_t>& key_of, std::size_t keys) {
  Groups g;
  g.start.assign(keys + 1, 0);
  for (const std::uint32_t k : key_of) ++g.start[k + 1];
  for (std::size_t k = 0; k < keys; ++k) g.start[k + 1] += g.start[k];
  g.items.resize(key_of.size());
  std::vector<std::size_t> fill(g.start.begin(), g.start.end() - 1);
  for (std::size_t i = 0; i < key_of.size(); ++i) {
    g.items[fill[key_of[i]]++] = static_cast<std::uint32_t>(i);
  }
  return g;
}

std::size_t nonempty_groups(const Groups& g) {
  std::size_t count = 0;
  for (std::size_t k = 0; k + 1 < g.start.size(); ++k) count += g.start[k + 1] > g.start[k];
  return count;
}

void put_entity(Emitter& e, int tag, const BoundingBox& box, int physical) {
  e.integer(tag);
  for (const double value : {box.min.x, box.min.y, 0.0, box.max.x, box.max.y, 0.0}) e.real(value);
  e.size(1);
  e.integer(physical);
  e.size(0);  // no bounding entities: a discrete entity without topology
  e.end_record();
}

void put_v41(std::string& out, const Mesh& mesh, const Layout& layout, bool binary) {
  const Classification c = classify(mesh, layout);
  const std::size_t curves = layout.curves.ids.size();
  const std::size_t surfaces = layout.surfaces.ids.size();
  Emitter e(out, binary);

  out += "$Entities\n";
  e.size(0);
  e.size(curves);
  e.size(surfaces);
  e.size(0);
  e.end_record();
  for (std::size_t i = 0; i < curves; ++i) {
    put_entity(e, static_cast<int>(i + 1), c.boxes[i], layout.curves.physical(i));
  }
  for (std::size_t i = 0; i < surfaces; ++i) {
    put_entity(e, static_cast<int>(i + 1), c.boxes[curves + i], layout.surfaces.physical(i));
  }
  end_section(out, binary, "$EndEntities");

  const std::size_t n = mesh.points.size();
  const Groups nodes = group_by(c.node_entity, curves + surfaces);
  out += "$Nodes\n";
  e.size(nonempty_groups(nodes));
  e.size(n);
  e.size(n == 0 ? 0 : 1);
  e.size(n);
  e.end_record();
  for (std::size_t k = 0; k < curves + surfaces; ++k) {
    if (nodes.start[k] == nodes.start[k + 1]) continue;
    const bool curve = k < curves;
    e.integer(curve ? 1 : 2);
    e.integer(static_cast<int>(curve ? k + 1 : k - curves + 1));
    e.integer(0);
    e.size(nodes.start[k + 1] - nodes.start[k]);
    e.end_record();
    for (std::size_t i = nodes.start[k]; i < nodes.start[k + 1]; ++i) {
      e.size(std::uint64_t{nodes.items[i]} + 1);
      e.end_record();
    }
    for (std::size_t i = nodes.start[k]; i < nodes.start[k + 1]; ++i) {
      const Point& p = mesh.points[nodes.items[i]];
      e.real(p.x);
      e.real(p.y);
      e.real(0.0);
      e.end_record();
    }
  }
  end_section(out, binary, "$EndNodes");

  const std::size_t triangles = mesh.triangles.size();
  const std::size_t elements = triangles + mesh.segments.size();
  const Groups by_surface = group_by(layout.triangle_surface, surfaces);
  const Groups by_curve = group_by(layout.segment_curve, curves);
  const int triangle_type = mesh.order() == 1 ? kTriangle : kTriangle6;
  const int line_type = mesh.order() == 1 ? kLine : kLine3;
  out += "$Elements\n";
  e.size(nonempty_groups(by_surface) + nonempty_groups(by_curve));
  e.size(elements);
  e.size(elements == 0 ? 0 : 1);
  e.size(elements);
  e.end_record();
  for (std::size_t k = 0; k < surfaces; ++k) {
    if (by_surface.start[k] == by_surface.start[k + 1]) continue;
    e.integer(2);
    e.integer(static_cast<int>(k + 1));
    e.integer(triangle_type);
    e.size(by_surface.start[k + 1] - by_surface.start[k]);
    e.end_record();
    for (std::size_t i = by_surface.start[k]; i < by_surface.start[k + 1]; ++i) {
      const std::uint32_t t = by_surface.items[i];
      e.size(std::uint64_t{t} + 1);
      for (const VertexId v : triangle_nodes(mesh, t)) {
        if (v != kInvalid) e.size(std::uint64_t{v} + 1);
      }
      e.end_record();
    }
  }
  for (std::size_t k = 0; k < curves; ++k) {
    if (by_curve.start[k] == by_curve.start[k + 1]) continue;
    e.integer(1);
    e.integer(static_cast<int>(k + 1));
    e.integer(line_type);
    e.size(by_curve.start[k + 1] - by_curve.start[k]);
    e.end_record();
    for (std::size_t i = by_curve.start[k]; i < by_curve.start[k + 1]; ++i) {
      const std::uint32_t s = by_curve.items[i];
      e.size(triangles + s + 1);
      for (const VertexId v : segment_nodes(mesh, s)) {
        if (v != kInvalid) e.size(std::uint64_t{v} + 1);
      }
      e.end_record();
    }
  }
  end_section(out, binary, "$EndElements");
}

void put_v22(std::string& out, const Mesh& mesh, const Layout& layout, bool binary) {
  Emitter e(out, binary);
  out += "$Nodes\n" + std::to_string(mesh.points.size()) + "\n";
  for (std::size_t v = 0; v < mesh.points.size(); ++v) {
    e.integer(static_cast<int>(v + 1));
    e.real(mesh.points[v].x);
    e.real(mesh.points[v].y);
    e.real(0.0);
    e.end_record();
  }
  end_section(out, binary, "$EndNodes");

  const std::size_t triangles = mesh.triangles.size();
  const std::size_t segments = mesh.segments.size();
  out += "$Elements\n" + std::to_string(triangles + segments) + "\n";
  // Text repeats type and tag count on every element; binary states them once per group of
  // elements alike, here all triangles and then all lines.
  const auto header = [&](int type, std::size_t count) {
    if (binary && count > 0) {
      e.integer(type);
      e.integer(static_cast<int>(count));
      e.integer(2);
    }
  };
  const auto element = [&](std::size_t tag, int type, std::uint32_t entity, int physical) {
    e.integer(static_cast<int>(tag));
    if (!binary) {
      e.integer(type);
      e.integer(2);
    }
    e.integer(physical);
    e.integer(static_cast<int>(entity + 1));
  };
  const int triangle_type = mesh.order() == 1 ? kTriangle : kTriangle6;
  const int line_type = mesh.order() == 1 ? kLine : kLine3;
  header(triangle_type, triangles);
  for (std::size_t t = 0; t < triangles; ++t) {
    const std::uint32_t surface = layout.triangle_surface[t];
    element(t + 1, triangle_type, surface, layout.surfaces.physical(surface));
    for (const VertexId v : triangle_nodes(mesh, t)) {
      if (v != kInvalid) e.integer(static_cast<int>(v + 1));
    }
    e.end_record();
  }
  header(line_type, segments);
  for (std::size_t s = 0; s < segments; ++s) {
    const std::uint32_t curve = layout.segment_curve[s];
    element(triangles + s + 1, line_type, curve, layout.curves.physical(curve));
    for (const VertexId v : segment_nodes(mesh, s)) {
      if (v != kInvalid) e.integer(static_cast<int>(v + 1));
    }
    e.end_record();
  }
  end_section(out, binary, "$EndElements");
}

// ---------------------------------------------------------------------------------------------
// Reading

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

class MshCursor {
 public:
  MshCursor(std::string_view bytes, std::string_view source)
      : bytes_(bytes), source_(source), pos_(0), last_(0) {}

  // In a binary file, messages give byte offsets, and sections read raw values between
  // begin_binary() and end_binary().
  void set_binary_file() { binary_file_ = true; }
  void set_swap() { swap_ = true; }
  [[nodiscard]] bool binary_file() const { return binary_file_; }
  [[nodiscard]] bool in_binary() const { return binary_; }
  [[nodiscard]] std::size_t remaining() const { return bytes_.size() - pos_; }
  [[nodiscard]] std::size_t last_field() const { return last_; }

  // True when only whitespace is left.
  bool at_end() {
    skip_space();
    return pos_ == bytes_.size();
  }

  std::string_view word(const std::string& expected) {
    skip_space();
    if (pos_ == bytes_.size()) fail_at(pos_, "unexpected end of file: expected " + expected);
    return take_word();
  }

  void expect_word(std::string_view expected) {
    const std::string quoted = "'" + std::string(expected) + "'";
    const std::string_view found = word(quoted);
    if (found != expected) {
      fail_at(last_, "expected " + quoted + ", found " + detail::quote_field(found));
    }
  }

  // The quoted name of a physical group: the text up to the closing quote on the same line.
  std::string quoted_name(const FieldName& name) {
    skip_space();
    last_ = pos_;
    if (pos_ == bytes_.size() || bytes_[pos_] != '"') {
      fail_at(pos_, "expected the " + detail::describe(name) + " in double quotes");
    }
    const std::size_t close = bytes_.find_first_of("\"\n", pos_ + 1);
    if (close == std::string_view::npos || bytes_[close] != '"') {
      fail_at(pos_, "the " + detail::describe(name) + " has no closing quote on its line");
    }
    const std::string text(bytes_.substr(pos_ + 1, close - pos_ - 1));
    pos_ = close + 1;
    return text;
  }

  // Moves past "$End<name>" for a section the reader does not use.
  void skip_section(std::string_view keyword) {
    const std::string end = "$End" + std::string(keyword.substr(1));
    const std::size_t at = bytes_.find(end, pos_);
    if (at == std::string_view::npos) {
      fail_at(last_, "the section " + std::string(keyword) + " is not closed by " + end);
    }
    pos_ = at + end.size();
  }

  // Raw values start after the line break that ends the current text line.
  void begin_binary() {
    while (pos_ < bytes_.size() && bytes_[pos_] != '\n') {
      if (!is_space(bytes_[pos_])) {
        fail_at(pos_, "expected binary data to start on the next line, found " +
                          detail::quote_field(bytes_.substr(pos_, 1)));
      }
      ++pos_;
    }
    if (pos_ == bytes_.size()) fail_at(pos_, "unexpected end of file: expected binary data");
    ++pos_;
    binary_ = true;
  }
  void end_binary() { binary_ = false; }

  // A field of type int (32 bits in binary) within [min, max].
  std::int64_t int_field(const FieldName& name, std::int64_t min = INT_MIN,
                         std::int64_t max = INT_MAX) {
    const std::int64_t value = binary_ ? std::int64_t{raw<std::int32_t>(name)} : text_integer(name);
    check_range(name, value, min, max);
    return value;
  }
  // A field of type size_t (64 bits in binary) up to `max`.
  std::uint64_t size_field(const FieldName& name, std::uint64_t max) {
    if (binary_) {
      const auto value = raw<std::uint64_t>(name);
      if (value > max) {
        fail_at(last_, "expected the " + detail::describe(name) + " from 0 to " +
                           std::to_string(max) + ", found " + std::to_string(value));
      }
      return value;
    }
    const std::int64_t value = text_integer(name);
    check_range(name, value, 0, static_cast<std::int64_t>(std::min<std::uint64_t>(max, INT64_MAX)));
    return static_cast<std::uint64_t>(value);
  }
  double real_field(const FieldName& name) {
    if (binary_) {
      const double value = raw<double>(name);
      if (!std::isfinite(value)) {
        fail_at(last_, "expected the " + detail::describe(name) + " (a finite number), found " +
                           std::to_string(value));
      }
      return value;
    }
    const std::string_view field = field_word(name);
    const char* begin = field.data();
    const char* end = begin + field.size();
    if (begin < end && *begin == '+' && end - begin > 1 && begin[1] != '-' && begin[1] != '+') {
      ++begin;
    }
    double value = 0.0;
    const auto [stop, error] = std::from_chars(begin, end, value);
    if (error != std::errc() || stop != end || !std::isfinite(value)) {
      fail_bad_field(name, field, "a finite number");
    }
    return value;
  }

  // Fails at the count, read at `count_at`, unless `count` items of at least `bytes_each` bytes
  // fit in the rest of the file.
  void check_room(std::uint64_t count, std::size_t bytes_each, const char* items,
                  std::size_t count_at) const {
    const std::uint64_t can_hold = remaining() / bytes_each;
    if (count > can_hold) {
      fail_at(count_at, "the header announces " + std::to_string(count) + " " + items +
                            ", but the " + std::to_string(remaining()) +
                            " bytes left in the file can hold at most " + std::to_string(can_hold));
    }
  }

  [[noreturn]] void fail_at(std::size_t offset, const std::string& message) const {
    if (binary_file_) {
      throw Error(ErrorCode::kParse, std::string(source_) + ": byte offset " +
                                         std::to_string(offset) + ": " + message);
    }
    // Lines are counted only on failure, so that a successful read pays nothing for them.
    std::size_t line = 1;
    std::size_t line_start = 0;
    for (std::size_t i = 0; i < offset && i < bytes_.size(); ++i) {
      if (bytes_[i] == '\n') {
        ++line;
        line_start = i + 1;
      }
    }
    throw Error(ErrorCode::kParse, std::string(source_) + ":" + std::to_string(line) + ":" +
                                       std::to_string(offset - line_start + 1) + ": " + message);
  }
  [[noreturn]] void fail_at_last(const std::string& message) const { fail_at(last_, message); }

 private:
  void skip_space() {
    while (pos_ < bytes_.size() && is_space(bytes_[pos_])) ++pos_;
  }

  template <typename T>
  T raw(const FieldName& name) {
    last_ = pos_;
    if (remaining() < sizeof(T)) {
      fail_at(pos_, "unexpected end of file: expected the " + detail::describe(name) + " (" +
                        std::to_string(sizeof(T)) + " bytes)");
    }
    char bytes[sizeof(T)];
    std::memcpy(bytes, bytes_.data() + pos_, sizeof(T));
    if (swap_) std::reverse(bytes, bytes + sizeof(T));
    pos_ += sizeof(T);
    T value;
    std::memcpy(&value, bytes, sizeof(T));
    return value;
  }

  std::string_view take_word() {
    last_ = pos_;
    while (pos_ < bytes_.size() && !is_space(bytes_[pos_])) ++pos_;
    return bytes_.substr(last_, pos_ - last_);
  }

  // As word(), with the message built only on failure: fields are read by the million.
  std::string_view field_word(const FieldName& name) {
    skip_space();
    if (pos_ == bytes_.size()) {
      fail_at(pos_, "unexpected end of file: expected the " + detail::describe(name));
    }
    return take_word();
  }

  std::int64_t text_integer(const FieldName& name) {
    const std::string_view field = field_word(name);
    const char* begin = field.data();
    const char* end = begin + field.size();
    if (begin < end && *begin == '+' && end - begin > 1 && begin[1] != '-') ++begin;
    std::int64_t value = 0;
    const auto [stop, error] = std::from_chars(begin, end, value);
    if (error == std::errc::result_out_of_range && stop == end) {
      fail_bad_field(name, field, "an integer in the 64-bit range");
    }
    if (error != std::errc() || stop != end) fail_bad_field(name, field, "an integer");
    return value;
  }

  void check_range(const FieldName& name, std::int64_t value, std::int64_t min,
                   std::int64_t max) const {
    if (value < min || value > max) {
      fail_at(last_, "expected the " + detail::describe(name) + " from " + std::to_string(min) +
                         " to " + std::to_string(max) + ", found " + std::to_string(value));
    }
  }

  [[noreturn]] void fail_bad_field(const FieldName& name, std::string_view field,
                                   const char* kind) const {
    fail_at(last_, "expected the " + detail::describe(name) + " (" + kind + "), found " +
                       detail::quote_field(field));
  }

  std::string_view bytes_;
  std::string_view source_;
  std::size_t pos_;
  std::size_t last_;  // start of the field read last, where messages point
  bool binary_file_ = false;
  bool binary_ = false;
  bool swap_ = false;
};

constexpr std::uint64_t kMaxItems = std::uint64_t{kInvalid} - 1;

const char* element_type_name(std::int64_t type) {
  switch (type) {
    case 3:
      return " (4-node quadrangle)";
    case 4:
      return " (4-node tetrahedron)";
    case 5:
      return " (8-node hexahedron)";
    case 6:
      return " (6-node prism)";
    case 7:
      return " (5-node pyramid)";
    case 8:
      return " (3-node second-order line)";
    case 9:
      return " (6-node second-order triangle)";
    default:
      return "";
  }
}

// Nodes by increasing tag; a tag is found by its position when the tags are 1 .. n.
class NodeTable {
 public:
  struct Entry {
    std::uint64_t tag;
    Point point;
    std::size_t offset;  // where the tag is in the file, for messages
  };

  void reserve(std::size_t count) { entries_.reserve(count); }
  void add(std::uint64_t tag, std::size_t offset) { entries_.push_back({tag, {}, offset}); }
  Entry& at(std::size_t i) { return entries_[i]; }
  [[nodiscard]] std::size_t size() const { return entries_.size(); }

  void finish(const MshCursor& cursor) {
    if (!std::is_sorted(entries_.begin(), entries_.end(), by_tag)) {
      std::stable_sort(entries_.begin(), entries_.end(), by_tag);
    }
    for (std::size_t i = 1; i < entries_.size(); ++i) {
      if (entries_[i].tag == entries_[i - 1].tag) {
        cursor.fail_at(std::max(entries_[i].offset, entries_[i - 1].offset),
                       "node " + std::to_string(entries_[i].tag) + " is listed twice");
      }
    }
    dense_ = entries_.empty() || entries_.back().tag == entries_.size();
  }

  // The vertex id of a node, or kInvalid when no node has the tag.
  [[nodiscard]] VertexId find(std::uint64_t tag) const {
    if (dense_) {
      return tag >= 1 && tag <= entries_.size() ? static_cast<VertexId>(tag - 1) : kInvalid;
    }
    const auto it = std::lower_bound(entries_.begin(), entries_.end(), tag,
                                     [](const Entry& e, std::uint64_t t) { return e.tag < t; });
    return it != entries_.end() && it->tag == tag ? static_cast<VertexId>(it - entries_.begin())
                                                  : kInvalid;
  }
  [[nodiscard]] std::uint64_t tag_of(VertexId v) const { return entries_[v].tag; }
  [[nodiscard]] std::vector<Point> points() const {
    std::vector<Point> result;
    result.reserve(entries_.size());
    for (const Entry& e : entries_) result.push_back(e.point);
    return result;
  }

 private:
  static bool by_tag(const Entry& a, const Entry& b) { return a.tag < b.tag; }
  std::vector<Entry> entries_;
  bool dense_ = true;
};

// A triangle or a line as read, with what decides its region or marker once the whole file is
// read: its physical tag (0 for none; 4.1 files give it through the entity) and its entity.
template <std::size_t N>
struct RawElement {
  std::uint64_t tag;
  std::array<VertexId, N> nodes;
  std::int32_t physical;
  std::int32_t entity_dim;
  std::int32_t entity;
  std::size_t offset;
  // Of a 6-node triangle in the mesh's order (mesh.hpp), of a 3-node line in entry 0.
  std::array<VertexId, 3> midside{kInvalid, kInvalid, kInvalid};
};

struct MshContents {
  int major = 4;
  std::map<std::pair<int, int>, std::string> names;  // (dim, physical tag) -> name
  // (dim, entity tag) -> its first physical tag, from the 4.1 $Entities section.
  std::map<std::pair<int, int>, int> entity_physical;
  NodeTable nodes;
  bool have_nodes = false;
  bool have_elements = false;
  std::vector<RawElement<3>> triangles;
  std::vector<RawElement<2>> lines;
  std::size_t six_node_triangles = 0;
  // 4.1 elements name their entity only; 2.2 elements carry their physical tag.
  bool physical_from_entities = true;
};

void read_mesh_format(MshCursor& cursor, MshContents& contents) {
  const std::string_view first = cursor.word("'$MeshFormat'");
  if (first != "$MeshFormat") {
    cursor.fail_at_last("expected '$MeshFormat' at the start of a Gmsh mesh file, found " +
                        detail::quote_field(first));
  }
  const std::string_view version = cursor.word("the format version");
  if (version == "4.1") {
    contents.major = 4;
  } else if (version == "2.2" || version == "2.1" || version == "2.0" || version == "2") {
    contents.major = 2;
  } else {
    cursor.fail_at_last("the MSH format version " + detail::quote_field(version) +
                        " is not supported: the reader takes versions 4.1 and 2.x");
  }
  const std::int64_t file_type = cursor.int_field({"file type"}, 0, 1);
  const std::int64_t data_size = cursor.int_field({"data size"});
  if (data_size != 8) {
    cursor.fail_at_last("expected the data size 8, found " + std::to_string(data_size));
  }
  if (file_type == 1) {
    cursor.set_binary_file();
    cursor.begin_binary();
    const std::int64_t one = cursor.int_field({"integer 1 that tells the byte order"});
    // Written on a machine of the other byte order, 1 reads as 2^24.
    if (one == std::int64_t{1} << 24) {
      cursor.set_swap();
    } else if (one != 1) {
      cursor.fail_at_last("expected the integer 1 that tells the byte order of the file, found " +
                          std::to_string(one));
    }
    cursor.end_binary();
  }
  cursor.expect_word("$EndMeshFormat");
}

void read_physical_names(MshCursor& cursor, MshContents& contents) {
  const std::int64_t count = cursor.int_field({"number of physical names"}, 0, INT_MAX);
  cursor.check_room(static_cast<std::uint64_t>(count), 6, "physical names", cursor.last_field());
  for (std::int64_t i = 0; i < count; ++i) {
    const std::int64_t dim = cursor.int_field({"dimension", "physical name", i + 1}, 0, 3);
    const std::int64_t tag = cursor.int_field({"tag", "physical name", i + 1});
    contents.names[{static_cast<int>(dim), static_cast<int>(tag)}] =
        cursor.quoted_name({"name", "physical group", tag});
  }
  cursor.expect_word("$EndPhysicalNames");
}

void read_entities(MshCursor& cursor, MshContents& contents) {
  if (cursor.binary_file()) cursor.begin_binary();
  static constexpr const char* kCountNames[] = {
      "number of point entities", "number of curve entities", "number of surface entities",
      "number of volume entities"};
  static constexpr const char* kKinds[] = {"point entity", "curve entity", "surface entity",
                                           "volume entity"};
  std::array<std::uint64_t, 4> counts{};
  std::array<std::size_t, 4> count_at{};
  for (std::size_t d = 0; d < 4; ++d) {
    counts[d] = cursor.size_field({kCountNames[d]}, INT_MAX);
    count_at[d] = cursor.last_field();
  }
  for (std::size_t d = 0; d < 4; ++d) {
    cursor.check_room(counts[d], cursor.in_binary() ? 28 : 10, kKinds[d], count_at[d]);
    for (std::uint64_t i = 0; i < counts[d]; ++i) {
      const std::int64_t tag =
          cursor.int_field({"tag", kKinds[d], static_cast<std::int64_t>(i + 1)});
      const int reals = d == 0 ? 3 : 6;
      for (int r = 0; r < reals; ++r) cursor.real_field({"bounding box", kKinds[d], tag});
      const std::uint64_t physicals =
          cursor.size_field({"number of physical tags", kKinds[d], tag}, INT_MAX);
      for (std::uint64_t p = 0; p < physicals; ++p) {
        const std::int64_t physical = cursor.int_field({"physical tag", kKinds[d], tag});
        if (p == 0) {
          contents.entity_physical[{static_cast<int>(d), static_cast<int>(tag)}] =
              static_cast<int>(physical);
        }
      }
      if (d == 0) continue;
      const std::uint64_t bounding =
          cursor.size_field({"number of bounding entities", kKinds[d], tag}, INT_MAX);
      for (std::uint64_t b = 0; b < bounding; ++b) {
        cursor.int_field({"bounding entity", kKinds[d], tag});
      }
    }
  }
  cursor.end_binary();
  cursor.expect_word("$EndEntities");
}

void read_z(MshCursor& cursor, std::uint64_t tag) {
  const auto number = static_cast<std::int64_t>(tag);
  const double z = cursor.real_field({"z coordinate", "node", number});
  if (z != 0.0) {
    cursor.fail_at_last("node " + std::to_string(tag) + " lies at z = " + std::to_string(z) +
                        ", off the plane z = 0 of a planar mesh");
  }
}

void read_nodes_v41(MshCursor& cursor, MshContents& contents) {
  if (cursor.binary_file()) cursor.begin_binary();
  const std::uint64_t blocks = cursor.size_field({"number of node blocks"}, kMaxItems);
  const std::uint64_t count = cursor.size_field({"number of nodes"}, kMaxItems);
  const std::size_t count_at = cursor.last_field();
  cursor.size_field({"smallest node tag"}, UINT64_MAX);
  cursor.size_field({"largest node tag"}, UINT64_MAX);
  cursor.check_room(count, cursor.in_binary() ? 32 : 8, "nodes", count_at);
  NodeTable& nodes = contents.nodes;
  nodes.reserve(count);
  for (std::uint64_t b = 0; b < blocks; ++b) {
    const auto block = static_cast<std::int64_t>(b + 1);
    const std::int64_t dim = cursor.int_field({"entity dimension", "node block", block}, 0, 3);
    cursor.int_field({"entity tag", "node block", block});
    const std::int64_t parametric =
        cursor.int_field({"parametric flag", "node block", block}, 0, 1);
    const std::uint64_t in_block =
        cursor.size_field({"number of nodes", "node block", block}, count - nodes.size());
    const std::size_t first = nodes.size();
    for (std::uint64_t i = 0; i < in_block; ++i) {
      const std::uint64_t tag = cursor.size_field({"tag", "node block", block}, UINT64_MAX);
      if (tag == 0) cursor.fail_at_last("node tags start at 1, found the tag 0");
      nodes.add(tag, cursor.last_field());
    }
    const std::int64_t parameters = parametric == 0 ? 0 : dim;
    for (std::size_t i = first; i < nodes.size(); ++i) {
      NodeTable::Entry& node = nodes.at(i);
      const auto number = static_cast<std::int64_t>(node.tag);
      node.point.x = cursor.real_field({"x coordinate", "node", number});
      node.point.y = cursor.real_field({"y coordinate", "node", number});
      read_z(cursor, node.tag);
      for (std::int64_t p = 0; p < parameters; ++p) {
        cursor.real_field({"parametric coordinate", "node", number});
      }
    }
  }
  if (nodes.size() != count) {
    cursor.fail_at(count_at, "the header announces " + std::to_string(count) + " nodes, but its " +
                                 std::to_string(blocks) + " blocks hold " +
                                 std::to_string(nodes.size()));
  }
  cursor.end_binary();
  cursor.expect_word("$EndNodes");
  nodes.finish(cursor);
}

void read_nodes_v2(MshCursor& cursor, MshContents& contents) {
  const bool binary = cursor.binary_file();
  const std::int64_t count = cursor.int_field({"number of nodes"}, 0, kMaxItems);
  cursor.check_room(static_cast<std::uint64_t>(count), binary ? 28 : 8, "nodes",
                    cursor.last_field());
  if (binary) cursor.begin_binary();
  NodeTable& nodes = contents.nodes;
  nodes.reserve(static_cast<std::size_t>(count));
  for (std::int64_t i = 0; i < count; ++i) {
    const std::int64_t tag = cursor.int_field({"tag", "node", i + 1}, 1, INT64_MAX);
    nodes.add(static_cast<std::uint64_t>(tag), cursor.last_field());
    NodeTable::Entry& node = nodes.at(static_cast<std::size_t>(i));
    node.point.x = cursor.real_field({"x coordinate", "node", tag});
    node.point.y = cursor.real_field({"y coordinate", "node", tag});
    read_z(cursor, node.tag);
  }
  cursor.end_binary();
  cursor.expect_word("$EndNodes");
  nodes.finish(cursor);
}

int nodes_per_element(MshCursor& cursor, std::int64_t type) {
  switch (type) {
    case kPoint:
      return 1;
    case kLine:
      return 2;
    case kTriangle:
      return 3;
    case kLine3:
      return 3;
    case kTriangle6:
      return 6;
    default:
      cursor.fail_at_last("element type " + std::to_string(type) + element_type_name(type) +
                          " is not supported: a planar triangle mesh has triangles (type 2, or 9 "
                          "with 6 nodes), lines (type 1, or 8 with 3 nodes) and points (type 15)");
  }
}

// Reads the node references of one element and files it as a triangle, a line, or nothing.
template <typename ReadNode>
void read_element(MshCursor& cursor, MshContents& contents, std::int64_t type, std::uint64_t tag,
                  std::size_t offset, std::int64_t physical, std::int64_t entity_dim,
                  std::int64_t entity, const ReadNode& read_node) {
  const int count = nodes_per_element(cursor, type);
  std::array<VertexId, 6> nodes{};
  for (int k = 0; k < count; ++k) {
    const std::uint64_t node_tag = read_node(k);
    const VertexId v = contents.nodes.find(node_tag);
    if (v == kInvalid) {
      cursor.fail_at_last("element " + std::to_string(tag) + " refers to node " +
                          std::to_string(node_tag) + ", which the $Nodes section does not list");
    }
    nodes[static_cast<std::size_t>(k)] = v;
  }
  if (type == kPoint) return;
  for (int j = 0; j < count; ++j) {
    for (int k = j + 1; k < count; ++k) {
      if (nodes[static_cast<std::size_t>(j)] == nodes[static_cast<std::size_t>(k)]) {
        cursor.fail_at(
            offset, "element " + std::to_string(tag) + " repeats node " +
                        std::to_string(contents.nodes.tag_of(nodes[static_cast<std::size_t>(j)])));
      }
    }
  }
  // Every tag that reaches here was read as an int.
  const auto p = static_cast<std::int32_t>(physical);
  const auto d = static_cast<std::int32_t>(entity_dim);
  const auto e = static_cast<std::int32_t>(entity);
  if (type == kTriangle || type == kTriangle6) {
    if (contents.triangles.size() == kMaxItems) cursor.fail_at(offset, "too many triangles");
    contents.triangles.push_back({tag, {nodes[0], nodes[1], nodes[2]}, p, d, e, offset});
    if (type == kTriangle6) {
      contents.triangles.back().midside = {nodes[4], nodes[5], nodes[3]};
      ++contents.six_node_triangles;
    }
  } else {
    contents.lines.push_back({tag, {nodes[0], nodes[1]}, p, d, e, offset});
    if (type == kLine3) contents.lines.back().midside[0] = nodes[2];
  }
}

void read_elements_v41(MshCursor& cursor, MshContents& contents) {
  if (cursor.binary_file()) cursor.begin_binary();
  const std::uint64_t blocks = cursor.size_field({"number of element blocks"}, UINT64_MAX);
  const std::uint64_t count = cursor.size_field({"number of elements"}, UINT64_MAX);
  const std::size_t count_at = cursor.last_field();
  cursor.size_field({"smallest element tag"}, UINT64_MAX);
  cursor.size_field({"largest element tag"}, UINT64_MAX);
  cursor.check_room(count, cursor.in_binary() ? 16 : 4, "elements", count_at);
  // Most elements of a planar mesh are triangles, but no more than the bytes left can hold.
  contents.triangles.reserve(std::min<std::uint64_t>(count, cursor.remaining() / 8));
  std::uint64_t read = 0;
  for (std::uint64_t b = 0; b < blocks; ++b) {
    const auto block = static_cast<std::int64_t>(b + 1);
    const std::int64_t dim = cursor.int_field({"entity dimension", "element block", block}, 0, 3);
    const std::int64_t entity = cursor.int_field({"entity tag", "element block", block});
    const std::int64_t type = cursor.int_field({"element type", "element block", block});
    nodes_per_element(cursor, type);
    const std::uint64_t in_block =
        cursor.size_field({"number of elements", "element block", block}, count - read);
    for (std::uint64_t i = 0; i < in_block; ++i) {
      const std::uint64_t tag = cursor.size_field({"tag", "element block", block}, UINT64_MAX);
      const std::size_t offset = cursor.last_field();
      const auto number = static_cast<std::int64_t>(tag);
      read_element(cursor, contents, type, tag, offset, 0, dim, entity, [&](int) {
        return cursor.size_field({"node", "element", number}, UINT64_MAX);
      });
    }
    read += in_block;
  }
  if (read != count) {
    cursor.fail_at(count_at, "the header announces " + std::to_string(count) +
                                 " elements, but its " + std::to_string(blocks) + " blocks hold " +
                                 std::to_string(read));
  }
  cursor.end_binary();
  cursor.expect_word("$EndElements");
}

void read_elements_v2(MshCursor& cursor, MshContents& contents) {
  const bool binary = cursor.binary_file();
  const std::int64_t count = cursor.int_field({"number of elements"}, 0, INT64_MAX);
  cursor.check_room(static_cast<std::uint64_t>(count), 8, "elements", cursor.last_field());
  contents.triangles.reserve(
      std::min<std::size_t>(static_cast<std::size_t>(count), cursor.remaining() / 16));
  const auto read_tags = [&](std::int64_t tags, std::int64_t number, std::int64_t& physical,
                             std::int64_t& entity) {
    physical = 0;
    entity = 0;
    for (std::int64_t k = 0; k < tags; ++k) {
      const std::int64_t value = cursor.int_field({"tag", "element", number});
      if (k == 0) physical = value;
      if (k == 1) entity = value;
    }
  };
  if (!binary) {
    for (std::int64_t i = 0; i < count; ++i) {
      const std::int64_t tag = cursor.int_field({"number", "element", i + 1}, 1, INT64_MAX);
      const std::size_t offset = cursor.last_field();
      const std::int64_t type = cursor.int_field({"type", "element", tag});
      nodes_per_element(cursor, type);
      const std::int64_t tags = cursor.int_field({"number of tags", "element", tag}, 0, INT_MAX);
      std::int64_t physical = 0;
      std::int64_t entity = 0;
      read_tags(tags, tag, physical, entity);
      read_element(cursor, contents, type, static_cast<std::uint64_t>(tag), offset, physical,
                   type == kTriangle || type == kTriangle6 ? 2 : 1, entity, [&](int) {
                     return static_cast<std::uint64_t>(
                         cursor.int_field({"node", "element", tag}, 1, INT64_MAX));
                   });
    }
  } else {
    cursor.begin_binary();
    for (std::int64_t read = 0; read < count;) {
      const std::int64_t type = cursor.int_field({"element type of a binary element header"});
      nodes_per_element(cursor, type);
      const std::int64_t in_group =
          cursor.int_field({"number of elements of a binary element header"}, 1, count - read);
      const std::int64_t tags =
          cursor.int_field({"number of tags of a binary element header"}, 0, INT_MAX);
      for (std::int64_t i = 0; i < in_group; ++i) {
        const std::int64_t tag = cursor.int_field({"number", "element", read + i + 1}, 1);
        const std::size_t offset = cursor.last_field();
        std::int64_t physical = 0;
        std::int64_t entity = 0;
        read_tags(tags, tag, physical, entity);
        read_element(
            cursor, contents, type, static_cast<std::uint64_t>(tag), offset, physical,
            type == kTriangle || type == kTriangle6 ? 2 : 1, entity, [&](int) {
              return static_cast<std::uint64_t>(cursor.int_field({"node", "element", tag}, 1));
            });
      }
      read += in_group;
    }
    cursor.end_binary();
  }
  cursor.expect_word("$EndElements");
}

// Elements in increasing tag order; a tag used twice is an error at its second use.
template <std::size_t N>
void sort_by_tag(std::vector<RawElement<N>>& elements, const MshCursor& cursor) {
  const auto by_tag = [](const RawElement<N>& a, const RawElement<N>& b) { return a.tag < b.tag; };
  if (!std::is_sorted(elements.begin(), elements.end(), by_tag)) {
    std::stable_sort(elements.begin(), elements.end(), by_tag);
  }
  for (std::size_t i = 1; i < elements.size(); ++i) {
    if (elements[i].tag == elements[i - 1].tag) {
      cursor.fail_at(std::max(elements[i].offset, elements[i - 1].offset),
                     "element " + std::to_string(elements[i].tag) + " is listed twice");
    }
  }
}

// The id a physical group stands for: the number in a name "<prefix><id>", else its tag.
std::optional<int> id_in_name(const std::string& name, std::string_view prefix) {
  if (!std::string_view(name).starts_with(prefix)) return std::nullopt;
  const char* begin = name.data() + prefix.size();
  const char* end = name.data() + name.size();
  int value = 0;
  const auto [stop, error] = std::from_chars(begin, end, value);
  if (error != std::errc() || stop != end || begin == end) return std::nullopt;
  return value;
}

// The region or marker of an element: its physical group's id (names starting with `prefix`
// carry it), else its entity's tag.
class GroupResolver {
 public:
  GroupResolver(const MshContents& contents, std::string_view prefix)
      : contents_(contents), prefix_(prefix) {}

  template <std::size_t N>
  int resolve(const RawElement<N>& element) {
    // Elements come in runs of one entity and one physical tag: the last answer is the next.
    const std::array key{element.entity_dim, element.entity, element.physical};
    if (has_last_ && key == last_key_) return last_value_;
    int physical = element.physical;
    if (contents_.physical_from_entities) {
      const auto found = contents_.entity_physical.find({element.entity_dim, element.entity});
      physical = found != contents_.entity_physical.end() ? found->second : 0;
    }
    has_last_ = true;
    last_key_ = key;
    last_value_ = physical != 0 ? id_of({element.entity_dim, physical}) : element.entity;
    return last_value_;
  }

 private:
  int id_of(const std::pair<int, int>& group) const {
    const auto named = contents_.names.find(group);
    if (named == contents_.names.end()) return group.second;
    return id_in_name(named->second, prefix_).value_or(group.second);
  }

  const MshContents& contents_;
  std::string_view prefix_;
  bool has_last_ = false;
  std::array<std::int32_t, 3> last_key_{};
  int last_value_ = 0;
};

// Element tags are unique across element types, so a triangle and a line may not share one.
void check_tags_distinct(const MshContents& contents, const MshCursor& cursor) {
  const auto& triangles = contents.triangles;
  const auto& lines = contents.lines;
  for (std::size_t t = 0, l = 0; t < triangles.size() && l < lines.size();) {
    if (triangles[t].tag == lines[l].tag) {
      cursor.fail_at(std::max(triangles[t].offset, lines[l].offset),
                     "element " + std::to_string(lines[l].tag) +
                         " is listed twice (as a triangle and as a line)");
    }
    triangles[t].tag < lines[l].tag ? ++t : ++l;
  }
}

Mesh assemble(MshContents& contents, const MshCursor& cursor, std::string_view source) {
  sort_by_tag(contents.triangles, cursor);
  sort_by_tag(contents.lines, cursor);
  check_tags_distinct(contents, cursor);
  Mesh mesh;
  mesh.points = contents.nodes.points();
  mesh.triangles.reserve(contents.triangles.size());
  mesh.triangle_regions.reserve(contents.triangles.size());
  GroupResolver regions(contents, "region_");
  const bool quadratic = !contents.triangles.empty() && contents.six_node_triangles > 0;
  if (quadratic && contents.six_node_triangles != contents.triangles.size()) {
    cursor.fail_at(contents.triangles.front().offset, "the mesh mixes 3-node and 6-node triangles");
  }
  if (quadratic) mesh.midside_nodes.reserve(contents.triangles.size());
  for (const RawElement<3>& t : contents.triangles) {
    std::array<VertexId, 3> corners = t.nodes;
    std::array<VertexId, 3> midside = t.midside;
    const Point& a = mesh.points[corners[0]];
    const Point& b = mesh.points[corners[1]];
    const Point& c = mesh.points[corners[2]];
    if (orient2d(a, b, c) == Sign::kNegative) {
      // Swapping corners 1 and 2 swaps the edges opposite them.
      std::swap(corners[1], corners[2]);
      std::swap(midside[1], midside[2]);
    }
    mesh.triangles.push_back(corners);
    if (quadratic) mesh.midside_nodes.push_back(midside);
    mesh.triangle_regions.push_back(regions.resolve(t));
  }
  GroupResolver markers(contents, "marker_");
  mesh.segments.reserve(contents.lines.size());
  for (const RawElement<2>& l : contents.lines) {
    if (quadratic && l.midside[0] == kInvalid) {
      cursor.fail_at(
          l.offset, "line " + std::to_string(l.tag) + " has 2 nodes in a mesh of 6-node triangles");
    }
    MeshSegment segment{l.nodes[0], l.nodes[1], markers.resolve(l)};
    if (quadratic) segment.midside = l.midside[0];
    mesh.segments.push_back(segment);
  }
  const NodeTable& nodes = contents.nodes;
  const auto& triangles = contents.triangles;
  mesh.neighbors = detail::compute_neighbors(
      mesh.triangles, mesh.points.size(),
      {std::string(source), [&](VertexId v) { return std::to_string(nodes.tag_of(v)); },
       [&](TriangleId t) { return std::to_string(triangles[t].tag); }});
  return mesh;
}

}  // namespace

Mesh parse_gmsh(std::string_view bytes, std::string_view source_name) {
  MshCursor cursor(bytes, source_name);
  MshContents contents;
  read_mesh_format(cursor, contents);
  contents.physical_from_entities = contents.major == 4;
  while (!cursor.at_end()) {
    const std::string_view keyword = cursor.word("a section");
    if (keyword == "$PhysicalNames") {
      read_physical_names(cursor, contents);
    } else if (keyword == "$Entities" && contents.major == 4) {
      read_entities(cursor, contents);
    } else if (keyword == "$PartitionedEntities") {
      cursor.fail_at_last("partitioned meshes are not supported: join the partitions first");
    } else if (keyword == "$Nodes" || keyword == "$Elements") {
      const bool nodes = keyword == "$Nodes";
      if (nodes ? contents.have_nodes : contents.have_elements) {
        cursor.fail_at_last("a second " + std::string(keyword) + " section");
      }
      if (!nodes && !contents.have_nodes) {
        cursor.fail_at_last("the $Elements section comes before the $Nodes section");
      }
      if (contents.major == 4) {
        nodes ? read_nodes_v41(cursor, contents) : read_elements_v41(cursor, contents);
      } else {
        nodes ? read_nodes_v2(cursor, contents) : read_elements_v2(cursor, contents);
      }
      (nodes ? contents.have_nodes : contents.have_elements) = true;
    } else if (keyword.starts_with("$") && !keyword.starts_with("$End")) {
      cursor.skip_section(keyword);
    } else {
      cursor.fail_at_last("expected a section such as $Nodes or $Elements, found " +
                          detail::quote_field(keyword));
    }
  }
  if (!contents.have_nodes || !contents.have_elements) {
    cursor.fail_at(bytes.size(), std::string("unexpected end of file: expected the ") +
                                     (contents.have_nodes ? "$Elements" : "$Nodes") + " section");
  }
  return assemble(contents, cursor, source_name);
}

Mesh read_gmsh(const std::filesystem::path& path) {
  const detail::FileText text = detail::read_file(path);
  return parse_gmsh(text.view(), path.string());
}

std::string format_gmsh(const Mesh& mesh, const GmshOptions& options) {
  detail::check_mesh(mesh);
  check_counts(mesh);
  const Layout layout = layout_of(mesh);
  const bool v41 = options.version == GmshVersion::k41;
  std::string out;
  out.reserve(64 * mesh.points.size() + 48 * (mesh.triangles.size() + mesh.segments.size()) + 256);
  out += v41 ? "$MeshFormat\n4.1 " : "$MeshFormat\n2.2 ";
  out += options.binary ? "1 8\n" : "0 8\n";
  if (options.binary) {
    const std::int32_t one = 1;
    char bytes[sizeof one];
    std::memcpy(bytes, &one, sizeof one);
    out.append(bytes, sizeof one);
    out += '\n';
  }
  out += "$EndMeshFormat\n";
  put_physical_names(out, layout);
  if (v41) {
    put_v41(out, mesh, layout, options.binary);
  } else {
    put_v22(out, mesh, layout, options.binary);
  }
  return out;
}

void write_gmsh(const std::filesystem::path& path, const Mesh& mesh, const GmshOptions& options) {
  detail::write_file_atomically(path, format_gmsh(mesh, options));
}

}  // namespace planemesh::io
