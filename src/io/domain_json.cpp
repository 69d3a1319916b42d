// Reader and writer of the JSON domain format (docs/domain-format.md).
//
// The reader parses the whole text with nlohmann-json, then walks the tree with the JSON path of
// every value at hand, so that each complaint names where it is (edges[12].control_points[3]).
// nlohmann reports a syntax error by byte offset; the offset is turned into line and column by
// counting line breaks in the text. The reader converts the accepted alternative forms into the
// model's one form: an arc given by centre and sense, or by a point on it, becomes a bulge; a
// spline without knots gets clamped uniform knots, one without an interval its whole valid
// range. It checks only what it needs to build the model; the rules of a domain are validate()'s.
//
// The writer builds ordered JSON values (so keys keep a readable order) and prints one vertex,
// edge or region per line.
#include "planemesh/io/domain_json.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>

#include "io/atomic_file.hpp"
#include "io/text_scanner.hpp"
#include "planemesh/error.hpp"
#include "planemesh/predicates.hpp"

namespace planemesh::io {

namespace {

using Json = nlohmann::json;
using OrderedJson = nlohmann::ordered_json;

constexpr int kFormatVersion = 1;

std::string type_of(const Json& j) {
  switch (j.type()) {
    case Json::value_t::null:
      return "null";
    case Json::value_t::object:
      return "an object";
    case Json::value_t::array:
      return "an array";
    case Json::value_t::string:
      return "a string";
    case Json::value_t::boolean:
      return "a boolean";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float:
      return "a number";
    default:
      return "an unsupported value";
  }
}

// "LINE:COLUMN" of the byte at `offset` (0-based).
std::string position_of(std::string_view text, std::size_t offset) {
  const std::string_view before = text.substr(0, std::min(offset, text.size()));
  const std::size_t line =
      1 + static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n'));
  const std::size_t line_start = before.rfind('\n');
  const std::size_t column =
      line_start == std::string_view::npos ? before.size() + 1 : before.size() - line_start;
  return std::to_string(line) + ":" + std::to_string(column);
}

// Finds where a value starts in text that nlohmann has accepted, so that the reader's
// complaints about values get a line and column besides their JSON path. It runs only on
// failure and, since the text is known to be valid JSON, skips values by quotes and brackets
// alone.
class ValueLocator {
 public:
  explicit ValueLocator(std::string_view text) : text_(text) {}

  // The offset of the value at a reader path ("edges[3].control_points[1]", "version"; "the
  // document" is the whole text), or of the innermost enclosing value the text holds.
  std::size_t value_at(std::string_view path) {
    pos_ = text_.starts_with("\xEF\xBB\xBF") ? 3 : 0;
    skip_space();
    if (path == "the document") return pos_;
    std::size_t i = 0;
    while (i < path.size()) {
      if (path[i] == '[') {
        const std::size_t close = path.find(']', i);
        std::size_t index = 0;
        for (std::size_t k = i + 1; k < close; ++k) {
          index = index * 10 + static_cast<std::size_t>(path[k] - '0');
        }
        if (!enter_index(index)) break;
        i = close + 1;
      } else {
        if (path[i] == '.') ++i;
        const std::size_t end = std::min(path.find_first_of(".[", i), path.size());
        if (!enter_key(path.substr(i, end - i))) break;
        i = end;
      }
    }
    return pos_;
  }

  // The 1-based line of each element of the array at top-level `key`; empty when there is none.
  std::vector<std::size_t> element_lines(std::string_view key) {
    std::vector<std::size_t> lines;
    value_at(key);
    if (!at('[')) return lines;
    std::size_t line = 1;
    std::size_t counted = 0;  // text before this offset has its line breaks in `line`
    ++pos_;
    skip_space();
    while (pos_ < text_.size() && !at(']')) {
      line += static_cast<std::size_t>(
          std::count(text_.begin() + static_cast<std::ptrdiff_t>(counted),
                     text_.begin() + static_cast<std::ptrdiff_t>(pos_), '\n'));
      counted = pos_;
      lines.push_back(line);
      skip_value();
      skip_separator();
    }
    return lines;
  }

