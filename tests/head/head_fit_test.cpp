// The canonical face fitted to the default model's reference frame: every landmark vertex on
// its point, a pose that explains most of the face, a texture inside the frame, and a motion map
// that moves what it should and holds what it should.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "face/ibug68_names.h"
#include "head/canonical_face.h"
#include "head/deformer.h"
#include "head/head_topology.h"
#include "head/landmark_vertices.h"
#include "head_test_util.h"

namespace vox::head {
namespace {

using testing::DefaultHead;
using testing::DefaultModel;
using testing::PointIndex;
using testing::ReferenceFrame;

double EyeDistance() {
  const auto& p = DefaultModel().reference_points;
  return (p.row(PointIndex("eye_l_outer")) - p.row(PointIndex("eye_r_outer"))).norm();
}

TEST(HeadFit, LandmarkVerticesLandOnThePoints) {
  const Head& h = DefaultHead();
  ASSERT_EQ(h.points.size(), 68u);
  for (std::size_t i = 0; i < h.points.size(); ++i) {
    const int v = Ibug68Vertices()[i];
    EXPECT_NEAR(h.rest(v, 0), DefaultModel().reference_points(h.points[i], 0), 1e-6);
    EXPECT_NEAR(h.rest(v, 1), DefaultModel().reference_points(h.points[i], 1), 1e-6);
  }
}

TEST(HeadFit, ThePoseAloneExplainsTheFace) {
  // A similarity of the canonical landmarks leaves under a tenth of the eye distance (measured:
  // 5.2 px of 65, most of it the jaw contour, a silhouette that differs most between faces;
  // 3.8 px without it): the table pairs the right vertices, and the smooth correction only has
  // to take up the speaker's own shape. A mirrored table leaves several times as much.
  const Head& h = DefaultHead();
  EXPECT_LT(h.pose_rms, 0.10 * EyeDistance()) << h.pose_rms << " px, eye distance " << EyeDistance();
  std::vector<std::string> mirrored = DefaultModel().face_space.point_names();
  for (int i = 0; i < 8; ++i) std::swap(mirrored[i], mirrored[16 - i]);
  for (int i = 36; i < 42; ++i) std::swap(mirrored[i], mirrored[i + 6]);
  std::swap(mirrored[48], mirrored[54]);
  const Head wrong = FitHead(mirrored, DefaultModel().reference_points, h.width, h.height);
  EXPECT_GT(wrong.pose_rms, 2 * h.pose_rms) << wrong.pose_rms;
  // Scale: the canonical eye corners are 8.9 units apart.
  EXPECT_NEAR(h.scale * 8.89, EyeDistance(), 0.15 * EyeDistance());
}

TEST(HeadFit, FacesTheCameraAndTexturesFromTheFrame) {
  const Head& h = DefaultHead();
  int facing = 0;
  for (const auto& t : h.face_triangles) facing += ScreenArea(h.rest, t) > 0;
  EXPECT_GT(facing, 0.95 * static_cast<double>(h.face_triangles.size()));
  // The outline (iBUG 0-16) closed across the temples: a vertex well inside takes its colour
  // from its own place; every texel below the temples lies inside (never the background).
  std::vector<Eigen::Vector2d> outline;
  for (int i = 0; i <= 16; ++i) outline.push_back(DefaultModel().reference_points.row(i).transpose());
  // Signed distance to the outline, positive inside.
  const auto depth = [&](const Eigen::Vector2d& p) {
    bool in = false;
    double nearest = 1e300;
    for (std::size_t a = 0, b = outline.size() - 1; a < outline.size(); b = a++) {
      const Eigen::Vector2d pa = outline[a], pb = outline[b];
      if ((pa.y() > p.y()) != (pb.y() > p.y()) &&
          p.x() < pa.x() + (p.y() - pa.y()) / (pb.y() - pa.y()) * (pb.x() - pa.x()))
        in = !in;
      const double t = std::clamp((p - pa).dot(pb - pa) / (pb - pa).squaredNorm(), 0.0, 1.0);
      nearest = std::min(nearest, (p - pa - t * (pb - pa)).norm());
    }
    return in ? nearest : -nearest;
  };
  const double temples = std::max(outline[0].y(), outline[16].y());
  int kept = 0, moved = 0;
  for (int v = 0; v < h.face_vertices; ++v) {
    const Eigen::Vector2d texel(h.uv(v, 0) * h.width, h.uv(v, 1) * h.height), at = h.rest.row(v).head<2>();
    if (at.y() <= temples || depth(at) > 3.0) {
      EXPECT_LT((texel - at).norm(), 1e-9) << v;
      ++kept;
    } else {
      EXPECT_GT(depth(texel), -1.0) << v << " takes its colour outside the face";
      ++moved;
    }
  }
  EXPECT_GT(kept, 5 * moved) << "most of the face is textured where it is";
  // The nose tip is nearer the camera than the ears.
  EXPECT_LT(h.rest(Ibug68Vertices()[30], 2), h.rest(Ibug68Vertices()[0], 2));
  // The cavity lies behind the lips.
  for (int v = h.face_vertices; v < h.vertices(); ++v) EXPECT_GT(h.rest(v, 2), h.rest(Ibug68Vertices()[62], 2));
}

TEST(HeadFit, PoseAtTheReferenceIsTheRestAndLipsPartWhenTheyMove) {
  const Head& h = DefaultHead();
  Eigen::RowVectorXd frame = ReferenceFrame(DefaultModel());
  Eigen::MatrixX3d x;
  h.Pose(frame, x);
  EXPECT_LT((x - h.rest).cwiseAbs().maxCoeff(), 1e-9);
  // Drop the lower lip (outer 55-59 and inner 65-67) 6 px.
  const auto& names = face::Ibug68Names();
  for (const int i : {55, 56, 57, 58, 59, 65, 66, 67}) frame(2 * PointIndex(names[i]) + 1) += 6;
  h.Pose(frame, x);
  const int upper = Ibug68Vertices()[62], lower = Ibug68Vertices()[66];
  EXPECT_NEAR(x(lower, 1) - h.rest(lower, 1), 6, 1e-9);
  EXPECT_NEAR(x(upper, 1), h.rest(upper, 1), 1e-9);
  // The unpinned lower-lip ring vertices between the landmarks follow the lower lip, the upper
  // ones stay with the upper lip: the opened mouth separates the two sheets.
  EXPECT_GT(x(178, 1) - h.rest(178, 1), 3.0);  // lower inner lip, between 87 and 88
  EXPECT_LT(std::abs(x(81, 1) - h.rest(81, 1)), 1.5);  // upper inner lip
  // The forehead's edge never moves; the eyes hardly.
  for (const int v : OpenMouth(CanonicalFace()).still) EXPECT_EQ(x(v, 1), h.rest(v, 1));
  EXPECT_LT(std::abs(x(159, 1) - h.rest(159, 1)), 0.3);
}

TEST(HeadFit, RefusesWhatCannotBeAHead) {
  const auto& m = DefaultModel();
  Eigen::MatrixXd line = m.reference_points;
  for (Eigen::Index i = 0; i < line.rows(); ++i) line(i, 1) = 100 + 0.5 * line(i, 0);  // collinear
  try {
    FitHead(m.face_space.point_names(), line, 360, 288);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("degenerate"), std::string::npos) << e.what();
  }
  Eigen::MatrixXd nan = m.reference_points;
  nan(5, 0) = std::nan("");
  EXPECT_THROW(FitHead(m.face_space.point_names(), nan, 360, 288), Error);
  std::vector<std::string> other(m.face_space.point_names().size(), "x");
  try {
    FitHead(other, m.reference_points, 360, 288);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("iBUG"), std::string::npos) << e.what();
  }
}

