// The face template: 26 named points on a frontal face and the mesh of springs joining
// neighbours (TR-98-20 §2.1: "we are now tracking 25 points on the face"; algorithms.md §7.2).
// Coordinates are normalised to a face box (u to the right, v down, [0,1] across the box of a
// frontal-face cascade), so one fit of the box places the whole template. "_l" and "_r" mean
// the image's left and right (the subject's right and left), as drawn on screen.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "core/mesh_edge.h"

namespace vox::track {

struct TemplatePoint {
  std::string name;
  double u = 0;  // across the face box, 0 = left edge, 1 = right edge
  double v = 0;  // down the face box, 0 = top edge, 1 = bottom edge
  bool stable = false;  // rigid with the skull: used to register head motion (eye corners, nose)
};

struct FaceTemplate {
  std::vector<TemplatePoint> points;
  std::vector<MeshEdge> edges;  // mesh springs, indices into points, first < second

  int size() const { return static_cast<int>(points.size()); }
  // Index of `name`, or -1 when the template has no such point.
  int Find(const std::string& name) const;
  // Points placed in a face box of the image (pixels).
  std::vector<cv::Point2d> Place(const cv::Rect2d& face_box) const;
  // Indices of the points flagged stable.
  std::vector<int> StableIndices() const;
};

// The default 26-point template and its 56-edge mesh.
const FaceTemplate& DefaultFaceTemplate();

}  // namespace vox::track
