// Readers and writers of Triangle's file formats.
//
// Reading: the whole file is loaded at once and walked record by record by a TextScanner, which
// converts fields with std::from_chars and knows the line and column of every field for
// messages. Counts from headers are checked against the bytes left in the file before anything
// is reserved, so a corrupt header cannot make the reader allocate without bound.
//
// Writing: rows are formatted with std::to_chars (shortest round-trip form for doubles) straight
// into large buffers, in chunks that two threads fill in parallel for big meshes, and the chunks
// are written in order through an AtomicFile.
#include "planemesh/io/triangle_format.hpp"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstring>
#include <exception>
#include <memory>
#include <mutex>
#include <system_error>
#include <thread>
#include <unordered_map>
#include <utility>

#include "io/atomic_file.hpp"
#include "io/mesh_checks.hpp"
#include "io/mesh_neighbors.hpp"
#include "io/poly_points.hpp"
#include "io/text_scanner.hpp"
#include "planemesh/error.hpp"
#include "planemesh/predicates.hpp"

namespace planemesh::io {

namespace {

using detail::FieldName;
using detail::TextScanner;

// Item counts stay below kInvalid, so that every 0-based index fits a VertexId / TriangleId.
constexpr std::int64_t kMaxCount = std::int64_t{kInvalid} - 1;

// ---------------------------------------------------------------------------------------------
// Reading

// Reserves room for `count` items, on huge pages when the array is large (see
// advise_huge_pages): faulting in the pages of a fresh array can cost more than filling it.
template <typename T>
void reserve_large(std::vector<T>& items, std::size_t count) {
  items.reserve(count);
  detail::advise_huge_pages(items.data(), items.capacity() * sizeof(T));
}

// Every field of a record takes at least one character and one separator (space or line
// break; the very last field of the file may lack it), so the rest of the file bounds how many
// records of `fields_per_record` fields it can hold. Fails at the header when `count` exceeds it.
void check_room(const TextScanner& scanner, std::int64_t count, std::int64_t fields_per_record,
                const char* items) {
  const auto room = static_cast<std::int64_t>(scanner.remaining_bytes() / 2 + 1);
  const std::int64_t can_hold = room / fields_per_record;
  if (count > can_hold) {
    scanner.fail_at_record("the header announces " + std::to_string(count) + " " + items +
                           ", but the " + std::to_string(scanner.remaining_bytes()) +
                           " bytes left in the file can hold at most " + std::to_string(can_hold));
  }
}

// The kinds of numbered items, with the words messages use for them.
struct ItemKind {
  const char* name;
  const char* plural;
  const char* number_field;
};
constexpr ItemKind kVertex{"vertex", "vertices", "vertex number"};
constexpr ItemKind kSegment{"segment", "segments", "segment number"};
constexpr ItemKind kHole{"hole", "holes", "hole number"};
constexpr ItemKind kRegion{"region", "regions", "region number"};
constexpr ItemKind kTriangle{"triangle", "triangles", "triangle number"};
constexpr ItemKind kEdge{"edge", "edges", "edge number"};

// Reads the number of the index-th item of a section and checks that the items are numbered
// consecutively; the first item's number (0 or 1) fixes the start. Returns the number as
// written in the file.
std::int64_t read_item_number(TextScanner& scanner, const ItemKind& kind, std::int64_t index,
                              std::int64_t& first) {
  const std::int64_t number = scanner.read_integer({kind.number_field});
  if (index == 0) {
    if (number != 0 && number != 1) {
      scanner.fail_at_last_field(std::string("expected the first ") + kind.name +
                                 " to be numbered 0 or 1, found " + std::to_string(number));
    }
    first = number;
    return number;
  }
  const std::int64_t expected = first + index;
  if (number == expected) return number;
  std::string message = std::string("expected ") + kind.number_field + " " +
                        std::to_string(expected) + ", found " + std::to_string(number);
  if (number >= first && number < expected) {
    message += std::string(": ") + kind.name + " " + std::to_string(number) + " is listed twice";
  } else {
    message += std::string(": ") + kind.plural + " must be numbered consecutively from " +
               std::to_string(first);
  }
  scanner.fail_at_last_field(message);
}

// The header line announced `count` items; the file ended before item `index` (0-based).
[[noreturn]] void fail_truncated(const TextScanner& scanner, const ItemKind& kind,
                                 std::int64_t index, std::int64_t count) {
  scanner.fail_at_end(std::string(kind.name) + " " + std::to_string(index + 1) + " of the " +
                      std::to_string(count) + " " + kind.plural + " that the header announces");
}

// The vertices that vertex references in a file point to.
struct VertexRange {
  std::size_t count = 0;
  std::int64_t first = 1;
  const char* when_empty = "the file lists no vertices";
};

// Turns the vertex number just read for `name` into a 0-based index, or fails at it.
VertexId to_vertex_index(const TextScanner& scanner, const FieldName& name, std::int64_t number,
                         const VertexRange& vertices) {
  // Compared before subtracting, so that no number in the file can overflow the difference.
  if (number < vertices.first ||
      static_cast<std::uint64_t>(number - vertices.first) >= vertices.count) {
    std::string message =
        detail::describe(name) + " is " + std::to_string(number) + ", out of range: ";
    if (vertices.count == 0) {
      message += vertices.when_empty;
    } else {
      message += "vertices are numbered " + std::to_string(vertices.first) + " to " +
                 std::to_string(vertices.first + static_cast<std::int64_t>(vertices.count) - 1);
    }
    scanner.fail_at_last_field(message);
  }
  return static_cast<VertexId>(number - vertices.first);
}

VertexId read_vertex_reference(TextScanner& scanner, const FieldName& name,
                               const VertexRange& vertices) {
  return to_vertex_index(scanner, name, scanner.read_integer(name), vertices);
}

int read_marker(TextScanner& scanner, const char* item, std::int64_t number) {
  return static_cast<int>(
      scanner.read_integer_in({"boundary marker", item, number}, INT_MIN, INT_MAX));
}

struct VertexHeader {
  std::int64_t count = 0;
  int attributes = 0;
  bool markers = false;
};

// "<#vertices> [<dimension>] [<#attributes>] [<#boundary markers>]" on the current record.
VertexHeader read_vertex_header(TextScanner& scanner) {
  VertexHeader header;
  header.count = scanner.read_integer_in({"number of vertices"}, 0, kMaxCount);
  if (!scanner.at_record_end()) {
    const std::int64_t dimension = scanner.read_integer({"dimension"});
    if (dimension != 2) {
      scanner.fail_at_last_field(
          "expected the dimension 2 (the vertices of a planar mesh), found " +
          std::to_string(dimension));
    }
  }
  if (!scanner.at_record_end()) {
    header.attributes =
        static_cast<int>(scanner.read_integer_in({"number of vertex attributes"}, 0, INT_MAX));
  }
  if (!scanner.at_record_end()) {
    header.markers = scanner.read_integer_in({"number of vertex boundary markers"}, 0, 1) == 1;
  }
  scanner.expect_record_end({"vertex header"});
  check_room(scanner, header.count, 3 + std::int64_t{header.attributes} + header.markers,
             "vertices");
  return header;
}

void read_vertices(TextScanner& scanner, const VertexHeader& header, NodeFile& nodes,
                   std::vector<std::size_t>* lines = nullptr) {
  const auto count = static_cast<std::size_t>(header.count);
  nodes.attribute_count = header.attributes;
  nodes.has_markers = header.markers;
  reserve_large(nodes.points, count);
  reserve_large(nodes.attributes, count * static_cast<std::size_t>(header.attributes));
  if (header.markers) reserve_large(nodes.markers, count);
  const std::string layout = "the header announces " + std::to_string(header.attributes) +
                             (header.attributes == 1 ? " attribute and " : " attributes and ") +
                             (header.markers ? "a boundary marker" : "no boundary marker") +
                             " per vertex";
  std::int64_t first = 1;
  for (std::size_t i = 0; i < count; ++i) {
    const auto index = static_cast<std::int64_t>(i);
    if (!scanner.next_record()) fail_truncated(scanner, kVertex, index, header.count);
    const std::int64_t number = read_item_number(scanner, kVertex, index, first);
    const double x = scanner.read_real({"x coordinate", "vertex", number});
    const double y = scanner.read_real({"y coordinate", "vertex", number});
    nodes.points.push_back({x, y});
    if (lines) lines->push_back(scanner.record_line());
    for (int a = 0; a < header.attributes; ++a) {
      nodes.attributes.push_back(scanner.read_real({"attribute", "vertex", number}));
    }
    if (header.markers) nodes.markers.push_back(read_marker(scanner, "vertex", number));
    scanner.expect_record_end({"line", "vertex", number}, layout);
  }
  nodes.first_index = static_cast<int>(first);
}

std::string source_of(const std::filesystem::path& path) {
  return path.string();
}

// NAME + extension, for the files of one set: "box.1" + ".ele" is "box.1.ele", which
// path::replace_extension would turn into "box.ele".
std::filesystem::path sibling(const std::filesystem::path& base, const char* extension) {
  return std::filesystem::path(base.native() + extension);
}

void read_segments(TextScanner& scanner, const VertexRange& vertices, PolyFile& poly) {
  if (!scanner.next_record()) {
    scanner.fail_at_end("the segment header '<#segments> <#boundary markers>'");
  }
  const std::int64_t count = scanner.read_integer_in({"number of segments"}, 0, kMaxCount);
  if (!scanner.at_record_end()) {
    poly.has_segment_markers =
        scanner.read_integer_in({"number of segment boundary markers"}, 0, 1) == 1;
  }
  scanner.expect_record_end({"segment header"});
  check_room(scanner, count, 3 + std::int64_t{poly.has_segment_markers}, "segments");
  reserve_large(poly.segments, static_cast<std::size_t>(count));
  std::int64_t first = 1;
  for (std::int64_t i = 0; i < count; ++i) {
    if (!scanner.next_record()) fail_truncated(scanner, kSegment, i, count);
    const std::int64_t number = read_item_number(scanner, kSegment, i, first);
    const VertexId a =
        read_vertex_reference(scanner, {"first endpoint", "segment", number}, vertices);
    const VertexId b =
        read_vertex_reference(scanner, {"second endpoint", "segment", number}, vertices);
    const int marker = poly.has_segment_markers ? read_marker(scanner, "segment", number) : 0;
    scanner.expect_record_end({"line", "segment", number},
                              poly.has_segment_markers ? "" : "the header announces no markers");
    poly.segments.push_back({a, b, marker});
    poly.lines.segments.push_back(scanner.record_line());
  }
}

void read_holes(TextScanner& scanner, PolyFile& poly) {
  if (!scanner.next_record()) scanner.fail_at_end("the number of holes");
  const std::int64_t count = scanner.read_integer_in({"number of holes"}, 0, kMaxCount);
  scanner.expect_record_end({"hole header"});
  check_room(scanner, count, 3, "holes");
  poly.holes.reserve(static_cast<std::size_t>(count));
  std::int64_t first = 1;
  for (std::int64_t i = 0; i < count; ++i) {
    if (!scanner.next_record()) fail_truncated(scanner, kHole, i, count);
    const std::int64_t number = read_item_number(scanner, kHole, i, first);
    const double x = scanner.read_real({"x coordinate", "hole", number});
    const double y = scanner.read_real({"y coordinate", "hole", number});
    scanner.expect_record_end({"line", "hole", number});
    poly.holes.push_back({x, y});
    poly.lines.holes.push_back(scanner.record_line());
  }
}

// The regions section is optional: a file may end after its holes.
void read_regions(TextScanner& scanner, PolyFile& poly) {
  if (!scanner.next_record()) return;
  const std::int64_t count = scanner.read_integer_in({"number of regions"}, 0, kMaxCount);
  scanner.expect_record_end({"region header"});
  check_room(scanner, count, 4, "regions");
  poly.regions.reserve(static_cast<std::size_t>(count));
  std::int64_t first = 1;
  for (std::int64_t i = 0; i < count; ++i) {
    if (!scanner.next_record()) fail_truncated(scanner, kRegion, i, count);
    const std::int64_t number = read_item_number(scanner, kRegion, i, first);
    PolyFile::Region region{};
    region.point.x = scanner.read_real({"x coordinate", "region", number});
    region.point.y = scanner.read_real({"y coordinate", "region", number});
    region.attribute = scanner.read_real({"attribute", "region", number});
    region.max_area =
        scanner.at_record_end() ? -1.0 : scanner.read_real({"maximum area", "region", number});
    region.has_max_area = region.max_area > 0.0;
    if (!region.has_max_area) region.max_area = -1.0;
    scanner.expect_record_end({"line", "region", number});
    poly.regions.push_back(region);
    poly.lines.regions.push_back(scanner.record_line());
  }
}

// True when the text's first record starts with the count 0, i.e. the vertices of this .poly
// are in a separate .node file. A malformed first record is left for parse_poly to report.
bool lists_no_vertices(std::string_view text) {
  TextScanner scanner(text, "");
  if (!scanner.next_record()) return false;
  try {
    return scanner.read_integer({"number of vertices"}) == 0;
  } catch (const Error&) {
    return false;
  }
}

bool is_integral_int(double value) {
  return value == std::trunc(value) && value >= double{INT_MIN} && value <= double{INT_MAX};
}

using Neighbors = std::vector<std::array<TriangleId, 3>>;

// Messages of compute_neighbors that number vertices and triangles from `first_index`.
detail::MeshItemNames numbered_from(std::string source, int first_index) {
  const auto name = [first_index](std::uint32_t id) {
    return std::to_string(std::int64_t{id} + first_index);
  };
  return {std::move(source), name, name};
}

// ---------------------------------------------------------------------------------------------
// Writing

// Where formatted text goes, in order: a string (format_*) or a file (write_*).
class Sink {
 public:
  Sink() = default;
  Sink(const Sink&) = delete;
  Sink& operator=(const Sink&) = delete;
  virtual ~Sink() = default;
  virtual void put(std::string_view text) = 0;
  // Announces that at most `bytes` more are coming.
  virtual void expect(std::size_t bytes) { (void)bytes; }
};

class StringSink final : public Sink {
 public:
  void put(std::string_view text) override { text_.append(text); }
  // Reserving the bound at once spares the string its regrowth copies, and huge pages spare it
  // most page faults; the part of the bound left unused is never touched.
  void expect(std::size_t bytes) override {
    if (text_.capacity() - text_.size() >= bytes) return;
    text_.reserve(text_.size() + bytes);
    detail::advise_huge_pages(text_.data(), text_.capacity());
  }
  std::string take() { return std::move(text_); }

