#include "hmm/gaussian.h"

#include <cmath>
#include <numbers>

#include <Eigen/Eigenvalues>

#include "core/error.h"
#include "core/numeric.h"

namespace vox::hmm {

GaussianDensity::GaussianDensity(const Gaussian& g, const std::string& what) : mean_(g.mean) {
  const Eigen::Index d = g.mean.size();
  if (d == 0) Fail("{}: Gaussian has zero dimensions", what);
  if (g.covariance.rows() != d || g.covariance.cols() != d)
    Fail("{}: covariance is {}x{} but the mean has {} dimensions", what, g.covariance.rows(),
         g.covariance.cols(), d);
  RequireFinite(g.mean, what + " mean");
  RequireFinite(g.covariance, what + " covariance");
  const Eigen::MatrixXd sym = 0.5 * (g.covariance + g.covariance.transpose());
  Eigen::LLT<Eigen::MatrixXd> llt(sym);
  if (llt.info() != Eigen::Success)
    Fail("{}: covariance is not positive definite (singular?); raise the variance floor", what);
  lower_ = llt.matrixL();
  const Eigen::VectorXd diag = lower_.diagonal();
  if ((diag.array() <= 0).any() || !diag.allFinite())
    Fail("{}: covariance is numerically singular; raise the variance floor", what);
  log_det_ = 2.0 * diag.array().log().sum();
  log_norm_ = -0.5 * (static_cast<double>(d) * std::log(2.0 * std::numbers::pi) + log_det_);
}

double GaussianDensity::EntropyNats() const {
  return 0.5 * (static_cast<double>(Dims()) * std::log(2.0 * std::numbers::pi * std::numbers::e) +
                log_det_);
}

void GaussianDensity::LogDensity(const Eigen::MatrixXd& x, Eigen::Ref<Eigen::VectorXd> out,
                                 Eigen::MatrixXd& scratch) const {
  VOX_ASSERT(x.cols() == mean_.size() && out.size() == x.rows());
  scratch.resize(x.rows(), x.cols());
  scratch.noalias() = x.rowwise() - mean_.transpose();
  // Y = (X - mu) L^{-T}: row t of Y is L^{-1}(x_t - mu), whose squared norm is the Mahalanobis
  // distance. One blocked triangular solve for all T frames.
  lower_.triangularView<Eigen::Lower>().transpose().solveInPlace<Eigen::OnTheRight>(scratch);
  out = (log_norm_ - 0.5 * scratch.rowwise().squaredNorm().array()).matrix();
}

double GaussianDensity::LogDensity(const Eigen::VectorXd& x) const {
  Eigen::VectorXd z = x - mean_;
  lower_.triangularView<Eigen::Lower>().solveInPlace(z);
  return log_norm_ - 0.5 * z.squaredNorm();
}

void GaussianFitOptions::Validate() const {
  if (!(variance_floor > 0) || !std::isfinite(variance_floor))
    FailOption("variance floor must be positive and finite (got {})", variance_floor);
  if (!std::isfinite(z)) FailOption("covariance prior weight z must be finite (got {})", z);
  if (!(min_weight > 0)) FailOption("min_weight must be positive (got {})", min_weight);
}

Eigen::MatrixXd FloorCovariance(const Eigen::MatrixXd& k, double floor) {
  const Eigen::MatrixXd sym = 0.5 * (k + k.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(sym);
  VOX_ASSERT(eig.info() == Eigen::Success);
  if (eig.eigenvalues().minCoeff() >= floor) return sym;
  const Eigen::VectorXd clamped = eig.eigenvalues().cwiseMax(floor);
  Eigen::MatrixXd out = eig.eigenvectors() * clamped.asDiagonal() * eig.eigenvectors().transpose();
  return 0.5 * (out + out.transpose());
}

std::vector<Gaussian> FitGaussians(const std::vector<Eigen::MatrixXd>& data,
                                   const std::vector<Eigen::MatrixXd>& weights,
                                   const GaussianFitOptions& options,
                                   const std::vector<Gaussian>& fallback, const Collective& ranks) {
  options.Validate();
  if (data.empty()) Fail("Gaussian fit: no sequences");
  if (weights.size() != data.size())
    Fail("Gaussian fit: {} data sequences but {} weight matrices", data.size(), weights.size());
  const Eigen::Index d = data[0].cols(), n = weights[0].cols();
  if (n == 0 || d == 0) Fail("Gaussian fit: zero states or zero dimensions");
  if (!fallback.empty() && static_cast<Eigen::Index>(fallback.size()) != n)
    Fail("Gaussian fit: {} fallback Gaussians for {} states", fallback.size(), n);
  Eigen::VectorXd total = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd first = Eigen::MatrixXd::Zero(n, d);  // sum_t w_ti x_t^T, one GEMM per sequence
  for (size_t s = 0; s < data.size(); ++s) {
    if (data[s].cols() != d || weights[s].cols() != n || weights[s].rows() != data[s].rows())
      Fail("Gaussian fit: sequence {} has {}x{} data and {}x{} weights (expected ?x{} and ?x{})", s,
           data[s].rows(), data[s].cols(), weights[s].rows(), weights[s].cols(), d, n);
    RequireFinite(data[s], fmt::format("Gaussian fit: sequence {}", s));
    if (!weights[s].allFinite() || (weights[s].array() < 0).any())
      Fail("Gaussian fit: weights of sequence {} must be finite and non-negative", s);
    total += weights[s].colwise().sum().transpose();
    first.noalias() += weights[s].transpose() * data[s];
  }
  Eigen::MatrixXd centred;
  auto fit = [&](Eigen::Index i) {
    if (total(i) < options.min_weight) {
      if (fallback.empty())
        Fail("Gaussian fit: state {} has total weight {} (< {}); it cannot be estimated", i,
             total(i), options.min_weight);
      return fallback[i];
    }
    const Eigen::VectorXd mean = first.row(i).transpose() / total(i);
    Eigen::MatrixXd scatter = Eigen::MatrixXd::Zero(d, d);
    for (size_t s = 0; s < data.size(); ++s) {
      // Centred, sqrt-weighted frames: scatter += W^T W is a symmetric rank-T update (SYRK),
      // numerically safer than sum w x x^T - N mu mu^T.
      centred.resize(data[s].rows(), d);
      centred.noalias() = data[s].rowwise() - mean.transpose();
      centred.array().colwise() *= weights[s].col(i).array().sqrt();
      scatter.selfadjointView<Eigen::Lower>().rankUpdate(centred.transpose());
    }
    scatter = scatter.selfadjointView<Eigen::Lower>();
    // §1.9: the entropic prior |K|^{-z/2} adds z to the denominator. For z < 0 a state with
    // total <= -z would have an unbounded optimum; keep the denominator at least half the ML one.
    const double denom = std::max(total(i) + options.z, 0.5 * total(i));
    return Gaussian{mean, FloorCovariance(scatter / denom, options.variance_floor)};
  };
  std::vector<Gaussian> out(static_cast<size_t>(n));
  if (ranks.size() == 1) {
    for (Eigen::Index i = 0; i < n; ++i) out[i] = fit(i);
    return out;
  }
  // The scatters (most of the cost: T D^2 per state) shared among the ranks by state; every
  // state's fit is the same arithmetic on every rank count.
  const std::vector<std::string> packed = GatherItems(ranks, static_cast<size_t>(n), [&](size_t i) {
    Packer p;
    PackGaussian(fit(static_cast<Eigen::Index>(i)), p);
    return p.Take();
  });
  for (size_t i = 0; i < out.size(); ++i) {
    Unpacker u(packed[i], "Gaussian fit");
    out[i] = UnpackGaussian(u);
  }
  return out;
}

void PackGaussian(const Gaussian& g, Packer& out) {
  out.Vector(g.mean);
  out.Matrix(g.covariance);
}

Gaussian UnpackGaussian(Unpacker& in) {
  Gaussian g;
  g.mean = in.Vector();
  g.covariance = in.Matrix();
  return g;
}

std::vector<Gaussian> FitGaussiansFromPaths(const std::vector<Eigen::MatrixXd>& data,
                                            const std::vector<std::vector<int>>& paths,
                                            int states, const GaussianFitOptions& options,
                                            const std::vector<Gaussian>& fallback) {
  if (paths.size() != data.size())
    Fail("Gaussian fit: {} data sequences but {} state paths", data.size(), paths.size());
  if (states <= 0) Fail("Gaussian fit: states must be positive (got {})", states);
  std::vector<Eigen::MatrixXd> weights(paths.size());
  for (size_t s = 0; s < paths.size(); ++s) {
    if (static_cast<Eigen::Index>(paths[s].size()) != data[s].rows())
      Fail("Gaussian fit: path {} has {} frames but the data has {}", s, paths[s].size(),
           data[s].rows());
    weights[s] = Eigen::MatrixXd::Zero(data[s].rows(), states);
    for (size_t t = 0; t < paths[s].size(); ++t) {
      if (paths[s][t] < 0 || paths[s][t] >= states)
        Fail("Gaussian fit: path {} frame {} has state {} outside 0..{}", s, t, paths[s][t],
             states - 1);
      weights[s](static_cast<Eigen::Index>(t), paths[s][t]) = 1.0;
    }
  }
  return FitGaussians(data, weights, options, fallback);
}

}  // namespace vox::hmm
