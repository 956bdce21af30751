// libsndfile decoder: WAV (all PCM/float/EXTENSIBLE variants), AIFF, FLAC, Ogg Vorbis/Opus and
// MP3 (libsndfile >= 1.1 with mpg123). Tried first for audio files (open_audio.cpp).
#pragma once

#include <memory>
#include <string>

#include "audio/frame_decoder.h"

namespace vox::audio {

// Opens `path` with libsndfile. Returns nullptr and sets `why` (libsndfile's message) when
// libsndfile does not recognise the file, so the caller can try FFmpeg; throws vox::Error for
// a recognised file whose stream is unusable.
std::unique_ptr<FrameDecoder> OpenSndfileDecoder(const std::string& path, std::string& why);
// The same from a file's bytes in memory, through libsndfile's virtual I/O; the decoder keeps
// `bytes` alive. `name` is used in errors.
std::unique_ptr<FrameDecoder> OpenSndfileDecoder(std::shared_ptr<const std::string> bytes,
                                                 const std::string& name, std::string& why);

}  // namespace vox::audio
