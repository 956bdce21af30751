// The feature configuration a model carries (VoxfaceModel::feature_config) as JSON and back, so
// that animating computes the features the model was trained on.
#pragma once

#include <nlohmann/json.hpp>

#include "features/feature_pipeline.h"

namespace vox::features {

// The feature configuration as JSON and back (VoxfaceModel::feature_config): the fields the
// model depends on (groups, LPC order, deltas, normalisation); framing and filters are the audio
// stage's fixed defaults. Parse throws vox::Error naming the bad field.
nlohmann::json FeatureConfigToJson(const FeaturePipelineOptions& options);
FeaturePipelineOptions FeatureConfigFromJson(const nlohmann::json& json);

}  // namespace vox::features
