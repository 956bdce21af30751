#include "hmm/hmm_diagnostics.h"

#include <cmath>
#include <numbers>

#include "core/error.h"
#include "hmm/forward_backward.h"
#include "hmm/reestimation.h"
#include "hmm/sequence_entropy.h"
#include "hmm/viterbi.h"

namespace vox::hmm {

HmmDiagnostics DiagnoseHmm(const GaussianHmm& model, const std::vector<Eigen::MatrixXd>& data,
                           double z, bool covariance_prior) {
  model.Validate();
  const std::vector<Eigen::MatrixXd> log_b = EmissionLogLikelihoods(model, data);
  HmmDiagnostics d;
  ForwardBackwardScratch fb;
  ViterbiScratch vs;
  Posteriors post;
  ViterbiPath path;
  Eigen::MatrixXd filtered;
  double occupancy_entropy = 0;
  for (size_t s = 0; s < data.size(); ++s) {
    WithContext(fmt::format("diagnostics of sequence {}", s), [&] {
      ForwardBackward(model.initial, model.transition, log_b[s], post, fb);
      ForwardLogLikelihood(model.initial, model.transition, log_b[s], fb, &filtered);
      Viterbi(model.initial, model.transition, log_b[s], path, vs);
    });
    d.frames += static_cast<int>(data[s].rows());
    d.log_likelihood += post.log_likelihood;
    d.conditional_entropy_nats += ConditionalStateEntropyFromFiltered(model.transition, filtered);
    occupancy_entropy += OccupancyEntropy(post.gamma);
    d.viterbi_log_probability += path.log_probability;
  }
  const double frames = d.frames;
  d.log_posterior = d.log_likelihood + LogPrior(model, z, covariance_prior);
  d.entropy_rate_nats = d.conditional_entropy_nats / frames;
  d.entropy_rate_bits = d.entropy_rate_nats / std::numbers::ln2;
  d.occupancy_entropy_rate_nats = occupancy_entropy / frames;
  d.occupancy_entropy_rate_bits = d.occupancy_entropy_rate_nats / std::numbers::ln2;
  // log P(X, s*) <= log P(X), so the mass is in [0, 1]; clamp rounding above 1.
  d.viterbi_posterior_mass =
      std::min(1.0, std::exp(d.viterbi_log_probability - d.log_likelihood));
  d.markov = DiagnoseMarkovChain(model.transition);
  return d;
}

}  // namespace vox::hmm
