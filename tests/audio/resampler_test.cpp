// The streaming soxr wrapper on its own: block independence, length, passthrough.
#include <gtest/gtest.h>

#include <cmath>

#include "audio/resampler.h"
#include "audio/decode_test_util.h"
#include "core/error.h"

namespace vox::audio {
namespace {

std::vector<float> ResampleInChunks(const std::vector<float>& in, int from, int to,
                                    std::size_t chunk, const ResamplerOptions& options = {}) {
  Resampler resampler(from, to, options);
  std::vector<float> out;
  for (std::size_t i = 0; i < in.size(); i += chunk)
    resampler.Process(in.data() + i, std::min(chunk, in.size() - i), out);
  resampler.Flush(out);
  return out;
}

TEST(Resampler, ChunkSizeDoesNotChangeOutput) {
  const auto in = testing::Sine(440.0, 44100, 0.5, 0.5);
  const auto whole = ResampleInChunks(in, 44100, 16000, in.size());
  // Tiny chunks and a tiny output block exercise soxr's partial-consumption path.
  ResamplerOptions small;
  small.output_block = 37;
  const auto pieces = ResampleInChunks(in, 44100, 16000, 113, small);
  ASSERT_EQ(pieces.size(), whole.size());
  for (std::size_t i = 0; i < whole.size(); ++i) EXPECT_NEAR(pieces[i], whole[i], 1e-6) << i;
}

TEST(Resampler, LengthIsRoundedRatio) {
  for (int n : {1, 100, 4410, 44101, 100003}) {
    const std::vector<float> in(static_cast<std::size_t>(n), 0.1f);
    const auto out = ResampleInChunks(in, 44100, 16000, 4096);
    EXPECT_NEAR(static_cast<double>(out.size()), n * 16000.0 / 44100.0, 1.0) << n;
  }
}

TEST(Resampler, EqualRatesPassThroughExactly) {
  const auto in = testing::Sine(123.0, 16000, 0.1, 0.9);
  Resampler resampler(16000, 16000);
  EXPECT_TRUE(resampler.passthrough());
  EXPECT_EQ(ResampleInChunks(in, 16000, 16000, 50), in);
}

TEST(Resampler, RejectsBadRates) {
  EXPECT_THROW(Resampler(0, 16000), Error);
  EXPECT_THROW(Resampler(44100, -1), Error);
  ResamplerOptions options;
  options.output_block = 0;
  EXPECT_THROW(options.Validate(), Error);
}

}  // namespace
}  // namespace vox::audio
