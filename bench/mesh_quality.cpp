// Quality figures of a mesh written by any of the tools of the refinement benchmark, measured by
// one piece of code, planemesh::quality_stats, so that the tools are compared on equal terms.
//
//   mesh_quality MESH.ele | MESH.node | MESH.msh
//
// Reads a Triangle .node/.ele pair (planemesh's reader) or a Gmsh .msh file, ASCII version 2.2 or
// 4.1, of which only the triangles count: points and lines (the boundary elements Gmsh writes
// with them) are skipped, and any other element of dimension 2 or more is refused. Prints one
// line of name-value pairs:
//
//   triangles N vertices V min_angle DEG mean_alpha Q min_alpha Q below_30_percent P
//
// `vertices` counts the vertices of the triangles, since a .msh file may list others;
// `below_30_percent` is the share of triangles whose smallest angle is under 30 degrees.
#include <algorithm>
#include <array>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "planemesh/error.hpp"
#include "planemesh/io/triangle_format.hpp"
#include "planemesh/mesh.hpp"
#include "planemesh/quality.hpp"

namespace {

// The non-blank lines of a text held whole in memory, with their numbers for messages.
class Lines {
 public:
  Lines(std::string_view text, std::string name) : text_(text), name_(std::move(name)) {}

  bool next(std::string_view& line) {
    while (at_ < text_.size()) {
      const std::size_t end = std::min(text_.find('\n', at_), text_.size());
      line = text_.substr(at_, end - at_);
      at_ = end + 1;
      ++number_;
      while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.remove_suffix(1);
      while (!line.empty() && line.front() == ' ') line.remove_prefix(1);
      if (!line.empty()) return true;
    }
    return false;
  }

  std::string_view expect(const char* what) {
    std::string_view line;
    if (!next(line)) fail(std::string("the file ends before ") + what);
    return line;
  }

  // Skips the lines up to and including `end`, the closing line of a section.
  void skip_to(std::string_view end) {
    std::string_view line;
    while (next(line)) {
      if (line == end) return;
    }
    fail("no " + std::string(end) + " line");
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(name_ + ":" + std::to_string(number_) + ": " + what);
  }

 private:
  std::string_view text_;
  std::string name_;
  std::size_t at_ = 0;
  std::size_t number_ = 0;
};

// The whitespace-separated fields of one line.
class Fields {
 public:
  Fields(std::string_view line, const Lines& lines) : line_(line), lines_(lines) {}

  template <typename T>
  T next(const char* what) {
    while (at_ < line_.size() && (line_[at_] == ' ' || line_[at_] == '\t')) ++at_;
    T value{};
    const char* first = line_.data() + at_;
    const char* last = line_.data() + line_.size();
    const auto result = std::from_chars(first, last, value);
    if (result.ec != std::errc() ||
        (result.ptr != last && *result.ptr != ' ' && *result.ptr != '\t')) {
      lines_.fail(std::string("expected ") + what + ", got '" + std::string(line_) + "'");
    }
    at_ = static_cast<std::size_t>(result.ptr - line_.data());
    return value;
  }

 private:
  std::string_view line_;
  const Lines& lines_;
  std::size_t at_ = 0;
};

// Gmsh element types of dimension 0 and 1 (point, lines of order 1 to 5), which come with a 2-D
// mesh as its boundary and are not part of it.
bool is_point_or_line(int type) {
  return type == 15 || type == 1 || type == 8 || type == 26 || type == 27 || type == 28;
}

constexpr int kTriangle = 2;

class MshReader {
 public:
  MshReader(std::string_view text, const std::string& name) : lines_(text, name) {}

  planemesh::Mesh read() {
    std::string_view line;
    while (lines_.next(line)) {
      if (line == "$MeshFormat") {
        read_format();
      } else if (line == "$Nodes") {
        require_format();
        version_ == 2 ? read_nodes_2() : read_nodes_4();
      } else if (line == "$Elements") {
        require_format();
        version_ == 2 ? read_elements_2() : read_elements_4();
      } else if (line.starts_with("$") && !line.starts_with("$End")) {
        lines_.skip_to("$End" + std::string(line.substr(1)));
      } else {
        lines_.fail("expected a section, got '" + std::string(line) + "'");
      }
    }
    if (mesh_.triangles.empty()) lines_.fail("no triangles");
    return std::move(mesh_);
  }

 private:
  void read_format() {
    const std::string_view line = lines_.expect("the format line");
    if (line.starts_with("2.2 ")) {
      version_ = 2;
    } else if (line.starts_with("4.1 ")) {
      version_ = 4;
    } else {
      lines_.fail("only the .msh versions 2.2 and 4.1 are read, not '" + std::string(line) + "'");
    }
    Fields fields(line.substr(4), lines_);
    if (fields.next<int>("the file type") != 0) lines_.fail("only ASCII .msh files are read");
    lines_.skip_to("$EndMeshFormat");
  }

  void require_format() const {
    if (version_ == 0) lines_.fail("a section before $MeshFormat");
  }

  void add_node(std::uint64_t tag, Fields& fields) {
    const double x = fields.next<double>("x");
    const double y = fields.next<double>("y");
    if (!index_.emplace(tag, static_cast<planemesh::VertexId>(mesh_.points.size())).second) {
      lines_.fail("node " + std::to_string(tag) + " appears twice");
    }
    mesh_.points.push_back({x, y});
  }

  planemesh::VertexId node(std::uint64_t tag) const {
    const auto found = index_.find(tag);
    if (found == index_.end()) lines_.fail("no node " + std::to_string(tag));
    return found->second;
  }

