// A hidden Markov model with full-covariance Gaussian outputs (TR-98-20 §3, the facial HMM of
// Voice Puppetry; algorithms.md §1.11, §2). Conventions of core/glossary.h: 0-based states,
// row-stochastic transition(i, j) = P(s_{t+1} = j | s_t = i), data T x D one row per frame.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "hmm/gaussian.h"

namespace vox::hmm {

struct GaussianHmm {
  Eigen::VectorXd initial;           // pi(i) = P(s_0 = i), sums to 1
  Eigen::MatrixXd transition;        // N x N, rows sum to 1; zeros are extinct transitions
  std::vector<Gaussian> outputs;     // one output density per state

  int States() const { return static_cast<int>(initial.size()); }
  int Dims() const { return outputs.empty() ? 0 : static_cast<int>(outputs[0].mean.size()); }
  // Throws vox::Error naming the first inconsistency (sizes, non-finite values, rows not
  // summing to 1 within 1e-8, covariances not positive definite).
  void Validate() const;
  // Declared here and defined in gaussian_hmm.cpp, so the one definition of each is libvoxface's,
  // which libvoxface_train calls instead of compiling an inline copy of its own.
  GaussianHmm();
  GaussianHmm(const GaussianHmm&);
  GaussianHmm(GaussianHmm&&) noexcept;
  GaussianHmm& operator=(const GaussianHmm&);
  GaussianHmm& operator=(GaussianHmm&&) noexcept;
  ~GaussianHmm();
};

// Checks a set of training/evaluation sequences: at least one, none empty, all with `dims`
// columns (dims <= 0: taken from the first), all finite. Throws vox::Error naming the sequence.
void ValidateSequences(const std::vector<Eigen::MatrixXd>& data, int dims = 0);

// Precomputed Cholesky factors of every state, reused across sequences and iterations.
class EmissionModel {
 public:
  explicit EmissionModel(const GaussianHmm& model);
  int States() const { return static_cast<int>(densities_.size()); }
  // log_b(t, i) = log N(x_t; mu_i, K_i): T x N. `log_b` and `scratch` are resized once.
  void LogLikelihoods(const Eigen::MatrixXd& x, Eigen::MatrixXd& log_b,
                      Eigen::MatrixXd& scratch) const;
  Eigen::MatrixXd LogLikelihoods(const Eigen::MatrixXd& x) const;
  const GaussianDensity& Density(int i) const { return densities_[static_cast<size_t>(i)]; }

 private:
  std::vector<GaussianDensity> densities_;
};

// Per-frame emission log-likelihoods of every sequence (each T_s x N).
std::vector<Eigen::MatrixXd> EmissionLogLikelihoods(const GaussianHmm& model,
                                                    const std::vector<Eigen::MatrixXd>& data);

// Removes the states whose keep[i] is false, renumbering survivors in their old order
// (glossary.h), and renormalises pi and the transition rows. Throws vox::Error when no state
// survives or a surviving row (or pi) would lose all its mass.
GaussianHmm RemoveStates(const GaussianHmm& model, const std::vector<bool>& keep);

// True if every surviving row/pi can be renormalised after removing the states with keep false.
bool CanRemoveStates(const GaussianHmm& model, const std::vector<bool>& keep);

// Draws one state path and its observations (T x D) from the model, deterministically from
// `seed` (std::mt19937_64). Used to build known-answer training tests and demos.
struct HmmSample {
  Eigen::MatrixXd observations;
  std::vector<int> states;
};
HmmSample SampleHmm(const GaussianHmm& model, int frames, unsigned long long seed);

}  // namespace vox::hmm
