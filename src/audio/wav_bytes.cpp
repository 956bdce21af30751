#include "audio/wav_bytes.h"

#include <algorithm>
#include <cmath>

#include "audio/audio_source.h"
#include "audio/frame_decoder.h"
#include "core/error.h"

namespace vox::audio {
namespace {

void Put32(std::vector<std::uint8_t>& out, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
}

}  // namespace

std::vector<std::uint8_t> NativeWavBytes(const std::string& path) {
  std::unique_ptr<FrameDecoder> decoder = OpenNativeAudio(path, 8);  // more: averaged to mono
  const int channels = decoder->channels();
  const int rate = decoder->rate();
  if (channels < 1 || channels > 64) Fail("{}: {} audio channels", path, channels);
  // RIFF header (44 bytes, sizes filled in at the end): PCM, 16 bits.
  std::vector<std::uint8_t> out = {'R', 'I', 'F', 'F', 0, 0, 0, 0, 'W', 'A', 'V', 'E', 'f', 'm', 't', ' ',
                                   16, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 16, 0,
                                   'd', 'a', 't', 'a', 0, 0, 0, 0};
  out[22] = static_cast<std::uint8_t>(channels);
  Put32(out, 24, static_cast<std::uint32_t>(rate));
  Put32(out, 28, static_cast<std::uint32_t>(rate * channels * 2));
  out[32] = static_cast<std::uint8_t>(channels * 2);
  std::vector<float> block(4096 * static_cast<std::size_t>(channels));
  constexpr std::size_t kMaxData = 0xFFFFFFFFu - 36;
  while (const std::size_t frames = decoder->ReadFrames(block.data(), 4096)) {
    const std::size_t n = frames * static_cast<std::size_t>(channels);
    if (out.size() - 44 + 2 * n > kMaxData) Fail("{}: the sound is too long for one WAV (4 GiB)", path);
    for (std::size_t i = 0; i < n; ++i) {
      const float v = std::isfinite(block[i]) ? std::clamp(block[i], -1.0f, 1.0f) : 0.0f;
      const auto s = static_cast<std::int16_t>(std::lround(v * 32767.0f));
      out.push_back(static_cast<std::uint8_t>(s & 0xff));
      out.push_back(static_cast<std::uint8_t>((s >> 8) & 0xff));
    }
  }
  Put32(out, 4, static_cast<std::uint32_t>(out.size() - 8));
  Put32(out, 40, static_cast<std::uint32_t>(out.size() - 44));
  return out;
}

}  // namespace vox::audio
