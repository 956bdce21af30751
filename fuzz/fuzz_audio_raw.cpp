// Raw PCM (src/audio/raw_pcm_source.*), what `voxface animate -` reads on standard input, here
// from memory through fmemopen: the first two bytes are the sample rate (little-endian, 1 to
// 65535 Hz, 0 is refused as --raw-rate 0 is), the third the channel count, then s16le samples.
// The stream goes through the shared downmix and 16 kHz resampling (decode_pipeline.h).
#include <cstdint>
#include <cstdio>
#include <memory>

#include "audio/audio_source.h"
#include "audio_read.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 3) return 0;
  vox::audio::OpenAudioOptions options;
  options.raw_rate = data[0] | (data[1] << 8);
  options.raw_channels = data[2];
  // fmemopen refuses an empty buffer; an empty stream is a file of no bytes instead.
  std::FILE* stream = size > 3 ? fmemopen(const_cast<std::uint8_t*>(data + 3), size - 3, "rb")
                               : std::fopen("/dev/null", "rb");
  if (stream == nullptr) return 0;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> closer(stream, &std::fclose);
  return vox::fuzz::Run([&] {
    auto source = vox::audio::OpenRawPcm(stream, "<fuzz stdin>", options);
    vox::fuzz::ReadToTheEnd(*source);
  });
}
