#include "eval/figure8_experiment.h"

#include "hmm/gaussian_hmm.h"
#include "hmm/viterbi.h"
#include "synth/pos_vel_states.h"
#include "synth/trajectory_solver.h"

namespace vox::eval {
namespace {

Figure8ModelResult Fit(const Figure8Data& data, const Figure8ExperimentOptions& options,
                       hmm::Estimator estimator, const hmm::ProgressCallback& progress) {
  hmm::TrainOptions train = options.training;
  train.estimator = estimator;
  Figure8ModelResult out;
  out.training = hmm::TrainHmm({data.observations}, train, progress);
  // Diagnose with the prior each estimator optimised, so log_posterior is its own objective.
  const double z = estimator == hmm::Estimator::kEntropic ? train.z.z_final : 0.0;
  out.diagnostics = hmm::DiagnoseHmm(out.training.model, {data.observations}, z,
                                     train.covariance_prior);
  return out;
}

nlohmann::json ModelJson(const Figure8ModelResult& m) {
  const hmm::HmmDiagnostics& d = m.diagnostics;
  return {
      {"entropy_rate_bits", d.entropy_rate_bits},
      {"entropy_rate_nats", d.entropy_rate_nats},
      {"occupancy_entropy_rate_bits", d.occupancy_entropy_rate_bits},
      {"viterbi_mass", d.viterbi_posterior_mass},
      {"perplexity", d.markov.perplexity},
      {"markov_entropy_rate_bits", d.markov.entropy_rate_bits},
      {"mean_dwell_frames", d.markov.mean_dwell_frames},
      {"states", m.training.model.States()},
      {"transitions", d.markov.transitions},
      {"loglik", d.log_likelihood},
      {"log_posterior", d.log_posterior},
      {"iterations", static_cast<int>(m.training.report.history.size())},
      {"converged", m.training.report.converged},
  };
}

}  // namespace

Figure8Result RunFigure8Experiment(const Figure8ExperimentOptions& options,
                                   const hmm::ProgressCallback& progress) {
  Figure8Result r;
  r.train = MakeFigure8(options.train);
  r.test = MakeFigure8(options.test);
  r.entropic = Fit(r.train, options, hmm::Estimator::kEntropic, progress);
  r.conventional = Fit(r.train, options, hmm::Estimator::kMaximumLikelihood, progress);

  // TR-98-20 §2.3: the state sequence comes from the model's Viterbi analysis of new data; the
  // trajectory itself uses only the state Gaussians, never the noisy test samples.
  const hmm::GaussianHmm& model = r.entropic.training.model;
  const Eigen::MatrixXd log_b = hmm::EmissionModel(model).LogLikelihoods(r.test.observations);
  // The test laps start at another phase than the training lap, so the learned initial
  // distribution (where the one training sequence began; entropic training makes it one-hot)
  // says nothing about them: decode from a uniform start.
  const Eigen::VectorXd uniform =
      Eigen::VectorXd::Constant(model.States(), 1.0 / static_cast<double>(model.States()));
  r.test_states = hmm::Viterbi(uniform, model.transition, log_b).states;

  const synth::TrajectorySynthesizer synthesizer(synth::PosVelStates(model));
  r.pos_vel = synthesizer.Run(r.test_states);
  r.pos_only = synth::PositionOnlyTrajectory(synthesizer, r.test_states);
  r.pos_smooth = synth::SmoothedPositionTrajectory(synthesizer, r.test_states, options.smoothing);
  r.pos_vel_rms = RmsError(r.pos_vel, r.test.clean);
  r.pos_only_rms = RmsError(r.pos_only, r.test.clean);
  r.pos_smooth_rms = RmsError(r.pos_smooth, r.test.clean);
  return r;
}

nlohmann::json Figure8Report(const Figure8Result& r, const Figure8ExperimentOptions& options) {
  return {
      {"experiment", "TR-98-20 Figure 4: figure-eight, entropic vs conventional HMM"},
      {"entropic", ModelJson(r.entropic)},
      {"conventional", ModelJson(r.conventional)},
      {"trajectory",
       {{"pos_vel", r.pos_vel_rms}, {"pos_only", r.pos_only_rms}, {"pos_smooth", r.pos_smooth_rms}}},
      {"setup",
       {{"initial_states", options.training.states},
        {"seed", options.training.seed},
        {"train_frames", options.train.frames},
        {"test_frames", options.test.frames},
        {"period_frames", options.train.period_frames},
        {"noise_sigma", options.train.noise_sigma},
        {"trajectory_error", "RMS Euclidean distance to the noiseless curve, test laps"},
        {"entropy_rate", "H(S|X)/T on the training data (algorithms.md §4.1)"}}},
  };
}

}  // namespace vox::eval
