#include "audio/normalization.h"

#include <cmath>

namespace vox::audio {

void NormalizeColumns(const NormalizationOptions& options, Eigen::MatrixXd* x) {
  if (x->rows() == 0) return;
  const double n = static_cast<double>(x->rows());
  for (Eigen::Index c = 0; c < x->cols(); ++c) {
    auto col = x->col(c);
    const double mean = col.sum() / n;
    const double var = (col.array() - mean).square().sum() / n;
    const double sd = std::sqrt(var);
    if (options.mean) col.array() -= mean;
    if (options.variance && sd >= options.min_stddev) col.array() /= sd;
  }
}

}  // namespace vox::audio
