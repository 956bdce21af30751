// A small voxface model trained in-test on a synthetic recording (alternating digital silence
// and harmonic tones) whose face closes its mouth in silence and opens it during a tone, so the
// animate pipeline can be checked without ../shared.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "audio/audio_source.h"
#include "model/voxface_model.h"

namespace vox::pipeline::testing {

inline constexpr int kRate = 16000;
inline constexpr double kClosed = 2.0;  // lip gap in silence, pixels
inline constexpr double kOpen = 12.0;   // lip gap during a tone

// Samples of `segments` (seconds, alternating silence then tone, starting with silence); the
// k-th tone has fundamental `base_hz` + 40 k.
std::vector<float> Recording(const std::vector<double>& segments, double base_hz);

// In-memory mono source at kRate.
std::unique_ptr<audio::AudioSource> MemorySource(std::vector<float> samples,
                                                 std::string name = "memory.wav");

// The model trained on Recording({0.8 x 16}) (cached: trained once per test binary), with a
// synthetic reference image of the face.
const model::VoxfaceModel& TestModel();
// The same, its features normalised per utterance (train --normalize-features).
const model::VoxfaceModel& NormalizedTestModel();

// Gap between lip_bottom and lip_top in one row of points [x0 y0 x1 y1 ...].
double LipGap(const Eigen::RowVectorXd& points);

}  // namespace vox::pipeline::testing
