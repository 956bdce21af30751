#include "hmm/random_init.h"

#include <cmath>
#include <limits>
#include <numeric>

#include "core/error.h"
#include "hmm/gaussian.h"
#include "hmm/kmeans_init.h"

namespace vox::hmm {

Eigen::VectorXd RandomDistribution(int n, std::mt19937_64& rng) {
  // U in [min positive double, 1): -log U is in (0, 745], never 0 or infinite.
  std::uniform_real_distribution<double> u(std::numeric_limits<double>::min(), 1.0);
  Eigen::VectorXd p(n);
  for (int i = 0; i < n; ++i) p(i) = -std::log(u(rng));
  return p / p.sum();
}

std::vector<Eigen::Index> DrawDistinctFrames(const Eigen::MatrixXd& x, int count,
                                             std::mt19937_64& rng) {
  const Eigen::Index t_len = x.rows();
  if (count < 0 || t_len < count) Fail("random start: need at least {} frames, got {}", count, t_len);
  // A partial Fisher-Yates shuffle draws without replacement in O(count) steps when the frames
  // are distinct; duplicates of a drawn frame are set aside and used only if distinct ones run out.
  std::vector<Eigen::Index> order(static_cast<size_t>(t_len));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  std::vector<Eigen::Index> picked, duplicates;
  for (Eigen::Index i = 0; i < t_len && static_cast<int>(picked.size()) < count; ++i) {
    const Eigen::Index j = std::uniform_int_distribution<Eigen::Index>(i, t_len - 1)(rng);
    std::swap(order[static_cast<size_t>(i)], order[static_cast<size_t>(j)]);
    const Eigen::Index t = order[static_cast<size_t>(i)];
    bool repeat = false;
    for (const Eigen::Index p : picked) repeat = repeat || x.row(p) == x.row(t);
    (repeat ? duplicates : picked).push_back(t);
  }
  for (size_t k = 0; static_cast<int>(picked.size()) < count; ++k) picked.push_back(duplicates[k]);
  return picked;
}

GaussianHmm RandomInitialHmm(const std::vector<Eigen::MatrixXd>& data, const TrainOptions& options) {
  const Eigen::MatrixXd x = InitialFrames(data, options);
  const int n = options.states;
  // Its own stream, so a random start and a k-means start from one seed are unrelated draws.
  std::mt19937_64 rng(options.seed ^ 0x5851f42d4c957f2dULL);

  // Means: random frames. Covariance: the global one, floored as the M-step floors (§1.9).
  const std::vector<Eigen::Index> frames = DrawDistinctFrames(x, n, rng);
  const Eigen::RowVectorXd mean = x.colwise().mean();
  const Eigen::MatrixXd centred = x.rowwise() - mean;
  const Eigen::MatrixXd global =
      FloorCovariance(centred.transpose() * centred / static_cast<double>(x.rows()),
                      AbsoluteVarianceFloor(x, options.variance_floor));
  GaussianHmm model;
  for (const Eigen::Index t : frames) model.outputs.push_back({x.row(t).transpose(), global});

  // pi and every row of A uniform on the simplex: fully connected, no structure guessed.
  model.initial = RandomDistribution(n, rng);
  model.transition.resize(n, n);
  for (int i = 0; i < n; ++i) model.transition.row(i) = RandomDistribution(n, rng).transpose();
  return model;
}

}  // namespace vox::hmm
