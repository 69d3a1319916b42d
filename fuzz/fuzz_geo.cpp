// The Gmsh .geo interpreter on arbitrary bytes, then validate() on the domain it builds.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "planemesh/domain.hpp"
#include "planemesh/error.hpp"
#include "planemesh/io/domain_readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const planemesh::io::GeoDomain geo = planemesh::io::parse_geo(text, "fuzz.geo");
    (void)planemesh::validate(geo.domain);
  } catch (const planemesh::Error& error) {
    // kInternal is a failed invariant, a bug whatever the input: it escapes like a crash.
    if (error.code() == planemesh::ErrorCode::kInternal) throw;
    // The expected answer to a malformed or unsupported script.
  }
  return 0;
}
