// The .ele and .edge readers on arbitrary bytes. They check vertex references against a vertex
// list they do not see, so the first byte describes one: bit 0 its first index (0 or 1), the
// other bits its size (0 to 127). The rest is the file, given to both readers.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "planemesh/error.hpp"
#include "planemesh/io/triangle_format.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const int first_index = data[0] & 1;
  const std::size_t vertex_count = data[0] >> 1;
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    (void)planemesh::io::parse_ele(text, "fuzz.ele", vertex_count, first_index);
  } catch (const planemesh::Error& error) {
    // kInternal is a failed invariant, a bug whatever the input: it escapes like a crash.
    if (error.code() == planemesh::ErrorCode::kInternal) throw;
    // The expected answer to a malformed file.
  }
  try {
    (void)planemesh::io::parse_edge(text, "fuzz.edge", vertex_count, first_index);
  } catch (const planemesh::Error& error) {
    if (error.code() == planemesh::ErrorCode::kInternal) throw;
  }
  return 0;
}