  // The offset of the first number written as `literal` outside strings.
  std::size_t number_at(std::string_view literal) {
    for (pos_ = 0; pos_ < text_.size();) {
      const char c = text_[pos_];
      if (c == '"') {
        skip_string();
      } else if (c == '-' || (c >= '0' && c <= '9')) {
        const std::size_t start = pos_;
        skip_scalar();
        if (text_.substr(start, pos_ - start) == literal) return start;
      } else {
        ++pos_;
      }
    }
    return 0;
  }

 private:
  void skip_space() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' ||
                                   text_[pos_] == '\n' || text_[pos_] == '\r')) {
      ++pos_;
    }
  }
  void skip_string() {
    for (++pos_; pos_ < text_.size();) {
      const char c = text_[pos_++];
      if (c == '\\') {
        ++pos_;
      } else if (c == '"') {
        return;
      }
    }
  }
  void skip_scalar() {
    while (pos_ < text_.size() &&
           std::string_view(",]} \t\r\n").find(text_[pos_]) == std::string_view::npos) {
      ++pos_;
    }
  }
  // Iterative, so that deeply nested documents need no deep stack.
  void skip_value() {
    if (pos_ >= text_.size()) return;
    if (text_[pos_] == '"') return skip_string();
    if (text_[pos_] != '[' && text_[pos_] != '{') return skip_scalar();
    std::size_t depth = 0;
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == '"') {
        skip_string();
        continue;
      }
      ++pos_;
      if (c == '[' || c == '{') {
        ++depth;
      } else if ((c == ']' || c == '}') && --depth == 0) {
        return;
      }
    }
  }
  void skip_separator() {
    skip_space();
    if (pos_ < text_.size() && (text_[pos_] == ',' || text_[pos_] == ':')) ++pos_;
    skip_space();
  }
  bool at(char c) const { return pos_ < text_.size() && text_[pos_] == c; }

  bool enter_index(std::size_t index) {
    if (!at('[')) return false;
    const std::size_t start = pos_;
    ++pos_;
    skip_space();
    for (std::size_t k = 0; k < index && !at(']'); ++k) {
      skip_value();
      skip_separator();
    }
    if (at(']') || pos_ >= text_.size()) {
      pos_ = start;
      return false;
    }
    return true;
  }

  // nlohmann keeps the last of repeated keys, so the last match is the value it read.
  bool enter_key(std::string_view key) {
    if (!at('{')) return false;
    const std::size_t start = pos_;
    std::size_t found = std::string_view::npos;
    ++pos_;
    skip_space();
    while (at('"')) {
      const std::size_t name = pos_ + 1;
      skip_string();
      const std::string_view text = text_.substr(name, pos_ - 1 - name);
      skip_separator();
      if (text == key) found = pos_;
      skip_value();
      skip_separator();
    }
    pos_ = found == std::string_view::npos ? start : found;
    return found != std::string_view::npos;
  }

  std::string_view text_;
  std::size_t pos_ = 0;
};

// nlohmann's explanation without its "[json.exception.<kind>] " tag and, for syntax errors, its
// own "parse error at line L, column C: " prefix (it counts columns differently).
std::string explanation(const std::string& what) {
  std::string text = what;
  if (const std::size_t tag = text.find("] ");
      !text.empty() && text[0] == '[' && tag != std::string::npos) {
    text = text.substr(tag + 2);
  }
  const std::size_t column = text.find("column ");
  const std::size_t colon = column == std::string::npos ? column : text.find(": ", column);
  return colon == std::string::npos ? text : text.substr(colon + 2);
}

class Reader {
 public:
  Reader(std::string_view text, std::string_view source) : text_(text), source_(source) {}

  Domain read(const Json& root) {
    const std::string top = "the document";
    expect_object(root, top);
    check_keys(root, top, {"version", "vertices", "edges", "regions"});
    if (root.contains("version") && integer(root["version"], "version") != kFormatVersion) {
      fail("version", "this reader knows version " + std::to_string(kFormatVersion) + " only");
    }
    if (!root.contains("vertices")) fail(top, "missing key \"vertices\"");
    read_vertices(root["vertices"]);
    if (root.contains("edges")) read_edges(root["edges"]);
    if (root.contains("regions")) read_regions(root["regions"]);
    return std::move(domain_);
  }

