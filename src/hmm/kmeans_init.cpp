#include "hmm/kmeans_init.h"

#include <limits>
#include <random>

#include "core/error.h"
#include "hmm/random_init.h"

namespace vox::hmm {
namespace {

// Squared distance of every frame to centre c.
void DistancesTo(const Eigen::MatrixXd& x, const Eigen::RowVectorXd& c, Eigen::VectorXd& out) {
  out = (x.rowwise() - c).rowwise().squaredNorm();
}

// Labels by nearest centre, with ||x||^2 - 2 x.c + ||c||^2 as one GEMM; returns per-frame d^2.
void Assign(const Eigen::MatrixXd& x, const Eigen::MatrixXd& centres, std::vector<int>& labels,
            Eigen::VectorXd& best) {
  const Eigen::VectorXd xn = x.rowwise().squaredNorm();
  const Eigen::RowVectorXd cn = centres.rowwise().squaredNorm().transpose();
  Eigen::MatrixXd d = -2.0 * x * centres.transpose();
  d.rowwise() += cn;
  d.colwise() += xn;
  labels.resize(static_cast<size_t>(x.rows()));
  best.resize(x.rows());
  for (Eigen::Index t = 0; t < x.rows(); ++t) {
    Eigen::Index k = 0;
    best(t) = std::max(0.0, d.row(t).minCoeff(&k));
    labels[static_cast<size_t>(t)] = static_cast<int>(k);
  }
}

Eigen::VectorXd JitteredDistribution(int n, double jitter, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::VectorXd p(n);
  for (int i = 0; i < n; ++i) p(i) = 1.0 + jitter * u(rng);
  return p / p.sum();
}

}  // namespace

Eigen::MatrixXd StackFrames(const std::vector<Eigen::MatrixXd>& data) {
  Eigen::Index total = 0;
  for (const auto& s : data) total += s.rows();
  Eigen::MatrixXd out(total, data.empty() ? 0 : data[0].cols());
  Eigen::Index row = 0;
  for (const auto& s : data) {
    out.middleRows(row, s.rows()) = s;
    row += s.rows();
  }
  return out;
}

double AbsoluteVarianceFloor(const Eigen::MatrixXd& frames, double relative_floor) {
  const Eigen::RowVectorXd mean = frames.colwise().mean();
  const double mean_var =
      (frames.rowwise() - mean).colwise().squaredNorm().sum() /
      static_cast<double>(frames.rows() * frames.cols());
  return relative_floor * (mean_var > 0 ? mean_var : 1.0);
}

KMeansResult KMeans(const Eigen::MatrixXd& x, int k, int iterations, unsigned long long seed) {
  const Eigen::Index t_len = x.rows();
  if (k < 1 || t_len < k) Fail("k-means: need at least {} frames, got {}", k, t_len);
  std::mt19937_64 rng(seed);
  KMeansResult out;
  out.centres.resize(k, x.cols());
  // k-means++: first centre uniform, then each next with probability proportional to D^2.
  out.centres.row(0) = x.row(std::uniform_int_distribution<Eigen::Index>(0, t_len - 1)(rng));
  Eigen::VectorXd d2, dnew;
  DistancesTo(x, out.centres.row(0), d2);
  for (int c = 1; c < k; ++c) {
    const double total = d2.sum();
    Eigen::Index pick = 0;
    if (total > 0) {
      double u = std::uniform_real_distribution<double>(0.0, total)(rng);
      while (pick < t_len - 1 && u >= d2(pick)) u -= d2(pick++);
    } else {
      pick = std::uniform_int_distribution<Eigen::Index>(0, t_len - 1)(rng);  // all frames equal
    }
    out.centres.row(c) = x.row(pick);
    DistancesTo(x, out.centres.row(c), dnew);
    d2 = d2.cwiseMin(dnew);
  }
  Eigen::VectorXd best;
  Assign(x, out.centres, out.labels, best);
  for (int it = 0; it < iterations; ++it) {
    Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(k, x.cols());
    Eigen::VectorXi counts = Eigen::VectorXi::Zero(k);
    for (Eigen::Index t = 0; t < t_len; ++t) {
      sums.row(out.labels[t]) += x.row(t);
      ++counts(out.labels[t]);
    }
    for (int c = 0; c < k; ++c) {
      if (counts(c) > 0) {
        out.centres.row(c) = sums.row(c) / counts(c);
      } else {
        Eigen::Index far = 0;
        best.maxCoeff(&far);
        out.centres.row(c) = x.row(far);
        best(far) = 0;  // another empty cluster takes the next-farthest frame
      }
    }
    Assign(x, out.centres, out.labels, best);
  }
  return out;
}

Eigen::MatrixXd InitialFrames(const std::vector<Eigen::MatrixXd>& data, const TrainOptions& options) {
  options.Validate();
  ValidateSequences(data);
  Eigen::MatrixXd x = StackFrames(data);
  if (x.rows() < options.states)
    Fail("training: {} frames in total but {} states requested; need at least one frame per "
         "state", x.rows(), options.states);
  return x;
}

GaussianHmm KMeansInitialHmm(const std::vector<Eigen::MatrixXd>& data, const TrainOptions& options) {
  const Eigen::MatrixXd x = InitialFrames(data, options);
  const int n = options.states;
  const double floor = AbsoluteVarianceFloor(x, options.variance_floor);
  const KMeansResult km = KMeans(x, n, options.kmeans_iterations, options.seed);
  Eigen::MatrixXd onehot = Eigen::MatrixXd::Zero(x.rows(), n);
  for (Eigen::Index t = 0; t < x.rows(); ++t) onehot(t, km.labels[t]) = 1.0;
  const Eigen::RowVectorXd mean = x.colwise().mean();
  const Eigen::MatrixXd centred = x.rowwise() - mean;
  Gaussian global{mean.transpose(),
                  FloorCovariance(centred.transpose() * centred / static_cast<double>(x.rows()),
                                  floor)};
  GaussianFitOptions fit;
  fit.variance_floor = floor;
  fit.min_weight = 2.0;  // clusters with fewer than 2 frames fall back to the global Gaussian
  std::vector<Gaussian> fallback(static_cast<size_t>(n), global);
  for (int i = 0; i < n; ++i) fallback[i].mean = km.centres.row(i).transpose();
  GaussianHmm model;
  model.outputs = FitGaussians({x}, {onehot}, fit, fallback);
  std::mt19937_64 rng(options.seed ^ 0x9e3779b97f4a7c15ULL);  // separate stream from k-means
  model.initial = JitteredDistribution(n, options.init_jitter, rng);
  model.transition.resize(n, n);
  for (int i = 0; i < n; ++i)
    model.transition.row(i) = JitteredDistribution(n, options.init_jitter, rng).transpose();
  return model;
}

GaussianHmm InitialHmm(const std::vector<Eigen::MatrixXd>& data, const TrainOptions& options) {
  options.Validate();
  return options.initialisation == Initialisation::kRandom ? RandomInitialHmm(data, options)
                                                           : KMeansInitialHmm(data, options);
}

}  // namespace vox::hmm
