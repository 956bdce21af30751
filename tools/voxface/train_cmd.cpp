// `voxface train VIDEO... [--tracks FILE ...] -o MODEL [--states 24] [--estimator entropic|ml]
// [--remap hard|soft] [--pca-variance 0.98] [--seed S] [--tracker dlib|mesh|hybrid] ...`: TR-98-20
// §2 learning (Figure 1) from synchronised speech video to a model for `voxface animate`
// (voxface::Train; docs/train-eval.md). Every training flag comes from
// voxface::TrainOptions::Describe() (docs/options.md).
#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "command.h"
#include "option_flags.h"
#include "output_check.h"
#include "progress.h"
#include "voxface/cluster.hpp"
#include "voxface/train.hpp"

namespace vox::cli::train_cmd {
namespace {

struct TrainArgs {
  std::vector<std::string> videos;
  std::vector<std::string> tracks;
  std::string output;
  std::shared_ptr<GivenOptions> given = std::make_shared<GivenOptions>();
};

void Info(const std::string& line) { voxface::Log(voxface::LogLevel::kInfo, line); }

void RunTrain(const TrainArgs& a) {
  const auto start = std::chrono::steady_clock::now();
  voxface::TrainOptions options;
  ApplyOptions(*a.given, &options);
  CheckOutputPath(a.output, a.videos);
  std::vector<voxface::ClipInput> clips;
  for (size_t i = 0; i < a.videos.size(); ++i)
    clips.push_back({a.videos[i], a.tracks.empty() || a.tracks[i] == "-" ? "" : a.tracks[i]});

  voxface::TrainProgress progress;
  ProgressDisplay display;  // the clips loaded (tracking them is most of the time)
  progress.on_clip = [&](const voxface::ClipProgress& c) {
    display.Update({"loading clips", "clips", c.index + 1, c.count});
    Info(fmt::format("train: clip {}/{} {}: {} frames, mean point confidence {:.2f}", c.index + 1, c.count,
                     c.name, c.frames, c.mean_confidence));
    if (c.index + 1 == c.count)
      Info(fmt::format("train: {} Baum-Welch facial HMM, {} initial states, seed {}", options.Get("estimator"),
                       options.Get("states"), options.Get("seed")));
  };
  progress.on_iteration = [](const voxface::IterationProgress& it) {
    Info(fmt::format("train: EM iteration {:>3}  Z {:.2f}  log-posterior {:.2f}  log-likelihood {:.2f}  "
                     "states {}  transitions {}",
                     it.iteration, it.z, it.log_posterior, it.log_likelihood, it.states, it.transitions));
  };
  const voxface::Cluster& cluster = voxface::Cluster::Join();
  if (cluster.size() > 1) Info(fmt::format("train: training on {} ranks", cluster.size()));
  const voxface::TrainResult trained = voxface::Train(clips, options, progress, cluster);
  // Every rank holds the same model; rank 0 writes it (atomically: a temporary renamed).
  if (!cluster.root()) return;
  trained.model.Save(a.output);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const voxface::TrainSummary& s = trained.summary;
  Info(fmt::format("train: wrote {}: {} clips, {} frames, {} PCA components ({:.1f}% variance), {} states, "
                   "{} transitions, perplexity {:.2f}, H(S|X)/T {:.4f} bits/frame, {:.1f} s",
                   a.output, s.clips, s.frames, s.components, 100 * s.kept_variance, s.states, s.transitions,
                   s.perplexity, s.entropy_rate_bits, seconds));
}

RunFunction Setup(CLI::App* app) {
  auto a = std::make_shared<TrainArgs>();
  app->add_option("videos", a->videos, "Training videos with speech and a frontal face")->required();
  app->add_option("--tracks", a->tracks,
                  "Tracks file per video, in order (OpenFace or points CSV; '-' = track it)");
  app->add_option("-o,--output", a->output, "Model file to write (.vxf)")->required();
  AddOptionFlags<voxface::TrainOptions>(app, voxface::TrainOptions::Describe(), a->given);
  app->parse_complete_callback([a] {
    CheckGivenOptions<voxface::TrainOptions>(*a->given, voxface::TrainOptions::Describe());
    if (!a->tracks.empty() && a->tracks.size() != a->videos.size())
      throw CLI::ValidationError("--tracks", fmt::format("{} files for {} videos; give one per video, in order "
                                                         "('-' to track that video)",
                                                         a->tracks.size(), a->videos.size()));
    // A model is a .vxf file whatever it is named; a .json name would read as tracks or points.
    if (std::filesystem::path(a->output).extension() != ".vxf")
      throw CLI::ValidationError("--output", "'" + a->output + "': the model is a .vxf file; name it NAME.vxf");
  });
  return [a] { RunTrain(*a); };
}

const CommandRegistrar kRegistrar({"train", "Learn a voice-to-face model from speech videos", Setup});

}  // namespace
}  // namespace vox::cli::train_cmd
