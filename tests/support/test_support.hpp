// Shared helpers of the test suite: point generators, an independent convex hull, invariant
// assertions, and the location of the shared corpus and mesh checker beside the checkout.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "planemesh/check.hpp"
#include "planemesh/domain.hpp"
#include "planemesh/geometry.hpp"
#include "planemesh/triangulation.hpp"

namespace planemesh::testing {

// Whether this build runs under AddressSanitizer: its shadow memory counts in the resident set
// and it runs several times slower, so tests of memory and time adapt to it.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kAddressSanitizer = true;
#else
inline constexpr bool kAddressSanitizer = false;
#endif
#else
inline constexpr bool kAddressSanitizer = false;
#endif

std::vector<Point> random_points(std::size_t count, std::uint64_t seed, double low = 0.0,
                                 double high = 1.0);
std::vector<Point> grid_points(int columns, int rows, double spacing = 1.0, Point origin = {});
// Points on a circle, rounded to doubles (so only nearly cocircular).
std::vector<Point> circle_points(std::size_t count, double radius = 1.0, Point centre = {});
// The outline of a comb, counter-clockwise: `teeth` teeth 1 long and 1/(2 teeth) wide hang from
// a bar over y in [0, 1]. Tooth k has points 4k (its foot on the left) to 4k + 2, so as a loop
// its right side is edge 4k + 1 and, for k > 0, its left side edge 4k - 1. Its long edges run
// close together over their whole length, so no grid cell separates them.
std::vector<Point> comb_points(int teeth);
// That outline as a domain: vertex i at point i, edge i from vertex i to the next.
Domain comb_domain(int teeth);

// The convex hull vertices in counter-clockwise order, collinear boundary points included,
// computed by Andrew's monotone chain with the exact orient2d. Independent of the library's
// triangulation code.
std::vector<Point> convex_hull_with_collinear(std::vector<Point> points);

// The triangles of the live mesh, each rotated so its smallest vertex id comes first, sorted.
std::set<std::array<VertexId, 3>> canonical_triangles(const Triangulation& mesh);

// Boundary edges (half-edges without twin) as ordered (origin, destination) point pairs.
std::vector<std::pair<Point, Point>> boundary_edges(const Triangulation& mesh);

// Asserts the checkers find nothing, printing what they find otherwise.
void expect_valid(const Triangulation& mesh, DelaunayCheck delaunay);

// Asserts the boundary of the mesh is exactly the convex hull of the used vertices, that the
// triangle count obeys Euler's formula for a triangulated disk (T = 2V - 2 - H), and that the
// triangle areas add up to the hull area.
void expect_convex_hull_boundary(const Triangulation& mesh, const std::vector<Point>& points);

// The folder ../shared beside the checkout (corpus, mesh checker), if present.
std::optional<std::filesystem::path> shared_dir();
std::filesystem::path source_dir();
std::filesystem::path cli_path();

// The whole content of a file, bytes as they are (empty when it cannot be read).
std::string read_file(const std::filesystem::path& path);

// CPU seconds the calling thread has used: the time bounds of the tests are measured with it, as
// the wall clock counts the time a loaded machine gives to other processes.
double thread_cpu_seconds();

// A Python interpreter that imports `module`: python3 on the PATH, else the system's own
// /usr/bin/python3 (a python3 installed elsewhere earlier on the PATH does not see Debian's
// python3-* packages). Empty when neither does.
std::optional<std::string> python_with_module(const std::string& module);

// A fresh empty folder under the system temporary directory for one test's files.
std::filesystem::path scratch_dir(const std::string& name);

// Runs a shell command; returns its exit status and captures stdout and stderr.
struct CommandResult {
  int status = -1;
  std::string out;
  std::string err;
};
CommandResult run_command(const std::string& command);

}  // namespace planemesh::testing
