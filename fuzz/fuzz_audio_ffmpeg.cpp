// The FFmpeg audio decoder (src/audio/ffmpeg_source.*) from memory through its custom
// AVIOContext: any container FFmpeg probes (MPEG program streams as GRID's, MP4/AAC, Matroska,
// WAV, ...), the best audio stream decoded, converted and read to the end through the shared
// downmix and resampling.
#include <cstdint>
#include <memory>
#include <string>

#include "audio/decode_pipeline.h"
#include "audio/ffmpeg_source.h"
#include "audio_read.h"
#include "ffmpeg_alloc_cap.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  vox::fuzz::CapFfmpegAllocations();
  auto bytes = std::make_shared<const std::string>(vox::fuzz::AsText(data, size));
  return vox::fuzz::Run([&] {
    auto source = vox::audio::MakeDecodedSource(vox::audio::OpenFfmpegDecoder(bytes, "fuzz.media"),
                                                "fuzz.media", {});
    vox::fuzz::ReadToTheEnd(*source);
  });
}
