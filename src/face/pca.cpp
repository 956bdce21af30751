#include "face/pca.h"

#include <cmath>

#include <Eigen/Eigenvalues>

#include "core/error.h"
#include "core/numeric.h"

namespace vox::face {

void PcaOptions::Validate() const {
  if (!(variance_fraction > 0.0 && variance_fraction <= 1.0))
    FailOption("pca: variance fraction {} must be in (0, 1]", variance_fraction);
  if (max_components < 0) FailOption("pca: max components {} must be >= 0", max_components);
}

Pca Pca::Fit(const std::vector<Eigen::MatrixXd>& sequences, const PcaOptions& options) {
  Eigen::Index rows = 0;
  for (const auto& s : sequences) rows += s.rows();
  if (sequences.empty() || rows == 0) Fail("pca: no frames to fit on");
  const Eigen::Index d = sequences.front().cols();
  Eigen::MatrixXd pooled(rows, d);
  Eigen::Index at = 0;
  for (std::size_t i = 0; i < sequences.size(); ++i) {
    if (sequences[i].cols() != d)
      Fail("pca: sequence {} has {} columns, sequence 0 has {}", i, sequences[i].cols(), d);
    pooled.middleRows(at, sequences[i].rows()) = sequences[i];
    at += sequences[i].rows();
  }
  return Fit(pooled, options);
}

Pca Pca::Fit(const Eigen::MatrixXd& frames, const PcaOptions& options) {
  options.Validate();
  if (frames.rows() == 0 || frames.cols() == 0) Fail("pca: no frames to fit on");
  RequireFinite(frames, "pca: face data");
  Pca p;
  p.mean_ = frames.colwise().mean();
  const Eigen::MatrixXd centred = frames.rowwise() - p.mean_;
  const Eigen::MatrixXd cov =
      (centred.transpose() * centred) / static_cast<double>(frames.rows());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(cov);
  VOX_ASSERT(eig.info() == Eigen::Success);
  // Eigen sorts ascending; rounding can make a null direction's eigenvalue slightly negative.
  const Eigen::Index d = frames.cols();
  Eigen::VectorXd values = eig.eigenvalues().reverse().cwiseMax(0.0);
  const Eigen::MatrixXd vectors = eig.eigenvectors().rowwise().reverse();
  p.total_variance_ = values.sum();
  if (!(p.total_variance_ > 0.0)) Fail("pca: face data has no variance (all frames identical)");

  Eigen::Index k = 0;
  double kept = 0;
  while (k < d && kept < options.variance_fraction * p.total_variance_) kept += values(k++);
  if (options.max_components > 0) k = std::min<Eigen::Index>(k, options.max_components);
  p.basis_ = vectors.leftCols(k);
  p.variances_ = values.head(k);
  for (Eigen::Index c = 0; c < k; ++c) {
    Eigen::Index arg = 0;
    // Strictly greater keeps the first of equal-magnitude entries: a reproducible sign.
    for (Eigen::Index r = 1; r < d; ++r)
      if (std::abs(p.basis_(r, c)) > std::abs(p.basis_(arg, c)) * (1 + 1e-12)) arg = r;
    if (p.basis_(arg, c) < 0) p.basis_.col(c) *= -1.0;
  }
  return p;
}

Pca Pca::FromParts(Eigen::RowVectorXd mean, Eigen::MatrixXd basis, Eigen::VectorXd variances,
                   double total_variance) {
  if (basis.rows() != mean.size() || variances.size() != basis.cols())
    Fail("pca: stored parts disagree: mean {}, basis {} x {}, variances {}", mean.size(),
         basis.rows(), basis.cols(), variances.size());
  RequireFinite(mean, "pca: stored mean");
  RequireFinite(basis, "pca: stored basis");
  RequireFinite(variances, "pca: stored variances");
  const Eigen::MatrixXd gram = basis.transpose() * basis;
  if (!gram.isApprox(Eigen::MatrixXd::Identity(gram.rows(), gram.cols()), 1e-9))
    Fail("pca: stored basis columns are not orthonormal");
  if (!(total_variance > 0.0)) Fail("pca: stored total variance {} must be > 0", total_variance);
  Pca p;
  p.mean_ = std::move(mean);
  p.basis_ = std::move(basis);
  p.variances_ = std::move(variances);
  p.total_variance_ = total_variance;
  return p;
}

Eigen::MatrixXd Pca::Project(const Eigen::MatrixXd& frames) const {
  if (frames.cols() != dim()) Fail("pca: frames have {} columns, the face space {}", frames.cols(), dim());
  return (frames.rowwise() - mean_) * basis_;
}

Eigen::MatrixXd Pca::Reconstruct(const Eigen::MatrixXd& coefficients) const {
  if (coefficients.cols() != components())
    Fail("pca: coefficients have {} columns, the face space keeps {}", coefficients.cols(),
         components());
  return (coefficients * basis_.transpose()).rowwise() + mean_;
}

double Pca::kept_fraction() const { return variances_.sum() / total_variance_; }

}  // namespace vox::face
