// `voxface features INPUT -o OUT.csv|OUT.json`: audio features for the vocal HMM, one row per
// video frame (or per 10 ms analysis frame with --rate analysis). Thin shell over
// voxface::WriteFeatures; the column set and framing are documented in docs/features.md.
#include <memory>
#include <string>

#include <fmt/format.h>

#include "command.h"
#include "option_flags.h"
#include "output_check.h"
#include "progress.h"
#include "voxface/features.hpp"

namespace vox::cli::features_cmd {
namespace {

struct FeaturesArgs {
  std::string input, output;
  voxface::FeatureOptions options = voxface::DefaultFeatureOptions();
  std::string fps = fmt::format("{}", options.fps.num);
  std::string rate = "video";
};

void RunFeatures(FeaturesArgs& args) {
  CheckOutputPath(args.output, {args.input});
  ProgressDisplay progress;  // the audio read
  voxface::WriteFeatures(args.input, args.output, args.options, progress.callback());
}

RunFunction Setup(CLI::App* app) {
  auto args = std::make_shared<FeaturesArgs>();
  voxface::FeatureOptions& o = args->options;
  app->add_option("input", args->input, "Audio or video file (WAV, FLAC, MP3, MPG, ...)")->required();
  app->add_option("-o,--output", args->output, "Output OUT.csv or OUT.json")->required();
  CLI::Option* fps =
      app->add_option("--fps", args->fps, "Video frame rate: 25, 30000/1001, 29.97, 60, ...")->capture_default_str();
  app->add_option("--rate", args->rate, "'video' (rows at --fps) or 'analysis' (10 ms frames)")
      ->capture_default_str();
  const voxface::FeatureOptions defaults = voxface::DefaultFeatureOptions();
  const auto check = [defaults](auto field) { return FieldCheck(defaults, field, voxface::CheckFeatureOptions); };
  app->add_option("--set", o.groups, "Feature groups: rasta-plp,plp,lpc,lpcc,formants,energy,bands,pitch")
      ->capture_default_str()
      ->check(check(&voxface::FeatureOptions::groups));
  app->add_flag("--deltas", o.deltas, "Append d_ columns (rastamat 9-point deltas)");
  app->add_flag("--normalize", o.normalize, "Per-utterance mean/variance normalisation");
  app->add_flag("--denoise", o.denoise,
                "Suppress additive noise in the PLP bands and energy (as trained models since it do)");
  app->add_option("--lpc-order", o.lpc_order, "LPC order for lpc and lpcc, 1-64")
      ->capture_default_str()
      ->check(check(&voxface::FeatureOptions::lpc_order));
  CLI::Option* frames =
      app->add_option("--frames", o.frames,
                      "Exact number of video frames (the video's own count); 0 = ceil(duration*fps)")
          ->capture_default_str()
          ->check(check(&voxface::FeatureOptions::frames));
  app->add_option("--sample-rate", o.sample_rate, "Analysis sample rate in Hz, 4000-384000")
      ->capture_default_str()
      ->check(check(&voxface::FeatureOptions::sample_rate));
  // --rate and --fps are command-line mistakes when wrong: reported with the others (exit 2).
  app->parse_complete_callback([args, fps, frames] {
    if (args->rate != "video" && args->rate != "analysis")
      throw CLI::ValidationError("--rate", "'" + args->rate + "' must be 'video' or 'analysis'");
    args->options.analysis_rate = args->rate == "analysis";
    if (args->options.analysis_rate) {
      // Rows every 10 ms have no video frame rate or count: those flags would be ignored.
      if (fps->count() > 0) throw CLI::ValidationError("--fps", "sets the rows' video frame rate, and --rate analysis has none");
      if (frames->count() > 0) throw CLI::ValidationError("--frames", "counts video frames, and --rate analysis has none");
      return;
    }
    try {
      args->options.fps = voxface::ParseFrameRate(args->fps);
    } catch (const std::exception& e) {
      throw CLI::ValidationError("--fps", e.what());
    }
  });
  return [args] { RunFeatures(*args); };
}

const CommandRegistrar kRegistrar({"features", "Extract audio features for the vocal HMM", Setup});

}  // namespace
}  // namespace vox::cli::features_cmd
