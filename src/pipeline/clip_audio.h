// The audio side of a training clip beyond its own features (clip_data.h's LoadClip and
// LoadClips call these): the perturbed copies of its sound (augment/perturbation.h) and variance
// normalisation with floors found from all the training clips. Internal to the pipeline stage.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "features/feature_pipeline.h"
#include "pipeline/clip_data.h"

namespace vox::pipeline {

// Fills clip->audio_copies (one per copy of options.augment) from the clip's sound (`samples` at
// `rate`, decoded once by LoadClip), extracted with `fo` (the clip's own feature options) onto
// the clip's frames. `name` seeds the copies' noise and rooms.
void AddAudioCopies(const std::vector<float>& samples, int rate, const std::string& name,
                    const ClipDataOptions& options, const features::FeaturePipelineOptions& fo, ClipData* clip);

// Variance normalisation whose floors are still to be found from the training clips: the clips
// are read mean-normalised and divided once every clip's s.d. is known (ScaleClips).
bool FloorsPending(const features::FeaturePipelineOptions& o);

// The floors from the clips' own s.d.s (kStddevFloorFraction of each column's median; not their
// copies': the floor is what speech as recorded spreads over), then every clip and copy divided
// as features::NormalizeColumns would with those floors; each clip records them.
void ScaleClips(std::vector<ClipData>* clips);

}  // namespace vox::pipeline
