// Optional per-utterance mean and variance normalisation (cepstral mean/variance
// normalisation applied to every column), computed in one pass over the whole utterance.
#pragma once

#include <Eigen/Core>

namespace vox::audio {

struct NormalizationOptions {
  // true: zero mean per column, the usual channel compensation for cepstra.
  bool mean = true;
  // true: unit variance per column, so no feature dominates the HMM's Gaussians by scale.
  bool variance = true;
  // 1e-10: a column whose standard deviation is below this (constant, e.g. voicing in a
  // silent file) is only mean-removed instead of being blown up.
  double min_stddev = 1e-10;
};

// Normalises x (T x D, rows = frames) in place; population statistics over its rows.
void NormalizeColumns(const NormalizationOptions& options, Eigen::MatrixXd* x);

}  // namespace vox::audio
