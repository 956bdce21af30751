// `voxface features INPUT -o OUT.csv|OUT.json`: audio features for the vocal HMM, one row per
// video frame (or per 10 ms analysis frame with --rate analysis). Thin shell over
// audio/feature_pipeline.h; the column set and framing are documented in docs/features.md.
#include <string>

#include <fmt/format.h>

#include "audio/audio_source.h"
#include "audio/feature_pipeline.h"
#include "audio/feature_writer.h"
#include "command.h"
#include "core/atomic_file.h"
#include "core/error.h"

namespace vox::cli {
namespace {

// The library's defaults, spelled as flags (docs/features.md "Default set").
std::string DefaultSet() {
  std::string list;
  for (audio::FeatureGroup g : audio::FeatureSetOptions{}.groups)
    list += (list.empty() ? "" : ",") + audio::FeatureGroupName(g);
  return list;
}

struct FeaturesArgs {
  std::string input, output;
  std::string fps = audio::FeaturePipelineOptions{}.fps.ToString();
  std::string rate = "video";
  std::string set = DefaultSet();
  bool deltas = false, normalize = false;
  int lpc_order = audio::LpcOptions{}.order;
  long long frames = 0;
  int sample_rate = audio::OpenAudioOptions{}.target_rate;
};

void RunFeatures(const FeaturesArgs& args) {
  audio::FeaturePipelineOptions options;
  options.features.groups = audio::ParseFeatureGroups(args.set);
  options.features.lpc.order = args.lpc_order;
  if (args.rate != "video" && args.rate != "analysis")
    Fail("--rate: '{}' must be 'video' or 'analysis'", args.rate);
  options.analysis_rate = args.rate == "analysis";
  if (!options.analysis_rate) options.fps = Rational::Parse(args.fps);
  options.num_video_frames = args.frames;
  options.deltas = args.deltas;
  options.normalize = args.normalize;
  options.Validate();
  const audio::FeatureFormat format = audio::FeatureFormatForPath(args.output);
  audio::OpenAudioOptions open;
  open.target_rate = args.sample_rate;
  auto source = audio::OpenAudio(args.input, open);
  AtomicFile file(args.output);
  audio::FeatureWriter writer(&file.stream(), format,
                              options.analysis_rate ? "analysis" : options.fps.ToString(),
                              source->sample_rate());
  audio::ExtractFeatures(*source, options, &writer);
  file.Commit();
}

RunFunction Setup(CLI::App* app) {
  auto args = std::make_shared<FeaturesArgs>();
  app->add_option("input", args->input, "Audio or video file (WAV, FLAC, MP3, MPG, ...)")
      ->required();
  app->add_option("-o,--output", args->output, "Output OUT.csv or OUT.json")->required();
  app->add_option("--fps", args->fps, "Video frame rate: 25, 30000/1001, 29.97, 60, ...")
      ->capture_default_str();
  app->add_option("--rate", args->rate, "'video' (rows at --fps) or 'analysis' (10 ms frames)")
      ->capture_default_str();
  app->add_option("--set", args->set,
                  "Feature groups: rasta-plp,plp,lpc,lpcc,formants,energy,bands,pitch")
      ->capture_default_str();
  app->add_flag("--deltas", args->deltas, "Append d_ columns (rastamat 9-point deltas)");
  app->add_flag("--normalize", args->normalize, "Per-utterance mean/variance normalisation");
  app->add_option("--lpc-order", args->lpc_order, "LPC order for lpc and lpcc")
      ->capture_default_str();
  app->add_option("--frames", args->frames,
                  "Exact number of video frames (the video's own count); 0 = ceil(duration*fps)")
      ->capture_default_str();
  app->add_option("--sample-rate", args->sample_rate, "Analysis sample rate in Hz")
      ->capture_default_str();
  return [args] { RunFeatures(*args); };
}

const CommandRegistrar kRegistrar({"features", "Extract audio features for the vocal HMM", Setup});

}  // namespace
}  // namespace vox::cli
