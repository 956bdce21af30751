// A synthetic breath for the silence tests (issue 23 point 2): white noise through one broad
// resonance (a two-pole band pass, 1.4 kHz centre, 800 Hz wide), as air through an open,
// unvoiced vocal tract: aspiration with no period in it, and no level of its own.
#pragma once

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace vox::testutil {

// `seconds` at `rate`, scaled to an RMS of `rms` (in the samples' units), the same every time.
inline std::vector<double> Aspiration(double seconds, double rms, int rate = 16000, unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> white(0.0, 1.0);
  const double r = std::exp(-M_PI * 800.0 / rate), theta = 2 * M_PI * 1400.0 / rate;
  const double a1 = 2 * r * std::cos(theta), a2 = -r * r;
  std::vector<double> y(static_cast<std::size_t>(seconds * rate));
  double y1 = 0, y2 = 0, power = 0;
  for (double& v : y) {
    v = white(rng) + a1 * y1 + a2 * y2;
    y2 = y1;
    y1 = v;
    power += v * v;
  }
  const double scale = rms / std::sqrt(power / static_cast<double>(std::max<std::size_t>(1, y.size())));
  for (double& v : y) v *= scale;
  return y;
}

}  // namespace vox::testutil
