// Formant frequencies and bandwidths from the roots of the LPC polynomial (algorithms.md
// §5.3): the companion matrix of z^p + a_1 z^{p-1} + ... + a_p is diagonalised with Eigen's
// EigenSolver; poles with Im z > 0 give F = fs/(2 pi) arg z and B = -(fs/pi) ln|z|; candidates
// with F > min_hz and B < max_bandwidth_hz are sorted by F and the lowest three are F1-F3.
#pragma once

#include <vector>

#include <Eigen/Dense>

namespace vox::features {

struct FormantOptions {
  // 0: the rule of thumb p = 2 + fs/1000 (18 at 16 kHz, 10 at 8 kHz): one pole pair per kHz
  // of bandwidth plus two for source and radiation (algorithms.md §5.3).
  int lpc_order = 0;
  // 90 Hz: below it poles model the glottal source, not the tract (MathWorks convention).
  double min_hz = 90.0;
  // 400 Hz: wider poles shape the spectral tilt rather than resonances (same convention).
  double max_bandwidth_hz = 400.0;
  void Validate() const;
  int ResolvedOrder(int sample_rate) const;
};

class FormantComputer {
 public:
  static constexpr int kNumFormants = 3;
  // Slots left empty (too few resonant poles, e.g. silence) are filled with the neutral tube
  // (17.5 cm, c = 350 m/s): F_n = (2n - 1) * 500 Hz, each above its lower neighbour, and
  // bandwidth max_bandwidth_hz so that they read as "no resonance found".
  static constexpr double kNeutralHz[kNumFormants] = {500.0, 1500.0, 2500.0};

  struct Scratch {
    Eigen::MatrixXd companion;
    Eigen::EigenSolver<Eigen::MatrixXd> solver;
    std::vector<double> freq, bw;
  };

  FormantComputer(const FormantOptions& options, int sample_rate);
  int lpc_order() const { return order_; }
  Scratch MakeScratch() const;
  // a: lpc_order()+1 coefficients (a[0] = 1). out: f1_hz, f1_bw, f2_hz, f2_bw, f3_hz, f3_bw.
  void Compute(const double* a, double* out, Scratch* scratch) const;

 private:
  FormantOptions options_;
  int sample_rate_, order_;
};

}  // namespace vox::features