 private:
  std::string text_;
};

class FileSink final : public Sink {
 public:
  explicit FileSink(const std::filesystem::path& path) : file_(path) {}
  void put(std::string_view text) override { file_.write(text); }
  void commit() { file_.commit(); }

 private:
  detail::AtomicFile file_;
};

// Chunk buffers handed back once written, so that later chunks reuse memory that is already
// mapped instead of faulting in fresh pages.
class BufferPool {
 public:
  explicit BufferPool(std::size_t buffer_size) : buffer_size_(buffer_size) {}
  detail::ByteBuffer take() {
    {
      const std::lock_guard lock(mutex_);
      if (!free_.empty()) {
        detail::ByteBuffer buffer = std::move(free_.back());
        free_.pop_back();
        return buffer;
      }
    }
    return detail::ByteBuffer(buffer_size_);
  }
  void give(detail::ByteBuffer buffer) {
    const std::lock_guard lock(mutex_);
    free_.push_back(std::move(buffer));
  }

 private:
  std::size_t buffer_size_;
  std::mutex mutex_;
  std::vector<detail::ByteBuffer> free_;
};

// Longest text of one number as the put_* functions write it.
constexpr std::size_t kMaxDoubleChars = 24;  // "-2.2250738585072014e-308"
constexpr std::size_t kMaxIntChars = 11;     // "-2147483648"

char* put_real(char* out, double value) {
  return std::to_chars(out, out + kMaxDoubleChars, value).ptr;
}

// The decimal digits of 0 to 9999, four per entry with leading zeros. Integers are written four
// digits at a time, about twice as fast as std::to_chars: a .ele file is mostly integers.
struct FourDigits {
  char digits[10000][4];
  constexpr FourDigits() : digits() {
    for (int i = 0; i < 10000; ++i) {
      digits[i][0] = static_cast<char>('0' + i / 1000);
      digits[i][1] = static_cast<char>('0' + i / 100 % 10);
      digits[i][2] = static_cast<char>('0' + i / 10 % 10);
      digits[i][3] = static_cast<char>('0' + i % 10);
    }
  }
};
constexpr FourDigits kFourDigits;

// Writes value < 10000 without leading zeros. It stores four bytes whatever the length, so the
// caller's buffer needs room for four: every row bound has it (kMaxIntChars per integer).
char* put_leading_digits(char* out, std::uint32_t value) {
  const int skip = value >= 1000 ? 0 : value >= 100 ? 1 : value >= 10 ? 2 : 3;
  std::memcpy(out, kFourDigits.digits[value] + skip, 4);
  return out + 4 - skip;
}

char* put_unsigned(char* out, std::uint32_t value) {
  if (value < 10000) return put_leading_digits(out, value);
  if (value < 100000000) {
    out = put_leading_digits(out, value / 10000);
    std::memcpy(out, kFourDigits.digits[value % 10000], 4);
    return out + 4;
  }
  out = put_leading_digits(out, value / 100000000);
  const std::uint32_t rest = value % 100000000;
  std::memcpy(out, kFourDigits.digits[rest / 10000], 4);
  std::memcpy(out + 4, kFourDigits.digits[rest % 10000], 4);
  return out + 8;
}

char* put_signed(char* out, int value) {
  if (value >= 0) return put_unsigned(out, static_cast<std::uint32_t>(value));
  *out++ = '-';
  // Negated in unsigned arithmetic, where the magnitude of INT_MIN still fits.
  return put_unsigned(out, 0u - static_cast<std::uint32_t>(value));
}

// Formats `rows` rows of at most `max_row_chars` characters each with `write_row(out, row)`,
// which returns the end of what it wrote, and passes them to the sink in order.
//
// The rows are cut into chunks of about one huge page. A helper thread and the calling thread
// both take the next unformatted chunk; the calling thread also hands every finished chunk, in
// order, to the sink, so that writing the file overlaps formatting the rest.
template <typename RowWriter>
void put_rows(Sink& sink, std::size_t rows, std::size_t max_row_chars, const RowWriter& write_row) {
  if (rows == 0) return;
  constexpr std::size_t kChunkBytes = std::size_t{2} << 20;
  const std::size_t rows_per_chunk = std::max<std::size_t>(1, kChunkBytes / max_row_chars);
  const std::size_t chunk_count = (rows + rows_per_chunk - 1) / rows_per_chunk;
  struct Chunk {
    detail::ByteBuffer buffer;
    std::size_t size = 0;
    std::atomic<bool> ready{false};
  };
  sink.expect(rows * max_row_chars);
  const auto chunks = std::make_unique<Chunk[]>(chunk_count);
  BufferPool pool(rows_per_chunk * max_row_chars);
  std::atomic<std::size_t> next_chunk{0};
  std::atomic<bool> stop{false};
  std::exception_ptr helper_failure;

  const auto format_chunk = [&](std::size_t c) {
    Chunk& chunk = chunks[c];
    chunk.buffer = pool.take();
    const std::size_t end = std::min(rows, (c + 1) * rows_per_chunk);
    char* out = chunk.buffer.data();
    for (std::size_t row = c * rows_per_chunk; row < end; ++row) out = write_row(out, row);
    chunk.size = static_cast<std::size_t>(out - chunk.buffer.data());
  };
  const auto helper_work = [&]() noexcept {
    for (std::size_t c = next_chunk++; c < chunk_count && !stop; c = next_chunk++) {
      try {
        format_chunk(c);
      } catch (...) {
        helper_failure = std::current_exception();
        stop = true;
      }
      chunks[c].ready = true;
      chunks[c].ready.notify_one();
    }
  };

  std::thread helper;
  if (chunk_count >= 2 && std::thread::hardware_concurrency() >= 2) {
    try {
      helper = std::thread(helper_work);
    } catch (const std::system_error&) {
      // No thread to spare: the calling thread formats every chunk.
    }
  }
  // Stops and joins the helper on every way out, a throwing sink included.
  struct Joiner {
    std::thread& helper;
    std::atomic<bool>& stop;
    ~Joiner() {
      stop = true;
      if (helper.joinable()) helper.join();
    }
  } joiner{helper, stop};

  for (std::size_t written = 0; written < chunk_count && !stop;) {
    Chunk& chunk = chunks[written];
    if (chunk.ready) {
      sink.put({chunk.buffer.data(), chunk.size});
      pool.give(std::move(chunk.buffer));
      ++written;
      continue;
    }
    const std::size_t c = next_chunk++;
    if (c < chunk_count) {
      format_chunk(c);
      chunks[c].ready = true;
    } else {
      chunk.ready.wait(false);
    }
  }
  stop = true;
  if (helper.joinable()) helper.join();
  if (helper_failure) std::rethrow_exception(helper_failure);
}

[[noreturn]] void fail_mesh(const std::string& message) {
  throw Error(ErrorCode::kInvalidInput, "cannot write the mesh: " + message);
}

void check_first_index(int first_index) {
  if (first_index != 0 && first_index != 1) {
    throw Error(
        ErrorCode::kInvalidInput,
        "the first index of a Triangle file must be 0 or 1, not " + std::to_string(first_index));
  }
}

void check_vertices(const Mesh& mesh) {
  const std::size_t n = mesh.points.size();
  if (static_cast<std::int64_t>(n) > kMaxCount) fail_mesh("too many vertices");
  if (mesh.attribute_count < 0) fail_mesh("negative attribute count");
  if (mesh.point_attributes.size() != n * static_cast<std::size_t>(mesh.attribute_count)) {
    fail_mesh(std::to_string(mesh.point_attributes.size()) + " point attributes for " +
              std::to_string(n) + " vertices of " + std::to_string(mesh.attribute_count) +
              " attributes");
  }
  if (!mesh.point_markers.empty() && mesh.point_markers.size() != n) {
    fail_mesh(std::to_string(mesh.point_markers.size()) + " point markers for " +
              std::to_string(n) + " vertices");
  }
  for (std::size_t v = 0; v < n; ++v) {
    if (!std::isfinite(mesh.points[v].x) || !std::isfinite(mesh.points[v].y)) {
      fail_mesh("vertex id " + std::to_string(v) + " has a non-finite coordinate");
    }
  }
  for (std::size_t i = 0; i < mesh.point_attributes.size(); ++i) {
    if (!std::isfinite(mesh.point_attributes[i])) {
      fail_mesh("vertex id " + std::to_string(i / static_cast<std::size_t>(mesh.attribute_count)) +
                " has a non-finite attribute");
    }
  }
}

void check_triangles(const Mesh& mesh) {
  const std::size_t n = mesh.points.size();
  if (static_cast<std::int64_t>(mesh.triangles.size()) > kMaxCount) fail_mesh("too many triangles");
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (const VertexId v : mesh.triangles[t]) {
      if (v >= n) {
        fail_mesh("triangle id " + std::to_string(t) + " refers to vertex id " + std::to_string(v) +
                  " of " + std::to_string(n));
      }
    }
  }
  if (!mesh.triangle_regions.empty() && mesh.triangle_regions.size() != mesh.triangles.size()) {
    fail_mesh(std::to_string(mesh.triangle_regions.size()) + " triangle regions for " +
              std::to_string(mesh.triangles.size()) + " triangles");
  }
}

void check_segments(const Mesh& mesh) {
  const std::size_t n = mesh.points.size();
  if (static_cast<std::int64_t>(mesh.segments.size()) > kMaxCount) fail_mesh("too many segments");
  for (std::size_t s = 0; s < mesh.segments.size(); ++s) {
    if (mesh.segments[s].a >= n || mesh.segments[s].b >= n) {
      fail_mesh("segment id " + std::to_string(s) + " refers to a vertex beyond the " +
                std::to_string(n) + " of the mesh");
    }
  }
}

// The mesh's neighbours, computed when the mesh carries none.
Neighbors neighbors_of(const Mesh& mesh) {
  if (mesh.neighbors.empty() && !mesh.triangles.empty()) {
    return detail::compute_neighbors(mesh.triangles, mesh.points.size(),
                                     numbered_from("cannot write the mesh", 0));
  }
  if (mesh.neighbors.size() != mesh.triangles.size()) {
    fail_mesh(std::to_string(mesh.neighbors.size()) + " neighbour triples for " +
              std::to_string(mesh.triangles.size()) + " triangles");
  }
  for (std::size_t t = 0; t < mesh.neighbors.size(); ++t) {
    for (const TriangleId u : mesh.neighbors[t]) {
      if (u != kInvalid && u >= mesh.triangles.size()) {
        fail_mesh("triangle id " + std::to_string(t) + " has neighbour id " + std::to_string(u) +
                  " of " + std::to_string(mesh.triangles.size()));
      }
    }
  }
  return mesh.neighbors;
}

void put_vertex_section(Sink& sink, const Mesh& mesh, std::uint32_t first) {
  const bool markers = !mesh.point_markers.empty();
  const auto attributes = static_cast<std::size_t>(mesh.attribute_count);
  sink.put(std::to_string(mesh.points.size()) + " 2 " + std::to_string(attributes) +
           (markers ? " 1\n" : " 0\n"));
  const std::size_t max_row =
      kMaxIntChars + (2 + attributes) * (1 + kMaxDoubleChars) + (1 + kMaxIntChars) + 1;
  put_rows(sink, mesh.points.size(), max_row, [&](char* out, std::size_t v) {
    out = put_unsigned(out, static_cast<std::uint32_t>(v) + first);
    *out++ = ' ';
    out = put_real(out, mesh.points[v].x);
    *out++ = ' ';
    out = put_real(out, mesh.points[v].y);
    for (std::size_t a = 0; a < attributes; ++a) {
      *out++ = ' ';
      out = put_real(out, mesh.point_attributes[v * attributes + a]);
    }
    if (markers) {
      *out++ = ' ';
      out = put_signed(out, mesh.point_markers[v]);
    }
    *out++ = '\n';
    return out;
  });
}

void put_node(Sink& sink, const Mesh& mesh, int first_index) {
  check_first_index(first_index);
  check_vertices(mesh);
  put_vertex_section(sink, mesh, static_cast<std::uint32_t>(first_index));
}

// Every region of a mesh with regional attributes must have one.
void check_region_attributes(const Mesh& mesh) {
  if (mesh.region_attributes.empty()) return;
  for (const int region : mesh.triangle_regions) {
    if (region < 0 || static_cast<std::size_t>(region) >= mesh.region_attributes.size()) {
      fail_mesh("triangle region " + std::to_string(region) + " has no regional attribute");
    }
  }
}

void put_ele(Sink& sink, const Mesh& mesh, int first_index) {
  check_first_index(first_index);
  check_triangles(mesh);
  detail::check_midside_nodes(mesh);
  check_region_attributes(mesh);
  const bool regions = !mesh.triangle_regions.empty();
  const bool attributes = regions && !mesh.region_attributes.empty();
  const bool quadratic = mesh.order() == 2;
  sink.put(std::to_string(mesh.triangles.size()) + (quadratic ? " 6" : " 3") +
           (regions ? " 1\n" : " 0\n"));
  const auto first = static_cast<std::uint32_t>(first_index);
  put_rows(sink, mesh.triangles.size(), 7 * (kMaxIntChars + 1) + kMaxDoubleChars + 1,
           [&](char* out, std::size_t t) {
             out = put_unsigned(out, static_cast<std::uint32_t>(t) + first);
             for (const VertexId v : mesh.triangles[t]) {
               *out++ = ' ';
               out = put_unsigned(out, v + first);
             }
             // Triangle's -o2 order is the mesh's: the node opposite each corner in turn.
             if (quadratic) {
               for (const VertexId v : mesh.midside_nodes[t]) {
                 *out++ = ' ';
                 out = put_unsigned(out, v + first);
               }
             }
             if (regions) {
               *out++ = ' ';
               const int region = mesh.triangle_regions[t];
               out = attributes
                         ? put_real(out, mesh.region_attributes[static_cast<std::size_t>(region)])
                         : put_signed(out, region);
             }
             *out++ = '\n';
             return out;
           });
}

void put_poly(Sink& sink, const Mesh& mesh, int first_index) {
  check_first_index(first_index);
  check_vertices(mesh);
  check_segments(mesh);
  const auto first = static_cast<std::uint32_t>(first_index);
  put_vertex_section(sink, mesh, first);
  sink.put(std::to_string(mesh.segments.size()) + " 1\n");
  put_rows(sink, mesh.segments.size(), 4 * (kMaxIntChars + 1), [&](char* out, std::size_t s) {
    const MeshSegment& segment = mesh.segments[s];
    out = put_unsigned(out, static_cast<std::uint32_t>(s) + first);
    *out++ = ' ';
    out = put_unsigned(out, segment.a + first);
    *out++ = ' ';
    out = put_unsigned(out, segment.b + first);
    *out++ = ' ';
    out = put_signed(out, segment.marker);
    *out++ = '\n';
    return out;
  });
  detail::PolyPoints points;
  if (!mesh.triangles.empty()) {
    check_triangles(mesh);
    check_region_attributes(mesh);
    points = detail::poly_points(mesh, neighbors_of(mesh));
  }
  sink.put(std::to_string(points.holes.size()) + "\n");
  put_rows(sink, points.holes.size(), kMaxIntChars + 2 * kMaxDoubleChars + 3,
           [&](char* out, std::size_t h) {
             out = put_unsigned(out, static_cast<std::uint32_t>(h) + first);
             *out++ = ' ';
             out = put_real(out, points.holes[h].x);
             *out++ = ' ';
             out = put_real(out, points.holes[h].y);
             *out++ = '\n';
             return out;
           });
  if (points.regions.empty()) return;
  // The attribute is what a .ele file gives the region's triangles; -1: no area bound.
  const bool attributes = !mesh.region_attributes.empty();
  sink.put(std::to_string(points.regions.size()) + "\n");
  put_rows(sink, points.regions.size(), 2 * kMaxIntChars + 3 * kMaxDoubleChars + 8,
           [&](char* out, std::size_t r) {
             const detail::RegionPoint& region = points.regions[r];
             out = put_unsigned(out, static_cast<std::uint32_t>(r) + first);
             *out++ = ' ';
             out = put_real(out, region.point.x);
             *out++ = ' ';
             out = put_real(out, region.point.y);
             *out++ = ' ';
             out = attributes
                       ? put_real(out,
                                  mesh.region_attributes[static_cast<std::size_t>(region.region)])
                       : put_signed(out, region.region);
             std::memcpy(out, " -1\n", 4);
             return out + 4;
           });
}

struct MarkedEdge {
  VertexId a;
  VertexId b;
  int marker;
};

std::vector<MarkedEdge> marked_edges(const Mesh& mesh) {
  check_triangles(mesh);
  check_segments(mesh);
  const Neighbors neighbors = neighbors_of(mesh);
  // Segment markers by edge key, sorted for binary search; a zero marker says nothing.
  const auto key = [](VertexId a, VertexId b) {
    return (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
  };
  std::vector<std::pair<std::uint64_t, int>> segment_markers;
  segment_markers.reserve(mesh.segments.size());
  for (const MeshSegment& segment : mesh.segments) {
    if (segment.marker != 0)
      segment_markers.emplace_back(key(segment.a, segment.b), segment.marker);
  }
  std::sort(segment_markers.begin(), segment_markers.end());
  std::vector<MarkedEdge> edges;
  edges.reserve(mesh.triangles.size() * 3 / 2 + 2);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (std::size_t k = 0; k < 3; ++k) {
      const TriangleId across = neighbors[t][k];
      if (across != kInvalid && across < t) continue;  // listed from the other side
      const VertexId a = mesh.triangles[t][(k + 1) % 3];
      const VertexId b = mesh.triangles[t][(k + 2) % 3];
      int marker = across == kInvalid ? 1 : 0;
      const auto found = std::lower_bound(segment_markers.begin(), segment_markers.end(),
                                          std::pair{key(a, b), INT_MIN});
      if (found != segment_markers.end() && found->first == key(a, b)) marker = found->second;
      edges.push_back({a, b, marker});
    }
  }
  return edges;
}

void put_edge(Sink& sink, const Mesh& mesh, int first_index) {
  check_first_index(first_index);
  const std::vector<MarkedEdge> edges = marked_edges(mesh);
  const auto first = static_cast<std::uint32_t>(first_index);
  sink.put(std::to_string(edges.size()) + " 1\n");
  put_rows(sink, edges.size(), 4 * (kMaxIntChars + 1), [&](char* out, std::size_t e) {
    out = put_unsigned(out, static_cast<std::uint32_t>(e) + first);
    *out++ = ' ';
    out = put_unsigned(out, edges[e].a + first);
    *out++ = ' ';
    out = put_unsigned(out, edges[e].b + first);
    *out++ = ' ';
    out = put_signed(out, edges[e].marker);
    *out++ = '\n';
    return out;
  });
}

void put_neigh(Sink& sink, const Mesh& mesh, int first_index) {
  check_first_index(first_index);
  check_triangles(mesh);
  const Neighbors neighbors = neighbors_of(mesh);
  const auto first = static_cast<std::uint32_t>(first_index);
  sink.put(std::to_string(mesh.triangles.size()) + " 3\n");
  put_rows(sink, neighbors.size(), 4 * (kMaxIntChars + 1), [&](char* out, std::size_t t) {
    out = put_unsigned(out, static_cast<std::uint32_t>(t) + first);
    for (const TriangleId u : neighbors[t]) {
      *out++ = ' ';
      if (u == kInvalid) {
        *out++ = '-';
        *out++ = '1';
      } else {
        out = put_unsigned(out, u + first);
      }
    }
    *out++ = '\n';
    return out;
  });
}

}  // namespace

