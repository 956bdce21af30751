#include "render/mesh_overlay.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "render/subpixel.h"

namespace vox::render {
namespace {

bool Finite(const cv::Point2f& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

}  // namespace

void MeshOverlayOptions::Validate() const {
  if (point_radius < 1) FailOption("mesh overlay: point radius must be >= 1 pixel, got {}", point_radius);
  if (edge_thickness < 1) FailOption("mesh overlay: edge thickness must be >= 1 pixel, got {}", edge_thickness);
  if (!(label_scale > 0)) FailOption("mesh overlay: label scale must be positive, got {}", label_scale);
}

cv::Scalar ConfidenceColor(float confidence) {
  float c = std::isfinite(confidence) ? std::clamp(confidence, 0.0f, 1.0f) : 0.0f;
  // Red (0,0,255) -> yellow (0,255,255) -> green (0,255,0): the traffic-light reading.
  double green = c < 0.5f ? 510.0 * c : 255.0;
  double red = c < 0.5f ? 255.0 : 510.0 * (1.0 - c);
  return {0.0, green, red};
}

void DrawMeshOverlay(const MeshView& mesh, const MeshOverlayOptions& options, cv::Mat* bgr) {
  options.Validate();
  if (!bgr || bgr->empty() || bgr->type() != CV_8UC3)
    Fail("mesh overlay: the frame must be a non-empty 8-bit BGR image");
  const size_t n = mesh.points.size();
  if (!mesh.confidence.empty() && mesh.confidence.size() != n)
    Fail("mesh overlay: {} confidences for {} points", mesh.confidence.size(), n);
  if (!mesh.labels.empty() && mesh.labels.size() != n)
    Fail("mesh overlay: {} labels for {} points", mesh.labels.size(), n);
  for (size_t e = 0; e < mesh.edges.size(); ++e)
    for (int i : {mesh.edges[e].a, mesh.edges[e].b})
      if (i < 0 || static_cast<size_t>(i) >= n)
        Fail("mesh overlay: edge {} refers to point {}, but there are {} points", e, i, n);

  // Edges first so that the points, which carry the confidence, stay on top.
  for (const auto& [a, b] : mesh.edges) {
    const cv::Point2f &pa = mesh.points[static_cast<size_t>(a)], &pb = mesh.points[static_cast<size_t>(b)];
    if (Finite(pa) && Finite(pb))
      cv::line(*bgr, ToSubpixel(pa), ToSubpixel(pb), options.edge_color, options.edge_thickness, cv::LINE_AA,
               kSubpixelShift);
  }
  const int radius = options.point_radius * kSubpixelScale;
  for (size_t i = 0; i < n; ++i) {
    if (!Finite(mesh.points[i])) continue;
    cv::Scalar color = ConfidenceColor(mesh.confidence.empty() ? 1.0f : mesh.confidence[i]);
    cv::circle(*bgr, ToSubpixel(mesh.points[i]), radius, color, cv::FILLED, cv::LINE_AA, kSubpixelShift);
  }
  if (!options.draw_labels || mesh.labels.empty()) return;
  for (size_t i = 0; i < n; ++i) {
    if (!Finite(mesh.points[i]) || mesh.labels[i].empty()) continue;
    cv::Point at(static_cast<int>(std::lround(mesh.points[i].x)) + options.point_radius + 2,
                 static_cast<int>(std::lround(mesh.points[i].y)) - options.point_radius - 2);
    // A dark outline under white text reads on both skin and background.
    cv::putText(*bgr, mesh.labels[i], at, cv::FONT_HERSHEY_SIMPLEX, options.label_scale,
                cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
    cv::putText(*bgr, mesh.labels[i], at, cv::FONT_HERSHEY_SIMPLEX, options.label_scale,
                cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
}

}  // namespace vox::render