 private:
  [[noreturn]] void fail(const std::string& path, const std::string& message) const {
    const std::size_t offset = ValueLocator(text_).value_at(path);
    throw Error(ErrorCode::kParse, std::string(source_) + ":" + position_of(text_, offset) + ": " +
                                       path + ": " + message);
  }

  void expect_object(const Json& j, const std::string& path) const {
    if (!j.is_object()) fail(path, "expected an object, got " + type_of(j));
  }

  const Json& expect_array(const Json& j, const std::string& path) const {
    if (!j.is_array()) fail(path, "expected an array, got " + type_of(j));
    return j;
  }

  void check_keys(const Json& object, const std::string& path,
                  std::initializer_list<const char*> allowed) const {
    for (const auto& item : object.items()) {
      if (std::find(allowed.begin(), allowed.end(), item.key()) != allowed.end()) continue;
      std::string names;
      for (const char* name : allowed) names += (names.empty() ? "" : ", ") + std::string(name);
      fail(path, "unknown key \"" + item.key() + "\" (expected one of: " + names + ")");
    }
  }

  const Json& required(const Json& object, const char* key, const std::string& path) const {
    if (!object.contains(key)) fail(path, std::string("missing key \"") + key + "\"");
    return object[key];
  }

  double number(const Json& j, const std::string& path) const {
    if (!j.is_number()) fail(path, "expected a number, got " + type_of(j));
    return j.get<double>();
  }

