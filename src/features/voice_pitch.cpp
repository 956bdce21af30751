#include "features/voice_pitch.h"

#include <algorithm>

#include "features/feature_pipeline.h"

namespace vox::features {

std::vector<double> VoicedF0(audio::AudioSource& source) {
  FeaturePipelineOptions o;
  o.features.groups = {FeatureGroup::kPitch};
  o.analysis_rate = true;
  FeatureTable table;
  ExtractFeatures(source, o, &table);
  const int col = table.Column("f0_hz");
  std::vector<double> out;
  for (Eigen::Index t = 0; t < table.values.rows(); ++t)
    if (table.values(t, col) > 0) out.push_back(table.values(t, col));
  return out;
}

double MedianF0(std::vector<double> f0) {
  if (f0.empty()) return 0.0;
  const auto mid = f0.begin() + static_cast<std::ptrdiff_t>(f0.size() / 2);
  std::nth_element(f0.begin(), mid, f0.end());
  return *mid;
}

}  // namespace vox::features
