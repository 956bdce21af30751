// Full-covariance Gaussian output densities for the HMM (TR-98-20 §3; algorithms.md §1.9, §2).
// Log densities are evaluated for all T frames of one state at once: one batched triangular
// solve (X - 1 mu^T) L^{-T} with the precomputed Cholesky factor K = L L^T, so the cost is a
// blocked TRSM per state instead of T small solves.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "core/collective.h"
#include "core/pack.h"

namespace vox::hmm {

// One Gaussian N(mean, covariance); covariance full, symmetric positive definite.
struct Gaussian {
  Eigen::VectorXd mean;
  Eigen::MatrixXd covariance;
};

// A Gaussian as bytes (core/pack.h) and back, bit for bit: for the ranks' exchange of fitted
// Gaussians and EM's checkpoint.
void PackGaussian(const Gaussian& g, Packer& out);
Gaussian UnpackGaussian(Unpacker& in);

// Precomputed log density of one Gaussian. Construction throws vox::Error when the covariance
// is not symmetric positive definite (`what` names the state in the message).
class GaussianDensity {
 public:
  GaussianDensity(const Gaussian& g, const std::string& what);

  int Dims() const { return static_cast<int>(mean_.size()); }
  // log |K| from the Cholesky diagonal.
  double LogDeterminant() const { return log_det_; }
  // Differential entropy 1/2 log|2 pi e K| in nats (the entropic prior's H_out, §1.8-1.9).
  double EntropyNats() const;
  // out(t) = log N(x.row(t); mean, K) for every row of x (T x D). `scratch` is resized to T x D
  // once and reused, so repeated calls allocate nothing.
  void LogDensity(const Eigen::MatrixXd& x, Eigen::Ref<Eigen::VectorXd> out,
                  Eigen::MatrixXd& scratch) const;
  double LogDensity(const Eigen::VectorXd& x) const;

 private:
  Eigen::VectorXd mean_;
  Eigen::MatrixXd lower_;  // Cholesky factor L, K = L L^T
  double log_det_ = 0;
  double log_norm_ = 0;    // -1/2 (D log 2 pi + log|K|)
};

// Options for fitting Gaussians to weighted data (the Gaussian M-step, §1.9, and the audio remap
// of the vocal HMM, §2 step 2).
struct GaussianFitOptions {
  // Entropic prior weight on the covariance: K = scatter / (sum w + z). 0 = maximum likelihood,
  // the remap's default, because §2 eq. for K_i^a is the plain weighted covariance.
  double z = 0.0;
  // Smallest eigenvalue any covariance may have (absolute units of the data). Clamping the
  // eigenvalues is the exact M-step under the constraint K >= floor*I, so EM stays monotone,
  // and it turns zero-variance dimensions and singular scatter into a usable density.
  double variance_floor = 1e-6;
  // A state whose total weight is below this keeps `fallback` (its old Gaussian); a mean from
  // fewer than ~1e-8 frames is numerically meaningless.
  double min_weight = 1e-8;
  void Validate() const;
};

// Fits one Gaussian per column of the weights: mu_i = sum_t w_ti x_t / sum_t w_ti and
// K_i = sum_t w_ti (x_t - mu_i)(x_t - mu_i)^T / (sum_t w_ti + z), eigenvalues floored.
// data[s] is T_s x D, weights[s] is T_s x N (soft posteriors gamma or one-hot Viterbi paths).
// States with weight < min_weight get fallback[i] (if fallback is non-empty) else throw.
// The ranks of an MPI job (core/collective.h) each fit a share of the states, given all the data.
std::vector<Gaussian> FitGaussians(const std::vector<Eigen::MatrixXd>& data,
                                   const std::vector<Eigen::MatrixXd>& weights,
                                   const GaussianFitOptions& options,
                                   const std::vector<Gaussian>& fallback = {},
                                   const Collective& ranks = SingleProcess());

// Same with hard state paths (path[s][t] in 0..states-1), e.g. a Viterbi alignment.
std::vector<Gaussian> FitGaussiansFromPaths(const std::vector<Eigen::MatrixXd>& data,
                                            const std::vector<std::vector<int>>& paths,
                                            int states, const GaussianFitOptions& options,
                                            const std::vector<Gaussian>& fallback = {});

// Symmetrises K and raises every eigenvalue to at least `floor` (exact projection used by the
// M-step; see GaussianFitOptions::variance_floor).
Eigen::MatrixXd FloorCovariance(const Eigen::MatrixXd& k, double floor);

}  // namespace vox::hmm
