// Seeded random starting model for conventional Baum-Welch (TrainOptions::initialisation =
// kRandom): the start of a "conventionally trained" HMM before data-driven initialisers became
// the norm, kept as a baseline for TR-98-20 §3's comparison (Rabiner 1989 §V.C: random A and pi
// are adequate, the output densities need a data-driven guess, here frames of the data).
//   means        N distinct training frames drawn uniformly without replacement (Forgy's
//                random start): every mean lies on the data, no clustering is involved;
//   covariances  the global ML covariance of all frames, floored, for every state: each state
//                starts able to explain any frame, so no state starts starved of posterior;
//   pi, A rows   Dirichlet(1) draws (uniform on the simplex), every entry > 0: fully connected.
#pragma once

#include <random>
#include <vector>

#include <Eigen/Core>

#include "hmm/gaussian_hmm.h"
#include "hmm/train_options.h"

namespace vox::hmm {

// One draw from Dirichlet(1, ..., 1) of size n: normalised Exp(1) variates from uniforms on the
// open interval (0, 1), so every entry is > 0 (a uniform of exactly 1 would give a zero).
Eigen::VectorXd RandomDistribution(int n, std::mt19937_64& rng);

// Row indices of `count` frames of x (T x D) drawn uniformly without replacement, skipping
// frames equal to one already drawn while distinct frames remain (so states start apart when
// the data allow). Requires T >= count.
std::vector<Eigen::Index> DrawDistinctFrames(const Eigen::MatrixXd& x, int count,
                                             std::mt19937_64& rng);

// The random initial HMM for `data` (validated like InitialHmm: non-empty, finite,
// >= options.states frames in total), deterministic in options.seed. Throws vox::Error on bad
// data or options.
GaussianHmm RandomInitialHmm(const std::vector<Eigen::MatrixXd>& data, const TrainOptions& options);

}  // namespace vox::hmm
