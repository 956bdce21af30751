// `voxface track VIDEO -o tracks.csv|tracks.json [--tracker dlib|mesh|hybrid] [--init points.json]
// [--passes 3] [--overlay overlay.mp4]`: a face tracker backend (track/tracker.h) on a video; the
// overlay is the input with the tracked points and mesh drawn and its sound kept.
#include <array>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "audio/audio_source.h"
#include "command.h"
#include "core/error.h"
#include "core/file_format.h"
#include "render/mesh_overlay.h"
#include "render/video_writer.h"
#include "track/track_video.h"
#include "tracker_flags.h"
#include "video/video_reader.h"

namespace vox::cli {
namespace {

struct TrackArgs {
  std::string video;
  std::string output;
  std::string overlay;
  std::string init;
  track::TrackVideoOptions options;
};

// Re-decodes the video, draws each frame's mesh (points coloured by confidence) and muxes the
// input's audio back in, so the overlay can be checked by eye and ear.
void WriteOverlay(const std::string& video_path, const track::Tracks& tr, const std::string& out) {
  auto reader = video::OpenVideo(video_path);
  const video::VideoInfo& info = reader->info();
  render::VideoWriterOptions wo;
  wo.width = info.width + info.width % 2;  // yuv420p needs even sizes: pad one column/row
  wo.height = info.height + info.height % 2;
  wo.fps = info.fps;
  std::unique_ptr<audio::AudioSource> sound;
  if (info.has_audio) {
    sound = audio::OpenAudio(video_path, {});
    wo.audio_rate = sound->sample_rate();
  }
  render::VideoWriter writer(out, wo);
  if (sound) {
    std::vector<float> buf(1 << 14);
    while (size_t n = sound->Read(buf.data(), buf.size())) writer.WriteAudio(buf.data(), n);
  }
  std::vector<cv::Point2f> pts(tr.points());
  std::vector<float> conf(tr.points());
  render::MeshOverlayOptions mo;
  mo.draw_labels = false;  // 26 or 68 names over a 120-px face hide the features being checked
  video::VideoFrame frame;
  cv::Mat canvas;
  for (int t = 0; reader->Next(&frame) && t < tr.frames(); ++t) {
    for (int k = 0; k < tr.points(); ++k) {
      pts[k] = cv::Point2f(static_cast<float>(tr.x(t, k)), static_cast<float>(tr.y(t, k)));
      conf[k] = static_cast<float>(tr.conf(t, k));
    }
    cv::copyMakeBorder(frame.bgr, canvas, 0, wo.height - info.height, 0, wo.width - info.width,
                       cv::BORDER_REPLICATE);
    render::DrawMeshOverlay({pts, conf, tr.edges, {}}, mo, &canvas);
    writer.WriteFrame(canvas);
  }
  writer.Finish();
}

RunFunction Setup(CLI::App* app) {
  auto args = std::make_shared<TrackArgs>();
  app->add_option("video", args->video, "Input video (anything FFmpeg decodes)")->required();
  app->add_option("-o,--output", args->output, "Tracks to write: .csv or .json")->required();
  AddTrackerFlags(app, &args->options);
  app->add_option("--init", args->init,
                  "mesh: points.json giving frame-0 pixel positions by name; missing names are fitted");
  app->add_option("--overlay", args->overlay, "Also write the video with the points drawn (MP4)");
  return [args] {
    ChooseFormat(args->output, {".csv", ".json"});  // before the work, so a typo costs nothing
    args->options.init_points = args->init;
    const track::Tracks tracks = track::TrackVideo(args->video, args->options);
    track::WriteTracks(tracks, args->output);
    if (!args->overlay.empty())
      WithContext("writing overlay " + args->overlay, [&] { WriteOverlay(args->video, tracks, args->overlay); });
  };
}

const CommandRegistrar kRegistrar({"track", "Track facial points in a video (dlib landmarks, or TR-98-20's spring mesh)", Setup});

}  // namespace
}  // namespace vox::cli
