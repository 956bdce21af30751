// Options, per-iteration records and the report of HMM training (algorithms.md §1.11).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "hmm/annealing.h"

namespace vox::hmm {

enum class Estimator {
  kEntropic,           // MAP under Brand's entropic prior with annealing and trimming (§1.11)
  kMaximumLikelihood,  // conventional Baum-Welch: Z = 0 throughout, no trimming
};

// Parses "entropic" / "ml" (the CLI spelling); throws vox::Error otherwise.
Estimator ParseEstimator(const std::string& name);
const char* EstimatorName(Estimator e);

// How the starting model is drawn (kmeans_init.h, random_init.h). Both are seeded.
enum class Initialisation {
  kKMeans,  // k-means++ clusters of the training frames, near-uniform A and pi (InitialHmm)
  kRandom,  // random frames as means, global covariance, Dirichlet(1) A and pi (RandomInitialHmm)
};

// Parses "kmeans" / "random"; throws vox::Error otherwise.
Initialisation ParseInitialisation(const std::string& name);
const char* InitialisationName(Initialisation i);

struct TrainOptions {
  // Initial (over-complete) state count; entropic training trims it down. 24 is a typical
  // facial-HMM size for a few minutes of video (Voice Puppetry trains from an over-complete model).
  int states = 24;
  // Entropic is the point of TR-98-20; ML is the baseline the paper compares against.
  Estimator estimator = Estimator::kEntropic;
  // Upper bound on M-steps; EM with annealing over 20 iterations typically converges well before.
  int max_iterations = 100;
  // Stop when |Δ log-posterior| <= tolerance * |log-posterior| at the final Z (§1.11 step 6).
  double tolerance = 1e-6;
  // Annealing of Z (§1.10); ignored for the ML estimator (Z = 0).
  ZSchedule z;
  // Parameter extinction (§1.7) and state trimming (§1.8); only active while Z > 0.
  bool trimming = true;
  // State trimming runs every trim_interval iterations: each run costs one forward pass per state.
  int trim_interval = 5;
  // Apply the entropic prior to the covariances too, K = scatter / (sum gamma + Z) (§1.9); off
  // leaves the Gaussians at their ML estimate even when Z > 0.
  bool covariance_prior = true;
  // Smallest covariance eigenvalue, relative to the mean per-dimension variance of all training
  // frames (so it is unit-free). 1e-4 keeps zero-variance dimensions and tiny states usable
  // without visibly smoothing real structure (1% of a typical standard deviation).
  double variance_floor = 1e-4;
  // The starting model. k-means++ by default: a data-driven start that both estimators share,
  // as TR-98-20 §3.1 compares entropic and conventional training "from the same initialization",
  // so any difference is the estimator's. kRandom is the textbook Baum-Welch start (random means,
  // fully connected random A and pi; Rabiner 1989 §V.C), the likelier start of §3's conventional
  // model, whose start the TR does not state (entropy rate 1.03 bits); eval trains it as its
  // vocal_conventional_random row. kmeans_iterations and init_jitter apply to kKMeans only.
  Initialisation initialisation = Initialisation::kKMeans;
  // Lloyd iterations after k-means++ seeding; 10 gets the centres close, EM does the rest.
  int kmeans_iterations = 10;
  // Initial transitions/initial probs are 1 + jitter * U(0,1), normalised: near-uniform, with a
  // little seeded asymmetry so no two states start exactly alike.
  double init_jitter = 0.1;
  // Seed of all randomness (k-means++ and jitter, or the random start): same seed and data ->
  // identical model.
  unsigned long long seed = 1;

  // Throws vox::Error naming the first bad field.
  void Validate() const;
  // Z at a given iteration: 0 for ML, the schedule for entropic.
  double ZAt(int iteration) const;
};

// One EM iteration: the model *entering* iteration k (after this iteration's trims) and its scores.
struct IterationRecord {
  int iteration = 0;
  double z = 0;                  // prior weight used for this iteration's posterior and M-step
  double log_likelihood = 0;     // log P(X | model), nats, summed over sequences
  double log_posterior = 0;      // log P(X | model) + log prior (§1.11 step 2), nats
  double log_posterior_before_trim = 0;  // same before this iteration's accepted trims
  int states = 0;                // surviving states
  int transitions = 0;           // non-zero transition probabilities
  int parameters_trimmed = 0;    // transitions / initial probs extinguished (§1.7)
  int parameter_trims_rejected = 0;  // proposed by the §1.7 test but lowering the posterior
  int states_trimmed = 0;        // states removed by the posterior test (§1.8)
  int states_unused_removed = 0;     // states with ~0 occupancy removed outright (§1.8)
};

struct TrainingReport {
  std::vector<IterationRecord> history;
  bool converged = false;           // tolerance met (false: max_iterations reached)
  double variance_floor_absolute = 0;  // the floor in data units actually used
};

// Called after every iteration's E-step (and trims), e.g. to print progress in the CLI.
using ProgressCallback = std::function<void(const IterationRecord&)>;

}  // namespace vox::hmm
