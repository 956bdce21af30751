// Draws a tracked mesh onto a video frame for inspection: points coloured by tracking confidence,
// mesh edges and optional point names, as in the paper's tracking figures (TR-98-20 §3).
#pragma once

#include <array>
#include <span>
#include <string>

#include <opencv2/core.hpp>

#include "core/mesh_edge.h"

namespace vox::render {

struct MeshOverlayOptions {
  // Point radius in pixels: 3 is visible on a 360x288 GRID frame without hiding the lip contour.
  int point_radius = 3;
  // Edge width in pixels; 1 keeps the texture under a dense mouth mesh readable.
  int edge_thickness = 1;
  // Edge colour (BGR): light blue, outside the green-yellow-red confidence ramp of the points.
  cv::Scalar edge_color{255, 200, 80};
  // Hershey font scale for labels: 0.35 is about 8 pixels high, legible at GRID resolution.
  double label_scale = 0.35;
  // Labels clutter dense meshes, so they can be switched off without dropping the names.
  bool draw_labels = true;
  void Validate() const;
};

// Views of the caller's arrays, so drawing every frame copies nothing.
struct MeshView {
  std::span<const cv::Point2f> points;  // pixel coordinates; non-finite = lost, not drawn
  std::span<const float> confidence;    // empty, or one per point in [0, 1] (clamped)
  std::span<const MeshEdge> edges;  // pairs of 0-based point indices
  std::span<const std::string> labels;        // empty, or one per point
};

// Green for confidence 1, yellow for 0.5, red for 0 (BGR), linear in between; NaN counts as 0.
cv::Scalar ConfidenceColor(float confidence);

// Draws edges, then points, then labels onto `bgr` (8-bit, 3 channels) in place, with
// sub-pixel positions. Throws vox::Error when the sizes disagree or an edge names a missing point.
void DrawMeshOverlay(const MeshView& mesh, const MeshOverlayOptions& options, cv::Mat* bgr);

}  // namespace vox::render
