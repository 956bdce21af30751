// Small numeric guards shared by every stage: nothing downstream may ever see NaN or Inf.
#pragma once

#include <cmath>
#include <string>

#include <Eigen/Core>

#include "core/error.h"

namespace vox {

template <typename Derived>
bool AllFinite(const Eigen::DenseBase<Derived>& m) {
  return m.allFinite();
}

// Throws vox::Error "<what>: contains NaN or Inf at row r, column c" if any entry is not finite.
template <typename Derived>
void RequireFinite(const Eigen::DenseBase<Derived>& m, const std::string& what) {
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c)
      if (!std::isfinite(static_cast<double>(m(r, c))))
        Fail("{}: contains NaN or Inf at row {}, column {}", what, r, c);
}

}  // namespace vox
