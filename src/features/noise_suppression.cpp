#include "features/noise_suppression.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace vox::features {

void NoiseSuppressionOptions::Validate() const {
  if (!(window_s >= 0.1 && window_s <= 10.0))
    FailOption("noise suppression: window {} s is outside [0.1, 10]", window_s);
  if (!(smoothing >= 0.0 && smoothing < 1.0))
    FailOption("noise suppression: smoothing {} is outside [0, 1)", smoothing);
  if (!(subtraction >= 0.0 && subtraction <= 10.0))
    FailOption("noise suppression: subtraction factor {} is outside [0, 10]", subtraction);
  if (!(floor > 0.0 && floor <= 1.0))
    FailOption("noise suppression: floor {} is outside (0, 1]", floor);
}

NoiseSuppressor::NoiseSuppressor(const NoiseSuppressionOptions& options, int channels,
                                 double hop_s)
    : options_((options.Validate(), options)), channels_(channels) {
  VOX_ASSERT(channels > 0 && hop_s > 0.0);
  const double frames = options_.window_s / hop_s;
  sub_window_ = std::max(1, static_cast<int>(std::lround(frames / kSubWindows)));
}

NoiseSuppressor::State NoiseSuppressor::MakeState() const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  State s;
  s.smoothed.assign(channels_, 0.0);
  s.current_min.assign(channels_, kInf);
  s.sub_minima.assign(static_cast<std::size_t>(channels_) * kSubWindows, kInf);
  return s;
}

void NoiseSuppressor::Apply(double* power, State* state) const {
  const double a = options_.smoothing;
  const bool first = state->frames == 0;
  const bool sub_window_ends = (state->frames + 1) % sub_window_ == 0;
  const int slot = static_cast<int>((state->frames / sub_window_) % kSubWindows);
  for (int c = 0; c < channels_; ++c) {
    double& s = state->smoothed[c];
    s = first ? power[c] : a * s + (1.0 - a) * power[c];
    double& current = state->current_min[c];
    current = std::min(current, s);
    double* minima = &state->sub_minima[static_cast<std::size_t>(c) * kSubWindows];
    double noise = current;
    for (int u = 0; u < kSubWindows; ++u) noise = std::min(noise, minima[u]);
    if (sub_window_ends) {
      minima[slot] = current;  // overwrites the oldest sub-window
      current = std::numeric_limits<double>::infinity();
    }
    power[c] = std::max(power[c] - options_.subtraction * noise, options_.floor * noise);
  }
  ++state->frames;
}

}  // namespace vox::features
