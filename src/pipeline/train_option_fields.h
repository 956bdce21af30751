// The training options described once (core/option_table.h): the flags of `voxface train`, the
// model's provenance (written and read through this table, train.cpp) and docs/options.md. The
// tracker's fields are track/track_option_fields.h's, lifted. tests/pipeline/train_test.cpp sets
// every recorded option away from its default and checks it round-trips through a model.
#pragma once

#include <vector>

#include "core/option_table.h"
#include "pipeline/train.h"

namespace vox::pipeline {

using TrainOptionField = OptionField<TrainModelOptions>;

// In the order the CLI lists them. Fields with recorded = false (thread counts, file locations)
// are not in the provenance.
const std::vector<TrainOptionField>& TrainOptionFields();

}  // namespace vox::pipeline