  // Gmsh orients a triangle by the normal of its surface, which may point down the z axis;
  // quality_stats counts a clockwise triangle as degenerate.
  void add_triangle(Fields& fields) {
    std::array<planemesh::VertexId, 3> t{};
    for (auto& v : t) v = node(fields.next<std::uint64_t>("a node tag"));
    const auto& p = mesh_.points;
    if (planemesh::signed_area(p[t[0]], p[t[1]], p[t[2]]) < 0) std::swap(t[1], t[2]);
    mesh_.triangles.push_back(t);
  }

  // "<#nodes>", then "<tag> <x> <y> <z>" per node.
  void read_nodes_2() {
    Fields header(lines_.expect("the node count"), lines_);
    const auto count = header.next<std::size_t>("the node count");
    reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
      Fields fields(lines_.expect("a node"), lines_);
      const auto tag = fields.next<std::uint64_t>("a node tag");
      add_node(tag, fields);
    }
    lines_.skip_to("$EndNodes");
  }

  // "<#elements>", then "<tag> <type> <#tags> <tags...> <nodes...>" per element.
  void read_elements_2() {
    Fields header(lines_.expect("the element count"), lines_);
    const auto count = header.next<std::size_t>("the element count");
    for (std::size_t i = 0; i < count; ++i) {
      Fields fields(lines_.expect("an element"), lines_);
      fields.next<std::uint64_t>("an element tag");
      const int type = fields.next<int>("an element type");
      if (is_point_or_line(type)) continue;
      if (type != kTriangle)
        lines_.fail("element type " + std::to_string(type) + " is not a triangle");
      const int tags = fields.next<int>("the tag count");
      for (int k = 0; k < tags; ++k) fields.next<long long>("a tag");
      add_triangle(fields);
    }
    lines_.skip_to("$EndElements");
  }

  // "<#blocks> <#nodes> <min tag> <max tag>", then per block "<dim> <entity> <parametric>
  // <#nodes>", that many tags, then that many "<x> <y> <z> [parametric coordinates]" lines.
  void read_nodes_4() {
    Fields header(lines_.expect("the node header"), lines_);
    const auto blocks = header.next<std::size_t>("the block count");
    reserve(header.next<std::size_t>("the node count"));
    std::vector<std::uint64_t> tags;
    for (std::size_t b = 0; b < blocks; ++b) {
      Fields block(lines_.expect("a node block"), lines_);
      block.next<int>("the entity dimension");
      block.next<int>("the entity tag");
      block.next<int>("the parametric flag");
      tags.resize(block.next<std::size_t>("the block's node count"));
      for (auto& tag : tags)
        tag = Fields(lines_.expect("a node tag"), lines_).next<std::uint64_t>("a node tag");
      for (const auto tag : tags) {
        Fields fields(lines_.expect("node coordinates"), lines_);
        add_node(tag, fields);
      }
    }
    lines_.skip_to("$EndNodes");
  }

  // "<#blocks> <#elements> <min tag> <max tag>", then per block "<dim> <entity> <type>
  // <#elements>" and that many "<tag> <nodes...>" lines.
  void read_elements_4() {
    Fields header(lines_.expect("the element header"), lines_);
    const auto blocks = header.next<std::size_t>("the block count");
    mesh_.triangles.reserve(header.next<std::size_t>("the element count"));
    for (std::size_t b = 0; b < blocks; ++b) {
      Fields block(lines_.expect("an element block"), lines_);
      const int dimension = block.next<int>("the entity dimension");
      block.next<int>("the entity tag");
      const int type = block.next<int>("the element type");
      const auto count = block.next<std::size_t>("the block's element count");
      if (dimension >= 2 && type != kTriangle) {
        lines_.fail("element type " + std::to_string(type) + " is not a triangle");
      }
      for (std::size_t i = 0; i < count; ++i) {
        Fields fields(lines_.expect("an element"), lines_);
        if (dimension < 2) continue;
        fields.next<std::uint64_t>("an element tag");
        add_triangle(fields);
      }
    }
    lines_.skip_to("$EndElements");
  }

  void reserve(std::size_t nodes) {
    mesh_.points.reserve(mesh_.points.size() + nodes);
    index_.reserve(index_.size() + nodes);
  }

  Lines lines_;
  int version_ = 0;  // 2 or 4, from $MeshFormat
  planemesh::Mesh mesh_;
  std::unordered_map<std::uint64_t, planemesh::VertexId> index_;
};

planemesh::Mesh read_msh(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error("cannot open " + path);
  std::ostringstream text;
  text << file.rdbuf();
  return MshReader(text.view(), path).read();
}

std::size_t used_vertices(const planemesh::Mesh& mesh) {
  std::vector<bool> used(mesh.points.size(), false);
  for (const auto& t : mesh.triangles) {
    for (const auto v : t) used[v] = true;
  }
  return static_cast<std::size_t>(std::count(used.begin(), used.end(), true));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: mesh_quality MESH.ele | MESH.node | MESH.msh\n");
    return 2;
  }
  const std::string path = argv[1];
  try {
    const planemesh::Mesh mesh =
        path.ends_with(".msh") ? read_msh(path) : planemesh::io::read_triangle_mesh(path);
    const planemesh::QualityStats stats = planemesh::quality_stats(mesh);
    const auto& bins = stats.min_angle_histogram;
    const std::size_t below_30 = bins[0] + bins[1] + bins[2];
    std::printf(
        "triangles %zu vertices %zu min_angle %.3f mean_alpha %.4f min_alpha %.4f "
        "below_30_percent %.3f\n",
        stats.triangles, used_vertices(mesh), stats.min_angle, stats.mean_alpha, stats.min_alpha,
        100.0 * static_cast<double>(below_30) / static_cast<double>(stats.triangles));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mesh_quality: %s\n", e.what());
    return 1;
  }
  return 0;
}
