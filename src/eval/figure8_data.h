// Synthetic data of TR-98-20 Figure 4: a noisy system orbiting a figure-eight, observed as
// [position, velocity] like the facial tracks (glossary.h), so that the HMM trainer and the
// eq. 3 trajectory solve can be exercised and scored against the noiseless curve.
#pragma once

#include <cstdint>

#include <Eigen/Core>

namespace vox::eval {

struct Figure8Options {
  // 600 frames = 10 laps at the default period: enough samples per region of the curve for an
  // HMM with a few dozen states to estimate full 4x4 covariances, and still a sub-second solve.
  int frames = 600;
  // Frames per lap of the eight. 60 gives per-frame steps of ~0.1 (a tenth of the amplitude), so
  // velocities are well above the noise and the dynamics are learnable, as in Figure 4.
  double period_frames = 60.0;
  // Standard deviation of the i.i.d. Gaussian noise added to each position coordinate (curve
  // amplitude is 1 in x, 0.5 in y): visibly noisy like Figure 4 while the shape stays clear.
  double noise_sigma = 0.03;
  // Phase of frame 0 in radians; 0 starts at the crossing point of the eight.
  double phase = 0.0;
  // Seed of the noise (std::mt19937_64); equal seeds give identical data.
  uint64_t seed = 1;
  void Validate() const;
};

struct Figure8Data {
  Eigen::MatrixXd clean;         // T x 2 noiseless positions (x, y) = (sin θ, sin 2θ / 2)
  Eigen::MatrixXd noisy;         // T x 2 clean + noise
  Eigen::MatrixXd observations;  // T x 4 [noisy position, noisy velocity y_t − y_{t-1}]
};

// The point of the eight at angle θ.
Eigen::Vector2d Figure8Point(double theta);

// θ_t = phase + 2π t / period. Frame 0's velocity uses a pre-roll sample y_{-1} drawn like the
// others (clean point at t = −1 plus its own noise), so every observation row is a genuine
// [position, velocity] pair for HMM training; the pre-roll sample itself is not returned.
Figure8Data MakeFigure8(const Figure8Options& options);

// Root-mean-square Euclidean distance between two T x D trajectories (per frame, per point).
double RmsError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

}  // namespace vox::eval
