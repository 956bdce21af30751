// Turns any FrameDecoder into an AudioSource: block-wise downmix (downmix.h), soxr resampling
// to the target rate (resampler.h), a finiteness check and clamping to full scale. Shared by
// the libsndfile, FFmpeg and raw-PCM decoders so they all stream through the same bounded
// buffers.
#pragma once

#include <memory>
#include <string>

#include "audio/audio_source.h"
#include "audio/frame_decoder.h"

namespace vox::audio {

// Frames pulled from a decoder per block: 4096 frames is 0.1 s at 44.1 kHz, so buffers stay
// under a megabyte even for eight-channel 192 kHz audio.
inline constexpr std::size_t kDecodeBlockFrames = 4096;

std::unique_ptr<AudioSource> MakeDecodedSource(std::unique_ptr<FrameDecoder> decoder,
                                               std::string name,
                                               const OpenAudioOptions& options);

}  // namespace vox::audio
