// The .poly reader on arbitrary bytes, alone and with a separate vertex list (the case of a
// .poly that lists 0 vertices), then the mapping of what it accepts onto a domain and the
// domain's validation.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "planemesh/domain.hpp"
#include "planemesh/error.hpp"
#include "planemesh/io/domain_readers.hpp"
#include "planemesh/io/triangle_format.hpp"

namespace {

planemesh::io::NodeFile separate_nodes() {
  planemesh::io::NodeFile nodes;
  nodes.points = {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 1}, {3, 1}, {3, 3}, {1, 3}};
  nodes.first_index = 1;
  return nodes;
}

void parse_and_map(std::string_view text, const planemesh::io::NodeFile* nodes) {
  try {
    const planemesh::io::PolyFile poly = planemesh::io::parse_poly(text, "fuzz.poly", nodes);
    const planemesh::io::PolyDomain mapped = planemesh::io::domain_from_poly(poly);
    (void)planemesh::validate(mapped.domain);
  } catch (const planemesh::Error& error) {
    // kInternal is a failed invariant, a bug whatever the input: it escapes like a crash.
    if (error.code() == planemesh::ErrorCode::kInternal) throw;
    // The expected answer to a malformed file.
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const planemesh::io::NodeFile nodes = separate_nodes();
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  parse_and_map(text, nullptr);
  parse_and_map(text, &nodes);
  return 0;
}
