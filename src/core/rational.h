// One frame-rate type for every stage (audio alignment, video decoding and encoding, models,
// motion): an exact fraction, because 30000/1001 is not 29.97 and frame times must not drift
// over an hour.
#pragma once

#include <cstdint>
#include <string>

namespace vox {

struct Rational {
  std::int64_t num = 25;
  std::int64_t den = 1;
  // 0 for a zero denominator (an unknown rate), never a division by zero.
  double value() const { return den ? static_cast<double>(num) / static_cast<double>(den) : 0.0; }
  std::string ToString() const;
  // A rate a frame grid can use: num and den in [1, 2^31 - 1] (FFmpeg's AVRational is int; the
  // bound also keeps sample_rate * den within int64) and at most kMaxFps frames per second.
  bool IsFrameRate() const;
  static constexpr double kMaxFps = 1000.0;
  // "25", "30000/1001", "29.97" (read as the NTSC 30000/1001, likewise 23.976 and 59.94), "12.5".
  // Throws vox::Error on anything else or a rate outside (0, 1000].
  static Rational Parse(const std::string& text);
};

}  // namespace vox
