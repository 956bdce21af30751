// State trimming for entropic HMM training (algorithms.md §1.8): delete state j whenever
//   log P(X | theta \ j) + log P(theta \ j)  >  log P(X | theta) + log P(theta),
// i.e. only deletions that raise the posterior. The likelihood of the pruned model (row and
// column j removed, rows renormalised) is computed exactly by one forward pass on the cached
// emission log-likelihoods, so no Gaussian is re-evaluated. States with ~0 occupancy (all their
// mass already extinct) are removed outright, as §1.8 prescribes.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/collective.h"
#include "hmm/forward_backward.h"
#include "hmm/gaussian_hmm.h"

namespace vox::hmm {

struct StateTrimOptions {
  double z = 1;                  // prior weight of the posterior being compared
  bool covariance_prior = true;  // include the Gaussian entropies in the prior (see LogPrior)
  // Occupancy (expected frames) below which a state is removed without the posterior test:
  // 1e-6 frames contributes nothing measurable to any statistic.
  double unused_occupancy = 1e-6;
};

struct StateTrimResult {
  int trimmed = 0;            // removed by the posterior test
  int unused_removed = 0;     // removed outright for ~0 occupancy
  double log_posterior_before = 0;  // posterior after unused removal, before tested deletions
  double log_posterior_after = 0;   // posterior of the final model
};

// Trims `model` in place and drops the matching columns of every log_b[s]. `occupancy` is
// sum_t gamma_t(i) from the E-step at this model (candidates are tried from the least occupied
// up; each accepted deletion is kept and the next candidate is tested against the new model).
// Never removes the last state, and skips deletions that would leave a row without mass.
StateTrimResult TrimStates(GaussianHmm& model, std::vector<Eigen::MatrixXd>& log_b,
                           const Eigen::VectorXd& occupancy, const StateTrimOptions& options,
                           ForwardBackwardScratch& scratch,
                           const Collective& ranks = SingleProcess());

// log_b with the columns of states whose keep[i] is false removed.
Eigen::MatrixXd KeepColumns(const Eigen::MatrixXd& log_b, const std::vector<bool>& keep);

}  // namespace vox::hmm
