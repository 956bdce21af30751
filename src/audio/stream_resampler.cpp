#include "audio/stream_resampler.h"

extern "C" {
#include <libavutil/channel_layout.h>
#include <libswresample/swresample.h>
}

#include <cstdint>
#include <limits>

#include "core/error.h"
#include <algorithm>

namespace vox::audio {

StreamResampler::StreamResampler(int input_rate, int output_rate) : in_rate_(input_rate), out_rate_(output_rate) {
  if (input_rate <= 0 || output_rate <= 0)
    Fail("resampler: sample rates must be positive (got {} -> {})", input_rate, output_rate);
  SwrContext* raw = nullptr;
  AVChannelLayout mono = AV_CHANNEL_LAYOUT_MONO;  // swr_alloc_set_opts2 takes it non-const
  const int rc = swr_alloc_set_opts2(&raw, &mono, AV_SAMPLE_FMT_FLT, output_rate, &mono, AV_SAMPLE_FMT_FLT,
                                     input_rate, 0, nullptr);
  swr_.reset(raw);
  if (rc < 0 || swr_init(swr_.get()) < 0)
    Fail("resampler: swresample cannot convert {} -> {} Hz", input_rate, output_rate);
}

void StreamResampler::Convert(const float* in, std::size_t n, std::vector<float>& out) {
  // What this call can give: its input's share plus what the filter held (swr_get_out_samples).
  const int capacity = swr_get_out_samples(swr_.get(), static_cast<int>(n));
  if (capacity < 0) Fail("resampler: swresample cannot size its output ({})", ffmpeg::AvErrorText(capacity));
  const std::size_t at = out.size();
  out.resize(at + static_cast<std::size_t>(capacity));
  auto* dst = reinterpret_cast<std::uint8_t*>(out.data() + at);
  const auto* src = reinterpret_cast<const std::uint8_t*>(in);
  const int got = swr_convert(swr_.get(), &dst, capacity, in ? &src : nullptr, static_cast<int>(n));
  if (got < 0) Fail("resampler: swresample failed ({})", ffmpeg::AvErrorText(got));
  out.resize(at + static_cast<std::size_t>(got));
}

void StreamResampler::Process(const float* in, std::size_t n, std::vector<float>& out) {
  // In pieces swresample's int counts hold.
  constexpr std::size_t kPiece = 1 << 20;
  for (std::size_t done = 0; done < n; done += kPiece) Convert(in + done, std::min(kPiece, n - done), out);
}

void StreamResampler::Flush(std::vector<float>& out) { Convert(nullptr, 0, out); }

}  // namespace vox::audio
