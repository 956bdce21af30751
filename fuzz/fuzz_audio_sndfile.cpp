// libsndfile's path (src/audio/sndfile_source.*) from memory: WAV, AIFF, FLAC, Ogg, MP3, AU and
// the rest of what libsndfile sniffs, opened through its virtual I/O and read to the end through
// the shared downmix and resampling. Input libsndfile does not recognise is not FFmpeg's to try
// here (fuzz_audio_ffmpeg covers that half).
#include <cstdint>
#include <memory>
#include <string>

#include "audio/decode_pipeline.h"
#include "audio/sndfile_source.h"
#include "audio_read.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto bytes = std::make_shared<const std::string>(vox::fuzz::AsText(data, size));
  return vox::fuzz::Run([&] {
    std::string why;
    auto decoder = vox::audio::OpenSndfileDecoder(bytes, "fuzz.wav", why);
    if (!decoder) return;
    auto source = vox::audio::MakeDecodedSource(std::move(decoder), "fuzz.wav", {});
    vox::fuzz::ReadToTheEnd(*source);
  });
}
