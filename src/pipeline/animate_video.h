// The MP4 output of `voxface animate`: the model's reference face warped to every synthesised
// frame (render/face_warp.h, TR-98-20 §2.4 "warp a 2D face image") with the input audio muxed in
// sync (render/video_writer.h), frames at the model's rate.
#pragma once

#include <filesystem>

#include "audio/audio_source.h"
#include "model/voxface_model.h"
#include "runtime/animate.h"

namespace vox::pipeline {

// `audio` is the same recording the animation was made from, opened afresh (it is read to the end
// and interleaved with the frames, so an hour is never held in memory). The video has
// animation.frames() frames, so it lasts ceil(audio duration x fps) / fps: the audio's duration
// within one frame. Throws vox::Error when the model has no reference image, the audio holds a
// different number of samples than were animated, or encoding fails; no file is left then.
void WriteAnimationVideo(const model::VoxfaceModel& model, const runtime::Animation& animation,
                         audio::AudioSource& audio, const std::filesystem::path& path);

}  // namespace vox::pipeline
