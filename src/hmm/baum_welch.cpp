#include "hmm/baum_welch.h"

#include <cmath>
#include <optional>

#include "core/error.h"
#include "hmm/kmeans_init.h"
#include "hmm/reestimation.h"
#include "hmm/state_trimming.h"

namespace vox::hmm {

TrainResult::TrainResult() = default;
TrainResult::TrainResult(const TrainResult&) = default;
TrainResult::TrainResult(TrainResult&&) noexcept = default;
TrainResult& TrainResult::operator=(const TrainResult&) = default;
TrainResult& TrainResult::operator=(TrainResult&&) noexcept = default;
TrainResult::~TrainResult() = default;

namespace {

struct LoopState {
  GaussianHmm model;
  std::vector<Eigen::MatrixXd> log_b;
  EStepStats stats;
  ForwardBackwardScratch scratch;
};

// Each rank evaluates the emissions of the sequences it owns (the E-step's shard); the others'
// are T_s x 0, so every rank still sees each sequence's length (the shard's weights).
void Evaluate(LoopState& s, const std::vector<Eigen::MatrixXd>& data, const Collective& ranks) {
  const EmissionModel em(s.model);
  s.log_b.resize(data.size());
  for (size_t i = 0; i < data.size(); ++i) s.log_b[i].resize(data[i].rows(), 0);
  const Shard mine = SequenceShard(data, ranks);
  Eigen::MatrixXd scratch;
  for (size_t i = mine.begin; i < mine.end; ++i) em.LogLikelihoods(data[i], s.log_b[i], scratch);
  RunEStep(s.model, s.log_b, s.stats, s.scratch, ranks);
}

bool Converged(const std::vector<IterationRecord>& h, const TrainOptions& o) {
  if (h.size() < 2) return false;
  const IterationRecord& a = h[h.size() - 2];
  const IterationRecord& b = h.back();
  // Only at the final Z: while annealing, the objective itself changes between iterations.
  if (a.z != b.z) return false;
  if (o.estimator == Estimator::kEntropic && !o.z.Finished(a.iteration)) return false;
  if (b.parameters_trimmed > 0 || b.states_trimmed > 0 || b.states_unused_removed > 0) return false;
  return std::abs(b.log_posterior - a.log_posterior) <= o.tolerance * std::abs(b.log_posterior);
}

}  // namespace

EmCheckpoint::~EmCheckpoint() = default;

TrainResult TrainHmm(const std::vector<Eigen::MatrixXd>& data, const TrainOptions& options,
                     const ProgressCallback& progress, const Collective& ranks, EmCheckpoint* checkpoint) {
  return TrainHmmFrom(InitialHmm(data, options), data, options, progress, ranks, checkpoint);
}

TrainResult TrainHmmFrom(const GaussianHmm& start, const std::vector<Eigen::MatrixXd>& data,
                         const TrainOptions& options, const ProgressCallback& progress,
                         const Collective& ranks, EmCheckpoint* checkpoint) {
  options.Validate();
  start.Validate();
  ValidateSequences(data, start.Dims());
  Eigen::Index frames = 0;
  for (const auto& x : data) frames += x.rows();
  if (frames < start.States())
    Fail("training: {} frames in total but {} states; need at least one frame per state", frames,
         start.States());
  TrainResult result;
  result.report.variance_floor_absolute =
      AbsoluteVarianceFloor(StackFrames(data), options.variance_floor);
  const bool entropic = options.estimator == Estimator::kEntropic;
  LoopState s;
  s.model = start;
  int first = 0;
  if (checkpoint)
    if (std::optional<EmState> saved = checkpoint->Resume()) {
      // The loop's whole state at the top of an iteration: the rest follows from it and the data.
      saved->model.Validate();
      s.model = std::move(saved->model);
      result.report.history = std::move(saved->history);
      first = saved->next_iteration;
      if (first < 0 || static_cast<size_t>(first) != result.report.history.size())
        Fail("EM checkpoint: iteration {} with {} recorded", first, result.report.history.size());
    }
  for (int k = first;; ++k) {
    const double z = options.ZAt(k);
    const bool trimming = entropic && options.trimming && z > 0;
    Evaluate(s, data, ranks);
    IterationRecord rec;
    rec.iteration = k;
    rec.z = z;
    rec.log_posterior_before_trim =
        s.stats.log_likelihood + LogPrior(s.model, z, options.covariance_prior);
    if (trimming && k % options.trim_interval == 0 && s.model.States() > 1) {
      const StateTrimResult st = TrimStates(s.model, s.log_b, s.stats.occupancy,
                                            {z, options.covariance_prior, 1e-6}, s.scratch, ranks);
      rec.states_trimmed = st.trimmed;
      rec.states_unused_removed = st.unused_removed;
      if (st.trimmed + st.unused_removed > 0) {
        RunEStep(s.model, s.log_b, s.stats, s.scratch, ranks);
        if (st.unused_removed > 0) rec.log_posterior_before_trim = st.log_posterior_before;
      }
    }
    double log_post = s.stats.log_likelihood + LogPrior(s.model, z, options.covariance_prior);
    if (trimming) {
      // §1.7 with the gradients of this E-step, applied to this model; the first-order test is
      // confirmed by the exact posterior so a trim never lowers it.
      GaussianHmm trimmed = s.model;
      const int count = TrimModelParameters(trimmed, s.stats, z);
      if (count > 0) {
        EStepStats stats;
        RunEStep(trimmed, s.log_b, stats, s.scratch, ranks);
        const double lp = stats.log_likelihood + LogPrior(trimmed, z, options.covariance_prior);
        if (lp >= log_post) {
          s.model = std::move(trimmed);
          s.stats = std::move(stats);
          log_post = lp;
          rec.parameters_trimmed = count;
        } else {
          rec.parameter_trims_rejected = count;
        }
      }
    }
    rec.log_likelihood = s.stats.log_likelihood;
    rec.log_posterior = log_post;
    rec.states = s.model.States();
    rec.transitions = CountTransitions(s.model);
    VOX_ASSERT(std::isfinite(rec.log_likelihood) && std::isfinite(rec.log_posterior));
    result.report.history.push_back(rec);
    if (progress) progress(rec);
    if (Converged(result.report.history, options)) {
      result.report.converged = true;
      break;
    }
    if (k >= options.max_iterations) break;
    MStepOptions m;
    m.z = z;
    m.covariance_prior = options.covariance_prior;
    m.variance_floor = result.report.variance_floor_absolute;
    s.model = MStep(s.model, s.stats, data, m, ranks);
    AssertFiniteModel(s.model);  // no parameter is ever NaN (checked every iteration)
    if (checkpoint) checkpoint->Save({k + 1, s.model, result.report.history});
  }
  result.model = std::move(s.model);
  return result;
}

}  // namespace vox::hmm
