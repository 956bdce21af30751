// FFmpeg decoder (libavformat/libavcodec/libswresample) for the audio track of containers
// libsndfile cannot read: GRID's MPEG-1 program streams with MPEG-1 Layer II audio, MP4/MOV
// with AAC, Matroska, and anything else FFmpeg demuxes.
#pragma once

#include <memory>
#include <string>

#include "audio/frame_decoder.h"

namespace vox::audio {

// Opens the best audio stream of `path` (FFmpeg's av_find_best_stream choice). Throws
// vox::Error naming the file when FFmpeg cannot read it, when it has no audio track, or when
// no decoder for its codec is installed.
std::unique_ptr<FrameDecoder> OpenFfmpegDecoder(const std::string& path);
// The same from a file's bytes in memory, through a custom AVIOContext (ffmpeg/memory_input.h);
// the decoder keeps `bytes` alive. `name` is used in errors.
std::unique_ptr<FrameDecoder> OpenFfmpegDecoder(std::shared_ptr<const std::string> bytes,
                                                const std::string& name);

}  // namespace vox::audio
