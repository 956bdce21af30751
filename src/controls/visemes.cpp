#include "controls/visemes.h"

#include <array>
#include <cmath>

#include "core/error.h"

namespace vox::controls {
namespace {

// Prototype mouths (open, round, spread, tuck) of the 14 speech visemes, from how each class
// is articulated: PP lips pressed; FF lower lip under the upper teeth; CH, RR, oh, ou rounded;
// SS, ih, E spread; aa wide open.
struct Prototype {
  double open, round, spread, tuck;
};
constexpr std::array<Prototype, 14> kPrototypes = {{
    {0.00, 0.10, 0.00, 0.20},  // PP
    {0.15, 0.00, 0.10, 0.80},  // FF
    {0.25, 0.00, 0.20, 0.30},  // TH
    {0.30, 0.00, 0.30, 0.00},  // DD
    {0.40, 0.00, 0.20, 0.00},  // kk
    {0.25, 0.50, 0.00, 0.00},  // CH
    {0.15, 0.00, 0.60, 0.00},  // SS
    {0.20, 0.00, 0.20, 0.00},  // nn
    {0.25, 0.60, 0.00, 0.00},  // RR
    {0.90, 0.00, 0.20, 0.00},  // aa
    {0.50, 0.00, 0.60, 0.00},  // E
    {0.35, 0.00, 0.80, 0.00},  // ih
    {0.60, 0.70, 0.00, 0.00},  // oh
    {0.25, 1.00, 0.00, 0.00},  // ou
}};

}  // namespace

const std::vector<std::string>& VisemeNames() {
  static const std::vector<std::string> names = {"sil", "PP", "FF", "TH", "DD", "kk", "CH", "SS",
                                                 "nn",  "RR", "aa", "E",  "ih", "oh", "ou"};
  return names;
}

void VisemeOptions::Validate() const {
  if (!(kernel_width > 0) || !std::isfinite(kernel_width)) FailOption("visemes: kernel width must be positive");
}

Eigen::MatrixXd Visemes(const MouthFeatures& m, const VisemeOptions& options) {
  options.Validate();
  const Eigen::Index frames = m.open.size();
  Eigen::MatrixXd w(frames, 15);
  const double inv = 1 / (2 * options.kernel_width * options.kernel_width);
  for (Eigen::Index t = 0; t < frames; ++t) {
    std::array<double, 14> d2{};
    double best = INFINITY;
    for (std::size_t k = 0; k < kPrototypes.size(); ++k) {
      const Prototype& p = kPrototypes[k];
      d2[k] = std::pow(m.open(t) - p.open, 2) + std::pow(m.round(t) - p.round, 2) +
              std::pow(m.spread(t) - p.spread, 2) + std::pow(m.tuck(t) - p.tuck, 2);
      best = std::min(best, d2[k]);
    }
    // Relative to the nearest prototype, so the kernel never underflows to all zeros.
    double total = 0;
    for (std::size_t k = 0; k < d2.size(); ++k) total += d2[k] = std::exp(-(d2[k] - best) * inv);
    w(t, 0) = 1 - m.voiced(t);
    for (std::size_t k = 0; k < d2.size(); ++k) w(t, static_cast<Eigen::Index>(k + 1)) = m.voiced(t) * d2[k] / total;
  }
  return w;
}

}  // namespace vox::controls