// -----------------------------------------------------------------------------------------------
// Public readers

NodeFile parse_node(std::string_view text, std::string_view source_name) {
  TextScanner scanner(text, source_name);
  if (!scanner.next_record()) {
    scanner.fail_at_end("the header '<#vertices> <dimension> <#attributes> <#boundary markers>'");
  }
  const VertexHeader header = read_vertex_header(scanner);
  NodeFile nodes;
  read_vertices(scanner, header, nodes);
  scanner.expect_text_end("the last vertex");
  return nodes;
}

NodeFile parse_point_list(std::string_view text, std::string_view source_name) {
  TextScanner scanner(text, source_name);
  NodeFile nodes;
  // At most one point per line: reserving for that many avoids regrowth on large lists.
  reserve_large(nodes.points,
                static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1);
  std::int64_t number = 0;
  while (scanner.next_record()) {
    if (number == kMaxCount) scanner.fail_at_record("too many points");
    ++number;
    const double x = scanner.read_real({"x coordinate", "point", number});
    const double y = scanner.read_real({"y coordinate", "point", number});
    scanner.expect_record_end({"line", "point", number},
                              "a point list holds one 'x y' pair per line; Triangle's format "
                              "needs the extension .node");
    nodes.points.push_back({x, y});
  }
  return nodes;
}

