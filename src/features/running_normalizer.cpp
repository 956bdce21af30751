#include "features/running_normalizer.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace vox::features {

void RunningNormalizationOptions::Validate() const {
  if (memory_frames < 1) FailOption("running normalisation: memory_frames must be >= 1");
}

RunningNormalizingSink::RunningNormalizingSink(const RunningNormalizationOptions& options, FrameSink* downstream)
    : options_(options), downstream_(downstream) {
  options_.Validate();
}

void RunningNormalizingSink::Begin(const std::vector<std::string>& columns) {
  const Eigen::Index d = static_cast<Eigen::Index>(columns.size());
  const std::vector<double>& floor = options_.normalization.stddev_floor;
  if (options_.normalization.variance && !floor.empty() && static_cast<Eigen::Index>(floor.size()) != d)
    Fail("features: {} s.d. floors for {} columns", floor.size(), d);
  seen_ = 0;
  mean_ = Eigen::ArrayXd::Zero(d);
  var_ = Eigen::ArrayXd::Zero(d);
  out_.resize(d);
  downstream_->Begin(columns);
}

void RunningNormalizingSink::Row(std::int64_t index, double time, const double* values) {
  const Eigen::Map<const Eigen::ArrayXd> x(values, mean_.size());
  ++seen_;
  // Weight of the new row: 1/n while n <= memory (the running mean and population variance of
  // all rows so far, West's update), then the fixed 1/memory of exponential forgetting.
  const double a = 1.0 / static_cast<double>(std::min<std::int64_t>(seen_, options_.memory_frames));
  const Eigen::ArrayXd delta = x - mean_;
  mean_ += a * delta;
  var_ = (1.0 - a) * (var_ + a * delta.square());
  const NormalizationOptions& n = options_.normalization;
  for (Eigen::Index c = 0; c < mean_.size(); ++c) {
    double v = n.mean ? x(c) - mean_(c) : x(c);
    if (n.variance) {
      const double by = StddevDivisor(n, static_cast<std::size_t>(c), std::sqrt(var_(c)));
      if (by > 0) v /= by;
    }
    out_(c) = v;
  }
  downstream_->Row(index, time, out_.data());
}

}  // namespace vox::features
