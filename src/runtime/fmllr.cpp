#include "runtime/fmllr.h"

#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "core/error.h"
#include "hmm/forward_backward.h"

namespace vox::runtime {

void FmllrOptions::Validate() const {
  if (iterations < 1 || iterations > 100) FailOption("fMLLR: iterations must be 1-100");
  if (!(prior_frames >= 0) || !std::isfinite(prior_frames)) FailOption("fMLLR: the prior must be >= 0 frames");
  if (min_frames < 1) FailOption("fMLLR: the minimum must be at least one frame");
  if (full_from_frames < 0) FailOption("fMLLR: the frames for full blocks must be >= 0");
}

std::vector<std::pair<int, int>> TransformBlocks(const std::vector<std::string>& columns, int acoustic_dims) {
  const int half = acoustic_dims / 2;
  bool deltas = acoustic_dims % 2 == 0 && half > 0;
  for (int i = 0; deltas && i < half; ++i)
    deltas = columns[static_cast<std::size_t>(half + i)] == "d_" + columns[static_cast<std::size_t>(i)];
  if (deltas) return {{0, half}, {half, half}};
  return {{0, acoustic_dims}};
}

namespace {

// One state's Gaussian as the acoustic block's target: the precision of the acoustic columns
// given the phonetic ones, and the regression that moves their mean with those columns.
struct StateTarget {
  Eigen::MatrixXd precision;   // Da x Da: (K^{-1})_aa
  Eigen::MatrixXd regression;  // Da x Dp: (K^{-1})_aa^{-1} (K^{-1})_ap
  Eigen::VectorXd mean;        // D
};

// The parameters theta: the free entries of each block's [A_k b_k] (all of them, or the
// diagonal of A_k and b_k), each as (row, column) of the full Da x (Da + 1) matrix W acting on
// xi = [x_acoustic; 1], and as (block, i, j) within [A_k b_k] (j = D_k: the bias).
struct Layout {
  std::vector<int> row, col, block, i, j;
  std::vector<std::pair<int, int>> blocks;
};

Layout MakeLayout(const std::vector<std::pair<int, int>>& blocks, int da, bool diagonal) {
  Layout l;
  l.blocks = blocks;
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const auto [first, n] = blocks[k];
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i < n; ++i) {
        if (diagonal && j < n && i != j) continue;
        l.row.push_back(first + i);
        l.col.push_back(j < n ? first + j : da);
        l.block.push_back(static_cast<int>(k));
        l.i.push_back(i);
        l.j.push_back(j);
      }
  }
  return l;
}

FeatureTransform ToTransform(const Eigen::VectorXd& theta, const Layout& l) {
  FeatureTransform f;
  for (const auto& [first, n] : l.blocks)
    f.blocks.push_back({first, Eigen::MatrixXd::Zero(n, n), Eigen::VectorXd::Zero(n)});
  for (std::size_t p = 0; p < l.row.size(); ++p) {
    FeatureTransform::Block& k = f.blocks[static_cast<std::size_t>(l.block[p])];
    if (l.j[p] < k.A.rows()) k.A(l.i[p], l.j[p]) = theta(static_cast<Eigen::Index>(p));
    else k.b(l.i[p]) = theta(static_cast<Eigen::Index>(p));
  }
  return f;
}

// sum_k log|det A_k|, or -inf when a block is singular or has flipped orientation (the
// transform must stay in the identity's component: det > 0).
double LogDet(const FeatureTransform& f) {
  double sum = 0;
  for (const FeatureTransform::Block& k : f.blocks) {
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(k.A);
    const double det = lu.determinant();
    if (!(det > 0) || !std::isfinite(det)) return -std::numeric_limits<double>::infinity();
    sum += std::log(det);
  }
  return sum;
}

}  // namespace