NodeFile read_node(const std::filesystem::path& path) {
  const detail::FileText text = detail::read_file(path);
  return parse_node(text.view(), source_of(path));
}

NodeFile read_points(const std::filesystem::path& path) {
  const auto extension = path.extension();
  if (extension == ".node") return read_node(path);
  if (extension == ".poly") return read_poly(path).nodes;
  const detail::FileText text = detail::read_file(path);
  return parse_point_list(text.view(), source_of(path));
}

PolyFile parse_poly(std::string_view text, std::string_view source_name,
                    const NodeFile* separate_nodes) {
  TextScanner scanner(text, source_name);
  if (!scanner.next_record()) {
    scanner.fail_at_end("the header '<#vertices> <dimension> <#attributes> <#boundary markers>'");
  }
  const VertexHeader header = read_vertex_header(scanner);
  PolyFile poly;
  VertexRange vertices;
  if (header.count > 0) {
    read_vertices(scanner, header, poly.nodes, &poly.lines.vertices);
    vertices.count = poly.nodes.points.size();
    vertices.first = poly.nodes.first_index;
  } else {
    poly.vertices_in_node_file = true;
    if (separate_nodes != nullptr) {
      vertices.count = separate_nodes->points.size();
      vertices.first = separate_nodes->first_index;
      vertices.when_empty = "the .node file lists no vertices";
    } else {
      vertices.when_empty = "the file lists no vertices, and no .node file was given";
    }
  }
  read_segments(scanner, vertices, poly);
  read_holes(scanner, poly);
  read_regions(scanner, poly);
  scanner.expect_text_end("the regions section");
  return poly;
}

