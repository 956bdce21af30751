#include "audio/resampler.h"

#include <soxr.h>

#include "core/error.h"

namespace vox::audio {

static_assert(SOXR_HQ == 4, "ResamplerOptions::quality_recipe default mirrors SOXR_HQ");

void ResamplerOptions::Validate() const {
  if (output_block == 0) FailOption("resampler: output_block must be positive");
}

Resampler::Resampler(int input_rate, int output_rate, const ResamplerOptions& options)
    : output_block_(options.output_block) {
  options.Validate();
  if (input_rate <= 0 || output_rate <= 0)
    Fail("resampler: sample rates must be positive (got {} -> {})", input_rate, output_rate);
  if (input_rate == output_rate) return;
  soxr_error_t error = nullptr;
  const soxr_io_spec_t io = soxr_io_spec(SOXR_FLOAT32_I, SOXR_FLOAT32_I);
  const soxr_quality_spec_t quality = soxr_quality_spec(options.quality_recipe, 0);
  // Single-threaded: benchmarks and CI run one core per job, and soxr's OpenMP split of a
  // mono stream buys nothing at speech rates.
  const soxr_runtime_spec_t runtime = soxr_runtime_spec(1);
  soxr_ = soxr_create(input_rate, output_rate, 1, &error, &io, &quality, &runtime);
  if (error != nullptr || soxr_ == nullptr)
    Fail("resampler: soxr_create {} -> {} Hz failed: {}", input_rate, output_rate,
         error != nullptr ? error : "unknown error");
  scratch_.resize(output_block_);
}

Resampler::~Resampler() { soxr_delete(soxr_); }

void Resampler::Process(const float* in, std::size_t n, std::vector<float>& out) {
  if (n == 0) return;  // soxr reads a null/zero-length input as end of stream
  if (passthrough()) {
    out.insert(out.end(), in, in + n);
    return;
  }
  Drain(in, n, out);
}

void Resampler::Flush(std::vector<float>& out) {
  if (!passthrough()) Drain(nullptr, 0, out);
}

// Feeds `in` (nullptr = end of input) and collects output until soxr has consumed all of it
// and, for the flush, until it has nothing left to give.
void Resampler::Drain(const float* in, std::size_t n, std::vector<float>& out) {
  std::size_t consumed = 0;
  while (true) {
    std::size_t in_done = 0;
    std::size_t out_done = 0;
    const float* feed = in != nullptr ? in + consumed : nullptr;
    const soxr_error_t error =
        soxr_process(soxr_, feed, n - consumed, &in_done, scratch_.data(), output_block_,
                     &out_done);
    if (error != nullptr) Fail("resampler: soxr_process failed: {}", error);
    consumed += in_done;
    out.insert(out.end(), scratch_.begin(), scratch_.begin() + out_done);
    if (in != nullptr && consumed == n && out_done < output_block_) return;
    if (in == nullptr && out_done == 0) return;
  }
}

}  // namespace vox::audio