  std::int64_t integer(const Json& j, const std::string& path) const {
    if (j.is_number_unsigned() &&
        j.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<int>::max())) {
      fail(path, "integer too large");
    }
    if (!j.is_number_integer()) fail(path, "expected an integer, got " + type_of(j));
    return j.get<std::int64_t>();
  }

  int small_integer(const Json& j, const std::string& path) const {
    const std::int64_t value = integer(j, path);
    if (value < std::numeric_limits<int>::min() || value > std::numeric_limits<int>::max()) {
      fail(path, "integer out of range: " + std::to_string(value));
    }
    return static_cast<int>(value);
  }

  std::string text(const Json& j, const std::string& path) const {
    if (!j.is_string()) fail(path, "expected a string, got " + type_of(j));
    return j.get<std::string>();
  }

  bool boolean(const Json& j, const std::string& path) const {
    if (!j.is_boolean()) fail(path, "expected true or false, got " + type_of(j));
    return j.get<bool>();
  }

  std::pair<double, double> pair(const Json& j, const std::string& path, const char* what) const {
    if (!j.is_array() || j.size() != 2) {
      fail(path, std::string("expected ") + what + ", got " +
                     (j.is_array() ? "an array of " + std::to_string(j.size()) : type_of(j)));
    }
    return {number(j[0], path + "[0]"), number(j[1], path + "[1]")};
  }

  Point point(const Json& j, const std::string& path) const {
    const auto [x, y] = pair(j, path, "a point [x, y]");
    return {x, y};
  }

  void read_vertices(const Json& list) {
    expect_array(list, "vertices");
    for (std::size_t i = 0; i < list.size(); ++i) {
      read_vertex(list[i], "vertices[" + std::to_string(i) + "]");
    }
  }

  void read_vertex(const Json& j, const std::string& path) {
    DomainVertex vertex;
    if (j.is_array()) {
      if (j.size() != 2 && j.size() != 3) {
        fail(path,
             "expected [x, y] or [x, y, weight], got an array of " + std::to_string(j.size()));
      }
      vertex.position = {number(j[0], path + "[0]"), number(j[1], path + "[1]")};
      if (j.size() == 3) vertex.weight = number(j[2], path + "[2]");
    } else if (j.is_object()) {
      check_keys(j, path, {"x", "y", "weight", "name"});
      vertex.position = {number(required(j, "x", path), path + ".x"),
                         number(required(j, "y", path), path + ".y")};
      if (j.contains("weight")) vertex.weight = number(j["weight"], path + ".weight");
      if (j.contains("name")) vertex.name = text(j["name"], path + ".name");
    } else {
      fail(path, "expected a vertex ([x, y] or an object), got " + type_of(j));
    }
    if (!vertex.name.empty()) {
      const auto [it, inserted] = names_.emplace(vertex.name, domain_.vertices.size());
      if (!inserted) {
        fail(path + ".name", "the name \"" + vertex.name + "\" is already used by vertex " +
                                 std::to_string(it->second));
      }
    }
    domain_.vertices.push_back(std::move(vertex));
  }

  VertexId vertex_reference(const Json& j, const std::string& path) const {
    if (j.is_string()) {
      const auto it = names_.find(j.get<std::string>());
      if (it == names_.end()) fail(path, "no vertex is named \"" + j.get<std::string>() + "\"");
      return static_cast<VertexId>(it->second);
    }
    if (!j.is_number_integer()) {
      fail(path, "expected a vertex index or name, got " + type_of(j));
    }
    const std::size_t count = domain_.vertices.size();
    if (!j.is_number_unsigned() || j.get<std::uint64_t>() >= count) {
      fail(path, "vertex " + j.dump() + " does not exist (there are " + std::to_string(count) +
                     " vertices, numbered from 0)");
    }
    return static_cast<VertexId>(j.get<std::uint64_t>());
  }

  void read_edges(const Json& list) {
    expect_array(list, "edges");
    for (std::size_t i = 0; i < list.size(); ++i) {
      read_edge(list[i], "edges[" + std::to_string(i) + "]");
    }
  }

  void read_edge(const Json& j, const std::string& path) {
    expect_object(j, path);
    const std::string type = j.contains("type") ? text(j["type"], path + ".type") : "segment";
    const std::initializer_list<const char*> common = {"vertices", "type", "filled", "marker",
                                                       "name"};
    DomainEdge edge;
    const Json& ends = required(j, "vertices", path);
    const auto [first, second] = edge_ends(ends, path + ".vertices");
    edge.first = first;
    edge.second = second;
    if (type == "segment") {
      check_keys(j, path, common);
    } else if (type == "arc") {
      check_keys(
          j, path,
          {"vertices", "type", "filled", "marker", "name", "bulge", "center", "sense", "through"});
      edge.shape = read_arc(j, path, first, second);
    } else if (type == "elliptic_arc") {
      check_keys(j, path,
                 {"vertices", "type", "filled", "marker", "name", "center", "semi_axes", "rotation",
                  "angles"});
      edge.shape = read_ellipse(j, path);
    } else if (type == "bspline") {
      check_keys(j, path,
                 {"vertices", "type", "filled", "marker", "name", "degree", "control_points",
                  "knots", "interval"});
      edge.shape = read_spline(j, path);
    } else {
      fail(path + ".type",
           "unknown edge type \"" + type + "\" (expected segment, arc, elliptic_arc or bspline)");
    }
    read_edge_attributes(j, path, edge);
    domain_.edges.push_back(std::move(edge));
  }

  std::pair<VertexId, VertexId> edge_ends(const Json& ends, const std::string& path) const {
    if (!ends.is_array() || ends.size() != 2) {
      fail(path,
           "expected [first, second] vertex references, got " +
               (ends.is_array() ? "an array of " + std::to_string(ends.size()) : type_of(ends)));
    }
    return {vertex_reference(ends[0], path + "[0]"), vertex_reference(ends[1], path + "[1]")};
  }

  void read_edge_attributes(const Json& j, const std::string& path, DomainEdge& edge) const {
    if (j.contains("filled")) {
      const std::string filled = text(j["filled"], path + ".filled");
      if (filled == "left") {
        edge.filled = FilledSide::kLeft;
      } else if (filled == "both") {
        edge.filled = FilledSide::kBoth;
      } else if (filled == "unspecified") {
        edge.filled = FilledSide::kUnspecified;
      } else {
        fail(path + ".filled",
             "expected \"left\", \"both\" or \"unspecified\", got \"" + filled + "\"");
      }
    }
    if (j.contains("marker")) edge.marker = small_integer(j["marker"], path + ".marker");
    if (j.contains("name")) edge.name = text(j["name"], path + ".name");
  }

  CircularArcShape read_arc(const Json& j, const std::string& path, VertexId first,
                            VertexId second) const {
    const int forms = static_cast<int>(j.contains("bulge")) +
                      static_cast<int>(j.contains("center")) +
                      static_cast<int>(j.contains("through"));
    if (forms != 1) {
      fail(path,
           "an arc needs exactly one of \"bulge\", \"center\" (with \"sense\") or "
           "\"through\"");
    }
    if (j.contains("sense") && !j.contains("center")) {
      fail(path + ".sense", "\"sense\" goes with \"center\" only");
    }
    if (j.contains("bulge")) return {number(j["bulge"], path + ".bulge")};
    const Point p0 = domain_.vertices[first].position;
    const Point p1 = domain_.vertices[second].position;
    if (j.contains("through"))
      return arc_through(point(j["through"], path + ".through"), p0, p1, path + ".through");
    const std::string sense = text(required(j, "sense", path), path + ".sense");
    if (sense != "ccw" && sense != "cw") {
      fail(path + ".sense", "expected \"ccw\" or \"cw\", got \"" + sense + "\"");
    }
    return arc_around(point(j["center"], path + ".center"), sense == "ccw", p0, p1,
                      path + ".center");
  }

  CircularArcShape arc_around(Point c, bool counter_clockwise, Point p0, Point p1,
                              const std::string& path) const {
    const double r0 = std::hypot(p0.x - c.x, p0.y - c.y);
    const double r1 = std::hypot(p1.x - c.x, p1.y - c.y);
    if (!(r0 > 0.0 && r1 > 0.0) || std::abs(r0 - r1) > 1e-9 * std::max(r0, r1)) {
      fail(path, "the centre is at distance " + Json(r0).dump() + " from the first vertex but " +
                     Json(r1).dump() +
                     " from the second: it is not the centre of an arc "
                     "through both");
    }
    double sweep = std::atan2(p1.y - c.y, p1.x - c.x) - std::atan2(p0.y - c.y, p0.x - c.x);
    const double turn = 2.0 * std::numbers::pi;
    if (counter_clockwise) {
      while (sweep <= 0.0) sweep += turn;
    } else {
      while (sweep >= 0.0) sweep -= turn;
    }
    return {std::tan(sweep / 4.0)};
  }

  CircularArcShape arc_through(Point m, Point p0, Point p1, const std::string& path) const {
    const Sign turn = orient2d(p0, m, p1);
    if (turn == Sign::kZero) {
      fail(path, "the point is in line with the end vertices: no arc passes through all three");
    }
    // The circumcentre of p0, m, p1, relative to p0.
    const double bx = m.x - p0.x;
    const double by = m.y - p0.y;
    const double cx = p1.x - p0.x;
    const double cy = p1.y - p0.y;
    const double d = 2.0 * (bx * cy - by * cx);
    const double b2 = bx * bx + by * by;
    const double c2 = cx * cx + cy * cy;
    const Point centre{p0.x + (cy * b2 - by * c2) / d, p0.y + (bx * c2 - cx * b2) / d};
    return arc_around(centre, turn == Sign::kPositive, p0, p1, path);
  }

  EllipticArcShape read_ellipse(const Json& j, const std::string& path) const {
    EllipticArcShape e;
    e.center = point(required(j, "center", path), path + ".center");
    std::tie(e.semi_axis_a, e.semi_axis_b) =
        pair(required(j, "semi_axes", path), path + ".semi_axes", "[a, b]");
    if (j.contains("rotation")) e.rotation = number(j["rotation"], path + ".rotation");
    std::tie(e.start_angle, e.end_angle) =
        pair(required(j, "angles", path), path + ".angles", "[start, end]");
    return e;
  }

  BSplineShape read_spline(const Json& j, const std::string& path) const {
    BSplineShape b;
    if (j.contains("degree")) b.degree = small_integer(j["degree"], path + ".degree");
    const Json& points =
        expect_array(required(j, "control_points", path), path + ".control_points");
    for (std::size_t i = 0; i < points.size(); ++i) {
      b.control_points.push_back(
          point(points[i], path + ".control_points[" + std::to_string(i) + "]"));
    }
    if (b.degree < 1) fail(path + ".degree", "the degree must be at least 1");
    const auto order = static_cast<std::size_t>(b.degree) + 1;
    if (b.control_points.size() < order) {
      fail(path + ".control_points", "a B-spline of degree " + std::to_string(b.degree) +
                                         " needs at least " + std::to_string(order) +
                                         " control points, got " +
                                         std::to_string(b.control_points.size()));
    }
    const std::size_t expected = b.control_points.size() + order;
    if (j.contains("knots")) {
      const Json& knots = expect_array(j["knots"], path + ".knots");
      for (std::size_t i = 0; i < knots.size(); ++i) {
        b.knots.push_back(number(knots[i], path + ".knots[" + std::to_string(i) + "]"));
      }
      if (b.knots.size() != expected) {
        fail(path + ".knots", "expected " + std::to_string(expected) +
                                  " knots (control points + degree + 1), got " +
                                  std::to_string(b.knots.size()));
      }
    } else {
      b.knots = clamped_uniform_knots(b.degree, b.control_points.size());
    }
    if (j.contains("interval")) {
      std::tie(b.t_start, b.t_end) = pair(j["interval"], path + ".interval", "[t_start, t_end]");
    } else {
      b.t_start = b.knots[static_cast<std::size_t>(b.degree)];
      b.t_end = b.knots[b.control_points.size()];
    }
    return b;
  }

  void read_regions(const Json& list) {
    expect_array(list, "regions");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string path = "regions[" + std::to_string(i) + "]";
      const Json& j = list[i];
      expect_object(j, path);
      check_keys(j, path, {"seed", "hole", "name", "attribute", "max_area"});
      Region region;
      region.seed = point(required(j, "seed", path), path + ".seed");
      if (j.contains("hole")) region.hole = boolean(j["hole"], path + ".hole");
      if (j.contains("name")) region.name = text(j["name"], path + ".name");
      if (j.contains("attribute")) {
        region.attribute = number(j["attribute"], path + ".attribute");
      }
      if (j.contains("max_area")) region.max_area = number(j["max_area"], path + ".max_area");
      domain_.regions.push_back(std::move(region));
    }
  }

  std::string_view text_;
  std::string_view source_;
  Domain domain_;
  std::map<std::string, std::size_t> names_;
};

