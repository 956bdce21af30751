// The training options, described once: each field's provenance key, how to read it from and
// write it to TrainModelOptions, and the value a model trained before the field existed implies.
// The model's provenance is written and read through this one table (train.cpp), so a field
// added here round-trips; tests/pipeline/train_test.cpp sets every recorded option away from
// its default and checks each entry sees the change and gets it back.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "pipeline/train.h"

namespace vox::pipeline {

struct TrainOptionField {
  const char* key;
  std::function<nlohmann::json(const TrainModelOptions&)> get;
  std::function<void(const nlohmann::json&, TrainModelOptions&)> set;  // throws on a wrong type
  // What a model without the key was trained with (empty: the key is required).
  std::optional<nlohmann::json> legacy;
};

// In the provenance's order.
const std::vector<TrainOptionField>& TrainOptionFields();

}  // namespace vox::pipeline
