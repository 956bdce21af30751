// Streaming sample-rate conversion with soxr, so an hour of 44.1 kHz audio is converted in
// fixed-size blocks instead of one whole-file call (issue: peak memory <= 200 MB per hour).
#pragma once

#include <cstddef>
#include <vector>

struct soxr;  // soxr.h's opaque handle, kept out of this header

namespace vox::audio {

struct ResamplerOptions {
  // soxr quality recipe; SOXR_HQ (20-bit, 95% passband) as the issue asks: far above the
  // ~16-bit dynamic range of the speech corpora, at a few percent of decode time.
  unsigned long quality_recipe = 4;  // == SOXR_HQ
  // Output samples produced per soxr_process call; bounds the scratch buffer (64 KiB floats).
  std::size_t output_block = 16384;

  void Validate() const;  // throws vox::Error on a zero block
};

// Mono float resampler from `input_rate` to `output_rate`. Equal rates pass samples through
// bit-exactly (no filter), which keeps 16 kHz inputs identical to the file.
class Resampler {
 public:
  Resampler(int input_rate, int output_rate, const ResamplerOptions& options = {});
  ~Resampler();
  Resampler(const Resampler&) = delete;
  Resampler& operator=(const Resampler&) = delete;

  // Appends the output for `n` more input samples to `out` (about n * ratio samples; soxr
  // holds back a filter's worth until Flush).
  void Process(const float* in, std::size_t n, std::vector<float>& out);
  // Ends the stream: appends the held-back tail. The total output is round(total_in * ratio)
  // samples, so durations are preserved to within a sample.
  void Flush(std::vector<float>& out);

  bool passthrough() const { return soxr_ == nullptr; }

 private:
  void Drain(const float* in, std::size_t n, std::vector<float>& out);

  soxr* soxr_ = nullptr;
  std::size_t output_block_;
  std::vector<float> scratch_;
};

}  // namespace vox::audio
