// `voxface track VIDEO -o tracks.csv|tracks.json [--tracker dlib|mesh|hybrid] [--init points.json]
// [--passes 3] [--overlay overlay.mp4]`: a face tracker backend on a video (voxface::Track); the
// overlay is the input with the tracked points and mesh drawn and its sound kept. The tracking
// flags come from voxface::TrackOptions::Describe() (docs/options.md).
#include <memory>
#include <string>

#include "command.h"
#include "option_flags.h"
#include "output_check.h"
#include "progress.h"
#include "voxface/train.hpp"

namespace vox::cli::track_cmd {
namespace {

struct TrackArgs {
  std::string video;
  std::string output;
  std::string overlay;
  std::shared_ptr<GivenOptions> given = std::make_shared<GivenOptions>();
};

void RunTrack(const TrackArgs& a) {
  voxface::TrackOptions options;
  ApplyOptions(*a.given, &options);
  ProgressDisplay progress;  // the frames tracked, then the overlay's written
  const voxface::Tracks tracks = voxface::Track(a.video, options, progress.callback());
  tracks.Save(a.output);
  if (!a.overlay.empty()) voxface::WriteTrackOverlay(a.video, tracks, a.overlay, progress.callback());
}

RunFunction Setup(CLI::App* app) {
  auto args = std::make_shared<TrackArgs>();
  app->add_option("video", args->video, "Input video (anything FFmpeg decodes)")->required();
  app->add_option("-o,--output", args->output, "Tracks to write: .csv or .json")->required();
  AddOptionFlags<voxface::TrackOptions>(app, voxface::TrackOptions::Describe(), args->given);
  app->add_option("--overlay", args->overlay, "Also write the video with the points drawn (MP4)");
  app->parse_complete_callback([args] {
    CheckGivenOptions<voxface::TrackOptions>(*args->given, voxface::TrackOptions::Describe());
    // The outputs' formats with the other flags, so a typo costs nothing.
    try {
      voxface::Tracks::CheckOutputPath(args->output);
    } catch (const voxface::Error& e) {
      throw CLI::ValidationError("--output", e.what());
    }
    try {
      if (!args->overlay.empty()) voxface::CheckOverlayPath(args->overlay);
    } catch (const voxface::Error& e) {
      throw CLI::ValidationError("--overlay", e.what());
    }
  });
  return [args] {
    CheckOutputPath(args->output, {args->video});
    if (!args->overlay.empty()) CheckOutputPath(args->overlay, {args->video, args->output});
    RunTrack(*args);
  };
}

const CommandRegistrar kRegistrar({"track", "Track facial points in a video (dlib landmarks, or TR-98-20's spring mesh)", Setup});

}  // namespace
}  // namespace vox::cli::track_cmd
