// Sample-rate conversion for a live stream (voxface::Stream): FFmpeg's swresample, whose
// polyphase filter (32 taps a phase, its default) holds back ~16 output samples, 1 ms at 16 kHz,
// where soxr's high-quality recipe (resampler.h, what whole files go through) holds back 30-37 ms
// between 10 ms calls: a frame of look-ahead for a filter no feature needs (bench/RESULTS.md
// "Live"). Mono float in and out; the same samples whatever the pieces are.
#pragma once

#include <cstddef>
#include <vector>

#include "ffmpeg/handles.h"

namespace vox::audio {

class StreamResampler {
 public:
  // Throws vox::Error on a rate that is not positive or a converter FFmpeg cannot make.
  StreamResampler(int input_rate, int output_rate);
  // Appends the output for `n` more input samples to `out`.
  void Process(const float* in, std::size_t n, std::vector<float>& out);
  // Ends the stream: appends what the filter still holds.
  void Flush(std::vector<float>& out);
  int input_rate() const { return in_rate_; }
  int output_rate() const { return out_rate_; }

 private:
  void Convert(const float* in, std::size_t n, std::vector<float>& out);

  ffmpeg::SwrPtr swr_;
  int in_rate_, out_rate_;
};

}  // namespace vox::audio
