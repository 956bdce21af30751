#include "features/feature_writer.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iterator>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/file_format.h"

namespace vox::features {

FeatureFormat FeatureFormatForPath(const std::string& path) {
  return ChooseFormat(path, {".csv", ".json"}) == 0 ? FeatureFormat::kCsv : FeatureFormat::kJson;
}

FeatureWriter::FeatureWriter(std::ostream* out, FeatureFormat format, std::string frame_rate,
                             int sample_rate)
    : out_(out), format_(format), frame_rate_(std::move(frame_rate)), sample_rate_(sample_rate) {}

void FeatureWriter::Begin(const std::vector<std::string>& columns) {
  columns_ = columns;
  std::vector<std::string> all = {"frame", "time"};
  all.insert(all.end(), columns.begin(), columns.end());
  if (format_ == FeatureFormat::kCsv) {
    *out_ << fmt::format("{}\n", fmt::join(all, ","));
  } else {
    *out_ << "{\"columns\":" << nlohmann::json(all).dump()
          << ",\"frame_rate\":" << nlohmann::json(frame_rate_).dump()
          << ",\"sample_rate\":" << sample_rate_ << ",\"rows\":[";
  }
}

void FeatureWriter::Row(std::int64_t index, double time, const double* values) {
  line_.clear();
  auto it = std::back_inserter(line_);
  if (format_ == FeatureFormat::kJson) line_ += first_row_ ? "\n[" : ",\n[";
  fmt::format_to(it, "{},{:.9g}", index, time);
  for (std::size_t j = 0; j < columns_.size(); ++j) {
    if (!std::isfinite(values[j]))
      Fail("features: column {} of frame {} is not finite", columns_[j], index);
    // +0.0 keeps "-0" out of the files.
    fmt::format_to(it, ",{:.9g}", values[j] == 0.0 ? 0.0 : values[j]);
  }
  line_ += format_ == FeatureFormat::kJson ? "]" : "\n";
  *out_ << line_;
  first_row_ = false;
}

void FeatureWriter::End() {
  if (format_ == FeatureFormat::kJson) *out_ << "\n]}\n";
  out_->flush();
}

}  // namespace vox::features
