// PCA face space: the facial HMM observes PCA coefficients of the registered points rather than
// the raw coordinates (TR-98-20 §3: "we reduced the dimensionality of the data using PCA,
// preserving 98% of the variance").
#pragma once

#include <vector>

#include <Eigen/Core>

namespace vox::face {

struct PcaOptions {
  // TR-98-20 §3 keeps 98% of the variance: "300 points leaves 20 dimensions nearly empty, which
  // can cause the Gaussians to collapse during learning"; the near-empty tail is mostly tracker
  // noise, so dropping it costs little motion.
  double variance_fraction = 0.98;
  // 0 = no cap. A cap bounds the HMM's per-state covariance size (D^2 parameters) when the data
  // are short; the smallest K reaching variance_fraction is used if it is below the cap.
  int max_components = 0;

  void Validate() const;  // throws vox::Error
};

class Pca {
 public:
  // Fits on all rows of all sequences pooled (T_i x D each, glossary.h). The covariance is the
  // ML estimate (divide by the frame count), as the HMM's Gaussians use. Keeps the smallest K
  // whose leading eigenvalues sum to >= variance_fraction of the total, capped at
  // max_components. Throws vox::Error on no frames, mismatched widths, NaN/Inf, or zero variance.
  static Pca Fit(const std::vector<Eigen::MatrixXd>& sequences, const PcaOptions& options);
  static Pca Fit(const Eigen::MatrixXd& frames, const PcaOptions& options);
  // Rebuilds a fitted space from stored parts (e.g. a model file): mean 1 x D, basis D x K with
  // orthonormal columns, variances K and the total variance of the data it was fitted on.
  static Pca FromParts(Eigen::RowVectorXd mean, Eigen::MatrixXd basis, Eigen::VectorXd variances,
                       double total_variance);

  // T x D -> T x K coefficients: (X - mean) * basis.
  Eigen::MatrixXd Project(const Eigen::MatrixXd& frames) const;
  // T x K -> T x D: coefficients * basis^T + mean.
  Eigen::MatrixXd Reconstruct(const Eigen::MatrixXd& coefficients) const;

  int dim() const { return static_cast<int>(basis_.rows()); }
  int components() const { return static_cast<int>(basis_.cols()); }
  const Eigen::RowVectorXd& mean() const { return mean_; }
  // Columns are the principal directions, by decreasing variance; each column's entry of
  // largest magnitude is positive (first such entry on ties), so the basis is deterministic.
  const Eigen::MatrixXd& basis() const { return basis_; }
  // Variance along each kept direction (the eigenvalues), decreasing.
  const Eigen::VectorXd& variances() const { return variances_; }
  double total_variance() const { return total_variance_; }
  // Fraction of the total variance the kept directions explain.
  double kept_fraction() const;

 private:
  Eigen::RowVectorXd mean_;
  Eigen::MatrixXd basis_;
  Eigen::VectorXd variances_;
  double total_variance_ = 0;
};

}  // namespace vox::face
