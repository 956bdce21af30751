#include "features/frame_analysis.h"

#include <cmath>
#include <numbers>

#include "core/error.h"

namespace vox::features {

void FrameOptions::Validate() const {
  if (!(hop_s > 0.0 && hop_s <= window_s && window_s <= 1.0))
    FailOption("frame options: need 0 < hop ({} s) <= window ({} s) <= 1 s", hop_s, window_s);
}

FrameLayout FrameLayout::Make(const FrameOptions& options, int sample_rate) {
  options.Validate();
  if (sample_rate < 1000 || sample_rate > 384000)
    Fail("frame options: unsupported sample rate {} Hz", sample_rate);
  FrameLayout layout;
  layout.sample_rate = sample_rate;
  // rastamat: winpts = round(wintime*sr), steppts = round(steptime*sr).
  layout.window = static_cast<int>(std::lround(options.window_s * sample_rate));
  layout.hop = static_cast<int>(std::lround(options.hop_s * sample_rate));
  if (layout.hop < 1) Fail("frame options: hop of {} s is under one sample", options.hop_s);
  return layout;
}

std::int64_t FrameLayout::NumFrames(std::int64_t num_samples) const {
  const std::int64_t usable = num_samples - (window - hop);
  return usable < hop ? 0 : usable / hop;
}

double FrameLayout::CentreTime(std::int64_t k) const {
  return (static_cast<double>(k) * hop + 0.5 * window) / sample_rate;
}

std::int64_t FrameLayout::CentredStart(std::int64_t k, int length) const {
  // Integer centre k*hop + window/2; an odd length puts the extra sample after the centre.
  return k * hop + window / 2 - length / 2;
}

std::vector<double> HanningWindow(int n) {
  std::vector<double> w(n);
  for (int i = 0; i < n; ++i)
    w[i] = 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * (i + 1) / (n + 1)));
  return w;
}

std::vector<double> HannWindow(int n) {
  std::vector<double> w(n, 1.0);
  for (int i = 0; n > 1 && i < n; ++i)
    w[i] = 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * i / (n - 1)));
  return w;
}

std::vector<double> HammingWindow(int n) {
  std::vector<double> w(n, 1.0);
  for (int i = 0; n > 1 && i < n; ++i)
    w[i] = 0.54 - 0.46 * std::cos(2.0 * std::numbers::pi * i / (n - 1));
  return w;
}

int NextPowerOfTwo(int n) {
  int p = 1;
  while (p < n) p *= 2;
  return p;
}

}  // namespace vox::features
