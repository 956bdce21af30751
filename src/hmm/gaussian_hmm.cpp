#include "hmm/gaussian_hmm.h"

#include <cmath>
#include <random>

#include <Eigen/Cholesky>

#include "core/error.h"
#include "core/numeric.h"

namespace vox::hmm {

GaussianHmm::GaussianHmm() = default;
GaussianHmm::GaussianHmm(const GaussianHmm&) = default;
GaussianHmm::GaussianHmm(GaussianHmm&&) noexcept = default;
GaussianHmm& GaussianHmm::operator=(const GaussianHmm&) = default;
GaussianHmm& GaussianHmm::operator=(GaussianHmm&&) noexcept = default;
GaussianHmm::~GaussianHmm() = default;

namespace {

constexpr double kStochasticTolerance = 1e-8;  // rows written as text with ~12 digits still pass

void RequireDistribution(const Eigen::VectorXd& p, const std::string& what) {
  RequireFinite(p, what);
  if ((p.array() < 0).any()) Fail("{}: has a negative probability", what);
  if (std::abs(p.sum() - 1.0) > kStochasticTolerance)
    Fail("{}: sums to {} instead of 1", what, p.sum());
}

int Draw(const Eigen::VectorXd& p, std::mt19937_64& rng) {
  const double u = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
  double acc = 0;
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    acc += p(i);
    if (u < acc) return static_cast<int>(i);
  }
  Eigen::Index last = p.size() - 1;
  while (last > 0 && p(last) <= 0) --last;  // rounding left u above the cumulative sum
  return static_cast<int>(last);
}

}  // namespace

void GaussianHmm::Validate() const {
  const Eigen::Index n = initial.size();
  if (n == 0) Fail("HMM has no states");
  if (transition.rows() != n || transition.cols() != n)
    Fail("HMM transition matrix is {}x{} for {} states", transition.rows(), transition.cols(), n);
  if (static_cast<Eigen::Index>(outputs.size()) != n)
    Fail("HMM has {} output Gaussians for {} states", outputs.size(), n);
  RequireDistribution(initial, "HMM initial probabilities");
  for (Eigen::Index i = 0; i < n; ++i)
    RequireDistribution(transition.row(i).transpose(), fmt::format("HMM transition row {}", i));
  const Eigen::Index d = outputs[0].mean.size();
  for (Eigen::Index i = 0; i < n; ++i) {
    if (outputs[i].mean.size() != d)
      Fail("HMM state {} has {} dimensions, state 0 has {}", i, outputs[i].mean.size(), d);
    GaussianDensity(outputs[i], fmt::format("HMM state {}", i));  // throws if not SPD
  }
}

void ValidateSequences(const std::vector<Eigen::MatrixXd>& data, int dims) {
  if (data.empty()) Fail("no data sequences given");
  const Eigen::Index d = dims > 0 ? dims : data[0].cols();
  for (size_t s = 0; s < data.size(); ++s) {
    if (data[s].rows() == 0) Fail("sequence {} is empty (0 frames)", s);
    if (data[s].cols() != d)
      Fail("sequence {} has {} dimensions, expected {}", s, data[s].cols(), d);
    RequireFinite(data[s], fmt::format("sequence {}", s));
  }
}

EmissionModel::EmissionModel(const GaussianHmm& model) {
  densities_.reserve(model.outputs.size());
  for (size_t i = 0; i < model.outputs.size(); ++i)
    densities_.emplace_back(model.outputs[i], fmt::format("HMM state {}", i));
}

void EmissionModel::LogLikelihoods(const Eigen::MatrixXd& x, Eigen::MatrixXd& log_b,
                                   Eigen::MatrixXd& scratch) const {
  log_b.resize(x.rows(), States());
  for (int i = 0; i < States(); ++i) densities_[i].LogDensity(x, log_b.col(i), scratch);
}

Eigen::MatrixXd EmissionModel::LogLikelihoods(const Eigen::MatrixXd& x) const {
  Eigen::MatrixXd log_b, scratch;
  LogLikelihoods(x, log_b, scratch);
  return log_b;
}

std::vector<Eigen::MatrixXd> EmissionLogLikelihoods(const GaussianHmm& model,
                                                    const std::vector<Eigen::MatrixXd>& data) {
  ValidateSequences(data, model.Dims());
  const EmissionModel em(model);
  std::vector<Eigen::MatrixXd> out(data.size());
  Eigen::MatrixXd scratch;
  for (size_t s = 0; s < data.size(); ++s) em.LogLikelihoods(data[s], out[s], scratch);
  return out;
}

bool CanRemoveStates(const GaussianHmm& model, const std::vector<bool>& keep) {
  const int n = model.States();
  VOX_ASSERT(static_cast<int>(keep.size()) == n);
  double pi_mass = 0;
  int survivors = 0;
  for (int i = 0; i < n; ++i) {
    if (!keep[i]) continue;
    ++survivors;
    pi_mass += model.initial(i);
    double row = 0;
    for (int j = 0; j < n; ++j)
      if (keep[j]) row += model.transition(i, j);
    if (!(row > 0)) return false;
  }
  return survivors > 0 && pi_mass > 0;
}

GaussianHmm RemoveStates(const GaussianHmm& model, const std::vector<bool>& keep) {
  if (!CanRemoveStates(model, keep))
    Fail("cannot remove these states: a surviving state or the initial distribution would have "
         "no probability mass left");
  std::vector<int> live;
  for (int i = 0; i < model.States(); ++i)
    if (keep[i]) live.push_back(i);
  const int m = static_cast<int>(live.size());
  GaussianHmm out;
  out.initial.resize(m);
  out.transition.resize(m, m);
  for (int a = 0; a < m; ++a) {
    out.initial(a) = model.initial(live[a]);
    for (int b = 0; b < m; ++b) out.transition(a, b) = model.transition(live[a], live[b]);
    out.transition.row(a) /= out.transition.row(a).sum();
    out.outputs.push_back(model.outputs[static_cast<size_t>(live[a])]);
  }
  out.initial /= out.initial.sum();
  return out;
}

HmmSample SampleHmm(const GaussianHmm& model, int frames, unsigned long long seed) {
  model.Validate();
  if (frames <= 0) Fail("sample length must be positive (got {})", frames);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<Eigen::MatrixXd> lower;
  for (const Gaussian& g : model.outputs) lower.push_back(g.covariance.llt().matrixL());
  HmmSample out;
  out.observations.resize(frames, model.Dims());
  out.states.resize(static_cast<size_t>(frames));
  int s = Draw(model.initial, rng);
  Eigen::VectorXd z(model.Dims());
  for (int t = 0; t < frames; ++t) {
    if (t > 0) s = Draw(model.transition.row(s).transpose(), rng);
    out.states[static_cast<size_t>(t)] = s;
    for (Eigen::Index k = 0; k < z.size(); ++k) z(k) = normal(rng);
    out.observations.row(t) = (model.outputs[s].mean + lower[s] * z).transpose();
  }
  return out;
}

}  // namespace vox::hmm
