// Inputs for the public-API tests: synthetic voiced audio, float WAV files, a scratch folder.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "common/shell_util.h"
#include "voxface/voxface.hpp"

namespace voxface::testing {

// The message of the voxface::Error `body` throws ("" when it throws nothing, a marker when it
// throws anything else): tests check that messages name the file or option.
template <typename Body>
std::string ErrorOf(Body&& body) {
  try {
    body();
  } catch (const Error& e) {
    return e.what();
  } catch (...) {
    return "<not a voxface::Error>";
  }
  return "";
}

// `seconds` of a 220 Hz tone with harmonics and a little deterministic noise at `rate` Hz,
// the same value on every channel (interleaved): voiced enough to move the face.
inline std::vector<float> Tone(int rate, int channels, double seconds) {
  const auto frames = static_cast<std::size_t>(rate * seconds);
  std::vector<float> s(frames * static_cast<std::size_t>(channels));
  uint32_t noise = 1;
  for (std::size_t i = 0; i < frames; ++i) {
    const double t = static_cast<double>(i) / rate;
    double v = 0;
    for (int h = 1; h <= 5; ++h) v += 0.3 / h * std::sin(2 * std::numbers::pi * 220.0 * h * t);
    noise = noise * 1664525u + 1013904223u;
    v += 0.02 * (static_cast<double>(noise >> 8) / (1 << 24) - 0.5);
    for (int c = 0; c < channels; ++c) s[i * static_cast<std::size_t>(channels) + c] = static_cast<float>(v);
  }
  return s;
}

// A 32-bit float WAV of `samples`: decoded back bit for bit, so a file and a buffer agree.
inline void WriteFloatWav(const std::filesystem::path& path, const std::vector<float>& samples, int rate,
                          int channels) {
  std::ofstream f(path, std::ios::binary);
  auto u32 = [&](uint32_t v) { f.write(reinterpret_cast<const char*>(&v), 4); };
  auto u16 = [&](uint16_t v) { f.write(reinterpret_cast<const char*>(&v), 2); };
  const auto bytes = static_cast<uint32_t>(samples.size() * 4);
  f.write("RIFF", 4), u32(36 + bytes), f.write("WAVEfmt ", 8), u32(16), u16(3), u16(static_cast<uint16_t>(channels));
  u32(static_cast<uint32_t>(rate)), u32(static_cast<uint32_t>(rate * channels * 4));
  u16(static_cast<uint16_t>(channels * 4)), u16(32), f.write("data", 4), u32(bytes);
  f.write(reinterpret_cast<const char*>(samples.data()), bytes);
}

inline std::filesystem::path Scratch() { return vox::testutil::ScratchDir("voxface_api_tests"); }

// The largest difference between two motions' points (infinite when the frame counts differ).
inline double MaxPointDiff(const Motion& a, const Motion& b) {
  if (a.frames() != b.frames() || a.point_count() != b.point_count()) return INFINITY;
  const std::vector<double> pa = a.points(), pb = b.points();
  double d = 0;
  for (std::size_t i = 0; i < pa.size(); ++i) d = std::fmax(d, std::fabs(pa[i] - pb[i]));
  return d;
}

}  // namespace voxface::testing
