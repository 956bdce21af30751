// ComputeMorphTargets (morph_targets.h): the motion in landmark space split into the controls'
// blendshapes and the modes of what they leave, then carried to the mesh by the head's
// deformation weights.
#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <fmt/format.h>
#include <Eigen/Eigenvalues>

#include "core/error.h"
#include "head/morph_targets.h"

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
  if (clip.points == nullptr) Fail("no frames to export");
  const Eigen::MatrixXd& points = *clip.points;
  const Eigen::Index T = points.rows(), B = clip.blendshapes.cols();
  const auto m = static_cast<Eigen::Index>(head.points.size());
  if (T == 0) Fail("no frames to export");
  if (clip.blendshapes.rows() != T || static_cast<Eigen::Index>(clip.blendshape_names.size()) != B)
    Fail("{} blendshape rows and {} names for {} frames", clip.blendshapes.rows(), clip.blendshape_names.size(), T);
  if (!points.allFinite() || !clip.blendshapes.allFinite()) Fail("the motion holds non-finite values");
  // R: each frame's landmark displacement from the reference (T x 2M), centred, then less what
  // the blendshapes explain — built in place, since an hour is 90,000 rows.
  Eigen::MatrixXd R(T, 2 * m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const int p = head.points[static_cast<std::size_t>(i)];
    if (2 * p + 1 >= points.cols()) Fail("frames of {} columns lack point {}", points.cols(), p);
    R.col(2 * i) = points.col(2 * p).array() - head.reference(i, 0);
    R.col(2 * i + 1) = points.col(2 * p + 1).array() - head.reference(i, 1);
  }
  const Eigen::RowVectorXd d_mean = R.colwise().mean();
  R.rowwise() -= d_mean;
  const Eigen::RowVectorXd a_mean = clip.blendshapes.colwise().mean();
  // Blendshape displacements: ridge least squares R ~ Ac beta. The ridge (1e-3 of the mean
  // variance) only matters for columns that move together (left / right pairs) or not at all.
  Eigen::MatrixXd beta = Eigen::MatrixXd::Zero(B, 2 * m);
  if (B > 0) {
    const Eigen::MatrixXd Ac = clip.blendshapes.rowwise() - a_mean;
    Eigen::MatrixXd gram = Ac.transpose() * Ac;
    const double ridge = 1e-3 * std::max(gram.trace() / static_cast<double>(B), 1e-12);
    gram.diagonal().array() += ridge;
    beta = gram.llt().solve(Ac.transpose() * R);
    R.noalias() -= Ac * beta;
  }
  MorphTargets out;
  // Base: every control at 0 and no residual, i.e. mean(D) - mean(A) beta.
  const Eigen::VectorXd base = (d_mean - a_mean * beta).transpose();
  out.base = head.rest + ToMesh(head, base);
  for (Eigen::Index k = 0; k < B; ++k) {
    out.names.push_back(clip.blendshape_names[static_cast<std::size_t>(k)]);
    out.shapes.push_back(ToMesh(head, beta.row(k).transpose()));
  }
  // The rest's modes from its 2M x 2M Gram matrix (R = U S V', R'R = V S^2 V'): no T-sized
  // factor. Modes under 1e-6 of the largest singular value are below a thousandth of a pixel.
  struct Mode {
    Eigen::VectorXd v;
    double peak;  // largest excursion of the signed coefficient, > 0
    double sign;
  };
  std::vector<Mode> modes;
  if (T > 1) {
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(R.transpose() * R);
    const Eigen::VectorXd& lambda = eig.eigenvalues();  // ascending
    const Eigen::Index n = lambda.size();
    const double top = n ? std::max(lambda(n - 1), 0.0) : 0.0;
    int mode = 0;
    for (Eigen::Index j = n - 1; j >= 0 && n - 1 - j < kMaxModes && lambda(j) > 1e-12 * top && lambda(j) > 1e-18; --j) {
      const Eigen::VectorXd v = eig.eigenvectors().col(j);
      const Eigen::VectorXd c = R * v;
      ++mode;
      for (const double sign : {1.0, -1.0}) {
        const double peak = (sign * c).maxCoeff();
        if (!(peak > 0)) continue;
        modes.push_back({v, peak, sign});
        out.names.push_back(fmt::format("mode{:02d}{}", mode, sign > 0 ? '+' : '-'));
        out.shapes.push_back(ToMesh(head, sign * peak * v));
      }
    }
  }
  out.weights.resize(T, static_cast<Eigen::Index>(out.names.size()));
  for (Eigen::Index k = 0; k < B; ++k) out.weights.col(k) = clip.blendshapes.col(k).cast<float>();
  for (std::size_t k = 0; k < modes.size(); ++k) {
    const Mode& md = modes[k];
    out.weights.col(B + static_cast<Eigen::Index>(k)) = ((md.sign * (R * md.v)).cwiseMax(0.0) / md.peak).cast<float>();
  }
  return out;
}

}  // namespace vox::head