TEST(Deformer, HandlesAreExactAndATranslationMovesEverything) {
  const FaceMesh& c = CanonicalFace();
  const HeadTopology t = OpenMouth(c);
  const std::vector<int> handles(Ibug68Vertices().begin(), Ibug68Vertices().end());
  const Eigen::MatrixXd W = BiharmonicWeights(c.vertices, t.triangles, handles, {});
  // The Laplacian of a constant is 0, so moving every handle alike moves every vertex alike.
  const Eigen::VectorXd moved = W * Eigen::VectorXd::Constant(68, 2.5);
  EXPECT_LT((moved.array() - 2.5).abs().maxCoeff(), 1e-8);
  for (std::size_t k = 0; k < handles.size(); ++k) EXPECT_EQ(W(handles[k], static_cast<Eigen::Index>(k)), 1.0);
  // A still vertex never moves; a repeated handle is refused.
  const Eigen::MatrixXd Ws = BiharmonicWeights(c.vertices, t.triangles, handles, t.still);
  for (const int v : t.still) EXPECT_EQ(Ws.row(v).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_THROW(BiharmonicWeights(c.vertices, t.triangles, std::vector<int>{1, 1}, {}), Error);
  // A mesh part no handle reaches has no determined motion.
  std::vector<std::array<int, 3>> two = {{0, 1, 2}, {3, 4, 5}};
  Eigen::MatrixX3d x(6, 3);
  x << 0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 0, 0, 6, 0, 0, 5, 1, 0;
  EXPECT_THROW(BiharmonicWeights(x, two, std::vector<int>{0}, {}), Error);
}

}  // namespace
}  // namespace vox::head
