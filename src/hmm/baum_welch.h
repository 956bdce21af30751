// Training of a Gaussian HMM by conventional (ML) or entropic Baum-Welch (algorithms.md §1.11,
// TR-98-20 §3 / Brand NC 1999). Per iteration k:
//   1. emission log-likelihoods and E-step at the model theta_k;
//   2. state trimming (§1.8) every trim_interval iterations while Z > 0, E-step again if any;
//   3. parameter extinction (§1.7) with the gradients of this E-step, kept only if the exact
//      log-posterior does not drop (E-step again to check);
//   4. record log-likelihood and log-posterior of theta_k (§1.11 step 2); stop if converged;
//   5. M-step (entropic MAP rows, §1.9 Gaussians) -> theta_{k+1}; Z follows the schedule (§1.10).
// At fixed Z the recorded log-posterior never decreases (MAP-EM plus posterior-raising trims).
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/collective.h"
#include "hmm/gaussian_hmm.h"
#include "hmm/train_options.h"

namespace vox::hmm {

struct TrainResult {
  GaussianHmm model;       // the last evaluated model (its scores are history.back())
  TrainingReport report;
  // Declared here and defined in baum_welch.cpp, so the one definition of each is libvoxface's,
  // which libvoxface_train calls instead of compiling an inline copy of its own.
  TrainResult();
  TrainResult(const TrainResult&);
  TrainResult(TrainResult&&) noexcept;
  TrainResult& operator=(const TrainResult&);
  TrainResult& operator=(TrainResult&&) noexcept;
  ~TrainResult();
};

// EM's state at the top of an iteration, all the loop needs to go on from there: a job stopped
// after any iteration and resumed from its last saved state ends with the same model, bit for
// bit, as one that ran through (its test: tests/hmm/em_checkpoint_test.cpp).
struct EmState {
  int next_iteration = 0;             // the iteration to run next (history.size())
  GaussianHmm model;                  // theta at that iteration
  std::vector<IterationRecord> history;
};
// Where EM keeps that state (pipeline/checkpoint.h: a file per job, written by rank 0).
class EmCheckpoint {
 public:
  virtual ~EmCheckpoint();
  virtual std::optional<EmState> Resume() = 0;  // the saved state, if any (same on every rank)
  virtual void Save(const EmState& state) = 0;  // after each M-step
};

// Trains from the seeded initial model InitialHmm (k-means++ by default, or the random start of
// options.initialisation), so the entropic and the ML estimator start identical for the same
// options.seed and initialisation. data: one T_s x D matrix per sequence.
// Throws vox::Error on bad data (empty/NaN sequences, fewer frames than states) or options.
// Under MPI every rank calls it with all the data; the E-step's forward-backward is shared by
// sequence and the M-step's Gaussians by state, and the model is the same bytes on any number
// of ranks (core/collective.h). `checkpoint` (optional) saves each iteration and resumes.
TrainResult TrainHmm(const std::vector<Eigen::MatrixXd>& data, const TrainOptions& options,
                     const ProgressCallback& progress = {}, const Collective& ranks = SingleProcess(),
                     EmCheckpoint* checkpoint = nullptr);

// Same from a given starting model (options.states and the initialisation fields are ignored).
TrainResult TrainHmmFrom(const GaussianHmm& start, const std::vector<Eigen::MatrixXd>& data,
                         const TrainOptions& options, const ProgressCallback& progress = {},
                         const Collective& ranks = SingleProcess(), EmCheckpoint* checkpoint = nullptr);

}  // namespace vox::hmm
