// `voxface animate AUDIO [--model MODEL] [--soft] [--gain G] [--view 2d|3d [--yaw DEG]]
// -o OUT.json|.csv|.controls.json|.controls.csv|.html|.glb|.gltf|.mp4`: synthesised facial
// motion for new audio (TR-98-20 §2.3) as point tracks, controls, a player page, a 3D head with
// morph targets, or a video of the model's reference face (warped, or its 3D head) with the
// audio muxed in. Written on the public API alone
// (include/voxface/voxface.hpp; docs/animate.md, docs/api.md).
#include <memory>
#include <string>

#include "command.h"
#include "output_check.h"
#include "voxface/voxface.hpp"

namespace vox::cli {
namespace {

struct AnimateArgs {
  std::string input, output, model, view = "2d";
  double yaw = 0;
  voxface::AnimateOptions options;
};

void RunAnimate(const AnimateArgs& args) {
  // The output format first, so a typo in it costs nothing.
  const std::shared_ptr<const voxface::Exporter> exporter = voxface::FindExporter(args.output);
  CheckOutputPath(args.output, {args.input});
  const voxface::Model model = args.model.empty() ? voxface::Model::Default() : voxface::Model::Load(args.model);
  const voxface::Animator animator(model, args.options);
  const voxface::Motion motion = animator.AnimateFile(args.input);
  exporter->Write(motion, voxface::ExportContext{&model, args.input, args.view, args.yaw}, args.output);
}

RunFunction Setup(CLI::App* app) {
  auto args = std::make_shared<AnimateArgs>();
  app->add_option("audio", args->input, "Speech audio (WAV, FLAC, MP3, a video's sound, ...)")
      ->required();
  app->add_option("-o,--output", args->output, "OUT.json / OUT.csv (points; the JSON with controls), OUT.controls.json / OUT.controls.csv (ARKit, Live Link Face), OUT.html (player), OUT.glb / OUT.gltf (3D head, morph targets) or OUT.mp4")
      ->required();
  app->add_option("--view", args->view, "The MP4's picture: 2d (the warped photo) or 3d (the textured 3D head)")
      ->check(CLI::IsMember({"2d", "3d"}))
      ->capture_default_str();
  app->add_option("--yaw", args->yaw, "With --view 3d: turn the head up to DEG degrees each way in a slow 8 s sway")
      ->check(CLI::Range(-60.0, 60.0))
      ->capture_default_str();
  app->add_option("--model", args->model, "Model from voxface train (default: the embedded GRID speaker-1 model)");
  app->add_flag("--soft", args->options.soft,
                "Posterior-weighted trajectory (Voice Puppetry) instead of the Viterbi path");
  app->add_option("--velocity-weight", args->options.velocity_weight,
                  "Hold each frame's velocity this much more to its state's (eq. 3's velocity term)")
      ->capture_default_str();
  app->add_option("--gain", args->options.gain,
                  "Scale of the motion about the rest face (1 = as learned, 2 = twice as large)")
      ->capture_default_str();
  // A turn without the 3D view is a command-line mistake, reported with the others.
  app->parse_complete_callback([args] {
    if (args->yaw != 0 && args->view != "3d")
      throw CLI::ValidationError("--yaw", "turns the 3D head, so it needs --view 3d");
  });
  return [args] { RunAnimate(*args); };
}

const CommandRegistrar kRegistrar({"animate", "Synthesise facial motion for new audio", Setup});

}  // namespace
}  // namespace vox::cli
