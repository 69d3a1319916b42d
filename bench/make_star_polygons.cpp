// Star-shaped polygons with many small input angles and a circular hole (bench/star_polygons.hpp),
// written as Triangle .poly files for the small-angle benchmark.
//
//   make_star_polygons [--stats] FIRST_SEED COUNT DIR
//
// writes DIR/star-SEED.poly for the COUNT seeds from FIRST_SEED on; with --stats, prints one line
// per polygon: seed, vertices of the outer boundary and of the hole, and how many outer vertices
// have an angle below 30, 10 and 5 degrees, and the smallest.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "star_polygons.hpp"

int main(int argc, char** argv) {
  int arg = 1;
  bool stats = false;
  if (arg < argc && std::string_view(argv[arg]) == "--stats") {
    stats = true;
    ++arg;
  }
  if (argc - arg != 3) {
    std::fprintf(stderr, "usage: make_star_polygons [--stats] FIRST_SEED COUNT DIR\n");
    return 2;
  }
  const std::uint64_t first = std::strtoull(argv[arg], nullptr, 10);
  const std::uint64_t count = std::strtoull(argv[arg + 1], nullptr, 10);
  const std::filesystem::path dir = argv[arg + 2];
  std::filesystem::create_directories(dir);
  for (std::uint64_t seed = first; seed < first + count; ++seed) {
    const auto polygon = planemesh::bench::star_polygon(seed);
    const auto path = dir / ("star-" + std::to_string(seed) + ".poly");
    std::ofstream out(path);
    out << planemesh::bench::star_poly_text(polygon);
    if (!out) {
      std::fprintf(stderr, "make_star_polygons: cannot write %s\n", path.c_str());
      return 1;
    }
    if (stats) {
      int below30 = 0, below10 = 0, below5 = 0;
      double smallest = 360.0;
      for (const double a : planemesh::bench::star_angles(polygon)) {
        below30 += a < 30.0;
        below10 += a < 10.0;
        below5 += a < 5.0;
        smallest = std::min(smallest, a);
      }
      std::printf("%llu %zu %zu %d %d %d %.3f\n", static_cast<unsigned long long>(seed),
                  polygon.outer.size(), polygon.hole.size(), below30, below10, below5, smallest);
    }
  }
  return 0;
}
