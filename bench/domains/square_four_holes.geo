// The refinement benchmark's domain (square_four_holes.json) for Gmsh's built-in kernel: the
// square [0, 10]^2 with four circular holes of radius 1.5 centred at (2.5, 2.5), (7.5, 2.5),
// (2.5, 7.5) and (7.5, 7.5). Gmsh's arcs must be shorter than a half circle, so each hole is
// four quarter circles. The mesh size h is the same everywhere; set it with `-setnumber h H`.
DefineConstant[ h = 0.1 ];
r = 1.5;

Point(1) = {0, 0, 0, h};
Point(2) = {10, 0, 0, h};
Point(3) = {10, 10, 0, h};
Point(4) = {0, 10, 0, h};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};

centres[] = {2.5, 2.5, 7.5, 2.5, 2.5, 7.5, 7.5, 7.5};
For i In {0 : 3}
  cx = centres[2 * i];
  cy = centres[2 * i + 1];
  c = newp; Point(c) = {cx, cy, 0, h};
  e = newp; Point(e) = {cx + r, cy, 0, h};
  n = newp; Point(n) = {cx, cy + r, 0, h};
  w = newp; Point(w) = {cx - r, cy, 0, h};
  s = newp; Point(s) = {cx, cy - r, 0, h};
  a1 = newc; Circle(a1) = {e, c, n};
  a2 = newc; Circle(a2) = {n, c, w};
  a3 = newc; Circle(a3) = {w, c, s};
  a4 = newc; Circle(a4) = {s, c, e};
  loops[i] = newll; Curve Loop(loops[i]) = {a1, a2, a3, a4};
EndFor

Plane Surface(1) = {1, loops[]};
