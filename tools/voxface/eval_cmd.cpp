// `voxface eval --model MODEL VIDEO... [--tracks F...] [--transcripts F...] [--report r.json] [--no-baselines] [--hard]
// [--velocity-weight W]`: TR-98-20 §3.1's reconstruction table on held-out clips (state
// sequence, vocal, action units) with the conventional-HMM and ridge baselines, as a table on
// stdout and optionally JSON (voxface::Evaluate; docs/train-eval.md).
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "command.h"
#include "option_flags.h"
#include "output_check.h"
#include "progress.h"
#include "voice_flags.h"
#include "voxface/train.hpp"

namespace vox::cli::eval_cmd {
namespace {

struct EvalArgs {
  std::string model;
  std::vector<std::string> videos;
  std::vector<std::string> tracks, transcripts;
  std::string report;
  bool no_baselines = false;
  voxface::EvaluateOptions options;
};

void RunEval(EvalArgs& a) {
  CheckOutputPath(a.report, a.videos);
  const voxface::Model model = voxface::Model::Load(a.model);
  a.options.baselines = !a.no_baselines;
  std::vector<voxface::ClipInput> clips;
  for (size_t i = 0; i < a.videos.size(); ++i)
    clips.push_back({a.videos[i], a.tracks.empty() || a.tracks[i] == "-" ? "" : a.tracks[i],
                     a.transcripts.empty() || a.transcripts[i] == "-" ? "" : ReadTranscript(a.transcripts[i])});
  ProgressDisplay progress;  // the clips loaded
  const voxface::Evaluation report = voxface::Evaluate(model, clips, a.options, progress.callback());
  progress.Close();
  if (!a.report.empty()) report.Save(a.report);
  std::fputs(report.table().c_str(), stdout);
}

RunFunction Setup(CLI::App* app) {
  auto a = std::make_shared<EvalArgs>();
  app->add_option("--model", a->model, "Model from voxface train")->required();
  app->add_option("videos", a->videos, "Held-out videos (ground truth = their tracked motion)")->required();
  app->add_option("--tracks", a->tracks, "Tracks file per video, in order ('-' = track it)");
  app->add_option("--report", a->report, "Also write the table as JSON");
  app->add_option("--transcripts", a->transcripts,
                  "What each video says, a text file per video in order ('-' for none): a model with the "
                  "phonetic stream is scored with the words aligned (animate --transcript)");
  app->add_flag("--no-baselines", a->no_baselines,
                "Skip the four rows that re-train on the model's training clips (vocal_conventional, "
                "vocal_conventional_random, ridge, vocal_discriminative), which must then be where training found "
                "them");
  app->add_flag("--soft,!--hard", a->options.soft,
                "Score the vocal rows with the posterior-weighted trajectory (--soft, animate's default) "
                "or through the Viterbi path (--hard)");
  app->add_flag("--adapt", a->options.adapt,
                "Adapt to each test clip's voice as animate --adapt does: the warp from its pitch, then fMLLR "
                "(every row scores the adapted features)");
  app->add_option("--phonetic-weight", a->options.phonetic_weight,
                  "The phonetic stream's weight in the vocal rows (animate --phonetic-weight)")
      ->check(FieldCheck(voxface::AnimateOptions{}, &voxface::AnimateOptions::phonetic_weight,
                         voxface::CheckAnimateOptions))
      ->capture_default_str();
  app->add_option("--live-lag", a->options.live_lags,
                  "Repeatable: add a row vocal_live_lagL scoring the clips' audio streamed live (voxface live --lag L)")
      ->expected(1)
      ->allow_extra_args(false)  // `--live-lag 1 a.mpg` still reads a.mpg as a video
      ->take_all()
      ->check(CLI::Range(0, 100000));
  app->add_option("--velocity-weight", a->options.velocity_weight,
                  "Eq. 3's velocity term weighted by this (animate --velocity-weight)")
      ->capture_default_str()
      ->check(FieldCheck(voxface::AnimateOptions{}, &voxface::AnimateOptions::velocity_weight,
                         voxface::CheckAnimateOptions));
  app->parse_complete_callback([a] {
    if (!a->tracks.empty() && a->tracks.size() != a->videos.size())
      throw CLI::ValidationError("--tracks", fmt::format("{} files for {} videos; give one per video, in order "
                                                         "('-' to track that video)",
                                                         a->tracks.size(), a->videos.size()));
    if (!a->transcripts.empty() && a->transcripts.size() != a->videos.size())
      throw CLI::ValidationError("--transcripts", fmt::format("{} files for {} videos; give one per video, in "
                                                              "order ('-' for none)",
                                                              a->transcripts.size(), a->videos.size()));
  });
  return [a] { RunEval(*a); };
}

const CommandRegistrar kRegistrar({"eval", "Score a model on held-out videos (TR-98-20 §3.1)", Setup});

}  // namespace
}  // namespace vox::cli::eval_cmd
