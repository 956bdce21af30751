#include "render/mesh_overlay.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"

namespace vox::render {
namespace {

cv::Vec3b At(const cv::Mat& m, int x, int y) { return m.at<cv::Vec3b>(y, x); }

TEST(ConfidenceColor, RunsGreenYellowRed) {
  EXPECT_EQ(ConfidenceColor(1.0f), cv::Scalar(0, 255, 0));
  EXPECT_EQ(ConfidenceColor(0.5f), cv::Scalar(0, 255, 255));
  EXPECT_EQ(ConfidenceColor(0.0f), cv::Scalar(0, 0, 255));
  EXPECT_EQ(ConfidenceColor(0.25f), cv::Scalar(0, 127.5, 255));
  EXPECT_EQ(ConfidenceColor(7.0f), ConfidenceColor(1.0f));            // clamped
  EXPECT_EQ(ConfidenceColor(std::nanf("")), ConfidenceColor(0.0f));  // unknown = bad
}

TEST(MeshOverlay, DrawsPointsByConfidenceEdgesAndLabels) {
  const std::vector<cv::Point2f> points = {{20.25f, 30.0f}, {80.0f, 30.0f}, {NAN, 5.0f}};
  const std::vector<float> confidence = {1.0f, 0.0f, 1.0f};
  const std::vector<MeshEdge> edges = {{0, 1}, {1, 2}};
  const std::vector<std::string> labels = {"lip_l", "lip_r", "lost"};
  MeshView mesh{points, confidence, edges, labels};
  MeshOverlayOptions options;

  cv::Mat frame(60, 120, CV_8UC3, cv::Scalar::all(0));
  DrawMeshOverlay(mesh, options, &frame);
  EXPECT_EQ(At(frame, 20, 30), cv::Vec3b(0, 255, 0));  // confident point: green
  EXPECT_EQ(At(frame, 80, 30), cv::Vec3b(0, 0, 255));  // lost-confidence point: red
  cv::Vec3b mid = At(frame, 50, 30);                   // on the edge between them
  EXPECT_GT(mid[0], 100);
  EXPECT_LT(cv::norm(cv::Scalar(mid[0], mid[1], mid[2]) - options.edge_color), 80.0);
  // Labels sit up and to the right of each point.
  cv::Rect label_area(24, 10, 30, 16);
  EXPECT_GT(cv::countNonZero(frame(label_area).reshape(1)), 20);
  // The lost point (NaN) and its edge are not drawn: the top rows stay black.
  EXPECT_EQ(cv::countNonZero(frame(cv::Rect(0, 0, 120, 8)).reshape(1)), 0);

  cv::Mat plain(60, 120, CV_8UC3, cv::Scalar::all(0));
  options.draw_labels = false;
  DrawMeshOverlay(mesh, options, &plain);
  EXPECT_EQ(cv::countNonZero(plain(label_area).reshape(1)), 0);
  EXPECT_EQ(At(plain, 20, 30), At(frame, 20, 30));
}

TEST(MeshOverlay, WithoutConfidencePointsAreGreen) {
  const std::vector<cv::Point2f> points = {{10.0f, 10.0f}};
  cv::Mat frame(20, 20, CV_8UC3, cv::Scalar::all(0));
  DrawMeshOverlay(MeshView{points, {}, {}, {}}, MeshOverlayOptions{}, &frame);
  EXPECT_EQ(At(frame, 10, 10), cv::Vec3b(0, 255, 0));
  EXPECT_EQ(At(frame, 0, 0), cv::Vec3b(0, 0, 0));
}

TEST(MeshOverlay, RejectsInconsistentInput) {
  const std::vector<cv::Point2f> points = {{1.0f, 1.0f}, {2.0f, 2.0f}};
  const std::vector<float> one_confidence = {0.5f};
  const std::vector<MeshEdge> bad_edge = {{0, 2}};
  const std::vector<std::string> one_label = {"a"};
  cv::Mat frame(10, 10, CV_8UC3, cv::Scalar::all(0));
  MeshOverlayOptions options;
  EXPECT_THROW(DrawMeshOverlay(MeshView{points, one_confidence, {}, {}}, options, &frame), vox::Error);
  EXPECT_THROW(DrawMeshOverlay(MeshView{points, {}, bad_edge, {}}, options, &frame), vox::Error);
  EXPECT_THROW(DrawMeshOverlay(MeshView{points, {}, {}, one_label}, options, &frame), vox::Error);
  cv::Mat gray(10, 10, CV_8UC1, cv::Scalar::all(0));
  EXPECT_THROW(DrawMeshOverlay(MeshView{points, {}, {}, {}}, options, &gray), vox::Error);
  options.point_radius = 0;
  EXPECT_THROW(DrawMeshOverlay(MeshView{points, {}, {}, {}}, options, &frame), vox::Error);
  EXPECT_EQ(cv::countNonZero(frame.reshape(1)), 0);  // nothing drawn before the checks
}

}  // namespace
}  // namespace vox::render
