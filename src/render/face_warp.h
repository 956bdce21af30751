// Piecewise-affine warp of a reference face image by moved control points (TR-98-20 §2.4: "warp
// a 2D face image to give the appearance of motion"). The reference points plus fixed anchors on
// the image border are Delaunay-triangulated once (cv::Subdiv2D); each frame, every triangle of
// the output is filled from its reference triangle through the affine map of its three corners.
// The border anchors never move, so the background stays put and the whole frame is covered.
// Per frame each triangle costs one cv::warpAffine over its output bounding box and a mask fill
// (about 1 ms for a 25-point face at 360x288).
#pragma once

#include <array>
#include <span>
#include <vector>

#include <opencv2/core.hpp>

namespace vox::render {

struct FaceWarpOptions {
  // Anchors per image side, corners included: 3 (corners + midpoints) keeps the triangles that
  // reach the border from being long slivers across the whole frame, which would smear the
  // background when a point near the edge moves.
  int anchors_per_side = 3;
  void Validate() const;
};

class FaceWarper {
 public:
  // reference: 8-bit BGR image; points: the P control points in it (pixels, glossary.h). Throws
  // vox::Error on an empty image, fewer than one point, a point outside the image, or two
  // coincident points.
  FaceWarper(const cv::Mat& reference, std::span<const cv::Point2f> points,
             const FaceWarpOptions& options = {});

  int points() const { return static_cast<int>(reference_points_.size()) - anchors_; }
  const cv::Mat& reference() const { return reference_; }
  // Triangles as indices into points + anchors (the first P vertices are the control points).
  const std::vector<std::array<int, 3>>& triangles() const { return triangles_; }

  // Renders the reference warped so that control point i lands on points[i]. `out` is
  // (re)allocated to the reference's size once; `patch` and `mask` are reused scratch.
  void Warp(std::span<const cv::Point2f> points, cv::Mat& out, cv::Mat& patch, cv::Mat& mask) const;
  cv::Mat Warp(std::span<const cv::Point2f> points) const;

 private:
  cv::Mat reference_;
  std::vector<cv::Point2f> reference_points_;  // control points then anchors
  int anchors_ = 0;
  std::vector<std::array<int, 3>> triangles_;
};

}  // namespace vox::render
