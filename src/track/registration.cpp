// Closed-form weighted 2-D Procrustes (Umeyama, PAMI 13(4), 1991) restricted to similarities.
#include "track/registration.h"

#include <cmath>

#include "core/error.h"

namespace vox::track {

cv::Point2d Similarity::ApplyLinear(const cv::Point2d& d) const {
  const double c = scale * std::cos(angle);
  const double s = scale * std::sin(angle);
  return {c * d.x - s * d.y, s * d.x + c * d.y};
}

cv::Point2d Similarity::Apply(const cv::Point2d& p) const {
  return ApplyLinear(p) + cv::Point2d(tx, ty);
}

cv::Point2d Similarity::ApplyInverse(const cv::Point2d& p) const {
  const cv::Point2d d = p - cv::Point2d(tx, ty);
  const double c = std::cos(angle) / scale;
  const double s = std::sin(angle) / scale;
  return {c * d.x + s * d.y, -s * d.x + c * d.y};
}

Similarity FitSimilarity(const std::vector<cv::Point2d>& from, const std::vector<cv::Point2d>& to,
                         const std::vector<double>& weights, const Similarity& fallback) {
  VOX_ASSERT(from.size() == to.size() && from.size() == weights.size());
  double wsum = 0;
  cv::Point2d mf(0, 0), mt(0, 0);
  int used = 0;
  for (size_t i = 0; i < from.size(); ++i) {
    if (!(weights[i] > 0)) continue;
    wsum += weights[i];
    mf += weights[i] * from[i];
    mt += weights[i] * to[i];
    ++used;
  }
  if (used < 2) return fallback;
  mf /= wsum;
  mt /= wsum;
  // With centred a = from - mf, b = to - mt: the best rotation-scale [c -s; s c] has
  // c = Σw(a·b)/Σw|a|², s = Σw(a×b)/Σw|a|².
  double dot = 0, cross = 0, norm = 0;
  for (size_t i = 0; i < from.size(); ++i) {
    if (!(weights[i] > 0)) continue;
    const cv::Point2d a = from[i] - mf;
    const cv::Point2d b = to[i] - mt;
    dot += weights[i] * (a.x * b.x + a.y * b.y);
    cross += weights[i] * (a.x * b.y - a.y * b.x);
    norm += weights[i] * (a.x * a.x + a.y * a.y);
  }
  if (norm < 1e-9 * wsum || (dot == 0 && cross == 0)) return fallback;
  Similarity s;
  s.scale = std::hypot(dot, cross) / norm;
  s.angle = std::atan2(cross, dot);
  const cv::Point2d rm = s.ApplyLinear(mf);
  s.tx = mt.x - rm.x;
  s.ty = mt.y - rm.y;
  return s;
}

}  // namespace vox::track