class Writer {
 public:
  std::string write(const Domain& domain) {
    std::string out = "{\n  \"version\": " + std::to_string(kFormatVersion) + ",\n";
    section(out, "vertices", domain.vertices.size(), [&](std::size_t i) {
      return vertex(domain.vertices[i], "vertices[" + std::to_string(i) + "]");
    });
    out += ",\n";
    section(out, "edges", domain.edges.size(), [&](std::size_t i) {
      return edge(domain.edges[i], "edges[" + std::to_string(i) + "]");
    });
    out += ",\n";
    section(out, "regions", domain.regions.size(), [&](std::size_t i) {
      return region(domain.regions[i], "regions[" + std::to_string(i) + "]");
    });
    out += "\n}\n";
    return out;
  }

 private:
  template <class Item>
  static void section(std::string& out, const char* key, std::size_t count, const Item& item) {
    out += "  \"" + std::string(key) + "\": [";
    for (std::size_t i = 0; i < count; ++i) {
      out += (i == 0 ? "\n    " : ",\n    ") + item(i).dump();
    }
    out += count == 0 ? "]" : "\n  ]";
  }

  static double finite(double value, const std::string& path) {
    if (!std::isfinite(value)) {
      throw Error(ErrorCode::kInvalidInput, "cannot write " + path + ": JSON has no place for " +
                                                Json(value).dump() + " (the value is not finite)");
    }
    return value;
  }

