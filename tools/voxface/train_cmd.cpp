// `voxface train VIDEO... [--tracks FILE ...] [--tracker dlib|mesh|hybrid] -o MODEL [--states 24] [--estimator entropic|ml]
// [--remap hard|soft] [--pca-variance 0.98] [--seed S]`: TR-98-20 §2 learning (Figure 1) from
// synchronised speech video to a model for `voxface animate` (docs/train-eval.md).
#include <chrono>
#include <string>
#include <vector>

#include "command.h"
#include "core/error.h"
#include "core/log.h"
#include "pipeline/train.h"
#include "tracker_flags.h"

namespace vox::cli {
namespace {

struct TrainArgs {
  std::vector<std::string> videos;
  std::vector<std::string> tracks;
  std::string output;
  std::string estimator = "entropic";
  std::string remap = "hard";
  pipeline::TrainModelOptions options;
};

void RunTrain(TrainArgs& a) {
  const auto start = std::chrono::steady_clock::now();
  pipeline::TrainModelOptions& o = a.options;
  o.hmm.estimator = hmm::ParseEstimator(a.estimator);
  o.remap.mode = synth::ParseRemapMode(a.remap);
  o.Validate();
  if (!a.tracks.empty() && a.tracks.size() != a.videos.size())
    Fail("--tracks: {} files for {} videos; give one per video, in order ('-' to track that video)",
         a.tracks.size(), a.videos.size());
  std::vector<pipeline::ClipInput> inputs;
  for (size_t i = 0; i < a.videos.size(); ++i)
    inputs.push_back({a.videos[i], a.tracks.empty() || a.tracks[i] == "-" ? "" : a.tracks[i]});

  const std::vector<pipeline::ClipData> clips = pipeline::LoadClips(
      inputs, o.clips, [](size_t i, size_t n, const pipeline::ClipData& c) {
        LogInfo("train: clip {}/{} {}: {} frames, mean point confidence {:.2f}", i + 1, n, c.name,
                c.frames(), c.confidence.size() ? c.confidence.mean() : 0.0);
      });
  LogInfo("train: {} {} facial HMM, {} initial states, seed {}", hmm::EstimatorName(o.hmm.estimator),
          "Baum-Welch", o.hmm.states, o.hmm.seed);
  const pipeline::TrainedModel trained =
      pipeline::TrainModel(clips, o, [](const hmm::IterationRecord& it) {
        LogInfo("train: EM iteration {:>3}  Z {:.2f}  log-posterior {:.2f}  log-likelihood {:.2f}  "
                "states {}  transitions {}",
                it.iteration, it.z, it.log_posterior, it.log_likelihood, it.states, it.transitions);
      });
  model::SaveModel(trained.model, a.output);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const hmm::HmmDiagnostics& d = trained.diagnostics;
  LogInfo("train: wrote {}: {} clips, {} frames, {} PCA components ({:.1f}% variance), {} states, "
          "{} transitions, perplexity {:.2f}, H(S|X)/T {:.4f} bits/frame, {:.1f} s",
          a.output, clips.size(), trained.frames, trained.model.face_space.components(),
          100 * trained.model.face_space.pca().kept_fraction(), trained.model.facial.States(),
          d.markov.transitions, d.markov.perplexity, d.entropy_rate_bits, seconds);
}

RunFunction Setup(CLI::App* app) {
  auto a = std::make_shared<TrainArgs>();
  app->add_option("videos", a->videos, "Training videos with speech and a frontal face")->required();
  app->add_option("--tracks", a->tracks,
                  "Tracks file per video, in order (OpenFace or points CSV; '-' = track it)");
  app->add_option("-o,--output", a->output, "Model file to write (.vxf)")->required();
  AddTrackerFlags(app, &a->options.clips.track);
  app->add_option("--states", a->options.hmm.states, "Initial facial HMM states")->capture_default_str();
  app->add_option("--estimator", a->estimator, "entropic or ml (conventional Baum-Welch)")
      ->capture_default_str();
  app->add_option("--remap", a->remap, "Vocal HMM outputs from the facial Viterbi path (hard) "
                  "or state posteriors (soft)")->capture_default_str();
  app->add_option("--pca-variance", a->options.pca.variance_fraction,
                  "Fraction of face variance the PCA keeps")->capture_default_str();
  app->add_option("--seed", a->options.hmm.seed, "Seed of the HMM initialisation")->capture_default_str();
  app->add_option("--iterations", a->options.hmm.max_iterations, "Most EM iterations")
      ->capture_default_str();
  return [a] { RunTrain(*a); };
}

const CommandRegistrar kRegistrar({"train", "Learn a voice-to-face model from speech videos", Setup});

}  // namespace
}  // namespace vox::cli
