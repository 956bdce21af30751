// Delta (slope) features as rastamat deltas.m (algorithms.md §5.1 step 7): the 9-point filter
// d[t] = sum_{k=1..4} k (x[t+k] - x[t-k]), not normalised (divide by 60 for a per-frame least-
// squares slope), with the sequence padded at both ends by repeating its first and last frame.
// DeltaStream computes the same thing incrementally with a 4-frame delay.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace vox::features {

// Half-length of deltas.m's default window (w = 9).
inline constexpr int kDeltaHalfWindow = 4;

// Offline: one delta row per row of `x` (T x D, rows = frames).
Eigen::MatrixXd Deltas(const Eigen::MatrixXd& x);

class DeltaStream {
 public:
  explicit DeltaStream(int dim);
  int dim() const { return dim_; }
  // Adds frame t. Returns true when the delta of frame t - 4 is ready; then `frame` and
  // `delta` (dim values each) receive that earlier frame and its delta.
  bool Push(const double* x, double* frame, double* delta);
  // After the last Push: call repeatedly until it returns false to drain the final frames.
  bool Flush(double* frame, double* delta);

 private:
  void Emit(std::int64_t t, double* frame, double* delta) const;
  const double* Row(std::int64_t t) const;  // clamps to [0, pushed_ - 1]

  int dim_;
  std::vector<double> ring_;  // last 2*4+1 frames, ring_[(t % 9) * dim_]
  std::int64_t pushed_ = 0, emitted_ = 0;
};

}  // namespace vox::features
