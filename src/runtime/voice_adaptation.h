// `voxface adapt`: a model adapted to one voice from separate audio of it (issue 22 point 3),
// the face side untouched. The adaptation is a VTLN warp (warp.h) from the voice's median pitch
// against the model's speaker's, then an fMLLR transform of the model's features of that audio
// under the warp (fmllr.h), both stored in the model's feature configuration ("warp", "fmllr"),
// which animate then applies to every input; the model's provenance says from what audio.
//
//   std::vector<std::unique_ptr<audio::AudioSource>> audio = ...;   // 16 kHz mono
//   const VoiceAdaptation a = AdaptToVoice(model, audio);
//   model::VoxfaceModel adapted = Adapted(model, a);
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "audio/audio_source.h"
#include "model/voxface_model.h"
#include "runtime/fmllr.h"

namespace vox::runtime {

// Voiced speech the pitch needs: 2 s of voiced frames (200 pitch periods of a 100 Hz voice many
// times over, and a few sentences: the median stops moving by more than a few Hz); the audio
// itself is usually two to three times longer.
inline constexpr double kMinVoicedSeconds = 2.0;

// The most audio the feature transform is estimated on: five minutes at 25 fps are 7,500
// frames, fifteen times the parameters of a block, and keep the estimate under a few seconds.
inline constexpr double kMaxTransformSeconds = 300.0;

struct VoiceAdaptation {
  double warp = 1.0;           // the VTLN factor animate applies
  double median_f0_hz = 0;     // the voice's
  double reference_f0_hz = 0;  // the model's speaker's
  double seconds = 0;          // audio read
  double voiced_seconds = 0;   // of it voiced
  std::vector<std::string> audio;  // the sources' names
  FeatureTransform transform;      // fMLLR under the warp
  int transform_frames = 0;        // the frames it was estimated on
  double log_likelihood_before = 0, log_likelihood_after = 0;  // nats a frame (FmllrResult)
};

// Reads every source to its end. Throws vox::Error for a model without the reference pitch (one
// trained before it was recorded), audio at another rate than 16 kHz, or less than
// kMinVoicedSeconds of voiced speech in all of it (the message gives both figures), or fewer
// frames than the transform needs (FmllrOptions::min_frames).
VoiceAdaptation AdaptToVoice(const model::VoxfaceModel& model,
                             const std::vector<std::unique_ptr<audio::AudioSource>>& audio);

// The model with the adaptation stored: feature_config["warp"] and provenance["adaptation"].
model::VoxfaceModel Adapted(const model::VoxfaceModel& model, const VoiceAdaptation& adaptation);

// The warp stored by Adapted (1 when none).
double StoredWarp(const model::VoxfaceModel& model);

}  // namespace vox::runtime
