// The phonetic stream (phonetic/phone_posteriors.h) joined to a table of acoustic features, for
// the callers that hold a whole utterance's samples: the training clips and their copies
// (pipeline/clip_data.h) and animate (runtime/animate.h). FeaturePipelineOptions::phonetic says
// whether a model's features carry it.
#pragma once

#include <string>
#include <vector>

#include "features/feature_pipeline.h"
#include "core/progress.h"
#include "features/frame_sink.h"

namespace vox::features {

// With fo.phonetic: the phonetic stream of `samples` (mono at `rate`, which must be the
// decoder's 16 kHz) appended to `table`, one row per existing row at fo.fps, its ph_ columns
// after the others. Without: nothing.
// `transcript`: what the speech says, when known (phonetic::Transcript; empty: unknown).
// `progress`: the phone decode's stages (phonetic::kPhoneStage) in the table's rows.
void AppendPhonetic(const std::vector<float>& samples, int rate, const FeaturePipelineOptions& fo,
                    const std::string& name, FeatureTable* table, const std::string& transcript = "",
                    const ProgressReporter& progress = {});

}  // namespace vox::features
