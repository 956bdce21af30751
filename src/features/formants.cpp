#include "features/formants.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.h"

namespace vox::features {

void FormantOptions::Validate() const {
  if (lpc_order != 0 && (lpc_order < 4 || lpc_order > 64))
    FailOption("formant options: LPC order {} is outside 4..64 (0 = automatic)", lpc_order);
  if (!(min_hz >= 0.0)) FailOption("formant options: min_hz {} is negative", min_hz);
  if (!(max_bandwidth_hz > 0.0)) FailOption("formant options: max bandwidth must be positive");
}

int FormantOptions::ResolvedOrder(int sample_rate) const {
  return lpc_order != 0 ? lpc_order : 2 + sample_rate / 1000;
}

FormantComputer::FormantComputer(const FormantOptions& options, int sample_rate)
    : options_(options), sample_rate_(sample_rate) {
  options_.Validate();
  order_ = options_.ResolvedOrder(sample_rate);
}

FormantComputer::Scratch FormantComputer::MakeScratch() const {
  Scratch s{Eigen::MatrixXd::Zero(order_, order_), Eigen::EigenSolver<Eigen::MatrixXd>(order_),
            {}, {}};
  s.freq.reserve(order_);
  s.bw.reserve(order_);
  return s;
}

void FormantComputer::Compute(const double* a, double* out, Scratch* scratch) const {
  const int p = order_;
  // Companion matrix: first row -a_1..-a_p, ones on the subdiagonal.
  Eigen::MatrixXd& c = scratch->companion;
  c.setZero();
  for (int j = 0; j < p; ++j) c(0, j) = -a[j + 1] / a[0];
  for (int i = 1; i < p; ++i) c(i, i - 1) = 1.0;
  scratch->freq.clear();
  scratch->bw.clear();
  if (c.row(0).cwiseAbs().maxCoeff() > 0.0) {
    scratch->solver.compute(c, /*computeEigenvectors=*/false);
    if (scratch->solver.info() == Eigen::Success) {
      const auto& roots = scratch->solver.eigenvalues();
      for (int i = 0; i < p; ++i) {
        const std::complex<double> z = roots[i];
        if (!(z.imag() > 0.0)) continue;
        const double f = sample_rate_ / (2.0 * std::numbers::pi) * std::atan2(z.imag(), z.real());
        const double b = -sample_rate_ / std::numbers::pi * std::log(std::abs(z));
        if (f > options_.min_hz && b < options_.max_bandwidth_hz && std::isfinite(b)) {
          scratch->freq.push_back(f);
          scratch->bw.push_back(b);
        }
      }
    }
  }
  // Sort candidates by frequency (insertion sort: at most p/2 of them, no allocation).
  auto& f = scratch->freq;
  auto& bw = scratch->bw;
  for (std::size_t i = 1; i < f.size(); ++i)
    for (std::size_t j = i; j > 0 && f[j] < f[j - 1]; --j) {
      std::swap(f[j], f[j - 1]);
      std::swap(bw[j], bw[j - 1]);
    }
  double previous = 0.0;
  for (int n = 0; n < kNumFormants; ++n) {
    if (static_cast<std::size_t>(n) < f.size()) {
      out[2 * n] = f[n];
      out[2 * n + 1] = std::max(bw[n], 0.0);
    } else {
      out[2 * n] = std::max(kNeutralHz[n], previous + 500.0);
      out[2 * n + 1] = options_.max_bandwidth_hz;
    }
    previous = out[2 * n];
  }
}

}  // namespace vox::features
