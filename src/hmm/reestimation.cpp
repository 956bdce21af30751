#include "hmm/reestimation.h"

#include <cmath>

#include "core/error.h"
#include "core/pack.h"
#include "hmm/entropic_map.h"
#include "hmm/parameter_trimming.h"

namespace vox::hmm {
namespace {

// Evidence below this (expected counts) carries no information; the row keeps its value.
constexpr double kNoEvidence = 1e-12;

Eigen::VectorXd MapRow(const Eigen::VectorXd& omega, const Eigen::VectorXd& previous, double z) {
  const double total = omega.sum();
  if (!(total > kNoEvidence)) return previous;
  if (z == 0) return omega / total;  // ML: EntropicMap(omega, 0) is the same, without a solve
  return EntropicMap(omega, z).theta;
}

}  // namespace

namespace {

// Every sequence's posteriors, in sequence order, on every rank: each rank runs forward-backward
// on the sequences it owns (SequenceShard) and the gather hands them round (core/collective.h).
std::vector<Posteriors> AllPosteriors(const GaussianHmm& model, const std::vector<Eigen::MatrixXd>& log_b,
                                      ForwardBackwardScratch& scratch, const Collective& ranks) {
  std::vector<Posteriors> all(log_b.size());
  auto run = [&](size_t s) {
    WithContext(fmt::format("sequence {}", s), [&] {
      ForwardBackward(model.initial, model.transition, log_b[s], all[s], scratch);
    });
  };
  if (ranks.size() == 1) {
    for (size_t s = 0; s < log_b.size(); ++s) run(s);
    return all;
  }
  const std::vector<std::string> packed = GatherItems(
      ranks, log_b.size(),
      [&](size_t s) {
        run(s);
        Packer p;
        p.Matrix(all[s].gamma);
        p.Matrix(all[s].xi_sum);
        p.Double(all[s].log_likelihood);
        return p.Take();
      },
      SequenceWeights(log_b));
  const Shard mine = SequenceShard(log_b, ranks);
  for (size_t s = 0; s < log_b.size(); ++s) {
    if (mine.Owns(s)) continue;  // computed here, in `all` already
    Unpacker u(packed[s], "posteriors");
    all[s].gamma = u.Matrix();
    all[s].xi_sum = u.Matrix();
    all[s].log_likelihood = u.Double();
  }
  return all;
}

}  // namespace

std::vector<double> SequenceWeights(const std::vector<Eigen::MatrixXd>& sequences) {
  std::vector<double> w;
  w.reserve(sequences.size());
  for (const Eigen::MatrixXd& x : sequences) w.push_back(static_cast<double>(x.rows()));
  return w;
}

Shard SequenceShard(const std::vector<Eigen::MatrixXd>& sequences, const Collective& ranks) {
  return ShardByWeight(SequenceWeights(sequences), ranks.rank(), ranks.size());
}

void RunEStep(const GaussianHmm& model, const std::vector<Eigen::MatrixXd>& log_b,
              EStepStats& out, ForwardBackwardScratch& scratch, const Collective& ranks) {
  const int n = model.States();
  std::vector<Posteriors> post = AllPosteriors(model, log_b, scratch, ranks);
  out.gamma.resize(log_b.size());
  out.transition_counts = Eigen::MatrixXd::Zero(n, n);
  out.initial_counts = Eigen::VectorXd::Zero(n);
  out.occupancy = Eigen::VectorXd::Zero(n);
  out.log_likelihood = 0;
  // Summed in sequence order, whatever rank computed each: the same sums on 1 rank or many.
  for (size_t s = 0; s < log_b.size(); ++s) {
    out.transition_counts += post[s].xi_sum;
    out.initial_counts += post[s].gamma.row(0).transpose();
    out.occupancy += post[s].gamma.colwise().sum().transpose();
    out.log_likelihood += post[s].log_likelihood;
    out.gamma[s] = std::move(post[s].gamma);
  }
}

double TotalLogLikelihood(const GaussianHmm& model, const std::vector<Eigen::MatrixXd>& log_b,
                          ForwardBackwardScratch& scratch, const Collective& ranks) {
  double total = 0;
  if (ranks.size() == 1) {
    for (const auto& lb : log_b) total += ForwardLogLikelihood(model.initial, model.transition, lb, scratch);
    return total;
  }
  const std::vector<std::string> packed = GatherItems(
      ranks, log_b.size(),
      [&](size_t s) {
        Packer p;
        p.Double(ForwardLogLikelihood(model.initial, model.transition, log_b[s], scratch));
        return p.Take();
      },
      SequenceWeights(log_b));
  for (const std::string& b : packed) total += Unpacker(b, "log-likelihood").Double();
  return total;
}

double EntropyNats(const Eigen::VectorXd& p) {
  double h = 0;
  for (Eigen::Index i = 0; i < p.size(); ++i)
    if (p(i) > 0) h -= p(i) * std::log(p(i));
  return h;
}

double LogPrior(const GaussianHmm& model, double z, bool covariance_prior) {
  if (z == 0) return 0;
  double h = EntropyNats(model.initial);
  for (int j = 0; j < model.States(); ++j) h += EntropyNats(model.transition.row(j).transpose());
  if (covariance_prior)
    for (int i = 0; i < model.States(); ++i)
      h += GaussianDensity(model.outputs[i], fmt::format("HMM state {}", i)).EntropyNats();
  return -z * h;
}

GaussianHmm MStep(const GaussianHmm& model, const EStepStats& stats,
                  const std::vector<Eigen::MatrixXd>& data, const MStepOptions& options,
                  const Collective& ranks) {
  const int n = model.States();
  GaussianHmm out;
  out.initial = MapRow(stats.initial_counts, model.initial, options.z);
  out.transition.resize(n, n);
  for (int j = 0; j < n; ++j)
    out.transition.row(j) =
        MapRow(stats.transition_counts.row(j).transpose(), model.transition.row(j).transpose(),
               options.z)
            .transpose();
  GaussianFitOptions fit;
  fit.z = options.covariance_prior ? options.z : 0.0;
  fit.variance_floor = options.variance_floor;
  out.outputs = FitGaussians(data, stats.gamma, fit, model.outputs, ranks);
  return out;
}

int TrimModelParameters(GaussianHmm& model, const EStepStats& stats, double z) {
  if (!(z > 0)) return 0;
  const int n = model.States();
  int trimmed = 0;
  // Gradient of log P(X) w.r.t. a live parameter: expected count / parameter (§1.7). Dead
  // entries get 0 (they stay dead whatever the test says).
  auto gradient = [](const Eigen::VectorXd& counts, const Eigen::VectorXd& theta) {
    Eigen::VectorXd g = Eigen::VectorXd::Zero(theta.size());
    for (Eigen::Index k = 0; k < theta.size(); ++k)
      if (theta(k) > 0) g(k) = counts(k) / theta(k);
    return g;
  };
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd row = model.transition.row(j).transpose();
    trimmed += TrimParameters(row, gradient(stats.transition_counts.row(j).transpose(), row), z);
    model.transition.row(j) = row.transpose();
  }
  trimmed += TrimParameters(model.initial, gradient(stats.initial_counts, model.initial), z);
  return trimmed;
}

int CountTransitions(const GaussianHmm& model) {
  return static_cast<int>((model.transition.array() > 0).count());
}

void AssertFiniteModel(const GaussianHmm& model) {
  VOX_ASSERT(model.initial.allFinite() && model.transition.allFinite());
  for (const Gaussian& g : model.outputs) VOX_ASSERT(g.mean.allFinite() && g.covariance.allFinite());
}

}  // namespace vox::hmm