  static OrderedJson point(Point p, const std::string& path) {
    return OrderedJson::array({finite(p.x, path + "[0]"), finite(p.y, path + "[1]")});
  }

  static OrderedJson vertex(const DomainVertex& v, const std::string& path) {
    if (v.weight == 1.0 && v.name.empty()) return point(v.position, path);
    OrderedJson j;
    j["x"] = finite(v.position.x, path + ".x");
    j["y"] = finite(v.position.y, path + ".y");
    if (v.weight != 1.0) j["weight"] = finite(v.weight, path + ".weight");
    if (!v.name.empty()) j["name"] = v.name;
    return j;
  }

  static OrderedJson edge(const DomainEdge& e, const std::string& path) {
    OrderedJson j;
    j["vertices"] = OrderedJson::array({e.first, e.second});
    if (!std::holds_alternative<StraightShape>(e.shape)) j["type"] = shape_name(e.shape);
    if (const auto* arc = std::get_if<CircularArcShape>(&e.shape)) {
      j["bulge"] = finite(arc->bulge, path + ".bulge");
    } else if (const auto* ellipse = std::get_if<EllipticArcShape>(&e.shape)) {
      j["center"] = point(ellipse->center, path + ".center");
      j["semi_axes"] = {finite(ellipse->semi_axis_a, path + ".semi_axes[0]"),
                        finite(ellipse->semi_axis_b, path + ".semi_axes[1]")};
      j["rotation"] = finite(ellipse->rotation, path + ".rotation");
      j["angles"] = {finite(ellipse->start_angle, path + ".angles[0]"),
                     finite(ellipse->end_angle, path + ".angles[1]")};
    } else if (const auto* spline = std::get_if<BSplineShape>(&e.shape)) {
      write_spline(j, *spline, path);
    }
    if (e.filled == FilledSide::kBoth) j["filled"] = "both";
    if (e.filled == FilledSide::kUnspecified) j["filled"] = "unspecified";
    if (e.marker) j["marker"] = *e.marker;
    if (!e.name.empty()) j["name"] = e.name;
    return j;
  }

