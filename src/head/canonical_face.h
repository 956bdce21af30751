// MediaPipe's canonical face mesh (assets/mediapipe-canonical-face/, Apache-2.0, credited
// there), embedded in the library: the generic face the 3D head is fitted from (head_fit.h).
//
// Conventions: vertices are MediaPipe Face Mesh's landmark indices, 0-based; canonical units
// are centimetre-like, x to the face's left (the image's right in a frontal view), y up, z toward
// the viewer. Triangles list vertex indices counter-clockwise seen from the front.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace vox::head {

struct FaceMesh {
  Eigen::MatrixX3d vertices;                  // V x 3
  std::vector<std::array<int, 3>> triangles;  // 0-based vertex indices
  int size() const { return static_cast<int>(vertices.rows()); }
};

// The embedded mesh (468 vertices, 898 triangles), parsed once.
const FaceMesh& CanonicalFace();

// The `v` and `f` records of a Wavefront OBJ (`f` with 3 corners, `a`, `a/t` or `a/t/n`; other
// records ignored). Throws vox::Error naming `source` and the line on a malformed record, a
// vertex index out of range, or a file with no triangles.
FaceMesh ParseObj(std::string_view text, const std::string& source);

}  // namespace vox::head
