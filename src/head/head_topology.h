// The canonical mesh made ready to move: its mouth opened, and its still forehead edge found.
#pragma once

#include <array>
#include <vector>

#include "head/canonical_face.h"

namespace vox::head {

struct HeadTopology {
  // The canonical triangles less the 18 that close the mouth across the inner lips
  // (InnerLipRing): without them the upper and lower lips are separate sheets, so a smooth
  // deformation can part them, and the ring is the rim of a hole a cavity fills (head_fit.h).
  std::vector<std::array<int, 3>> triangles;
  // The mesh outline's vertices above the temples (above iBUG contour points 0 and 16, the
  // highest the landmarks reach): the forehead's edge, which stays still while the face
  // speaks, so motion fades out over the forehead instead of dragging it.
  std::vector<int> still;
};

// Throws vox::Error when `mesh` is not the canonical mesh (the lip ring is not closed by exactly
// ring - 2 triangles).
HeadTopology OpenMouth(const FaceMesh& mesh);

}  // namespace vox::head