  static void write_spline(OrderedJson& j, const BSplineShape& b, const std::string& path) {
    j["degree"] = b.degree;
    OrderedJson points = OrderedJson::array();
    for (std::size_t i = 0; i < b.control_points.size(); ++i) {
      points.push_back(
          point(b.control_points[i], path + ".control_points[" + std::to_string(i) + "]"));
    }
    j["control_points"] = std::move(points);
    OrderedJson knots = OrderedJson::array();
    for (std::size_t i = 0; i < b.knots.size(); ++i) {
      knots.push_back(finite(b.knots[i], path + ".knots[" + std::to_string(i) + "]"));
    }
    j["knots"] = std::move(knots);
    j["interval"] = {finite(b.t_start, path + ".interval[0]"),
                     finite(b.t_end, path + ".interval[1]")};
  }

  static OrderedJson region(const Region& r, const std::string& path) {
    OrderedJson j;
    j["seed"] = point(r.seed, path + ".seed");
    if (r.hole) j["hole"] = true;
    if (!r.name.empty()) j["name"] = r.name;
    if (r.attribute) j["attribute"] = *r.attribute;
    if (r.max_area) j["max_area"] = finite(*r.max_area, path + ".max_area");
    return j;
  }
};

}  // namespace

Domain parse_domain_json(std::string_view text, std::string_view source_name) {
  Json root;
  try {
    root = Json::parse(text.begin(), text.end());
  } catch (const Json::parse_error& e) {
    // nlohmann counts the characters read, so the offending one is the last of them.
    throw Error(ErrorCode::kParse, std::string(source_name) + ":" +
                                       position_of(text, e.byte == 0 ? 0 : e.byte - 1) + ": " +
                                       explanation(e.what()));
  } catch (const Json::out_of_range& e) {
    // A number beyond the range of a double; nlohmann quotes it but gives no position.
    const std::string what = explanation(e.what());
    const std::size_t open = what.find('\'');
    const std::size_t close = open == std::string::npos ? open : what.find('\'', open + 1);
    const std::size_t offset = close == std::string::npos
                                   ? 0
                                   : ValueLocator(text).number_at(
                                         std::string_view(what).substr(open + 1, close - open - 1));
    throw Error(ErrorCode::kParse,
                std::string(source_name) + ":" + position_of(text, offset) + ": " + what);
  } catch (const Json::exception& e) {
    throw Error(ErrorCode::kParse, std::string(source_name) + ": " + explanation(e.what()));
  }
  Domain domain = Reader(text, source_name).read(root);
  domain.source.file = std::string(source_name);
  domain.source.vertex_lines = ValueLocator(text).element_lines("vertices");
  domain.source.edge_lines = ValueLocator(text).element_lines("edges");
  domain.source.region_lines = ValueLocator(text).element_lines("regions");
  return domain;
}

Domain read_domain_json(const std::filesystem::path& path) {
  const detail::FileText text = detail::read_file(path);
  return parse_domain_json(text.view(), path.string());
}

std::string format_domain_json(const Domain& domain) {
  return Writer().write(domain);
}

void write_domain_json(const std::filesystem::path& path, const Domain& domain) {
  detail::write_file_atomically(path, format_domain_json(domain));
}

}  // namespace planemesh::io
