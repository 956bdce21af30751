// Everything a frame of synthesised motion drives beyond its points: ARKit blendshapes, the 15
// visemes, FACS action units (TR-98-20 §2.4's output), the calibrated mouth opening, voicing,
// Rhubarb mouth shapes per frame and as timed cues. Computed from the points alone (plus the
// audio's energy for voicing), so tracked motion and synthesised motion get the same controls.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "controls/arkit.h"
#include "controls/mouth_cues.h"
#include "controls/mouth_shapes.h"
#include "controls/visemes.h"

namespace vox::model {
struct VoxfaceModel;
}

namespace vox::controls {

struct ControlOptions {
  VoicingOptions voicing;
  VisemeOptions visemes;
  MouthShapeOptions shapes;
  MouthCueOptions cues;  // Rhubarb's timing rules and --extendedShapes (default all nine)
};

struct Controls {
  Eigen::MatrixXd blendshapes;             // T x 52, ArkitNames() order, in [0, 1]
  std::vector<std::string> undriven;       // blendshapes always 0 for this model
  Eigen::MatrixXd visemes;                 // T x 15, VisemeNames() order, rows sum to 1
  std::vector<std::string> action_units;   // face::KnownActionUnits() names
  Eigen::MatrixXd action_unit_values;      // T x AUs: least-squares activations (IOD units, signed)
  Eigen::VectorXd opening;                 // T: calibrated mouth opening, [0, 1], times voicing
  Eigen::VectorXd voiced;                  // T: [0, 1]
  std::vector<MouthShape> shapes;          // T: per frame, before timing
  std::vector<MouthCue> cues;              // Rhubarb cues (MakeMouthCues)
};

// Per-frame shapes as Rhubarb's timed cues (MakeMouthCues), ending with the audio at `duration`
// seconds (0: T / fps; the last frame may reach past the audio); none for no frames.
std::vector<MouthCue> TimedCues(const std::vector<MouthShape>& shapes, double fps, const MouthCueOptions& options,
                                double duration);

// The groups of controls, each its own pass over the frames, so that a writer computes only
// what it writes (export/format.h Needs): the Live Link CSV reads the blendshapes, Rhubarb's cue
// files the mouth shapes, the motion JSON all three.
enum ControlPart : unsigned {
  kBlendshapes = 1u << 0,  // blendshapes, undriven
  kMouth = 1u << 1,        // visemes, opening, voiced, shapes, cues
  kActionUnits = 1u << 2,  // action_units, action_unit_values
  kAllControls = kBlendshapes | kMouth | kActionUnits,
};

// `points` T x 2P in the model's registered face (runtime::Animation::points); `voice` the
// audio's energy and periodicity per frame (VoiceEvidence; empty energies: all voiced); `fps`
// the frames' rate; `duration` the audio's length in seconds, where the cues end (0: T / fps).
// Only the groups in `parts` are filled; the others stay empty. Each group's values do not
// depend on which others are computed with it.
Controls ComputeControls(const model::VoxfaceModel& model, const Eigen::MatrixXd& points,
                         const VoiceEvidence& voice, double fps, const ControlOptions& options = {},
                         double duration = 0, unsigned parts = kAllControls);

}  // namespace vox::controls