PolyFile read_poly(const std::filesystem::path& path) {
  const detail::FileText text = detail::read_file(path);
  if (!lists_no_vertices(text.view())) return parse_poly(text.view(), source_of(path));
  std::filesystem::path node_path = path;
  node_path.replace_extension(".node");
  NodeFile nodes = read_node(node_path);
  PolyFile poly = parse_poly(text.view(), source_of(path), &nodes);
  poly.nodes = std::move(nodes);
  return poly;
}

EleFile parse_ele(std::string_view text, std::string_view source_name, std::size_t vertex_count,
                  int vertex_first_index) {
  TextScanner scanner(text, source_name);
  if (!scanner.next_record()) {
    scanner.fail_at_end("the header '<#triangles> <nodes per triangle> <#attributes>'");
  }
  EleFile ele;
  const std::int64_t count = scanner.read_integer_in({"number of triangles"}, 0, kMaxCount);
  if (!scanner.at_record_end()) {
    const std::int64_t nodes = scanner.read_integer({"number of nodes per triangle"});
    if (nodes != 3 && nodes != 6) {
      scanner.fail_at_last_field("expected 3 or 6 nodes per triangle, found " +
                                 std::to_string(nodes));
    }
    ele.nodes_per_triangle = static_cast<int>(nodes);
  }
  if (!scanner.at_record_end()) {
    ele.attribute_count =
        static_cast<int>(scanner.read_integer_in({"number of triangle attributes"}, 0, INT_MAX));
  }
  scanner.expect_record_end({"triangle header"});
  check_room(scanner, count, 1 + std::int64_t{ele.nodes_per_triangle} + ele.attribute_count,
             "triangles");
  const auto n = static_cast<std::size_t>(count);
  const auto attributes = static_cast<std::size_t>(ele.attribute_count);
  reserve_large(ele.triangles, n);
  if (ele.nodes_per_triangle == 6) reserve_large(ele.midpoints, n);
  reserve_large(ele.attributes, n * attributes);

  const VertexRange vertices{vertex_count, vertex_first_index, "the .node file lists no vertices"};
  static constexpr const char* kCorner[] = {"first corner", "second corner", "third corner"};
  static constexpr const char* kMidpoint[] = {"fourth node", "fifth node", "sixth node"};
  const std::string layout = "the header announces " + std::to_string(ele.nodes_per_triangle) +
                             " nodes and " + std::to_string(ele.attribute_count) +
                             (ele.attribute_count == 1 ? " attribute" : " attributes") +
                             " per triangle";
  std::int64_t first = 1;
  for (std::size_t i = 0; i < n; ++i) {
    const auto index = static_cast<std::int64_t>(i);
    if (!scanner.next_record()) fail_truncated(scanner, kTriangle, index, count);
    const std::int64_t number = read_item_number(scanner, kTriangle, index, first);
    std::array<VertexId, 3> corners{};
    for (std::size_t k = 0; k < 3; ++k) {
      corners[k] = read_vertex_reference(scanner, {kCorner[k], "triangle", number}, vertices);
    }
    if (corners[0] == corners[1] || corners[1] == corners[2] || corners[0] == corners[2]) {
      const auto shown = [&](std::size_t k) {
        return std::to_string(std::int64_t{corners[k]} + vertex_first_index);
      };
      scanner.fail_at_record("triangle " + std::to_string(number) +
                             " repeats a vertex: its corners are " + shown(0) + ", " + shown(1) +
                             " and " + shown(2));
    }
    ele.triangles.push_back(corners);
    if (ele.nodes_per_triangle == 6) {
      std::array<VertexId, 6> nodes{corners[0], corners[1], corners[2]};
      for (std::size_t k = 0; k < 3; ++k) {
        nodes[3 + k] = read_vertex_reference(scanner, {kMidpoint[k], "triangle", number}, vertices);
      }
      for (std::size_t j = 0; j < 6; ++j) {
        for (std::size_t k = std::max<std::size_t>(j + 1, 3); k < 6; ++k) {
          if (nodes[j] != nodes[k]) continue;
          scanner.fail_at_record("triangle " + std::to_string(number) + " repeats vertex " +
                                 std::to_string(std::int64_t{nodes[j]} + vertex_first_index) +
                                 " among its six nodes");
        }
      }
      ele.midpoints.push_back({nodes[3], nodes[4], nodes[5]});
    }
    for (std::size_t a = 0; a < attributes; ++a) {
      ele.attributes.push_back(scanner.read_real({"attribute", "triangle", number}));
    }
    scanner.expect_record_end({"line", "triangle", number}, layout);
  }
  ele.first_index = static_cast<int>(first);
  scanner.expect_text_end("the last triangle");
  return ele;
}