FmllrResult EstimateFmllr(const hmm::GaussianHmm& vocal, const Eigen::MatrixXd& features,
                          const std::vector<std::pair<int, int>>& blocks, const FmllrOptions& options) {
  options.Validate();
  const Eigen::Index frames = features.rows(), dims = features.cols();
  if (dims != vocal.Dims()) Fail("fMLLR: features have {} columns, the vocal HMM {}", dims, vocal.Dims());
  if (frames < options.min_frames)
    Fail("fMLLR: {} frames of speech, at least {} are needed", frames, options.min_frames);
  int da = 0;
  for (const auto& [first, n] : blocks) da = std::max(da, first + n);
  const Eigen::Index dp = dims - da;
  std::vector<StateTarget> targets;
  for (const hmm::Gaussian& g : vocal.outputs) {
    const Eigen::MatrixXd precision = g.covariance.llt().solve(Eigen::MatrixXd::Identity(dims, dims));
    StateTarget s;
    s.precision = precision.topLeftCorner(da, da);
    s.regression = dp > 0 ? Eigen::MatrixXd(s.precision.llt().solve(precision.topRightCorner(da, dp)))
                          : Eigen::MatrixXd(da, 0);
    s.mean = g.mean;
    targets.push_back(std::move(s));
  }
  const Layout layout = MakeLayout(blocks, da, frames < options.full_from_frames);
  const auto params = static_cast<Eigen::Index>(layout.row.size());
  Eigen::VectorXd theta0 = Eigen::VectorXd::Zero(params);
  for (Eigen::Index p = 0; p < params; ++p)
    if (layout.col[static_cast<std::size_t>(p)] == layout.row[static_cast<std::size_t>(p)]) theta0(p) = 1.0;
  // xi_t = [acoustic x_t; 1], the raw (untransformed) features the transform acts on.
  Eigen::MatrixXd xi(frames, da + 1);
  xi.leftCols(da) = features.leftCols(da);
  xi.col(da).setOnes();
  const double beta = static_cast<double>(frames), tau = options.prior_frames;

  FmllrResult result;
  Eigen::VectorXd theta = theta0;
  const hmm::EmissionModel emissions(vocal);
  Eigen::MatrixXd moved, log_b, scratch;
  hmm::Posteriors post;
  hmm::ForwardBackwardScratch fb;
  for (int pass = 0; pass <= options.iterations; ++pass) {
    // E-step under the current transform; its likelihood includes the Jacobian log|A|.
    const FeatureTransform current = ToTransform(theta, layout);
    moved = features;
    ApplyTransform(current, &moved);
    emissions.LogLikelihoods(moved, log_b, scratch);
    hmm::ForwardBackward(vocal.initial, vocal.transition, log_b, post, fb);
    result.log_likelihood.push_back(
        (post.log_likelihood + beta * LogDet(current) - 0.5 * tau * (theta - theta0).squaredNorm()) / beta);
    if (pass == options.iterations) break;
    // Sufficient statistics: the quadratic part of the auxiliary function is
    // -1/2 theta' H theta + c' theta, with H = sum_s G_s (x) P_s over the parameters' entries.
    Eigen::MatrixXd h = tau * Eigen::MatrixXd::Identity(params, params);
    Eigen::MatrixXd c_full = Eigen::MatrixXd::Zero(da, da + 1);
    for (std::size_t s = 0; s < targets.size(); ++s) {
      const StateTarget& target = targets[s];
      const Eigen::VectorXd gamma = post.gamma.col(static_cast<Eigen::Index>(s));
      if (gamma.sum() < 1e-6) continue;
      const Eigen::MatrixXd weighted = xi.array().colwise() * gamma.array();
      const Eigen::MatrixXd g = xi.transpose() * weighted;  // (Da+1)^2
      // M_s = sum_t gamma m_st xi_t' with m_st = mu_a - R (p_t - mu_p).
      Eigen::MatrixXd m = target.mean.head(da) * weighted.colwise().sum();
      if (dp > 0) {
        const Eigen::MatrixXd centred =
            features.rightCols(dp).rowwise() - target.mean.tail(dp).transpose();
        m -= target.regression * (centred.transpose() * weighted);
      }
      c_full += target.precision * m;
      for (Eigen::Index q = 0; q < params; ++q) {
        const int rq = layout.row[static_cast<std::size_t>(q)], cq = layout.col[static_cast<std::size_t>(q)];
        for (Eigen::Index p = 0; p < params; ++p)
          h(p, q) += g(layout.col[static_cast<std::size_t>(p)], cq) * target.precision(layout.row[static_cast<std::size_t>(p)], rq);
      }
    }
    Eigen::VectorXd c = tau * theta0;
    for (Eigen::Index p = 0; p < params; ++p)
      c(p) += c_full(layout.row[static_cast<std::size_t>(p)], layout.col[static_cast<std::size_t>(p)]);
    const auto objective = [&](const Eigen::VectorXd& t) {
      const double logdet = LogDet(ToTransform(t, layout));
      return beta * logdet - 0.5 * t.dot(h * t) + c.dot(t);
    };
    // M-step: ascent preconditioned by the quadratic part's Hessian, with backtracking; the log
    // determinant's gradient is A^{-T} in each block's A entries.
    const Eigen::LLT<Eigen::MatrixXd> metric(h);
    if (metric.info() != Eigen::Success) Fail("fMLLR: the statistics are not positive definite");
    double q_now = objective(theta);
    for (int step = 0; step < 50; ++step) {
      Eigen::VectorXd grad = c - h * theta;
      std::vector<Eigen::MatrixXd> inv_t;
      for (const FeatureTransform::Block& k : ToTransform(theta, layout).blocks) inv_t.push_back(k.A.inverse().transpose());
      for (Eigen::Index p = 0; p < params; ++p) {
        const auto q = static_cast<std::size_t>(p);
        const Eigen::MatrixXd& inv = inv_t[static_cast<std::size_t>(layout.block[q])];
        if (layout.j[q] < inv.rows()) grad(p) += beta * inv(layout.i[q], layout.j[q]);
      }
      const Eigen::VectorXd direction = metric.solve(grad);
      double alpha = 1.0, q_next = -std::numeric_limits<double>::infinity();
      for (int halving = 0; halving < 30; ++halving, alpha *= 0.5) {
        q_next = objective(theta + alpha * direction);
        if (q_next >= q_now) break;
      }
      if (!(q_next >= q_now)) break;
      theta += alpha * direction;
      const double gain = q_next - q_now;
      q_now = q_next;
      if (gain < 1e-9 * beta) break;
    }
  }
  result.transform = ToTransform(theta, layout);
  return result;
}

}  // namespace vox::runtime
