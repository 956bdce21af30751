// `voxface animate AUDIO [--model MODEL] [--soft] [--gain G] -o OUT.json|OUT.csv|OUT.mp4`:
// synthesised facial motion for new audio (TR-98-20 §2.3) as point tracks, or as the model's
// reference face warped per frame with the audio muxed in. Thin shell over runtime/animate.h
// (docs/animate.md).
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <memory>
#include <string>

#include "audio/audio_source.h"
#include "command.h"
#include "core/error.h"
#include "model/voxface_model.h"
#include "runtime/animate.h"
#include "pipeline/animate_video.h"
#include "runtime/motion_writer.h"

namespace vox::cli {
namespace {

struct AnimateArgs {
  std::string input, output, model;
  bool soft = false;
  double velocity_weight = 1.0;
  double gain = 1.0;
};

std::string DefaultModelPath() {
#ifdef VOX_DEFAULT_MODEL
  return VOX_DEFAULT_MODEL;
#else
  return "";
#endif
}

void RunAnimate(const AnimateArgs& args) {
  // Check the output kind before any work, so a typo costs nothing.
  std::string ext = std::filesystem::path(args.output).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const bool video = ext == ".mp4";
  runtime::MotionFormat format = runtime::MotionFormat::kJson;
  if (!video) format = runtime::MotionFormatForPath(args.output);
  std::string model_path = args.model;
  if (model_path.empty()) {
    model_path = DefaultModelPath();
    if (model_path.empty() || !std::filesystem::exists(model_path))
      Fail("no default model: run make default-model or pass --model");
  }
  const model::VoxfaceModel model = model::LoadModel(model_path);
  runtime::AnimateOptions options;
  options.soft = args.soft;
  options.trajectory.velocity_weight = args.velocity_weight;
  options.gain = args.gain;
  const runtime::Animator animator(model, options);
  const runtime::Animation animation = [&] {
    auto source = audio::OpenAudio(args.input, animator.open_options());
    return animator.Run(*source);
  }();
  if (video) {
    auto source = audio::OpenAudio(args.input, animator.open_options());
    pipeline::WriteAnimationVideo(model, animation, *source, args.output);
  } else {
    runtime::WriteMotion(animation, args.output, format);
  }
}

RunFunction Setup(CLI::App* app) {
  auto args = std::make_shared<AnimateArgs>();
  app->add_option("audio", args->input, "Speech audio (WAV, FLAC, MP3, a video's sound, ...)")
      ->required();
  app->add_option("-o,--output", args->output, "OUT.json, OUT.csv (point tracks) or OUT.mp4")
      ->required();
  app->add_option("--model", args->model,
                  "Model from voxface train (default: models/default.vxf of the source tree)");
  app->add_flag("--soft", args->soft,
                "Posterior-weighted trajectory (Voice Puppetry) instead of the Viterbi path");
  app->add_option("--velocity-weight", args->velocity_weight,
                  "Hold each frame's velocity this much more to its state's (eq. 3's velocity term)")
      ->capture_default_str();
  app->add_option("--gain", args->gain,
                  "Scale of the motion about the rest face (1 = as learned, 2 = twice as large)")
      ->capture_default_str();
  return [args] { RunAnimate(*args); };
}

const CommandRegistrar kRegistrar({"animate", "Synthesise facial motion for new audio", Setup});

}  // namespace
}  // namespace vox::cli
