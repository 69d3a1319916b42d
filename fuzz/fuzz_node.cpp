// The .node reader and the plain point-list reader on arbitrary bytes. A parse that succeeds
// must survive a write/read round trip bit for bit, as triangle_format.hpp promises.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string_view>

#include "planemesh/error.hpp"
#include "planemesh/io/triangle_format.hpp"
#include "planemesh/mesh.hpp"

namespace {

using planemesh::io::NodeFile;

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

void check_round_trip(const NodeFile& parsed) {
  planemesh::Mesh mesh;
  mesh.points = parsed.points;
  mesh.attribute_count = parsed.attribute_count;
  mesh.point_attributes = parsed.attributes;
  mesh.point_markers = parsed.markers;
  const NodeFile again =
      planemesh::io::parse_node(planemesh::io::format_node(mesh, parsed.first_index), "again.node");
  bool same = again.points.size() == parsed.points.size() &&
              again.attributes.size() == parsed.attributes.size() &&
              again.markers == parsed.markers && again.first_index == parsed.first_index;
  for (std::size_t i = 0; same && i < parsed.points.size(); ++i) {
    same = same_bits(again.points[i].x, parsed.points[i].x) &&
           same_bits(again.points[i].y, parsed.points[i].y);
  }
  for (std::size_t i = 0; same && i < parsed.attributes.size(); ++i) {
    same = same_bits(again.attributes[i], parsed.attributes[i]);
  }
  if (!same) {
    std::fprintf(stderr, "format_node/parse_node round trip changed the file's data\n");
    __builtin_trap();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    check_round_trip(planemesh::io::parse_node(text, "fuzz.node"));
  } catch (const planemesh::Error& error) {
    // kInternal is a failed invariant, a bug whatever the input: it escapes like a crash.
    if (error.code() == planemesh::ErrorCode::kInternal) throw;
    // The expected answer to a malformed file.
  }
  try {
    check_round_trip(planemesh::io::parse_point_list(text, "fuzz.txt"));
  } catch (const planemesh::Error& error) {
    if (error.code() == planemesh::ErrorCode::kInternal) throw;
  }
  return 0;
}
