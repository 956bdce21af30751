#include "features/deltas.h"

#include <algorithm>

namespace vox::features {
namespace {
constexpr int kRing = 2 * kDeltaHalfWindow + 1;
}  // namespace

Eigen::MatrixXd Deltas(const Eigen::MatrixXd& x) {
  const Eigen::Index t_max = x.rows() - 1;
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(x.rows(), x.cols());
  for (Eigen::Index t = 0; t <= t_max; ++t)
    for (int k = 1; k <= kDeltaHalfWindow; ++k)
      d.row(t) += k * (x.row(std::min(t + k, t_max)) - x.row(std::max<Eigen::Index>(t - k, 0)));
  return d;
}

DeltaStream::DeltaStream(int dim) : dim_(dim), ring_(static_cast<std::size_t>(kRing) * dim) {}

const double* DeltaStream::Row(std::int64_t t) const {
  t = std::clamp<std::int64_t>(t, std::max<std::int64_t>(0, pushed_ - kRing), pushed_ - 1);
  return &ring_[static_cast<std::size_t>(t % kRing) * dim_];
}

void DeltaStream::Emit(std::int64_t t, double* frame, double* delta) const {
  const double* centre = Row(t);
  for (int j = 0; j < dim_; ++j) {
    frame[j] = centre[j];
    delta[j] = 0.0;
  }
  for (int k = 1; k <= kDeltaHalfWindow; ++k) {
    // Edges repeat the first/last frame (Row clamps): deltas.m pads the same way.
    const double* ahead = Row(t + k);
    const double* behind = Row(t - k);
    for (int j = 0; j < dim_; ++j) delta[j] += k * (ahead[j] - behind[j]);
  }
}

bool DeltaStream::Push(const double* x, double* frame, double* delta) {
  std::copy(x, x + dim_, &ring_[static_cast<std::size_t>(pushed_ % kRing) * dim_]);
  ++pushed_;
  if (pushed_ - emitted_ <= kDeltaHalfWindow) return false;
  Emit(emitted_++, frame, delta);
  return true;
}

bool DeltaStream::Flush(double* frame, double* delta) {
  if (emitted_ >= pushed_) return false;
  Emit(emitted_++, frame, delta);
  return true;
}

}  // namespace vox::features