EleFile read_ele(const std::filesystem::path& path, std::size_t vertex_count,
                 int vertex_first_index) {
  const detail::FileText text = detail::read_file(path);
  return parse_ele(text.view(), source_of(path), vertex_count, vertex_first_index);
}

EdgeFile parse_edge(std::string_view text, std::string_view source_name, std::size_t vertex_count,
                    int vertex_first_index) {
  TextScanner scanner(text, source_name);
  if (!scanner.next_record()) scanner.fail_at_end("the header '<#edges> <#boundary markers>'");
  EdgeFile file;
  const std::int64_t count = scanner.read_integer_in({"number of edges"}, 0, kMaxCount);
  if (!scanner.at_record_end()) {
    file.has_markers = scanner.read_integer_in({"number of edge boundary markers"}, 0, 1) == 1;
  }
  scanner.expect_record_end({"edge header"});
  check_room(scanner, count, 3 + std::int64_t{file.has_markers}, "edges");
  const auto n = static_cast<std::size_t>(count);
  reserve_large(file.edges, n);
  if (file.has_markers) reserve_large(file.markers, n);
  const VertexRange vertices{vertex_count, vertex_first_index, "the .node file lists no vertices"};
  std::int64_t first = 1;
  for (std::size_t i = 0; i < n; ++i) {
    const auto index = static_cast<std::int64_t>(i);
    if (!scanner.next_record()) fail_truncated(scanner, kEdge, index, count);
    const std::int64_t number = read_item_number(scanner, kEdge, index, first);
    const VertexId a = read_vertex_reference(scanner, {"first endpoint", "edge", number}, vertices);
    const FieldName second{"second endpoint", "edge", number};
    const std::int64_t b_number = scanner.read_integer(second);
    if (b_number == -1) {
      scanner.fail_at_last_field("edge " + std::to_string(number) +
                                 " is a Voronoi ray (second endpoint -1), not an edge of a mesh");
    }
    const VertexId b = to_vertex_index(scanner, second, b_number, vertices);
    file.edges.push_back({a, b});
    if (file.has_markers) file.markers.push_back(read_marker(scanner, "edge", number));
    scanner.expect_record_end({"line", "edge", number},
                              file.has_markers ? "" : "the header announces no markers");
  }
  file.first_index = static_cast<int>(first);
  scanner.expect_text_end("the last edge");
  return file;
}

