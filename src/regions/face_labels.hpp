// Sub-domain labels of the triangles of a constrained triangulation, shared by the refinement
// (which refines only filled sub-domains) and the removal of obsolete triangles.
#pragma once

#include <vector>

#include "planemesh/domain.hpp"
#include "planemesh/recover.hpp"

namespace planemesh {

inline constexpr int kUnlabelled = -1;
// Every empty face floods as one label: edges between two empty faces need not be constrained
// (the discretisation leaves them out), and what lies in any of them is deleted alike.
inline constexpr int kEmptyFace = -2;

// Per triangle id: the filled face it lies in, kEmptyFace, or kUnlabelled (dead or unreached).
// Labels come from the sides of every segment and spread across unconstrained edges. Throws
// Error(kInternal) if two faces meet without a constrained edge between them.
[[nodiscard]] std::vector<int> flood_face_labels(const Triangulation& mesh,
                                                 const std::vector<ConstraintSegment>& segments,
                                                 const Subdivision& faces);

}  // namespace planemesh
