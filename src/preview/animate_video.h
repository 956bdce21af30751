// The MP4 output of `voxface animate`: the model's reference face warped to every synthesised
// frame (render/face_warp.h, TR-98-20 §2.4 "warp a 2D face image"), or its textured 3D head
// driven by the frame's points (render/head_view.h, §2.4's "textured low-poly 3D head"), with
// the input audio muxed in sync (render/video_writer.h), frames at the model's rate.
#pragma once

#include <filesystem>

#include "audio/audio_source.h"
#include "audio/frame_decoder.h"
#include "core/progress.h"
#include "model/voxface_model.h"
#include "runtime/animate.h"

namespace vox::preview {

struct VideoView {
  // false: the warped photo; true: the 3D head.
  bool three_d = false;
  // 3D only: a slow head turn of this amplitude (degrees, |yaw| <= 60), so the depth shows:
  // yaw(t) = yaw_degrees sin(2 pi t / turn_period); 0 keeps the head frontal.
  double yaw_degrees = 0;
  // One turn and back: slow next to speech, so the turn never reads as a gesture.
  double turn_period = 8.0;
  // The picture's size in pixels (`--size WxH`), both even for yuv420p, 16 to 7680 a side;
  // 0 x 0: the reference frame's size (padded to even). The 3D head renders at any size; the 2D
  // warp scales the reference photo and its points to fit, centred, the margins continuing the
  // photo's edges.
  int width = 0;
  int height = 0;
  void Validate() const;
};

// `audio` is the recording the animation was made from, opened afresh with
// audio::OpenNativeAudio: the MP4 carries it at its own rate and channels (AAC; a rate AAC lacks
// goes out at the nearest AAC rate above it), not the 16 kHz mono analysis copy. It is read to
// the end and interleaved with the frames, so an hour is never held in memory, and starts with
// frame 0. The video has animation.frames() frames, so it lasts ceil(audio duration x fps) / fps:
// the audio's duration within one frame. Throws vox::Error when the model has no reference image,
// the audio's duration differs from what was animated (by more than one analysis sample), it has
// more than render::kMaxAudioChannels (8) channels (open it with that limit to get those mixed to
// mono), the 3D head cannot be fitted to the model's points (head::FitHead), or encoding fails;
// no file is left then. `progress` hears "writing NAME" in frames as each is encoded (the slow
// part of animate: a minute of 25 fps speech is 1500 pictures to draw and compress).
void WriteAnimationVideo(const model::VoxfaceModel& model, const runtime::Animation& animation,
                         audio::FrameDecoder& audio, const std::filesystem::path& path,
                         const VideoView& view = {}, const ProgressReporter& progress = {});

// The same for a mono stream (audio in memory, or the analysis copy), muxed at its rate.
void WriteAnimationVideo(const model::VoxfaceModel& model, const runtime::Animation& animation,
                         audio::AudioSource& audio, const std::filesystem::path& path,
                         const VideoView& view = {}, const ProgressReporter& progress = {});

}  // namespace vox::preview
