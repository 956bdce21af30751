#include "head/head_fit.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SVD>

#include "core/error.h"
#include "head/canonical_face.h"
#include "head/deformer.h"
#include "head/head_topology.h"
#include "head/landmark_vertices.h"

namespace vox::head {
namespace {

constexpr int kMinLandmarks = 8;

struct Pose3 {
  double scale = 0;
  Eigen::Matrix3d rotation;  // canonical -> image frame
  Eigen::Vector2d shift;
};

// Least-squares affine camera p = A X + t, then the nearest scaled rotation to A (its rows'
// SVD): TR-style weak perspective, which a face a metre from the camera is.
Pose3 FitPose(const Eigen::MatrixX3d& X, const Eigen::MatrixX2d& p) {
  const auto m = X.rows();
  Eigen::MatrixXd design(m, 4);
  design << X, Eigen::VectorXd::Ones(m);
  const Eigen::MatrixXd sol = design.colPivHouseholderQr().solve(p);  // 4 x 2
  const Eigen::Matrix<double, 2, 3> A = sol.topRows(3).transpose();
  const Eigen::JacobiSVD<Eigen::Matrix<double, 2, 3>> svd(A, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector2d s = svd.singularValues();
  if (!(s(1) > 0.2 * s(0)))
    Fail("the reference points are degenerate: no head pose fits them (axis ratio {:.3f})", s(1) / s(0));
  Pose3 pose;
  pose.scale = 0.5 * (s(0) + s(1));
  const Eigen::Matrix<double, 2, 3> rows = svd.matrixU() * svd.matrixV().leftCols(2).transpose();
  pose.rotation.row(0) = rows.row(0);
  pose.rotation.row(1) = rows.row(1);
  pose.rotation.row(2) = rows.row(0).cross(rows.row(1));
  pose.shift = p.colwise().mean().transpose() -
               pose.scale * (pose.rotation.topRows(2) * X.colwise().mean().transpose());
  return pose;
}

void CheckPoints(const Eigen::MatrixX2d& p, int width, int height) {
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    const double x = p(i, 0), y = p(i, 1);
    if (!std::isfinite(x) || !std::isfinite(y) || x < -0.5 * width || x > 1.5 * width || y < -0.5 * height ||
        y > 1.5 * height)
      Fail("reference point {} ({}, {}) is not in the {}x{} reference image", i, x, y, width, height);
  }
  const Eigen::RowVector2d mean = p.colwise().mean();
  const Eigen::MatrixX2d c = p.rowwise() - mean;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(c.transpose() * c);
  const double lo = eig.eigenvalues()(0), hi = eig.eigenvalues()(1);
  if (!(hi > 1e-6) || !(lo > 1e-4 * hi))
    Fail("the reference points are degenerate (collinear or coincident): no 3D head fits them");
}

// Where each vertex takes its colour from: its own place in the frame, except below the temples
// outside the tracked face outline (iBUG 0-16), where the frame shows background or hair: the
// canonical cheeks reach past a narrower jaw between the contour's landmarks, and a turned head
// shows them. Those take the colour just inside the outline at their height (kInset px in).
Eigen::MatrixX2d InsideOutline(const Eigen::MatrixX3d& x, const std::vector<MatchedLandmark>& matched) {
  constexpr double kInset = 2.0;
  Eigen::MatrixX2d out = x.leftCols<2>();
  std::array<Eigen::Vector2d, 17> contour;
  int found = 0;
  for (const MatchedLandmark& m : matched)
    for (int i = 0; i < 17; ++i)
      if (Ibug68Vertices()[i] == m.vertex) {
        contour[static_cast<std::size_t>(i)] = x.row(m.vertex).head<2>().transpose();
        ++found;
      }
  if (found != 17) return out;  // a point set without the outline: the frame as it is
  // The outline's x at height y along one chain (0 -> 8 or 16 -> 8, top to the chin).
  const auto chain_x = [&](int from, int step, double y) {
    for (int i = from; i != 8; i += step) {
      const Eigen::Vector2d a = contour[static_cast<std::size_t>(i)], b = contour[static_cast<std::size_t>(i + step)];
      if (y >= std::min(a.y(), b.y()) && y <= std::max(a.y(), b.y()) && a.y() != b.y())
        return a.x() + (y - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
    }
    return std::nan("");
  };
  const double top = std::max(contour[0].y(), contour[16].y()), chin = contour[8].y();
  for (Eigen::Index v = 0; v < out.rows(); ++v) {
    double& u = out(v, 0);
    double& w = out(v, 1);
    if (w <= top) continue;
    w = std::min(w, chin - kInset);
    const double left = chain_x(0, 1, w), right = chain_x(16, -1, w);
    if (std::isnan(left) || std::isnan(right) || right - left <= 2 * kInset) continue;
    u = std::clamp(u, left + kInset, right - kInset);
  }
  return out;
}

}  // namespace

double ScreenArea(const Eigen::MatrixX3d& x, const std::array<int, 3>& t) {
  const double ax = x(t[1], 0) - x(t[0], 0), ay = x(t[1], 1) - x(t[0], 1);
  const double bx = x(t[2], 0) - x(t[0], 0), by = x(t[2], 1) - x(t[0], 1);
  return 0.5 * (ax * by - ay * bx);
}

void HeadFitOptions::Validate() const {
  if (!(cavity_depth > 0 && cavity_depth <= 5)) FailOption("head: cavity depth {} not in (0, 5]", cavity_depth);
  if (!(cavity_taper >= 0 && cavity_taper < 1)) FailOption("head: cavity taper {} not in [0, 1)", cavity_taper);
}

Head FitHead(const std::vector<std::string>& names, const Eigen::MatrixXd& points, int width, int height,
             const HeadFitOptions& options) {
  options.Validate();
  if (width <= 0 || height <= 0) Fail("the reference image is empty");
  if (points.rows() != static_cast<Eigen::Index>(names.size()) || points.cols() != 2)
    Fail("{} reference points for {} names", points.rows(), names.size());
  const std::vector<MatchedLandmark> matched = MatchLandmarks(names);
  if (static_cast<int>(matched.size()) < kMinLandmarks)
    Fail("the model's points are not a face the 3D head knows: {} of them carry iBUG 68-point names, {} needed",
         matched.size(), kMinLandmarks);
  const FaceMesh& canonical = CanonicalFace();
  const auto m = static_cast<Eigen::Index>(matched.size());
  Head head;
  head.width = width;
  head.height = height;
  head.reference.resize(m, 2);
  Eigen::MatrixX3d X(m, 3);
  std::vector<int> handles;
  for (Eigen::Index i = 0; i < m; ++i) {
    head.points.push_back(matched[i].point);
    handles.push_back(matched[i].vertex);
    head.reference.row(i) = points.row(matched[i].point);
    X.row(i) = canonical.vertices.row(matched[i].vertex);
  }
  CheckPoints(head.reference, width, height);
  const Pose3 pose = FitPose(X, head.reference);
  head.scale = pose.scale;

  const HeadTopology topology = OpenMouth(canonical);
  std::vector<int> still;
  for (const int v : topology.still)
    if (std::find(handles.begin(), handles.end(), v) == handles.end()) still.push_back(v);
  const Eigen::MatrixXd W = BiharmonicWeights(canonical.vertices, topology.triangles, handles, still);

  // (1) the pose, depth about the landmarks' mean depth.
  const int n = canonical.size();
  Eigen::MatrixX3d posed = (pose.scale * canonical.vertices * pose.rotation.transpose());
  posed.col(0).array() += pose.shift(0);
  posed.col(1).array() += pose.shift(1);
  double depth = 0;
  for (const int v : handles) depth += posed(v, 2);
  posed.col(2).array() -= depth / static_cast<double>(m);
  // (2) the misfit spread smoothly, landing every landmark vertex on its point.
  Eigen::MatrixX2d misfit(m, 2);
  for (Eigen::Index i = 0; i < m; ++i) misfit.row(i) = head.reference.row(i) - posed.row(handles[i]).head<2>();
  head.pose_rms = std::sqrt(misfit.rowwise().squaredNorm().mean());
  posed.leftCols<2>() += W * misfit;

  // The cavity: a copy of the lip ring set back and tapered, closed by a cap round its centre.
  const std::span<const int> ring = InnerLipRing();
  const auto r = static_cast<int>(ring.size());
  const int total = n + r + 1;
  head.face_vertices = n;
  head.rest.resize(total, 3);
  head.rest.topRows(n) = posed;
  head.weights.resize(total, m);
  head.weights.topRows(n) = W;
  Eigen::RowVector3d centre = Eigen::RowVector3d::Zero();
  Eigen::RowVectorXd centre_w = Eigen::RowVectorXd::Zero(m);
  for (const int v : ring) {
    centre += posed.row(v) / r;
    centre_w += W.row(v) / r;
  }
  const double tau = options.cavity_taper, back = options.cavity_depth * pose.scale;
  head.cavity_shade.resize(r + 1);
  for (int k = 0; k < r; ++k) {
    head.rest.row(n + k) = (1 - tau) * posed.row(ring[k]) + tau * centre;
    head.rest(n + k, 2) = posed(ring[k], 2) + back;
    head.weights.row(n + k) = (1 - tau) * W.row(ring[k]) + tau * centre_w;
    head.cavity_shade(k) = 0.8;
  }
  head.rest.row(n + r) = centre;
  head.rest(n + r, 2) = centre(2) + 1.4 * back;
  head.weights.row(n + r) = centre_w;
  head.cavity_shade(r) = 0.35;

  // Triangles facing the camera have a positive signed area on screen (ScreenArea); the
  // canonical winding is made so (most of the face faces a frontal camera; a few triangles at
  // the silhouette may not).
  int facing = 0;
  for (const auto& t : topology.triangles) facing += ScreenArea(posed, t) > 0 ? 1 : -1;
  for (const auto& t : topology.triangles)
    head.face_triangles.push_back(facing >= 0 ? t : std::array<int, 3>{t[0], t[2], t[1]});
  for (int k = 0; k < r; ++k) {
    const int a = ring[k], b = ring[(k + 1) % r], ca = n + k, cb = n + (k + 1) % r;
    head.cavity_triangles.push_back({a, b, cb});
    head.cavity_triangles.push_back({a, cb, ca});
    head.cavity_triangles.push_back({ca, cb, n + r});
  }
  head.uv = Eigen::MatrixX2d::Zero(total, 2);
  const Eigen::MatrixX2d texel = InsideOutline(posed, matched);
  head.uv.col(0).head(n) = (texel.col(0) / width).cwiseMax(0.0).cwiseMin(1.0);
  head.uv.col(1).head(n) = (texel.col(1) / height).cwiseMax(0.0).cwiseMin(1.0);
  return head;
}

void Head::Pose(const FrameRow& frame, Eigen::MatrixX3d& out) const {
  out = rest;
  const auto m = static_cast<Eigen::Index>(points.size());
  Eigen::MatrixX2d d(m, 2);
  for (Eigen::Index i = 0; i < m; ++i) {
    const Eigen::Index p = points[static_cast<std::size_t>(i)];
    if (2 * p + 1 >= frame.size()) Fail("a frame of {} values lacks point {}", frame.size(), p);
    d(i, 0) = frame(2 * p) - reference(i, 0);
    d(i, 1) = frame(2 * p + 1) - reference(i, 1);
  }
  out.leftCols<2>().noalias() += weights * d;
}

}  // namespace vox::head
