// Mesh files named on the command line: the extension picks the writer or the reader.
#pragma once

#include <string>
#include <vector>

#include "arguments.hpp"
#include "planemesh/io/gmsh_format.hpp"
#include "planemesh/io/output_files.hpp"
#include "planemesh/mesh.hpp"
#include "planemesh/pipeline.hpp"
#include "report.hpp"

namespace planemesh::cli {

// Takes the writer settings off the command line: --msh-version 4.1|2.2 (default 4.1),
// --msh-binary, --svg-colour region|quality (default region) and --svg-window
// XMIN,YMIN,XMAX,YMAX (default: the whole mesh). main() calls it for every command
// that writes meshes before the command parses its own options, so that each command's parser needs
// no line for them; queue_outputs then applies them for the rest of the run.
void take_output_options(Arguments& args);

// Fails with a UsageError naming the file when an extension has no writer.
void check_output_names(const std::vector<std::string>& outputs);

// Formats `mesh` for each output and queues it: NAME.node or NAME.ele gives both NAME.node and
// NAME.ele (Triangle's pair), NAME.poly the mesh's vertices and segments, NAME.svg a picture,
// NAME.msh a Gmsh mesh, NAME.vtu a VTK grid with quality fields, NAME.json the statistics.
void queue_outputs(io::OutputFiles& files, const std::vector<std::string>& outputs,
                   const Mesh& mesh, int first_index);
// The same for a generated mesh: NAME.json also reports the time per stage and the refinement.
void queue_outputs(io::OutputFiles& files, const std::vector<std::string>& outputs,
                   const MeshResult& result, int first_index);

// Writes `mesh` to every output (as queue_outputs does, all or none) and reports each file.
void write_outputs(const std::vector<std::string>& outputs, const Mesh& mesh, int first_index,
                   const Reporter& report);

// Reads a mesh: a Gmsh .msh file, or a Triangle .node/.ele pair named by either file or by
// their common NAME (as in "box.1"). Any other name is a UsageError.
Mesh read_mesh_file(const std::string& name);

}  // namespace planemesh::cli
