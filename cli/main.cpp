// planemesh: the command-line front end of the library.
//
// Exit codes: 0 success; 1 the input cannot be meshed (unreadable file, invalid domain or points,
// a built-in limit reached); 2 a mistake in the command line; 3 an output file could not be
// written; 4 an internal error (a bug: please report it with the input); 5 a limit of the run was
// reached (--time-limit, --max-nodes, or the machine's memory), nothing written.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "commands.hpp"
#include "outputs.hpp"
#include "planemesh/error.hpp"
#include "report.hpp"

namespace {

constexpr const char* kUsage =
    "usage: planemesh COMMAND [options]\n"
    "\n"
    "Triangular finite-element meshes of planar domains.\n"
    "\n"
    "commands:\n"
    "  mesh DOMAIN -o OUT          mesh a domain (.json, .poly, .geo)\n"
    "  triangulate POINTS -o OUT   Delaunay triangulation of a point set\n"
    "  stats MESH                  quality report of a mesh (.msh, .node/.ele)\n"
    "  convert IN OUT              write a mesh in another format (.msh, .vtu, .node/.ele, ...)\n"
    "  renumber IN OUT             renumber the nodes of a mesh for a small matrix band\n"
    "\n"
    "Run 'planemesh COMMAND --help' for the options of a command.\n"
    "Exit codes: 0 success, 1 input cannot be meshed, 2 command-line mistake, 3 output not\n"
    "written, 4 internal error, 5 --time-limit, --max-nodes or the machine's memory reached.\n";

int exit_code_of(planemesh::ErrorCode code) {
  switch (code) {
    case planemesh::ErrorCode::kIo:
      return 3;
    case planemesh::ErrorCode::kInternal:
      return 4;
    case planemesh::ErrorCode::kResourceLimit:
      return 5;
    default:
      return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace planemesh;
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::fputs(kUsage, args.empty() ? stderr : stdout);
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "--version") {
    std::puts("planemesh 0.1.0");
    return 0;
  }
  const std::string command = args[0];
  args.erase(args.begin());
  try {
    struct Command {
      const char* name;
      int (*run)(cli::Arguments&);
      const char* help;
      bool writes_meshes;
    };
    static const Command kCommands[] = {
        {"mesh", cli::run_mesh, cli::kMeshHelp, true},
        {"triangulate", cli::run_triangulate, cli::kTriangulateHelp, true},
        {"stats", cli::run_stats, cli::kStatsHelp, false},
        {"convert", cli::run_convert, cli::kConvertHelp, true},
        {"renumber", cli::run_renumber, cli::kRenumberHelp, true},
    };
    cli::Arguments arguments(args);
    for (const Command& c : kCommands) {
      if (command != c.name) continue;
      if (arguments.flag("--help") || arguments.flag("-h")) {
        std::fputs(c.help, stdout);
        return 0;
      }
      if (c.writes_meshes) cli::take_output_options(arguments);
      return c.run(arguments);
    }
    throw cli::UsageError("unknown command '" + command + "'");
  } catch (const cli::UsageError& e) {
    cli::print_error(e.what());
    std::fputs("run 'planemesh --help' for usage\n", stderr);
    return 2;
  } catch (const Error& e) {
    cli::print_error(e.what());
    return exit_code_of(e.code());
  } catch (const std::bad_alloc&) {
    cli::print_error("out of memory");
    return 1;
  } catch (const std::exception& e) {
    cli::print_error(std::string("internal error: ") + e.what());
    return 4;
  }
}
