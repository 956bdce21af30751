// Shared fixtures for the trajectory tests: random full-covariance position+velocity states and an
// independent dense reference (A = Wᵀ P W, b = Wᵀ h; algorithms.md §3.1) solved by Eigen LDLT.
#pragma once

#include <random>
#include <vector>

#include <Eigen/Dense>

#include "synth/trajectory_solver.h"

namespace vox::synth::testing {

inline Eigen::MatrixXd RandomNormal(Eigen::Index r, Eigen::Index c, std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::MatrixXd m(r, c);
  for (Eigen::Index i = 0; i < r; ++i)
    for (Eigen::Index j = 0; j < c; ++j) m(i, j) = n(rng);
  return m;
}

// N states over [pos; vel] in D dimensions with full SPD covariances (pos–vel cross terms).
inline std::vector<PosVelGaussian> RandomStates(int n, Eigen::Index d, std::mt19937_64& rng) {
  std::vector<PosVelGaussian> states;
  for (int i = 0; i < n; ++i) {
    const Eigen::MatrixXd b = RandomNormal(2 * d, 2 * d, rng);
    PosVelGaussian g;
    g.mean = 3.0 * RandomNormal(2 * d, 1, rng);
    g.covariance = b * b.transpose() / (2.0 * d) + 0.2 * Eigen::MatrixXd::Identity(2 * d, 2 * d);
    states.push_back(g);
  }
  return states;
}

inline std::vector<int> RandomSequence(int frames, int n, std::mt19937_64& rng) {
  std::uniform_int_distribution<int> u(0, n - 1);
  std::vector<int> s(static_cast<size_t>(frames));
  for (int& v : s) v = u(rng);
  return s;
}

// Rows are random occupancies with some exact zeros (sparse like entropic posteriors).
inline Eigen::MatrixXd RandomGamma(int frames, int n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::MatrixXd g(frames, n);
  for (int t = 0; t < frames; ++t) {
    for (int i = 0; i < n; ++i) g(t, i) = u(rng) < 0.4 ? 0.0 : u(rng);
    g(t, static_cast<int>(u(rng) * n) % n) += 0.1;
    g.row(t) /= g.row(t).sum();
  }
  return g;
}

// Dense reference for the soft case (the hard case is a one-hot gamma): frame 0 uses
// P_0 = Σ γ blkdiag((K^pp)⁻¹, 0), later frames P_t = Σ γ K⁻¹; general inverses on purpose, so
// the reference shares no code with the solver.
inline Eigen::VectorXd DenseSolve(const std::vector<PosVelGaussian>& states,
                                  const Eigen::MatrixXd& gamma, double ridge = 0.0) {
  const Eigen::Index d = states.front().mean.size() / 2, frames = gamma.rows();
  Eigen::MatrixXd w = Eigen::MatrixXd::Zero(2 * d * frames, d * frames);
  Eigen::MatrixXd p = Eigen::MatrixXd::Zero(2 * d * frames, 2 * d * frames);
  Eigen::VectorXd h = Eigen::VectorXd::Zero(2 * d * frames);
  const Eigen::MatrixXd eye = Eigen::MatrixXd::Identity(d, d);
  for (Eigen::Index t = 0; t < frames; ++t) {
    w.block(2 * d * t, d * t, d, d) = eye;
    w.block(2 * d * t + d, d * t, d, d) = eye;
    if (t > 0) w.block(2 * d * t + d, d * (t - 1), d, d) = -eye;
    for (size_t i = 0; i < states.size(); ++i) {
      const double g = gamma(t, static_cast<Eigen::Index>(i));
      Eigen::MatrixXd pi = Eigen::MatrixXd::Zero(2 * d, 2 * d);
      if (t == 0) {
        pi.topLeftCorner(d, d) = states[i].covariance.topLeftCorner(d, d).inverse();
        pi.topLeftCorner(d, d) += ridge * eye;
      } else {
        pi = states[i].covariance.inverse();
        pi += ridge * Eigen::MatrixXd::Identity(2 * d, 2 * d);
      }
      Eigen::VectorXd mu = states[i].mean;
      if (t == 0) mu.tail(d).setZero();
      p.block(2 * d * t, 2 * d * t, 2 * d, 2 * d) += g * pi;
      h.segment(2 * d * t, 2 * d) += g * pi * mu;
    }
  }
  const Eigen::MatrixXd a = w.transpose() * p * w;
  return a.ldlt().solve(w.transpose() * h);
}

inline Eigen::MatrixXd OneHot(const std::vector<int>& s, int n) {
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(s.size()), n);
  for (size_t t = 0; t < s.size(); ++t) g(static_cast<Eigen::Index>(t), s[t]) = 1.0;
  return g;
}

// T x D trajectory from the stacked T·D vector of the dense solve.
inline Eigen::MatrixXd Unstack(const Eigen::VectorXd& v, Eigen::Index d) {
  Eigen::MatrixXd y(v.size() / d, d);
  for (Eigen::Index t = 0; t < y.rows(); ++t) y.row(t) = v.segment(d * t, d).transpose();
  return y;
}

inline double RelativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& ref) {
  return (a - ref).cwiseAbs().maxCoeff() / std::max(1.0, ref.cwiseAbs().maxCoeff());
}

}  // namespace vox::synth::testing
