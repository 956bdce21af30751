// The MP4 preview as the export stage's format "mp4" (export/format.h): the model's reference
// face warped per frame, or its 3D head (ExportSettings::view), the input's own audio (its rate
// and channels) muxed in (preview/animate_video.h). It needs OpenCV and video encoding, so it
// lives on the training side; libvoxface_train registers it when loaded (src/api_train/
// formats.cpp), replacing the placeholder that tells a runtime-only program what to link.
#include "preview/mp4_format.h"

#include "audio/audio_source.h"
#include "core/error.h"
#include "core/file_format.h"
#include "preview/animate_video.h"
#include "render/video_writer.h"

namespace vox::preview {
namespace {

class Mp4Format final : public exporting::Format {
 public:
  std::string name() const override { return "mp4"; }
  // ".3d.mp4" is always the 3D head, so one run can write both previews (`-o a.mp4 -o a.3d.mp4`).
  std::vector<std::string> extensions() const override { return {".mp4", ".3d.mp4"}; }
  exporting::Needs needs() const override { return {.model = true, .audio = true, .training = true}; }
  void Write(const exporting::ExportRequest& r, const std::filesystem::path& file) const override {
    const std::string path = file.string();
    if (r.model == nullptr) Fail("{}: the MP4 preview needs the model (its reference face)", path);
    if (r.audio_path.empty()) Fail("{}: the MP4 preview needs the audio the motion came from", path);
    // The recording itself, at its own rate and channels (more than AAC's 8 mixed to mono): the
    // motion was made from a 16 kHz mono copy, which is for analysis, not for listening.
    auto native = audio::OpenNativeAudio(r.audio_path, render::kMaxAudioChannels);
    VideoView view;
    const std::string name = ToLower(file.filename().string());
    if (r.settings.view == "3d" || (name.size() > 7 && name.ends_with(".3d.mp4")))
      view.three_d = true;
    else if (r.settings.view != "2d")
      Fail("{}: unknown view '{}' (known: 2d, 3d)", path, r.settings.view);
    view.yaw_degrees = r.settings.yaw_degrees;
    view.width = r.settings.width;
    view.height = r.settings.height;
    view.Validate();
    WriteAnimationVideo(*r.model, *r.animation, *native, path, view, r.progress);
  }
};

}  // namespace

std::shared_ptr<const exporting::Format> MakeMp4Format() { return std::make_shared<Mp4Format>(); }

}  // namespace vox::preview
