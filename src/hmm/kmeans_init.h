// Seeded, deterministic initial model shared by the entropic and the ML trainer, so both start
// from the identical model (TR-98-20 §3.1 compares the two): k-means++ (Arthur & Vassilvitskii 2007)
// on all training frames, a few Lloyd iterations, per-cluster covariances, near-uniform
// transitions.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "hmm/gaussian_hmm.h"
#include "hmm/train_options.h"

namespace vox::hmm {

struct KMeansResult {
  Eigen::MatrixXd centres;  // k x D
  std::vector<int> labels;  // cluster of each frame (0..k-1)
};

// k-means++ seeding then `iterations` Lloyd steps on the rows of `frames` (T x D), from `seed`.
// An empty cluster is re-seeded at the frame farthest from its centre. Requires T >= k.
KMeansResult KMeans(const Eigen::MatrixXd& frames, int k, int iterations, unsigned long long seed);

// All frames of all sequences stacked (sum T_s x D).
Eigen::MatrixXd StackFrames(const std::vector<Eigen::MatrixXd>& data);
// What every initialisation starts from: the options and sequences validated (non-empty,
// finite) and the frames stacked, with at least one frame per requested state.
Eigen::MatrixXd InitialFrames(const std::vector<Eigen::MatrixXd>& data, const TrainOptions& options);

// The absolute variance floor: options.variance_floor times the mean per-dimension variance of
// the stacked frames (or times 1 if every dimension is constant).
double AbsoluteVarianceFloor(const Eigen::MatrixXd& frames, double relative_floor);

// The k-means initial HMM for `data` (validated: non-empty, finite, >= options.states frames in
// total). Covariance of each cluster is its ML scatter, floored; clusters with < 2 frames get the
// global covariance. Throws vox::Error on bad data.
GaussianHmm KMeansInitialHmm(const std::vector<Eigen::MatrixXd>& data, const TrainOptions& options);

// The initial HMM TrainHmm starts from: KMeansInitialHmm for options.initialisation = kKMeans
// (the default), RandomInitialHmm (random_init.h) for kRandom.
GaussianHmm InitialHmm(const std::vector<Eigen::MatrixXd>& data, const TrainOptions& options);

}  // namespace vox::hmm