namespace {

// A 6-node .ele makes a second-order mesh when every segment is an edge of its triangles, which
// gives the segment its mid-side node; otherwise the mid-side nodes stay vertices in no triangle.
void add_midside_nodes(Mesh& mesh, const std::vector<std::array<VertexId, 3>>& triangles,
                       std::vector<std::array<VertexId, 3>> midpoints) {
  std::unordered_map<std::uint64_t, VertexId> midside_of;
  const auto key = [](VertexId a, VertexId b) {
    return a < b ? (std::uint64_t{a} << 32) | b : (std::uint64_t{b} << 32) | a;
  };
  for (const MeshSegment& s : mesh.segments) midside_of.emplace(key(s.a, s.b), kInvalid);
  for (std::size_t t = 0; t < triangles.size() && !midside_of.empty(); ++t) {
    for (std::size_t k = 0; k < 3; ++k) {
      const auto found = midside_of.find(key(triangles[t][(k + 1) % 3], triangles[t][(k + 2) % 3]));
      if (found != midside_of.end()) found->second = midpoints[t][k];
    }
  }
  for (const auto& [edge, midside] : midside_of) {
    if (midside == kInvalid) return;
  }
  for (MeshSegment& s : mesh.segments) s.midside = midside_of[key(s.a, s.b)];
  mesh.midside_nodes = std::move(midpoints);
}

}  // namespace

