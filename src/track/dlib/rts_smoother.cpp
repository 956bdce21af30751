// Constant-velocity Kalman filter + RTS smoother, ML noise levels per point group, Huber weights.
#include "track/dlib/rts_smoother.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "core/error.h"

namespace vox::track {

void SmootherOptions::Validate() const {
  if (measurement_sd_iod.empty() || accel_sd_iod.empty()) FailOption("smoother: no candidate noise levels");
  for (double v : measurement_sd_iod)
    if (!(v > 0)) FailOption("smoother: measurement noise levels must be positive");
  for (double v : accel_sd_iod)
    if (!(v > 0)) FailOption("smoother: acceleration noise levels must be positive");
  if (!(rigid_accel_sd_iod > 0)) FailOption("smoother: the rigid acceleration noise must be positive");
  if (robust_iterations < 0 || robust_iterations > 10) FailOption("smoother: robust iterations not in [0, 10]");
  if (!(huber_k > 0) || !(confidence_k > 0)) FailOption("smoother: huber_k and confidence_k must be positive");
}

double SmoothSeries(const double* z, const double* w, int n, const SeriesModel& m, double* out,
                    std::vector<double>* scratch) {
  if (n <= 0) return 0;
  // Per frame: filtered state (2) and covariance (3), predicted state (2) and covariance (3).
  scratch->resize(10 * static_cast<size_t>(n));
  double* xf = scratch->data();
  double* pf = xf + 2 * n;
  double* xp = pf + 3 * n;
  double* pp = xp + 2 * n;
  // Diffuse start: the first fit fixes the position, the second the velocity.
  constexpr double kDiffuse = 1e8;
  double x0 = z[0], x1 = 0, p00 = kDiffuse, p01 = 0, p11 = kDiffuse;
  double ll = 0;
  for (int t = 0; t < n; ++t) {
    if (t > 0) {
      x0 += x1;
      const double a = p00 + 2 * p01 + p11 + m.q / 3, b = p01 + p11 + m.q / 2, c = p11 + m.q;
      p00 = a, p01 = b, p11 = c;
    }
    xp[2 * t] = x0, xp[2 * t + 1] = x1;
    pp[3 * t] = p00, pp[3 * t + 1] = p01, pp[3 * t + 2] = p11;
    const double s = p00 + m.r / w[t];
    const double k0 = p00 / s, k1 = p01 / s, e = z[t] - x0;
    if (t >= 2) ll -= 0.5 * (std::log(2 * std::numbers::pi * s) + e * e / s);
    x0 += k0 * e;
    x1 += k1 * e;
    const double n00 = p00 - k0 * p00, n01 = p01 - k0 * p01, n11 = p11 - k1 * p01;
    p00 = n00, p01 = n01, p11 = n11;
    xf[2 * t] = x0, xf[2 * t + 1] = x1;
    pf[3 * t] = p00, pf[3 * t + 1] = p01, pf[3 * t + 2] = p11;
  }
  // RTS: x_s(t) = x_f(t) + C (x_s(t+1) - x_p(t+1)), C = P_f(t) Fᵀ P_p(t+1)⁻¹.
  double s0 = xf[2 * (n - 1)], s1 = xf[2 * (n - 1) + 1];
  out[n - 1] = s0;
  for (int t = n - 2; t >= 0; --t) {
    const double f00 = pf[3 * t], f01 = pf[3 * t + 1], f11 = pf[3 * t + 2];
    // P_f Fᵀ with F = [[1, 1], [0, 1]].
    const double a00 = f00 + f01, a01 = f01, a10 = f01 + f11, a11 = f11;
    const double q00 = pp[3 * (t + 1)], q01 = pp[3 * (t + 1) + 1], q11 = pp[3 * (t + 1) + 2];
    const double det = q00 * q11 - q01 * q01;
    const double i00 = q11 / det, i01 = -q01 / det, i11 = q00 / det;
    const double c00 = a00 * i00 + a01 * i01, c01 = a00 * i01 + a01 * i11;
    const double c10 = a10 * i00 + a11 * i01, c11 = a10 * i01 + a11 * i11;
    const double d0 = s0 - xp[2 * (t + 1)], d1 = s1 - xp[2 * (t + 1) + 1];
    s0 = xf[2 * t] + c00 * d0 + c01 * d1;
    s1 = xf[2 * t + 1] + c10 * d0 + c11 * d1;
    out[t] = s0;
  }
  return ll;
}

namespace {

struct Run {
  int begin, end;  // [begin, end)
};

// Maximal runs of found frames not crossing a segment start.
std::vector<Run> Runs(const std::vector<uint8_t>& found, const std::vector<uint8_t>& start) {
  std::vector<Run> runs;
  const int n = static_cast<int>(found.size());
  for (int t = 0; t < n;) {
    if (!found[t]) {
      ++t;
      continue;
    }
    int e = t + 1;
    while (e < n && found[e] && !start[e]) ++e;
    runs.push_back({t, e});
    t = e;
  }
  return runs;
}

// One point coordinate through every run.
struct Column {
  const double* z;  // raw, T
  double* w;        // weights, T
  double* out;      // smoothed, T
};

double SmoothColumn(const Column& c, const std::vector<Run>& runs, const SeriesModel& m,
                    std::vector<double>* scratch) {
  double ll = 0;
  for (const Run& r : runs)
    ll += SmoothSeries(c.z + r.begin, c.w + r.begin, r.end - r.begin, m, c.out + r.begin, scratch);
  return ll;
}

}  // namespace

std::vector<SeriesModel> SmoothTracks(const std::vector<int>& groups, const std::vector<int>& rigid,
                                      const std::vector<uint8_t>& found,
                                      const std::vector<uint8_t>& segment_start, double iod,
                                      const SmootherOptions& o, Eigen::MatrixXd* x, Eigen::MatrixXd* y,
                                      Eigen::MatrixXd* confidence) {
  o.Validate();
  const int t_count = static_cast<int>(x->rows()), k_count = static_cast<int>(x->cols());
  VOX_ASSERT(static_cast<int>(groups.size()) == k_count && y->rows() == t_count && y->cols() == k_count);
  VOX_ASSERT(static_cast<int>(found.size()) == t_count && static_cast<int>(segment_start.size()) == t_count);
  if (!(iod > 0) || !std::isfinite(iod)) Fail("smoother: face size (inter-ocular distance) is not positive");
  const int g_count = groups.empty() ? 0 : *std::max_element(groups.begin(), groups.end()) + 1;
  const std::vector<Run> runs = Runs(found, segment_start);
  // Column-major Eigen: column k of x is point k's series, contiguous in time.
  const Eigen::MatrixXd raw_x = *x, raw_y = *y;
  Eigen::MatrixXd wx = Eigen::MatrixXd::Ones(t_count, k_count), wy = wx;
  std::vector<double> scratch;
  std::vector<SeriesModel> models(g_count);
  auto columns = [&](int k) {
    return std::array<Column, 2>{Column{raw_x.col(k).data(), wx.col(k).data(), x->col(k).data()},
                                 Column{raw_y.col(k).data(), wy.col(k).data(), y->col(k).data()}};
  };
  for (int it = 0; it <= o.robust_iterations; ++it) {
    // ML noise levels on the first pass and after the first re-weighting (outliers no longer
    // inflate the measurement noise); later passes only refine the weights.
    if (it <= 1)
      for (int g = 0; g < g_count; ++g) {
        const bool fixed = std::find(rigid.begin(), rigid.end(), g) != rigid.end();
        auto accel = [&](size_t ia) { return (fixed ? o.rigid_accel_sd_iod : o.accel_sd_iod[ia]) * iod; };
        auto ll_of = [&](size_t im, size_t ia) {
          const double sm = o.measurement_sd_iod[im] * iod, sa = accel(ia);
          double ll = 0;
          for (int k = 0; k < k_count; ++k)
            if (groups[k] == g)
              for (const Column& c : columns(k)) ll += SmoothColumn(c, runs, {sm * sm, sa * sa}, &scratch);
          return ll;
        };
        size_t im = o.measurement_sd_iod.size() / 2, ia = o.accel_sd_iod.size() / 2;
        double best = ll_of(im, ia);
        for (bool moved = true; moved;) {
          moved = false;
          for (size_t j = 0; j < o.measurement_sd_iod.size(); ++j)
            if (j != im)
              if (const double ll = ll_of(j, ia); ll > best) best = ll, im = j, moved = true;
          for (size_t j = 0; j < o.accel_sd_iod.size() && !fixed; ++j)
            if (j != ia)
              if (const double ll = ll_of(im, j); ll > best) best = ll, ia = j, moved = true;
        }
        const double sm = o.measurement_sd_iod[im] * iod, sa = accel(ia);
        models[g] = {sm * sm, sa * sa};
      }
    for (int k = 0; k < k_count; ++k)
      for (const Column& c : columns(k)) SmoothColumn(c, runs, models[groups[k]], &scratch);
    if (it == o.robust_iterations) break;
    for (int k = 0; k < k_count; ++k) {
      const double lim = o.huber_k * std::sqrt(models[groups[k]].r);
      for (int t = 0; t < t_count; ++t) {
        const double d = std::hypot(raw_x(t, k) - (*x)(t, k), raw_y(t, k) - (*y)(t, k));
        const double w = d > lim ? (lim / d) * (lim / d) : 1.0;
        wx(t, k) = wy(t, k) = std::max(w, 1e-6);
      }
    }
  }
  // Agreement of each fit with the smoothed track; frames without a fit hold the nearest
  // smoothed position with confidence 0.
  confidence->setZero(t_count, k_count);
  for (int k = 0; k < k_count; ++k) {
    const double lim = o.confidence_k * std::sqrt(models[groups[k]].r);
    for (int t = 0; t < t_count; ++t)
      if (found[t]) {
        const double d = std::hypot(raw_x(t, k) - (*x)(t, k), raw_y(t, k) - (*y)(t, k)) / lim;
        (*confidence)(t, k) = std::exp(-0.5 * d * d);
      }
  }
  int last = -1;
  for (int t = 0; t < t_count && last < 0; ++t)
    if (found[t]) last = t;
  if (last < 0) return models;
  for (int t = 0; t < t_count; ++t) {
    if (found[t]) {
      last = t;
      continue;
    }
    x->row(t) = x->row(last);
    y->row(t) = y->row(last);
  }
  return models;
}

}  // namespace vox::track
