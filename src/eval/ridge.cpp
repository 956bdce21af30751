#include "eval/ridge.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "core/error.h"
#include "core/numeric.h"

namespace vox::eval {
namespace {

// Sufficient statistics of (z, y) pairs: enough to fit ridge with an intercept and to score
// any fitted map on these frames without keeping the frames.
struct Stats {
  double n = 0;
  Eigen::VectorXd sz, sy;  // sums of z and y
  Eigen::MatrixXd szz, szy;  // sums of z z^T and z y^T
  double syy = 0;          // sum of |y|^2

  void Add(const Stats& o) {
    if (n == 0) { *this = o; return; }
    n += o.n; sz += o.sz; sy += o.sy; szz += o.szz; szy += o.szy; syy += o.syy;
  }
};

Stats Collect(const Eigen::MatrixXd& z, const Eigen::MatrixXd& y) {
  Stats s;
  s.n = static_cast<double>(z.rows());
  s.sz = z.colwise().sum().transpose();
  s.sy = y.colwise().sum().transpose();
  s.szz = z.transpose() * z;
  s.szy = z.transpose() * y;
  s.syy = y.squaredNorm();
  return s;
}

// Centred ridge: minimise (1/n) sum |y - b - W^T z|^2 + lambda |W|^2 for each lambda, sharing
// one eigen-decomposition of the covariance across the lambda grid.
struct Solver {
  Eigen::VectorXd mz, my, evals;
  Eigen::MatrixXd evecs, proj;  // proj = V^T G
  explicit Solver(const Stats& s) {
    mz = s.sz / s.n;
    my = s.sy / s.n;
    const Eigen::MatrixXd c = s.szz / s.n - mz * mz.transpose();
    const Eigen::MatrixXd g = s.szy / s.n - mz * my.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(c);
    VOX_ASSERT(eig.info() == Eigen::Success);
    evals = eig.eigenvalues().cwiseMax(0.0);
    evecs = eig.eigenvectors();
    proj = evecs.transpose() * g;
  }
  void Solve(double lambda, Eigen::MatrixXd& w, Eigen::RowVectorXd& b) const {
    w = evecs * ((evals.array() + lambda).inverse().matrix().asDiagonal() * proj);
    b = (my - w.transpose() * mz).transpose();
  }
};

// sum over the frames behind `s` of |y - b - W^T z|^2, expanded in the statistics.
double SquaredError(const Stats& s, const Eigen::MatrixXd& w, const Eigen::RowVectorXd& b) {
  const Eigen::VectorXd bt = b.transpose();
  const double e = s.syy - 2.0 * (bt.dot(s.sy) + (w.transpose() * s.szy).trace()) +
                   s.n * bt.squaredNorm() + 2.0 * bt.dot(w.transpose() * s.sz) +
                   (w.transpose() * s.szz * w).trace();
  return std::max(e, 0.0);  // rounding can push an exact fit a hair below 0
}

}  // namespace

void RidgeOptions::Validate() const {
  if (contexts.empty() || lambdas.empty()) FailOption("ridge: empty context or lambda grid");
  for (int k : contexts)
    if (k < 0 || k > 100) FailOption("ridge: context {} outside 0..100 frames", k);
  for (double l : lambdas)
    if (!(l > 0) || !std::isfinite(l)) FailOption("ridge: lambda {} must be positive and finite", l);
  if (folds < 2) FailOption("ridge: {} cross-validation folds, need >= 2", folds);
}

Eigen::MatrixXd StackContext(const Eigen::MatrixXd& features, int context) {
  const Eigen::Index t = features.rows(), f = features.cols();
  Eigen::MatrixXd out(t, f * (2 * context + 1));
  for (Eigen::Index r = 0; r < t; ++r)
    for (int j = -context; j <= context; ++j)
      out.block(r, (j + context) * f, 1, f) = features.row(std::clamp<Eigen::Index>(r + j, 0, t - 1));
  return out;
}

RidgeModel RidgeModel::Fit(const std::vector<Eigen::MatrixXd>& features,
                           const std::vector<Eigen::MatrixXd>& targets,
                           const RidgeOptions& options) {
  options.Validate();
  if (features.size() != targets.size())
    Fail("ridge: {} feature clips for {} face clips", features.size(), targets.size());
  const auto clips = static_cast<int>(features.size());
  const std::size_t grid = options.contexts.size() * options.lambdas.size();
  if (grid == 1) return FitFixed(features, targets, options.contexts[0], options.lambdas[0]);
  if (clips < 2) Fail("ridge: cross-validation needs >= 2 training clips, got {}", clips);
  // Standardisation statistics are taken once from every training clip: they use no targets,
  // so sharing them across folds cannot leak the held-out faces into model selection.
  // FitFixed also checks every clip's shape and values; only its standardisation is used here.
  const RidgeModel base = FitFixed(features, targets, 0, options.lambdas[0]);
  const int folds = std::min(options.folds, clips);

  std::vector<RidgeCandidate> candidates;
  double held_frames = 0;
  for (const auto& y : targets) held_frames += static_cast<double>(y.size());
  for (int k : options.contexts) {
    std::vector<Stats> fold_stats(static_cast<std::size_t>(folds));
    for (int i = 0; i < clips; ++i) {
      const Eigen::MatrixXd x = (features[i].rowwise() - base.feature_mean_).array().rowwise() /
                                base.feature_scale_.array();
      fold_stats[static_cast<std::size_t>(i % folds)].Add(Collect(StackContext(x, k), targets[i]));
    }
    std::vector<double> sse(options.lambdas.size(), 0.0);
    for (int f = 0; f < folds; ++f) {
      Stats train;
      for (int g = 0; g < folds; ++g)
        if (g != f) train.Add(fold_stats[static_cast<std::size_t>(g)]);
      const Solver solver(train);
      Eigen::MatrixXd w;
      Eigen::RowVectorXd b;
      for (std::size_t l = 0; l < options.lambdas.size(); ++l) {
        solver.Solve(options.lambdas[l], w, b);
        sse[l] += SquaredError(fold_stats[static_cast<std::size_t>(f)], w, b);
      }
    }
    for (std::size_t l = 0; l < options.lambdas.size(); ++l)
      candidates.push_back({k, options.lambdas[l], sse[l] / held_frames});
  }
  // Simplest model among the (near-)best: smaller k first, then larger lambda; a candidate must
  // beat the incumbent by more than rounding to displace it.
  std::vector<RidgeCandidate> ranked = candidates;
  std::stable_sort(ranked.begin(), ranked.end(), [](const RidgeCandidate& a, const RidgeCandidate& b) {
    return a.context != b.context ? a.context < b.context : a.lambda > b.lambda;
  });
  RidgeCandidate best = ranked.front();
  for (const RidgeCandidate& c : ranked)
    if (c.cv_mse < best.cv_mse * (1 - 1e-9)) best = c;
  RidgeModel model = FitFixed(features, targets, best.context, best.lambda);
  model.candidates_ = std::move(candidates);
  return model;
}

RidgeModel RidgeModel::FitFixed(const std::vector<Eigen::MatrixXd>& features,
                                const std::vector<Eigen::MatrixXd>& targets, int context,
                                double lambda) {
  if (features.empty() || features.size() != targets.size())
    Fail("ridge: {} feature clips for {} face clips", features.size(), targets.size());
  if (context < 0 || !(lambda > 0)) Fail("ridge: context {} / lambda {} invalid", context, lambda);
  const Eigen::Index f = features[0].cols(), d = targets[0].cols();
  Eigen::Index n = 0;
  for (std::size_t i = 0; i < features.size(); ++i) {
    if (features[i].cols() != f || targets[i].cols() != d)
      Fail("ridge: clip {} has {} features / {} face dims, clip 0 has {} / {}", i,
           features[i].cols(), targets[i].cols(), f, d);
    if (features[i].rows() != targets[i].rows() || features[i].rows() == 0)
      Fail("ridge: clip {} has {} feature frames and {} face frames", i, features[i].rows(),
           targets[i].rows());
    RequireFinite(features[i], fmt::format("ridge: clip {} features", i));
    RequireFinite(targets[i], fmt::format("ridge: clip {} face vectors", i));
    n += features[i].rows();
  }
  RidgeModel m;
  m.context_ = context;
  m.lambda_ = lambda;
  m.feature_mean_ = Eigen::RowVectorXd::Zero(f);
  Eigen::RowVectorXd sq = Eigen::RowVectorXd::Zero(f);
  for (const auto& x : features) m.feature_mean_ += x.colwise().sum();
  m.feature_mean_ /= static_cast<double>(n);
  for (const auto& x : features) sq += (x.rowwise() - m.feature_mean_).colwise().squaredNorm();
  // A constant feature carries nothing; scale 1 keeps it at exactly 0 instead of dividing by 0.
  m.feature_scale_ = (sq / static_cast<double>(n)).cwiseSqrt();
  for (Eigen::Index c = 0; c < f; ++c)
    if (!(m.feature_scale_(c) > 1e-12 * (1 + std::abs(m.feature_mean_(c))))) m.feature_scale_(c) = 1;
  Stats all;
  for (std::size_t i = 0; i < features.size(); ++i) {
    const Eigen::MatrixXd x =
        (features[i].rowwise() - m.feature_mean_).array().rowwise() / m.feature_scale_.array();
    all.Add(Collect(StackContext(x, context), targets[i]));
  }
  Solver(all).Solve(lambda, m.weights_, m.intercept_);
  return m;
}

Eigen::MatrixXd RidgeModel::Predict(const Eigen::MatrixXd& features) const {
  if (features.cols() != feature_mean_.size())
    Fail("ridge: clip has {} features, the model {}", features.cols(), feature_mean_.size());
  RequireFinite(features, "ridge: features");
  const Eigen::MatrixXd x =
      (features.rowwise() - feature_mean_).array().rowwise() / feature_scale_.array();
  return (StackContext(x, context_) * weights_).rowwise() + intercept_;
}

}  // namespace vox::eval