Mesh read_triangle_mesh(const std::filesystem::path& path) {
  std::filesystem::path base = path;
  const auto extension = path.extension();
  if (extension == ".node" || extension == ".ele" || extension == ".poly" || extension == ".edge" ||
      extension == ".neigh") {
    base.replace_extension();
  }
  NodeFile nodes = read_node(sibling(base, ".node"));
  const std::filesystem::path ele_path = sibling(base, ".ele");
  EleFile ele = read_ele(ele_path, nodes.points.size(), nodes.first_index);

  Mesh mesh;
  const std::filesystem::path poly_path = sibling(base, ".poly");
  const std::filesystem::path edge_path = sibling(base, ".edge");
  bool have_segments = false;
  if (std::filesystem::exists(poly_path)) {
    const detail::FileText text = detail::read_file(poly_path);
    const PolyFile poly = parse_poly(text.view(), source_of(poly_path), &nodes);
    if (poly.vertices_in_node_file || poly.nodes.points == nodes.points) {
      mesh.segments.reserve(poly.segments.size());
      for (const auto& segment : poly.segments) {
        mesh.segments.push_back({segment.a, segment.b, segment.marker});
      }
      have_segments = true;
    }
  }
  if (!have_segments && std::filesystem::exists(edge_path)) {
    const detail::FileText text = detail::read_file(edge_path);
    const EdgeFile edges =
        parse_edge(text.view(), source_of(edge_path), nodes.points.size(), nodes.first_index);
    for (std::size_t e = 0; e < edges.markers.size(); ++e) {
      if (edges.markers[e] != 0) {
        mesh.segments.push_back({edges.edges[e][0], edges.edges[e][1], edges.markers[e]});
      }
    }
  }

  // Triangle writes counter-clockwise triangles; other programs' files may not, and every
  // measure of the mesh assumes it. Swapping corners 1 and 2 swaps the edges opposite them.
  for (std::size_t t = 0; t < ele.triangles.size(); ++t) {
    auto& corners = ele.triangles[t];
    if (orient2d(nodes.points[corners[0]], nodes.points[corners[1]], nodes.points[corners[2]]) !=
        Sign::kNegative) {
      continue;
    }
    std::swap(corners[1], corners[2]);
    if (ele.nodes_per_triangle == 6) std::swap(ele.midpoints[t][1], ele.midpoints[t][2]);
  }
  mesh.neighbors = detail::compute_neighbors(ele.triangles, nodes.points.size(),
                                             numbered_from(source_of(ele_path), ele.first_index));
  if (ele.attribute_count > 0) {
    const auto stride = static_cast<std::size_t>(ele.attribute_count);
    bool integral = true;
    for (std::size_t t = 0; t < ele.triangles.size() && integral; ++t) {
      integral = is_integral_int(ele.attributes[t * stride]);
    }
    if (integral) {
      mesh.triangle_regions.reserve(ele.triangles.size());
      for (std::size_t t = 0; t < ele.triangles.size(); ++t) {
        mesh.triangle_regions.push_back(static_cast<int>(ele.attributes[t * stride]));
      }
    }
  }
  if (ele.nodes_per_triangle == 6) {
    add_midside_nodes(mesh, ele.triangles, std::move(ele.midpoints));
  }
  mesh.triangles = std::move(ele.triangles);
  mesh.points = std::move(nodes.points);
  mesh.attribute_count = nodes.attribute_count;
  mesh.point_attributes = std::move(nodes.attributes);
  mesh.point_markers = std::move(nodes.markers);
  return mesh;
}

// -----------------------------------------------------------------------------------------------
// Public writers

namespace {

template <typename Put>
std::string format_with(const Put& put_text, const Mesh& mesh, int first_index) {
  StringSink sink;
  put_text(sink, mesh, first_index);
  return sink.take();
}

template <typename Put>
void write_with(const Put& put_text, const std::filesystem::path& path, const Mesh& mesh,
                int first_index) {
  FileSink sink(path);
  put_text(sink, mesh, first_index);
  sink.commit();
}

}  // namespace

std::string format_node(const Mesh& mesh, int first_index) {
  return format_with(put_node, mesh, first_index);
}
std::string format_ele(const Mesh& mesh, int first_index) {
  return format_with(put_ele, mesh, first_index);
}
std::string format_poly(const Mesh& mesh, int first_index) {
  return format_with(put_poly, mesh, first_index);
}
std::string format_edge(const Mesh& mesh, int first_index) {
  return format_with(put_edge, mesh, first_index);
}
std::string format_neigh(const Mesh& mesh, int first_index) {
  return format_with(put_neigh, mesh, first_index);
}

void write_node(const std::filesystem::path& path, const Mesh& mesh, int first_index) {
  write_with(put_node, path, mesh, first_index);
}
void write_ele(const std::filesystem::path& path, const Mesh& mesh, int first_index) {
  write_with(put_ele, path, mesh, first_index);
}
void write_poly(const std::filesystem::path& path, const Mesh& mesh, int first_index) {
  write_with(put_poly, path, mesh, first_index);
}
void write_edge(const std::filesystem::path& path, const Mesh& mesh, int first_index) {
  write_with(put_edge, path, mesh, first_index);
}
void write_neigh(const std::filesystem::path& path, const Mesh& mesh, int first_index) {
  write_with(put_neigh, path, mesh, first_index);
}

}  // namespace planemesh::io
