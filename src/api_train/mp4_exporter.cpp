// The MP4 preview as an exporter (pipeline/animate_video.h): the model's reference face warped
// per frame, or its 3D head (ExportContext::view), the input's own audio (its rate and
// channels) muxed in. It needs OpenCV and video
// encoding, so it lives in the training library, which registers it when loaded; the runtime
// library alone offers json and csv.
#include "api/api_impl.h"
#include "audio/audio_source.h"
#include "pipeline/animate_video.h"
#include "render/video_writer.h"

namespace voxface {
namespace {

class Mp4Exporter final : public Exporter {
 public:
  std::string name() const override { return "mp4"; }
  std::vector<std::string> extensions() const override { return {".mp4"}; }
  void Write(const Motion& motion, const ExportContext& context, const std::string& path) const override {
    detail::Guard([&] {
      if (context.model == nullptr) vox::Fail("{}: the MP4 preview needs the model (its reference face)", path);
      if (context.audio_path.empty()) vox::Fail("{}: the MP4 preview needs the audio the motion came from", path);
      // The recording itself, at its own rate and channels (more than AAC's 8 mixed to mono): the
      // motion was made from a 16 kHz mono copy, which is for analysis, not for listening.
      auto native = vox::audio::OpenNativeAudio(context.audio_path, vox::render::kMaxAudioChannels);
      vox::pipeline::VideoView view;
      if (context.view == "3d")
        view.three_d = true;
      else if (context.view != "2d")
        vox::Fail("{}: unknown view '{}' (known: 2d, 3d)", path, context.view);
      view.yaw_degrees = context.yaw_degrees;
      view.Validate();
      vox::pipeline::WriteAnimationVideo(context.model->impl().model, motion.impl().animation, *native, path, view);
    });
  }
};

const bool kRegistered = [] {
  RegisterExporter(std::make_shared<Mp4Exporter>());
  return true;
}();

}  // namespace
}  // namespace voxface
