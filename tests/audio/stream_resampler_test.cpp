// The live stream's resampler (audio/stream_resampler.h): any pieces give the same samples, a
// tone keeps its frequency and level, the length is kept, and it holds back about a millisecond.
#include "audio/stream_resampler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/error.h"

namespace vox::audio {
namespace {

std::vector<float> Tone(int rate, double hz, double seconds) {
  std::vector<float> x(static_cast<std::size_t>(rate * seconds));
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = static_cast<float>(0.5 * std::sin(2 * M_PI * hz * i / rate));
  return x;
}

std::vector<float> Convert(const std::vector<float>& in, std::size_t piece, int from, int to) {
  StreamResampler r(from, to);
  std::vector<float> out;
  for (std::size_t at = 0; at < in.size(); at += piece) r.Process(in.data() + at, std::min(piece, in.size() - at), out);
  r.Flush(out);
  return out;
}

TEST(StreamResampler, AnyPiecesGiveTheSameSamplesAndTheToneIsKept) {
  const std::vector<float> in = Tone(48000, 1000, 1.0);
  const std::vector<float> ref = Convert(in, in.size(), 48000, 16000);
  EXPECT_NEAR(static_cast<double>(ref.size()), 16000.0, 2.0);
  for (std::size_t piece : {1u, 7u, 480u, 4096u}) EXPECT_EQ(Convert(in, piece, 48000, 16000), ref) << piece;
  // Level and frequency: the output is 1 kHz at 16 kHz, amplitude 0.5 (past the filter's start).
  double dot_s = 0, dot_c = 0;
  for (std::size_t i = 1000; i < 15000; ++i) {
    dot_s += ref[i] * std::sin(2 * M_PI * 1000 * i / 16000.0);
    dot_c += ref[i] * std::cos(2 * M_PI * 1000 * i / 16000.0);
  }
  EXPECT_NEAR(2 * std::hypot(dot_s, dot_c) / 14000, 0.5, 0.01);
}

TEST(StreamResampler, HoldsBackAboutAMillisecondBetweenPieces) {
  StreamResampler r(48000, 16000);
  const std::vector<float> in = Tone(48000, 300, 0.5);
  std::vector<float> out;
  double worst = 0;
  for (std::size_t at = 0; at + 480 <= in.size(); at += 480) {
    r.Process(in.data() + at, 480, out);
    if (at > 4800) worst = std::max(worst, (at + 480) / 3.0 - static_cast<double>(out.size()));
  }
  EXPECT_LE(worst, 32.0);  // samples at 16 kHz: 2 ms
  EXPECT_THROW(StreamResampler(0, 16000), Error);
}

}  // namespace
}  // namespace vox::audio
