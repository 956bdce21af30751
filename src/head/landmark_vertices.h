// The correspondence between the 68 iBUG landmark points (face/ibug68_names.h, the points the
// dlib and OpenFace front ends give and voxface models store) and MediaPipe's canonical face
// vertices (canonical_face.h): the one table of it in voxface (docs/head3d.md prints it).
//
// Each iBUG point is paired with the canonical vertex at the same place on the face, chosen by
// its anatomical definition (eye and mouth corners, lid and lip mid-points, nose tip and base,
// brow arcs, the jaw contour on the mesh's outline) and checked on the mesh itself:
// tests/head/landmark_vertices_test.cpp verifies the left/right and up/down order of every
// group, that pairs mirror each other, and that a similarity fit of these vertices to dlib's
// points on the default model's reference frame leaves under a tenth of the eye distance
// (tests/head/head_fit_test.cpp; 8 % measured, most of it the jaw's silhouette).
// The 26-point template's names are iBUG names too, so older models map through the same table.
#pragma once

#include <array>
#include <span>
#include <string>
#include <vector>

namespace vox::head {

// Canonical vertex of iBUG point i (0-67), in iBUG order.
std::span<const int> Ibug68Vertices();

// The mouth opening's rim in the canonical mesh: the 20 inner-lip vertices in order round the
// mouth (from the image-left corner along the upper lip to the image-right corner and back along
// the lower lip). The canonical mesh is closed across it by 18 triangles; the head drops them
// so the lips can part (head_topology.h).
std::span<const int> InnerLipRing();

struct MatchedLandmark {
  int point;   // index into the model's points
  int vertex;  // canonical vertex
};
// The model's points that the table knows, by name (any order, any subset of the 68 names).
std::vector<MatchedLandmark> MatchLandmarks(const std::vector<std::string>& point_names);

}  // namespace vox::head
