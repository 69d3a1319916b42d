// The invariants a writer relies on, checked before it formats anything: a mesh built by hand
// or by another program can break them, and a writer must then refuse it rather than read out of
// bounds or write a file no reader accepts.
#pragma once

#include "planemesh/mesh.hpp"

namespace planemesh::io::detail {

// Throws Error(kInvalidInput, "cannot write the mesh: ...") naming the first item at fault:
// non-finite coordinates, triangles or segments that refer to missing vertices, per-vertex or
// per-triangle arrays (markers, regions) of the wrong size.
void check_mesh(const Mesh& mesh);

}  // namespace planemesh::io::detail
