// The JSON domain reader on arbitrary bytes. A domain it accepts must come back equal from a
// write/read round trip (domain_json.hpp promises it) and must not break validate(), which is
// the next thing every caller does with it.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

#include "planemesh/domain.hpp"
#include "planemesh/error.hpp"
#include "planemesh/io/domain_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  planemesh::Domain domain;
  try {
    domain = planemesh::io::parse_domain_json(text, "fuzz.json");
  } catch (const planemesh::Error& error) {
    // kInternal is a failed invariant, a bug whatever the input: it escapes like a crash.
    if (error.code() == planemesh::ErrorCode::kInternal) throw;
    // The expected answer to a malformed file.
    return 0;
  }
  std::string written;
  try {
    written = planemesh::io::format_domain_json(domain);
  } catch (const planemesh::Error& error) {
    if (error.code() == planemesh::ErrorCode::kInternal) throw;
    // Numbers that overflow to infinity are read (validate() reports them) but cannot be
    // written back; the round trip does not apply.
    (void)planemesh::validate(domain);
    return 0;
  }
  if (!(planemesh::io::parse_domain_json(written, "again.json") == domain)) {
    std::fprintf(stderr,
                 "format_domain_json/parse_domain_json round trip changed the domain:\n%s\n",
                 written.c_str());
    __builtin_trap();
  }
  (void)planemesh::validate(domain);
  return 0;
}
