// `voxface animate AUDIO [--model MODEL] [--soft] [--gain G] -o OUT.json|OUT.csv|OUT.mp4`:
// synthesised facial motion for new audio (TR-98-20 §2.3) as point tracks, or as the model's
// reference face warped per frame with the audio muxed in. Written on the public API alone
// (include/voxface/voxface.hpp; docs/animate.md, docs/api.md).
#include <memory>
#include <string>

#include "command.h"
#include "output_check.h"
#include "voxface/voxface.hpp"

namespace vox::cli {
namespace {

struct AnimateArgs {
  std::string input, output, model;
  voxface::AnimateOptions options;
};

void RunAnimate(const AnimateArgs& args) {
  // The output format first, so a typo in it costs nothing.
  const std::shared_ptr<const voxface::Exporter> exporter = voxface::FindExporter(args.output);
  CheckOutputPath(args.output, {args.input});
  const voxface::Model model = args.model.empty() ? voxface::Model::Default() : voxface::Model::Load(args.model);
  const voxface::Animator animator(model, args.options);
  const voxface::Motion motion = animator.AnimateFile(args.input);
  exporter->Write(motion, voxface::ExportContext{&model, args.input}, args.output);
}

RunFunction Setup(CLI::App* app) {
  auto args = std::make_shared<AnimateArgs>();
  app->add_option("audio", args->input, "Speech audio (WAV, FLAC, MP3, a video's sound, ...)")
      ->required();
  app->add_option("-o,--output", args->output, "OUT.json / OUT.csv (points; the JSON with controls), OUT.controls.json / OUT.controls.csv (ARKit, Live Link Face), OUT.html (player) or OUT.mp4")
      ->required();
  app->add_option("--model", args->model, "Model from voxface train (default: the embedded GRID speaker-1 model)");
  app->add_flag("--soft", args->options.soft,
                "Posterior-weighted trajectory (Voice Puppetry) instead of the Viterbi path");
  app->add_option("--velocity-weight", args->options.velocity_weight,
                  "Hold each frame's velocity this much more to its state's (eq. 3's velocity term)")
      ->capture_default_str();
  app->add_option("--gain", args->options.gain,
                  "Scale of the motion about the rest face (1 = as learned, 2 = twice as large)")
      ->capture_default_str();
  return [args] { RunAnimate(*args); };
}

const CommandRegistrar kRegistrar({"animate", "Synthesise facial motion for new audio", Setup});

}  // namespace
}  // namespace vox::cli
