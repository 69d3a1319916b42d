// Triangle's .poly and .node files as domains.
//
// The parsing is triangle_format's; this file only maps the parsed records onto the domain
// model: vertices in file order (so the file's numbering, shifted to 0, is the vertex id),
// segments as kUnspecified straight edges, hole points as hole regions, region lines as regions.
// What the model cannot hold (vertex markers and attributes) is returned beside the domain rather
// than dropped.
#include "planemesh/io/domain_readers.hpp"

namespace planemesh::io {

namespace {

PolyDomain vertices_from(const NodeFile& nodes) {
  PolyDomain result;
  result.first_index = nodes.first_index;
  result.domain.vertices.reserve(nodes.points.size());
  for (const Point& point : nodes.points) result.domain.add_vertex(point);
  result.has_vertex_markers = nodes.has_markers;
  result.vertex_markers = nodes.markers;
  result.vertex_attribute_count = nodes.attribute_count;
  result.vertex_attributes = nodes.attributes;
  return result;
}

}  // namespace

PolyDomain domain_from_node(const NodeFile& nodes) {
  return vertices_from(nodes);
}

PolyDomain domain_from_poly(const PolyFile& poly) {
  PolyDomain result = vertices_from(poly.nodes);
  Domain& domain = result.domain;
  domain.edges.reserve(poly.segments.size());
  for (const PolyFile::Segment& segment : poly.segments) {
    const EdgeId edge =
        domain.add_edge(segment.a, segment.b, StraightShape{}, FilledSide::kUnspecified);
    if (poly.has_segment_markers) domain.edges[edge].marker = segment.marker;
  }
  domain.regions.reserve(poly.holes.size() + poly.regions.size());
  for (const Point& hole : poly.holes) {
    Region region;
    region.seed = hole;
    region.hole = true;
    domain.regions.push_back(region);
  }
  for (const PolyFile::Region& line : poly.regions) {
    Region region;
    region.seed = line.point;
    region.attribute = line.attribute;
    if (line.has_max_area) region.max_area = line.max_area;
    domain.regions.push_back(region);
  }
  domain.source.vertex_lines = poly.lines.vertices;
  domain.source.edge_lines = poly.lines.segments;
  domain.source.region_lines = poly.lines.holes;
  domain.source.region_lines.insert(domain.source.region_lines.end(), poly.lines.regions.begin(),
                                    poly.lines.regions.end());
  return result;
}

PolyDomain read_poly_domain(const std::filesystem::path& path) {
  PolyDomain result = domain_from_poly(read_poly(path));
  result.domain.source.file = path.string();
  return result;
}

PolyDomain read_node_domain(const std::filesystem::path& path) {
  return domain_from_node(read_node(path));
}

}  // namespace planemesh::io
