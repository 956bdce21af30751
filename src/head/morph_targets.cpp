// ComputeMorphTargets (head_gltf.h): the motion in landmark space split into the controls'
// blendshapes and the modes of what they leave, then carried to the mesh by the head's
// deformation weights.
#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <fmt/format.h>
#include <Eigen/SVD>

#include "core/error.h"
#include "head/head_gltf.h"

namespace vox::head {
namespace {

// Past this many modes the rest of the motion is numerical noise: a model's face space has a
// few tens of dimensions at most (docs/train-eval.md), and each mode is two targets.
constexpr Eigen::Index kMaxModes = 32;

// The mesh's displacement (V x 3, z 0) for landmark displacements `d` (2M, x y interleaved).
Eigen::MatrixX3d ToMesh(const Head& head, const Eigen::Ref<const Eigen::VectorXd>& d) {
  const auto m = static_cast<Eigen::Index>(head.points.size());
  Eigen::MatrixX3d out = Eigen::MatrixX3d::Zero(head.vertices(), 3);
  const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>> xy(d.data(), m, 2);
  out.leftCols<2>() = head.weights * xy;
  return out;
}

}  // namespace

MorphTargets ComputeMorphTargets(const Head& head, const HeadClip& clip) {
  const Eigen::Index T = clip.points.rows(), B = clip.blendshapes.cols();
  const auto m = static_cast<Eigen::Index>(head.points.size());
  if (T == 0) Fail("no frames to export");
  if (clip.blendshapes.rows() != T || static_cast<Eigen::Index>(clip.blendshape_names.size()) != B)
    Fail("{} blendshape rows and {} names for {} frames", clip.blendshapes.rows(), clip.blendshape_names.size(), T);
  if (!clip.points.allFinite() || !clip.blendshapes.allFinite()) Fail("the motion holds non-finite values");
  // D: each frame's landmark displacement from the reference, T x 2M.
  Eigen::MatrixXd D(T, 2 * m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const int p = head.points[static_cast<std::size_t>(i)];
    if (2 * p + 1 >= clip.points.cols()) Fail("frames of {} columns lack point {}", clip.points.cols(), p);
    D.col(2 * i) = clip.points.col(2 * p).array() - head.reference(i, 0);
    D.col(2 * i + 1) = clip.points.col(2 * p + 1).array() - head.reference(i, 1);
  }
  const Eigen::RowVectorXd d_mean = D.colwise().mean();
  const Eigen::RowVectorXd a_mean = clip.blendshapes.colwise().mean();
  const Eigen::MatrixXd Dc = D.rowwise() - d_mean, Ac = clip.blendshapes.rowwise() - a_mean;
  // Blendshape displacements: ridge least squares Dc ~ Ac beta. The ridge (1e-3 of the mean
  // variance) only matters for columns that move together (left / right pairs) or not at all.
  Eigen::MatrixXd beta = Eigen::MatrixXd::Zero(B, 2 * m);
  if (B > 0) {
    Eigen::MatrixXd gram = Ac.transpose() * Ac;
    const double ridge = 1e-3 * std::max(gram.trace() / static_cast<double>(B), 1e-12);
    gram.diagonal().array() += ridge;
    beta = gram.llt().solve(Ac.transpose() * Dc);
  }
  const Eigen::MatrixXd R = Dc - Ac * beta;
  MorphTargets out;
  // Base: every control at 0 and no residual, i.e. mean(D) - mean(A) beta.
  const Eigen::VectorXd base = (d_mean - a_mean * beta).transpose();
  out.base = head.rest + ToMesh(head, base);
  std::vector<Eigen::VectorXf> columns;
  for (Eigen::Index k = 0; k < B; ++k) {
    out.names.push_back(clip.blendshape_names[static_cast<std::size_t>(k)]);
    out.shapes.push_back(ToMesh(head, beta.row(k).transpose()));
    columns.push_back(clip.blendshapes.col(k).cast<float>());
  }
  if (T > 1) {
    const Eigen::BDCSVD<Eigen::MatrixXd> svd(R, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const Eigen::VectorXd& s = svd.singularValues();
    const double floor = std::max(1e-9 * (s.size() ? s(0) : 0.0), 1e-9);
    int mode = 0;
    for (Eigen::Index j = 0; j < s.size() && j < kMaxModes && s(j) > floor; ++j) {
      const Eigen::VectorXd c = svd.matrixU().col(j) * s(j);
      ++mode;
      for (const double sign : {1.0, -1.0}) {
        const double peak = (sign * c).maxCoeff();
        if (!(peak > 0)) continue;
        out.names.push_back(fmt::format("mode{:02d}{}", mode, sign > 0 ? '+' : '-'));
        out.shapes.push_back(ToMesh(head, sign * peak * svd.matrixV().col(j)));
        columns.push_back(((sign * c).cwiseMax(0.0) / peak).cast<float>());
      }
    }
  }
  out.weights.resize(T, static_cast<Eigen::Index>(columns.size()));
  for (std::size_t k = 0; k < columns.size(); ++k) out.weights.col(static_cast<Eigen::Index>(k)) = columns[k];
  return out;
}

}  // namespace vox::head
