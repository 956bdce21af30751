#include "preview/track_overlay.h"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "audio/audio_source.h"
#include "core/error.h"
#include "core/file_format.h"
#include "render/mesh_overlay.h"
#include "render/video_writer.h"
#include "video/video_reader.h"

namespace vox::preview {

void WriteTrackOverlay(const std::string& video_path, const track::Tracks& tr, const std::string& out,
                       const ProgressReporter& progress) {
  WithContext("writing overlay " + out, [&] {
    ChooseFormat(out, {".mp4"});  // the writer makes MP4 whatever the name says
    auto reader = video::OpenVideo(video_path);
    const video::VideoInfo& info = reader->info();
    render::VideoWriterOptions wo;
    wo.width = info.width + info.width % 2;  // yuv420p needs even sizes: pad one column/row
    wo.height = info.height + info.height % 2;
    wo.fps = info.fps;
    // The video's own sound, at its rate and channels (more than AAC's 8 mixed to mono): the
    // overlay is for watching and listening, not for analysis.
    std::unique_ptr<audio::FrameDecoder> sound;
    if (info.has_audio) {
      sound = audio::OpenNativeAudio(video_path, render::kMaxAudioChannels);
      wo.audio_rate = sound->rate();
      wo.audio_channels = sound->channels();
    }
    render::VideoWriter writer(out, wo);
    if (sound) {
      constexpr std::size_t kBlockFrames = 1 << 14;
      std::vector<float> buf(kBlockFrames * static_cast<std::size_t>(sound->channels()));
      while (std::size_t n = sound->ReadFrames(buf.data(), kBlockFrames)) writer.WriteAudio(buf.data(), n);
    }
    std::vector<cv::Point2f> pts(tr.points());
    std::vector<float> conf(tr.points());
    render::MeshOverlayOptions mo;
    mo.draw_labels = false;  // 26 or 68 names over a 120-px face hide the features being checked
    video::VideoFrame frame;
    cv::Mat canvas;
    const std::string stage = "writing " + std::filesystem::path(out).filename().string();
    progress.Report(stage, "frames", 0, tr.frames());
    for (int t = 0; reader->Next(&frame) && t < tr.frames(); ++t) {
      for (int k = 0; k < tr.points(); ++k) {
        pts[k] = cv::Point2f(static_cast<float>(tr.x(t, k)), static_cast<float>(tr.y(t, k)));
        conf[k] = static_cast<float>(tr.conf(t, k));
      }
      cv::copyMakeBorder(frame.bgr, canvas, 0, wo.height - info.height, 0, wo.width - info.width,
                         cv::BORDER_REPLICATE);
      render::DrawMeshOverlay({pts, conf, tr.edges, {}}, mo, &canvas);
      writer.WriteFrame(canvas);
      progress.Report(stage, "frames", t + 1, tr.frames());
    }
    writer.Finish();
  });
}

}  // namespace vox::preview
