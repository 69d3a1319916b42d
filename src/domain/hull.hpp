// Exact tests on small convex hulls and segments, built on orient2d only: the decisions the
// domain checks take about pieces of edges (are two pieces apart, does a piece hold a point, do
// two pieces leave a common point in separate directions).
#pragma once

#include <vector>

#include "planemesh/geometry.hpp"

namespace planemesh::detail {

// Counter-clockwise hull vertices without collinear points: 1 point, 2 (a segment) or more.
std::vector<Point> convex_hull(std::vector<Point> points);

BoundingBox box_of(const std::vector<Point>& points);
// Grows `box` to hold p, as box_of does point by point: the box of points met one at a time,
// without gathering them first.
void extend_box(BoundingBox& box, Point p);
bool boxes_overlap(const BoundingBox& a, const BoundingBox& b);  // closed boxes
bool box_contains(const BoundingBox& box, Point p);

// True when p lies in the closed convex polygon `hull` (as returned by convex_hull).
bool hull_contains(const std::vector<Point>& hull, Point p);

// True when the two closed convex polygons are proven disjoint: their boxes are apart or a line
// through an edge of one of them has the other strictly on its outer side.
bool hulls_separated(const std::vector<Point>& a, const std::vector<Point>& b);

// True when the two convex polygons are proven to be more than `gap` apart: their boxes are, or
// they are separated (hulls_separated) and the distance between them, computed in floating
// point, exceeds `gap`.
bool hulls_apart(const std::vector<Point>& a, const std::vector<Point>& b, double gap);

// True when p is proven to be more than `gap` away from the convex polygon `hull`.
bool point_apart(const std::vector<Point>& hull, Point p, double gap);

// `a` and `b` are point sets whose hulls contain `apex`. True when the cones from `apex` spanned
// by the two sets are each narrower than a half plane, meet only at `apex`, and are more than
// 1e-10 radians apart.
bool cones_disjoint(Point apex, const std::vector<Point>& a, const std::vector<Point>& b);

// The rays from `apex` through p and through q are less than 1e-10 radians apart: too close for
// computed points to tell them apart.
bool same_ray(Point apex, Point p, Point q);

// p lies on the closed segment ab but is neither a nor b.
bool in_segment_interior(Point a, Point b, Point p);

// The open segments ab and cd cross at a single point interior to both.
bool segments_cross(Point a, Point b, Point c, Point d);

}  // namespace planemesh::detail
