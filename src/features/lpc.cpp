#include "features/lpc.h"

#include <cmath>

#include <Eigen/Core>

#include "features/frame_analysis.h"
#include "core/error.h"

namespace vox::features {

double LevinsonDurbin(const double* r, int order, double* a, double* tmp) {
  a[0] = 1.0;
  for (int i = 1; i <= order; ++i) a[i] = 0.0;
  if (!(r[0] > 0.0)) return 0.0;
  double error = r[0];
  for (int i = 1; i <= order; ++i) {
    double acc = r[i];
    for (int j = 1; j < i; ++j) acc += a[j] * r[i - j];
    const double k = -acc / error;
    const double next = error * (1.0 - k * k);
    // |k| >= 1 means r is not positive definite (rounding on a perfectly predictable signal):
    // stop, keeping the stable order i-1 model already in a (higher coefficients stay 0).
    if (!(next > 0.0)) return error;
    for (int j = 1; j < i; ++j) tmp[j] = a[j] + k * a[i - j];
    for (int j = 1; j < i; ++j) a[j] = tmp[j];
    a[i] = k;
    error = next;
  }
  return error;
}

void LpcToCepstrum(const double* a, int order, int num_cep, double* c) {
  const double a0 = a[0];
  c[0] = -std::log(a0);
  for (int n = 1; n < num_cep; ++n) {
    double sum = 0.0;
    for (int m = 1; m < n; ++m)
      if (m <= order) sum += (n - m) * (a[m] / a0) * c[n - m];
    const double an = n <= order ? a[n] / a0 : 0.0;
    c[n] = -(an + sum / n);
  }
}

void LpcOptions::Validate() const {
  if (order < 1 || order > 64) FailOption("lpc options: order {} is outside 1..64", order);
  if (!(preemphasis >= 0.0 && preemphasis < 1.0))
    FailOption("lpc options: pre-emphasis {} is outside [0, 1)", preemphasis);
  if (!(noise_correction >= 0.0 && noise_correction < 1.0))
    FailOption("lpc options: noise correction {} is outside [0, 1)", noise_correction);
}

LpcComputer::LpcComputer(const LpcOptions& options, int frame_length) : options_(options) {
  options_.Validate();
  if (frame_length <= options_.order)
    Fail("lpc options: frame of {} samples is too short for order {}", frame_length,
         options_.order);
  window_ = HammingWindow(frame_length);
}

LpcComputer::Scratch LpcComputer::MakeScratch() const {
  Scratch s;
  s.frame.assign(window_.size(), 0.0);
  s.r.assign(options_.order + 1, 0.0);
  s.tmp.assign(options_.order + 1, 0.0);
  return s;
}

double LpcComputer::Compute(const float* samples, double* a, Scratch* scratch) const {
  const int n = frame_length();
  const int p = options_.order;
  double* x = scratch->frame.data();
  // Pre-emphasis, then Hamming window.
  const double alpha = options_.preemphasis;
  x[0] = (1.0 - alpha) * samples[0] * window_[0];
  for (int i = 1; i < n; ++i) x[i] = (samples[i] - alpha * samples[i - 1]) * window_[i];
  // Biased autocorrelation r_k = sum_n x_n x_{n+k}.
  double* r = scratch->r.data();
  // (Eigen's dot products vectorise with several accumulators; a plain loop cannot reorder.)
  for (int k = 0; k <= p; ++k)
    r[k] = Eigen::Map<const Eigen::VectorXd>(x, n - k).dot(Eigen::Map<const Eigen::VectorXd>(x + k, n - k));
  r[0] *= 1.0 + options_.noise_correction;
  return LevinsonDurbin(r, p, a, scratch->tmp.data());
}

}  // namespace vox::features
