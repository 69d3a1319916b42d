// The native domain format: JSON, described with examples in docs/domain-format.md.
//
// The reader is strict: unknown keys, wrong types, vertex references that do not exist and knot
// vectors of the wrong length are Error(ErrorCode::kParse) whose message names the file and the
// JSON path ("domain.json: edges[12].control_points[3]: expected a point [x, y], got a string");
// syntax errors name the line and column instead ("domain.json:3:17: ..."). Whether the domain
// obeys the rules of a domain is not the reader's business: validate() reports that, and its
// edge, vertex and region ids are the positions in the JSON arrays.
//
// The writer produces the canonical form: vertices as [x, y] (or an object when they carry a
// weight other than 1 or a name), edges referring to vertices by index, arcs by their bulge, and
// numbers in the shortest form that reads back to the same double, so that a write/read round
// trip gives an equal Domain.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "planemesh/domain.hpp"

namespace planemesh::io {

// Parses the text of a domain file; `source_name` prefixes messages.
Domain parse_domain_json(std::string_view text, std::string_view source_name);

// Reads a domain file. Throws Error(kParse) when it cannot be opened or read.
Domain read_domain_json(const std::filesystem::path& path);

// The canonical JSON text of a domain. Throws Error(kInvalidInput) for numbers JSON cannot hold
// (NaN, infinities).
std::string format_domain_json(const Domain& domain);

// Writes format_domain_json(domain) to `path` atomically. Throws Error(kIo) on failure.
void write_domain_json(const std::filesystem::path& path, const Domain& domain);

}  // namespace planemesh::io
