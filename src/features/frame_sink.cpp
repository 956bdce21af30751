#include "features/frame_sink.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace vox::features {

NormalizationOptions::NormalizationOptions() = default;
NormalizationOptions::NormalizationOptions(const NormalizationOptions&) = default;
NormalizationOptions::NormalizationOptions(NormalizationOptions&&) noexcept = default;
NormalizationOptions& NormalizationOptions::operator=(const NormalizationOptions&) = default;
NormalizationOptions& NormalizationOptions::operator=(NormalizationOptions&&) noexcept = default;
NormalizationOptions::~NormalizationOptions() = default;

FeatureTable::FeatureTable() = default;
FeatureTable::FeatureTable(const FeatureTable&) = default;
FeatureTable::FeatureTable(FeatureTable&&) noexcept = default;
FeatureTable& FeatureTable::operator=(const FeatureTable&) = default;
FeatureTable& FeatureTable::operator=(FeatureTable&&) noexcept = default;
FeatureTable::~FeatureTable() = default;

void NormalizeColumns(const NormalizationOptions& options, Eigen::MatrixXd* x) {
  if (x->rows() == 0) return;
  if (options.variance && !options.stddev_floor.empty() &&
      static_cast<Eigen::Index>(options.stddev_floor.size()) != x->cols())
    Fail("features: {} s.d. floors for {} columns", options.stddev_floor.size(), x->cols());
  const double n = static_cast<double>(x->rows());
  for (Eigen::Index c = 0; c < x->cols(); ++c) {
    auto col = x->col(c);
    const double mean = col.sum() / n;
    const double var = (col.array() - mean).square().sum() / n;
    const double sd = std::sqrt(var);
    if (options.mean) col.array() -= mean;
    if (!options.variance) continue;
    const double by = StddevDivisor(options, static_cast<std::size_t>(c), sd);
    if (by > 0) col.array() /= by;
  }
}

double StddevDivisor(const NormalizationOptions& options, std::size_t c, double sd) {
  const double by = options.stddev_floor.empty() ? sd : std::max(sd, options.stddev_floor[c]);
  return by >= options.min_stddev ? by : 0.0;
}

Eigen::MatrixXd FitRows(const Eigen::MatrixXd& values, Eigen::Index rows) {
  VOX_ASSERT(values.rows() > 0 || rows == 0);
  Eigen::MatrixXd out(rows, values.cols());
  const Eigen::Index common = std::min(rows, values.rows());
  out.topRows(common) = values.topRows(common);
  for (Eigen::Index r = common; r < rows; ++r) out.row(r) = values.row(common - 1);
  return out;
}

int FeatureTable::Column(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) Fail("features: no column named '{}'", name);
  return static_cast<int>(it - columns.begin());
}

void FeatureTable::Begin(const std::vector<std::string>& names) {
  columns = names;
  times.clear();
  values.resize(std::max<std::int64_t>(reserve_rows_, 0), static_cast<Eigen::Index>(names.size()));
  times.reserve(static_cast<std::size_t>(values.rows()));
}

void FeatureTable::Row(std::int64_t index, double time, const double* row) {
  VOX_ASSERT(index == static_cast<std::int64_t>(times.size()));
  const auto t = static_cast<Eigen::Index>(index);
  if (t == values.rows()) values.conservativeResize(std::max<Eigen::Index>(1024, 2 * t), Eigen::NoChange);
  values.row(t) = Eigen::Map<const Eigen::RowVectorXd>(row, values.cols());
  times.push_back(time);
}

void FeatureTable::End() {
  const auto rows = static_cast<Eigen::Index>(times.size());
  if (rows != values.rows()) values.conservativeResize(rows, Eigen::NoChange);
}

void NormalizingSink::Begin(const std::vector<std::string>& columns) {
  table_.Begin(columns);
  downstream_->Begin(columns);
}

void NormalizingSink::Row(std::int64_t index, double time, const double* values) {
  table_.Row(index, time, values);
}

void NormalizingSink::End() {
  table_.End();
  NormalizeColumns(options_, &table_.values);
  // Row by row through one buffer (not a row-major copy of the whole utterance: on an hour that
  // is tens of MB at the peak), and the table released before the downstream finishes.
  Eigen::RowVectorXd row(table_.values.cols());
  for (Eigen::Index t = 0; t < table_.values.rows(); ++t) {
    row = table_.values.row(t);
    downstream_->Row(t, table_.times[t], row.data());
  }
  table_ = FeatureTable();
  downstream_->End();
}

void ColumnTap::Begin(const std::vector<std::string>& columns) {
  const auto it = std::find(columns.begin(), columns.end(), column_);
  index_ = it == columns.end() ? -1 : it - columns.begin();
  values_.clear();
  downstream_->Begin(columns);
}

void ColumnTap::Row(std::int64_t index, double time, const double* values) {
  if (index_ >= 0) values_.push_back(values[index_]);
  downstream_->Row(index, time, values);
}

Eigen::VectorXd ColumnTap::values() const {
  return Eigen::Map<const Eigen::VectorXd>(values_.data(), static_cast<Eigen::Index>(values_.size()));
}

}  // namespace vox::features
