// The figure-eight experiment of TR-98-20 Figure 4: an entropic and a conventional (ML) HMM fitted
// to a noisy figure-eight of positions and velocities from the same initialisation and the same
// initial state count, compared on ambiguity (entropy rate, Viterbi mass), sparsity (perplexity,
// surviving states and transitions) and fit; then three syntheses from the entropic model's state
// sequence for a fresh noisy lap, scored against the noiseless curve:
//   pos_vel    - the eq. 3 closed-form trajectory (positions and velocities),
//   pos_only   - the geodesic on positions alone (frames clump on the state means),
//   pos_smooth - positions plus a smoothness penalty.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "eval/figure8_data.h"
#include "hmm/baum_welch.h"
#include "hmm/hmm_diagnostics.h"
#include "synth/trajectory_baselines.h"

namespace vox::eval {

struct Figure8ExperimentOptions {
  // Training data: 5 noisy laps, 300 frames — the size of TR-98-20 §3's first experiment. The
  // entropic prior has weight Z = 1 against the expected counts, so its effect shows where the
  // evidence per parameter is modest, as in the paper; with 10x the data both estimators agree.
  Figure8Options train{.frames = 300, .period_frames = 60.0, .noise_sigma = 0.03, .phase = 0.0,
                       .seed = 1};
  // Test lap(s) whose Viterbi state sequence drives the syntheses: 3 laps, started at another
  // phase with other noise, so the trajectories are scored on data the models never saw.
  Figure8Options test{.frames = 180, .period_frames = 60.0, .noise_sigma = 0.03, .phase = 0.37,
                      .seed = 2};
  // Weight of the smoothness penalty of the pos_smooth baseline (trajectory_baselines.h).
  synth::SmoothingOptions smoothing;
  // Training options shared by both fits; `estimator` is set per fit, everything else (state
  // count, seed, schedule) is identical so the two start from the same initial model.
  hmm::TrainOptions training;
};

struct Figure8ModelResult {
  hmm::TrainResult training;
  hmm::HmmDiagnostics diagnostics;  // on the training data
};

struct Figure8Result {
  Figure8Data train;
  Figure8Data test;
  Figure8ModelResult entropic;
  Figure8ModelResult conventional;
  std::vector<int> test_states;  // entropic Viterbi path through the test observations
  Eigen::MatrixXd pos_vel, pos_only, pos_smooth;  // T_test x 2 syntheses
  double pos_vel_rms = 0, pos_only_rms = 0, pos_smooth_rms = 0;  // vs test.clean
};

// Runs everything; deterministic for fixed options.
Figure8Result RunFigure8Experiment(const Figure8ExperimentOptions& options,
                                   const hmm::ProgressCallback& progress = {});

// {"entropic": M, "conventional": M, "trajectory": {"pos_vel": e, "pos_only": e, "pos_smooth": e}}
// with M = {entropy_rate_bits, viterbi_mass, perplexity, states, transitions, loglik, ...}.
nlohmann::json Figure8Report(const Figure8Result& result, const Figure8ExperimentOptions& options);


}  // namespace vox::eval
