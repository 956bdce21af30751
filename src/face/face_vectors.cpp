#include "face/face_vectors.h"

#include <set>

#include "core/error.h"
#include "core/numeric.h"

namespace vox::face {
namespace {

void CheckNames(const std::vector<std::string>& names) {
  if (names.empty()) Fail("face space: no point names");
  std::set<std::string> seen;
  for (const auto& n : names)
    if (!seen.insert(n).second) Fail("face space: point name '{}' appears twice", n);
}

}  // namespace

Eigen::MatrixXd StackVelocities(const Eigen::MatrixXd& positions) {
  const Eigen::Index t = positions.rows(), k = positions.cols();
  Eigen::MatrixXd out(t, 2 * k);
  out.leftCols(k) = positions;
  if (t == 0) return out;
  out.block(0, k, 1, k).setZero();  // frame 0: no velocity (glossary.h)
  if (t > 1) out.block(1, k, t - 1, k) = positions.bottomRows(t - 1) - positions.topRows(t - 1);
  return out;
}

int FindPoint(const std::vector<std::string>& names, const std::string& name) {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

FaceSpace FaceSpace::Fit(const std::vector<Eigen::MatrixXd>& clips,
                         std::vector<std::string> point_names, const PcaOptions& options) {
  CheckNames(point_names);
  FaceSpace s;
  s.names_ = std::move(point_names);
  for (std::size_t i = 0; i < clips.size(); ++i) s.CheckClip(clips[i], "clip " + std::to_string(i));
  s.pca_ = Pca::Fit(clips, options);
  return s;
}

FaceSpace FaceSpace::FromParts(std::vector<std::string> point_names, Pca pca) {
  CheckNames(point_names);
  if (pca.dim() != 2 * static_cast<int>(point_names.size()))
    Fail("face space: PCA has dimension {}, {} points need {}", pca.dim(), point_names.size(),
         2 * point_names.size());
  FaceSpace s;
  s.names_ = std::move(point_names);
  s.pca_ = std::move(pca);
  return s;
}

void FaceSpace::CheckClip(const Eigen::MatrixXd& points, const std::string& what) const {
  if (points.cols() != 2 * static_cast<Eigen::Index>(names_.size()))
    Fail("face space: {} has {} columns, {} points need {}", what, points.cols(), names_.size(),
         2 * names_.size());
  RequireFinite(points, "face space: " + what);
}

Eigen::MatrixXd FaceSpace::Positions(const Eigen::MatrixXd& points) const {
  CheckClip(points, "clip");
  return pca_.Project(points);
}

std::vector<Eigen::MatrixXd> FaceSpace::Observations(
    const std::vector<Eigen::MatrixXd>& clips) const {
  std::vector<Eigen::MatrixXd> out;
  out.reserve(clips.size());
  for (std::size_t i = 0; i < clips.size(); ++i) {
    CheckClip(clips[i], "clip " + std::to_string(i));
    out.push_back(StackVelocities(pca_.Project(clips[i])));
  }
  return out;
}

Eigen::MatrixXd FaceSpace::ToPoints(const Eigen::MatrixXd& positions) const {
  RequireFinite(positions, "face space: positions");
  return pca_.Reconstruct(positions);
}

}  // namespace vox::face
