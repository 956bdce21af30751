// TR-98-20 §3.1 reconstruction table on held-out clips, with conventional-HMM (k-means and random
// start) and ridge baselines.
#include "pipeline/evaluate.h"

#include <filesystem>

#include <fmt/format.h>

#include "audio/audio_source.h"
#include "core/error.h"
#include "core/log.h"
#include "runtime/voice_adaptation.h"
#include "face/action_units.h"
#include "face/face_vectors.h"
#include "hmm/hmm_diagnostics.h"
#include "hmm/markov_diagnostics.h"
#include "hmm/viterbi.h"
#include "pipeline/discriminative_vocal.h"
#include "runtime/stream.h"
#include "pipeline/train.h"
#include "synth/pos_vel_states.h"
#include "synth/vocal_hmm.h"
#include "track/ibug68.h"

namespace vox::pipeline {

void EvaluateOptions::Validate() const {
  animate.Validate();
  for (int lag : live_lags) runtime::StreamOptions{.lag = lag}.Validate();
  metrics.Validate();
  ridge.Validate();
}

eval::MetricsOptions MetricsFor(const std::vector<std::string>& names) {
  eval::MetricsOptions o;
  // A 68-point set has the inner lip mid-points: their gap is the mouth's real opening (the
  // outer mid-points also move with the lips' thickness as they purse or stretch).
  if (face::FindPoint(names, track::ibug68::kInnerUpperName) >= 0 &&
      face::FindPoint(names, track::ibug68::kInnerLowerName) >= 0) {
    o.upper_lip = track::ibug68::kInnerUpperName;
    o.lower_lip = track::ibug68::kInnerLowerName;
  }
  return o;
}

namespace {

// The §3.1 "most probable state sequence" reconstruction: Viterbi on the true observations,
// then the eq. 3 trajectory through that state sequence.
Eigen::MatrixXd StateSequenceReconstruction(const model::VoxfaceModel& m,
                                            const synth::TrajectorySynthesizer& synth,
                                            const Eigen::MatrixXd& truth) {
  const Eigen::MatrixXd obs = m.face_space.Observations({truth})[0];
  const Eigen::MatrixXd log_b = hmm::EmissionLogLikelihoods(m.facial, {obs})[0];
  const hmm::ViterbiPath path = hmm::Viterbi(m.facial.initial, m.facial.transition, log_b);
  return m.face_space.ToPoints(synth.Run(path.states));
}

std::vector<Eigen::MatrixXd> Animate(const model::VoxfaceModel& m, const runtime::AnimateOptions& o,
                                     const std::vector<ClipData>& clips) {
  const runtime::Animator animator(m, o);
  runtime::AnimateScratch scratch;
  std::vector<Eigen::MatrixXd> out;
  for (const ClipData& c : clips)
    out.push_back(WithContext("clip " + c.name, [&] { return animator.RunFeatures(c.features, scratch).points; }));
  return out;
}

// Each clip's audio (its file, c.name) through the live runtime at `lag`, fitted to its frames.
std::vector<Eigen::MatrixXd> AnimateLive(const model::VoxfaceModel& m, const runtime::AnimateOptions& o, int lag,
                                         const std::vector<ClipData>& clips) {
  const runtime::Animator animator = runtime::StreamingAnimator(m, o);
  std::vector<Eigen::MatrixXd> out;
  for (const ClipData& c : clips)
    out.push_back(WithContext("clip " + c.name, [&] {
      std::vector<Eigen::RowVectorXd> rows;
      runtime::AnimationStream stream(animator, {.lag = lag, .name = c.name},
                                      [&](const runtime::StreamFrame& f) { rows.push_back(f.points); });
      const std::unique_ptr<audio::AudioSource> source = audio::OpenAudio(c.name, animator.open_options());
      std::vector<float> piece(320);  // 20 ms, as a microphone delivers
      while (const std::size_t n = source->Read(piece.data(), piece.size())) stream.Push(piece.data(), n);
      stream.Finish();
      Eigen::MatrixXd points(static_cast<Eigen::Index>(rows.size()), rows.front().size());
      for (std::size_t t = 0; t < rows.size(); ++t) points.row(static_cast<Eigen::Index>(t)) = rows[t];
      return features::FitRows(points, c.frames());
    }));
  return out;
}

// A conventional model: ML Baum-Welch (Z = 0, so never trimmed) with the model's seed, states,
// training clips and face space, from the k-means start the entropic model had (`init` kKMeans,
// §3.1's "same initialization") or from a random fully connected one (kRandom), remapped to audio
// the same way. `obs` are the training clips' facial observations in m's face space.
model::VoxfaceModel ConventionalModel(const model::VoxfaceModel& m, const std::vector<ClipData>& train,
                                      const std::vector<Eigen::MatrixXd>& obs, hmm::Initialisation init) {
  TrainModelOptions o = OptionsFromProvenance(m.provenance);
  o.hmm.estimator = hmm::Estimator::kMaximumLikelihood;
  o.hmm.initialisation = init;
  LogInfo("eval: training the conventional (ML, {} start) facial HMM, {} states, on {} clips",
          hmm::InitialisationName(init), o.hmm.states, train.size());
  model::VoxfaceModel c = m;
  c.facial = TrainFacialHmm(obs, o.hmm).model;
  const std::vector<ClipData> heard = WithAudioCopies(train);  // as TrainModel remaps
  c.vocal = synth::RemapVocalHmm(c.facial, FacialObservations(m.face_space, heard), ClipFeatures(heard), o.remap,
                                 ClipNames(heard))
                .vocal;
  return c;
}

double VocalEntropyRate(const hmm::GaussianHmm& vocal, const std::vector<ClipData>& test) {
  return hmm::DiagnoseHmm(vocal, ClipFeatures(test), 0.0).entropy_rate_bits;
}

nlohmann::json MetricsJson(const eval::TrajectoryMetrics& t) {
  return {{"err", t.err},           {"rmse_px", t.rmse_px}, {"rmse_iod", t.rmse_iod},
          {"vel_rmse_px", t.vel_rmse_px}, {"mouth_r", t.mouth_r},
          {"mouth_sd_ratio", t.mouth_sd_ratio}};
}

}  // namespace

EvaluationReport EvaluateModel(const model::VoxfaceModel& given, const std::vector<ClipData>& test_clips,
                               const std::vector<ClipData>& given_train, const EvaluateOptions& options) {
  options.Validate();
  // Every row scores the features the animator computes: without the phonetic stream when the
  // options leave it out, for the training clips (the baselines' data) as for the test clips.
  const model::VoxfaceModel m = runtime::ModelFor(given, options.animate);
  std::vector<ClipData> train = given_train;
  for (ClipData& c : train)
    if (c.feature_columns.size() > m.feature_columns.size()) {
      const auto d = static_cast<Eigen::Index>(m.feature_columns.size());
      c.feature_columns.resize(m.feature_columns.size());
      c.features = Eigen::MatrixXd(c.features.leftCols(d));
      for (Eigen::MatrixXd& copy : c.audio_copies) copy = Eigen::MatrixXd(copy.leftCols(d));
    }
  if (test_clips.empty()) Fail("eval: no test clips");
  const std::vector<std::string>& names = m.face_space.point_names();
  std::vector<ClipData> test = test_clips;
  for (ClipData& c : test) {
    if (c.point_names != names) Fail("clip {}: its points are not the model's", c.name);
    if (c.feature_columns != m.feature_columns) Fail("clip {}: its audio features are not the model's", c.name);
    // The truth in the model's face frame and about its rest face, as the training clips were
    // put (LoadClips): the metrics score motion, not where the tracker started the clip's points.
    AlignToFace(m.face_space.mean_face(), &c);
    RecentreOnFace(m.face_space.mean_face(), &c);
  }
  EvaluationReport r;
  std::vector<Eigen::MatrixXd> truth;
  for (const ClipData& c : test) {
    r.clips.push_back(c.name);
    r.frames += c.frames();
    truth.push_back(c.points);
  }
  const Eigen::RowVectorXd& rest = m.face_space.mean_face();
  auto add_row = [&](const std::string& name, const std::vector<Eigen::MatrixXd>& predicted) {
    r.rows.push_back({name, eval::EvaluatePooled(predicted, truth, names, options.metrics, rest)});
  };

  const synth::TrajectorySynthesizer synth(synth::PosVelStates(m.facial), options.animate.trajectory);
  std::vector<Eigen::MatrixXd> predicted;
  for (const Eigen::MatrixXd& t : truth) predicted.push_back(StateSequenceReconstruction(m, synth, t));
  add_row("state_sequence", predicted);

  add_row("vocal", Animate(m, options.animate, test));
  for (int lag : options.live_lags) add_row(fmt::format("vocal_live_lag{}", lag), AnimateLive(given, options.animate, lag, test));

  const face::ActionUnitBasis au = face::ActionUnitBasis::Build(names, rest);
  predicted.clear();
  for (const Eigen::MatrixXd& t : truth) predicted.push_back(au.Reconstruct(au.Fit(t)));
  add_row("action_units", predicted);

  // The yardstick of doing nothing: the rest face on every frame (err 1 by eq. 4's definition;
  // its vel_rmse_px is the truth's own frame-to-frame motion, tracker jitter included).
  predicted.clear();
  for (const Eigen::MatrixXd& t : truth) predicted.push_back(rest.replicate(t.rows(), 1));
  add_row("rest_face", predicted);

  r.entropy_rate_entropic_bits = VocalEntropyRate(m.vocal, test);
  const hmm::MarkovDiagnostics markov = hmm::DiagnoseMarkovChain(m.facial.transition);
  r.perplexity = markov.perplexity;
  r.states = m.facial.States();

  if (options.baselines) {
    if (train.empty()) Fail("eval: the baselines need the model's training clips");
    const std::vector<Eigen::MatrixXd> obs = FacialObservations(m.face_space, train);
    const model::VoxfaceModel conventional = ConventionalModel(m, train, obs, hmm::Initialisation::kKMeans);
    add_row("vocal_conventional", Animate(conventional, options.animate, test));
    r.has_conventional = true;
    r.entropy_rate_conventional_bits = VocalEntropyRate(conventional.vocal, test);
    r.perplexity_conventional = hmm::DiagnoseMarkovChain(conventional.facial.transition).perplexity;
    r.states_conventional = conventional.facial.States();

    const model::VoxfaceModel random = ConventionalModel(m, train, obs, hmm::Initialisation::kRandom);
    add_row("vocal_conventional_random", Animate(random, options.animate, test));
    r.entropy_rate_conventional_random_bits = VocalEntropyRate(random.vocal, test);
    r.perplexity_conventional_random = hmm::DiagnoseMarkovChain(random.facial.transition).perplexity;
    r.states_conventional_random = random.facial.States();

    // The regressions learn from what the model's audio side learnt from: the clips and their
    // perturbed copies.
    const std::vector<ClipData> heard = WithAudioCopies(train);
    LogInfo("eval: fitting the ridge baseline on {} clips ({} with the audio copies)", train.size(), heard.size());
    std::vector<Eigen::MatrixXd> targets;
    for (const ClipData& c : heard) targets.push_back(m.face_space.Positions(c.points));
    const eval::RidgeModel ridge = eval::RidgeModel::Fit(ClipFeatures(heard), targets, options.ridge);
    r.ridge_context = ridge.context();
    r.ridge_lambda = ridge.lambda();
    predicted.clear();
    for (const ClipData& c : test) predicted.push_back(m.face_space.ToPoints(ridge.Predict(c.features)));
    add_row("ridge", predicted);

    // The voice-driven path with the ridge's audio context in its emissions (what the HMM would
    // need to beat the ridge: discriminative_vocal.h), decoded and synthesised like `vocal`.
    LogInfo("eval: fitting the discriminative emissions on {} clips", train.size());
    const DiscriminativeVocal disc = DiscriminativeVocal::Fit(m, heard, options.ridge);
    r.discriminative_context = disc.regression().context();
    r.discriminative_lambda = disc.regression().lambda();
    const runtime::Animator animator(m, options.animate);
    runtime::AnimateScratch scratch;
    predicted.clear();
    for (const ClipData& c : test) {
      scratch.log_b = disc.LogLikelihoods(c.features);
      predicted.push_back(animator.Decode(scratch).points);
    }
    add_row("vocal_discriminative", predicted);
  }
  return r;
}

EvaluationReport EvaluateModelOnVideos(const model::VoxfaceModel& m, const std::vector<ClipInput>& test,
                                       const EvaluateOptions& options) {
  const runtime::Animator animator(m, options.animate);
  // The training run's tracking options when recorded, so truth and training data agree.
  ClipDataOptions clip_options;
  if (options.baselines || m.provenance.contains("options"))
    clip_options = OptionsFromProvenance(m.provenance).clips;
  clip_options.features = animator.feature_options();
  auto progress = [&options](const char* what, std::size_t count) {
    options.progress.Report(fmt::format("loading {} clips", what), "clips", 0, static_cast<int64_t>(count));
    return [what, &options](size_t i, size_t n, const ClipData& c) {
      LogInfo("eval: {} clip {}/{} {}: {} frames", what, i + 1, n, c.name, c.frames());
      options.progress.Report(fmt::format("loading {} clips", what), "clips", static_cast<int64_t>(i + 1),
                              static_cast<int64_t>(n));
    };
  };
  // The baselines' training clips before the test clips are tracked (minutes): a model used away
  // from where it was trained (the default model outside the repository) records paths that are
  // not there, and the user should hear so at once, with the way round it.
  std::vector<ClipInput> train_inputs;
  if (options.baselines) {
    train_inputs = ClipsFromProvenance(m.provenance);
    for (const ClipInput& c : train_inputs)
      for (const std::string& file : {c.video, c.tracks})
        if (!file.empty() && !std::filesystem::exists(file))
          Fail("eval: the rows vocal_conventional, vocal_conventional_random, ridge and vocal_discriminative "
               "re-train on the model's {} training clips, and {} is not there (paths as recorded in training): "
               "run eval where the clips are, or give --no-baselines",
               train_inputs.size(), file);
  }
  ClipDataOptions test_options = clip_options;
  test_options.augment = "none";  // the test clips are scored as they are
  std::vector<ClipData> test_clips = LoadClips(test, test_options, progress("test", test.size()));
  // A warp (animate --warp, --adapt, or one `voxface adapt` stored): the test clips' features are
  // the ones animate would compute, for every row alike (it is the front end, not a row's).
  if (options.animate.adapt || options.animate.warp != 1.0 || runtime::StoredWarp(m) != 1.0)
    for (std::size_t i = 0; i < test_clips.size(); ++i) {
      ClipData& c = test_clips[i];
      WithContext("clip " + c.name, [&] {
        std::unique_ptr<audio::AudioSource> source = audio::OpenAudio(c.name, animator.open_options());
        if (test[i].transcript.empty()) {
          c.features = features::FitRows(animator.Features(*source), c.frames());
          return;
        }
        runtime::AnimateOptions aligned = options.animate;  // this clip's words in its phonetic stream
        aligned.transcript = test[i].transcript;
        c.features = features::FitRows(runtime::Animator(m, aligned).Features(*source), c.frames());
      });
    }
  std::vector<ClipData> train_clips;
  if (options.baselines)
    train_clips = LoadClips(train_inputs, clip_options, progress("training", train_inputs.size()));
  return EvaluateModel(m, test_clips, train_clips, options);
}

nlohmann::json EvaluationReport::ToJson() const {
  nlohmann::json rows_json = nlohmann::json::object();
  for (const EvaluationRow& row : rows) rows_json[row.name] = MetricsJson(row.metrics);
  nlohmann::json entropy = {{"entropic", entropy_rate_entropic_bits}};
  if (has_conventional) {
    entropy["conventional"] = entropy_rate_conventional_bits;
    entropy["conventional_random"] = entropy_rate_conventional_random_bits;
  }
  nlohmann::json j = {{"rows", rows_json},
                      {"entropy_rate_bits", entropy},
                      {"perplexity", perplexity},
                      {"states", states},
                      {"clips", clips},
                      {"frames", frames}};
  if (has_conventional) {
    j["perplexity_conventional"] = perplexity_conventional;
    j["states_conventional"] = states_conventional;
    j["perplexity_conventional_random"] = perplexity_conventional_random;
    j["states_conventional_random"] = states_conventional_random;
    j["ridge"] = {{"context", ridge_context}, {"lambda", ridge_lambda}};
    j["discriminative"] = {{"context", discriminative_context}, {"lambda", discriminative_lambda}};
  }
  return j;
}

std::string EvaluationReport::Table() const {
  // 25 characters: the longest row name, vocal_conventional_random.
  std::string s = fmt::format("{:<25} {:>8} {:>9} {:>9} {:>12} {:>8} {:>9}\n", "row", "err", "rmse_px",
                              "rmse_iod", "vel_rmse_px", "mouth_r", "mouth_sd");
  for (const EvaluationRow& row : rows) {
    const eval::TrajectoryMetrics& t = row.metrics;
    s += fmt::format("{:<25} {:>8.4f} {:>9.3f} {:>9.4f} {:>12.3f} {:>8.3f} {:>9.3f}\n", row.name, t.err,
                     t.rmse_px, t.rmse_iod, t.vel_rmse_px, t.mouth_r, t.mouth_sd_ratio);
  }
  s += fmt::format("entropy rate H(S|audio)/T: entropic {:.4f}", entropy_rate_entropic_bits);
  if (has_conventional)
    s += fmt::format(", conventional {:.4f}, conventional_random {:.4f}", entropy_rate_conventional_bits,
                     entropy_rate_conventional_random_bits);
  s += " bits/frame";
  s += fmt::format("\nfacial perplexity: {:.3f} ({} states)", perplexity, states);
  if (has_conventional)
    s += fmt::format(", conventional {:.3f} ({} states), conventional_random {:.3f} ({} states); "
                     "ridge k = {}, lambda = {:g}",
                     perplexity_conventional, states_conventional, perplexity_conventional_random,
                     states_conventional_random, ridge_context, ridge_lambda);
  s += fmt::format("\n{} test clips, {} frames\n", clips.size(), frames);
  return s;
}

}  // namespace vox::pipeline
