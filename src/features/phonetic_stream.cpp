// The phonetic stream appended to acoustic features (phonetic_stream.h).
#include "features/phonetic_stream.h"

#include <algorithm>

#include "core/error.h"
#include "phonetic/phone_posteriors.h"

namespace vox::features {

void AppendPhonetic(const std::vector<float>& samples, int rate, const FeaturePipelineOptions& fo,
                    const std::string& name, FeatureTable* table, const std::string& transcript,
                    const ProgressReporter& progress) {
  if (!fo.phonetic) return;
  if (rate != phonetic::kSampleRate)
    Fail("{}: the phonetic stream needs {} Hz audio, not {} Hz", name, phonetic::kSampleRate, rate);
  const Eigen::MatrixXd p = phonetic::PhoneClassFeatures(samples, fo.fps, table->values.rows(), name, {transcript}, progress);
  Eigen::MatrixXd joined(table->values.rows(), table->values.cols() + p.cols());
  joined << table->values, p;
  table->values = std::move(joined);
  const std::vector<std::string>& names = phonetic::ColumnNames();
  table->columns.insert(table->columns.end(), names.begin(), names.end());
}

}  // namespace vox::features
