#include "augment/fft_ops.h"

#include <algorithm>
#include <complex>

#include <unsupported/Eigen/FFT>

#include "core/fft_planning.h"

namespace vox::augment {
namespace {

std::size_t NextPow2(std::size_t n) {
  std::size_t p = 1;
  while (p < n) p <<= 1;
  return p;
}

std::vector<std::complex<double>> Spectrum(const std::vector<float>& x, std::size_t n, Eigen::FFT<double>& fft) {
  std::vector<double> padded(n, 0.0);
  std::copy(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(std::min(x.size(), n)), padded.begin());
  std::vector<std::complex<double>> out;
  const std::lock_guard<std::mutex> lock(FftPlanningMutex());  // a new size plans (core/fft_planning.h)
  fft.fwd(out, padded);
  return out;
}

}  // namespace

std::vector<float> Convolve(const std::vector<float>& x, const std::vector<float>& h) {
  if (x.empty() || h.empty()) return std::vector<float>(x.size(), 0.0f);
  const std::size_t n = NextPow2(x.size() + h.size() - 1);
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> a = Spectrum(x, n, fft);
  const std::vector<std::complex<double>> b = Spectrum(h, n, fft);
  for (std::size_t k = 0; k < a.size(); ++k) a[k] *= b[k];
  std::vector<double> y;
  {
    const std::lock_guard<std::mutex> lock(FftPlanningMutex());
    fft.inv(y, a);
  }
  return std::vector<float>(y.begin(), y.begin() + static_cast<std::ptrdiff_t>(x.size()));
}

std::size_t BestLag(const std::vector<float>& x, const std::vector<float>& y, std::size_t max_lag) {
  if (x.empty() || y.empty()) return 0;
  const std::size_t n = NextPow2(std::max(x.size(), y.size()) + max_lag);
  Eigen::FFT<double> fft;
  const std::vector<std::complex<double>> a = Spectrum(x, n, fft);
  std::vector<std::complex<double>> b = Spectrum(y, n, fft);
  for (std::size_t k = 0; k < b.size(); ++k) b[k] *= std::conj(a[k]);
  std::vector<double> r;
  {
    const std::lock_guard<std::mutex> lock(FftPlanningMutex());
    fft.inv(r, b);  // r[d] = sum_i x[i] y[i + d]
  }
  std::size_t best = 0;
  for (std::size_t d = 1; d <= std::min(max_lag, r.size() - 1); ++d)
    if (r[d] > r[best]) best = d;
  return best;
}

}  // namespace vox::augment
