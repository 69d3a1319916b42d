// CPU seconds of the domain stage (repair and validation) on polygons of many vertices, against
// the stages that follow it when the polygon is meshed without refinement.
//
//   bench_domain [--runs R] [--domain-only] [--shape circle|star|comb] [--poly FILE] COUNT...
//
// The polygon has COUNT vertices: on the unit circle (circle), alternately on the unit circle and
// on a circle of radius 0.01 (star), or at the tips and roots of unit-long teeth (comb). The edges
// of a star or a comb lie close together over their whole length, so no grid cell separates them.
// Each figure is the median of R runs (default 3); the runs of the counts alternate, and only the
// first run of each starts from a fresh heap, as the command-line tool always does (`planemesh mesh
// POLY --refine none --verbose` gives those figures). --domain-only times repair and validation
// only. --poly writes the polygon of the last count as a Triangle .poly file instead.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <map>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include "planemesh/pipeline.hpp"
#include "planemesh/repair.hpp"

namespace {

using planemesh::Domain;
using planemesh::Point;
using planemesh::VertexId;

double cpu_seconds() {
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

enum class Shape { kCircle, kStar, kComb };

Point polygon_point(Shape shape, std::size_t i, std::size_t count) {
  const double a = 2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(count);
  switch (shape) {
    case Shape::kCircle:
      return {std::cos(a), std::sin(a)};
    case Shape::kStar: {
      const double r = i % 2 == 0 ? 1.0 : 0.01;
      return {r * std::cos(a), r * std::sin(a)};
    }
    case Shape::kComb: {
      // Teeth pointing down, from left to right, then the back of the comb: walked backwards
      // from its end, so that the boundary runs counter-clockwise.
      const std::size_t teeth = std::max<std::size_t>(1, (count - 2) / 4);
      i = count - 1 - i;
      if (i >= 4 * teeth) return i == 4 * teeth ? Point{0.0, 1.0} : Point{1.0, 1.0};
      const double w = 1.0 / static_cast<double>(2 * teeth);
      const std::size_t tooth = teeth - 1 - i / 4;
      const double left = 2.0 * w * static_cast<double>(tooth);
      switch (i % 4) {
        case 0:
          return {left + w, 0.0};
        case 1:
          return {left + w, -1.0};
        case 2:
          return {left, -1.0};
        default:
          return {left, 0.0};
      }
    }
  }
  return {};
}

std::size_t vertex_count(Shape shape, std::size_t count) {
  return shape == Shape::kComb ? 4 * std::max<std::size_t>(1, (count - 2) / 4) + 2 : count;
}

Domain polygon(Shape shape, std::size_t requested) {
  const std::size_t count = vertex_count(shape, requested);
  Domain domain;
  std::vector<VertexId> loop;
  loop.reserve(count);
  for (std::size_t i = 0; i < count; ++i)
    loop.push_back(domain.add_vertex(polygon_point(shape, i, count)));
  for (std::size_t i = 0; i < count; ++i) domain.add_edge(loop[i], loop[(i + 1) % count]);
  return domain;
}

bool write_poly(const char* file, Shape shape, std::size_t requested) {
  const std::size_t count = vertex_count(shape, requested);
  std::FILE* out = std::fopen(file, "w");
  if (out == nullptr) return false;
  std::fprintf(out, "%zu 2 0 0\n", count);
  for (std::size_t i = 0; i < count; ++i) {
    const Point p = polygon_point(shape, i, count);
    std::fprintf(out, "%zu %.17g %.17g\n", i, p.x, p.y);
  }
  std::fprintf(out, "%zu 0\n", count);
  for (std::size_t i = 0; i < count; ++i) std::fprintf(out, "%zu %zu %zu\n", i, i, (i + 1) % count);
  std::fprintf(out, "0\n");
  return std::fclose(out) == 0;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

struct Figures {
  std::vector<double> repair;
  std::vector<double> validate;
  std::map<std::string, std::vector<double>> stages;
  std::vector<std::string> stage_order;
};

// The pipeline runs first: repair and validation free memory that a later run takes back without
// the page faults of a fresh process, which at a million vertices cost a good part of the stage.
void run_once(const Domain& domain, bool domain_only, Figures& figures) {
  if (!domain_only) {
    planemesh::MeshOptions options;
    options.refine.mode = planemesh::RefineMode::kNone;
    const planemesh::MeshResult result = planemesh::generate(domain, options);
    for (const planemesh::StageReport& stage : result.stages) {
      auto& values = figures.stages[stage.stage];
      if (values.empty()) figures.stage_order.push_back(stage.stage);
      values.push_back(stage.cpu_seconds);
    }
  }
  double start = cpu_seconds();
  const planemesh::RepairResult repaired = planemesh::repair_domain(domain);
  figures.repair.push_back(cpu_seconds() - start);
  start = cpu_seconds();
  const planemesh::DomainReport report = planemesh::validate(repaired.domain);
  figures.validate.push_back(cpu_seconds() - start);
  if (!report.ok()) std::fprintf(stderr, "bench_domain: the polygon is not valid\n");
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 3;
  const char* poly = nullptr;
  bool domain_only = false;
  Shape shape = Shape::kCircle;
  const char* shape_name = "circle";
  std::vector<std::size_t> counts;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--runs" && i + 1 < argc) {
      runs = std::max(1, std::atoi(argv[++i]));
    } else if (arg == "--domain-only") {
      domain_only = true;
    } else if (arg == "--shape" && i + 1 < argc) {
      shape_name = argv[++i];
      const std::string_view name = shape_name;
      if (name == "circle") {
        shape = Shape::kCircle;
      } else if (name == "star") {
        shape = Shape::kStar;
      } else if (name == "comb") {
        shape = Shape::kComb;
      } else {
        counts.clear();
        break;
      }
    } else if (arg == "--poly" && i + 1 < argc) {
      poly = argv[++i];
    } else {
      counts.push_back(static_cast<std::size_t>(std::strtoull(argv[i], nullptr, 10)));
    }
  }
  if (counts.empty() ||
      std::any_of(counts.begin(), counts.end(), [](std::size_t n) { return n < 6; })) {
    std::fprintf(stderr,
                 "usage: bench_domain [--runs R] [--domain-only] [--shape circle|star|comb] "
                 "[--poly FILE] COUNT...\n");
    return 2;
  }
  if (poly != nullptr) return write_poly(poly, shape, counts.back()) ? 0 : 1;
  std::vector<Domain> domains;
  for (const std::size_t n : counts) domains.push_back(polygon(shape, n));
  std::vector<Figures> figures(counts.size());
  for (int run = 0; run < runs; ++run) {
    for (std::size_t k = 0; k < counts.size(); ++k) run_once(domains[k], domain_only, figures[k]);
  }
  std::printf("%s, CPU seconds, medians of %d runs\n", shape_name, runs);
  for (std::size_t k = 0; k < counts.size(); ++k) {
    const Figures& f = figures[k];
    std::printf("%9zu  repair %7.3f  validate %7.3f", domains[k].vertices.size(), median(f.repair),
                median(f.validate));
    for (const std::string& stage : f.stage_order)
      std::printf("  | %s %7.3f", stage.c_str(), median(f.stages.at(stage)));
    std::printf("\n");
  }
  return 0;
}
