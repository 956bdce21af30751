// ComputeControls (controls.h) in pieces, for motion that arrives block by block
// (runtime::AnimationSink: an hour of offline `animate` is never held whole, issue 24). Every
// control is a function of its own frame except two: the voicing, which reads the utterance's
// energy percentiles and smooths over neighbours (mouth_features.h), and the cues, which time
// every frame's shape (mouth_cues.h). So the voicing of all frames is computed first, from the
// audio's evidence alone (known before the first frame of motion); each block's controls then
// come from its points and its frames' voicing; and the cues from every frame's shape at the
// end. The same values as ComputeControls over the whole, however the frames are split (test).
//
//   controls::BlockControls c(model, voice, frames, options);
//   for (each block) use(c.Block(points_block, first, parts));
//   cues = controls::TimedCues(shapes, fps, options.cues, duration);
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "controls/calibration.h"
#include "controls/controls.h"
#include "controls/face_measures.h"
#include "face/face_vectors.h"

namespace vox::controls {

class BlockControls {
 public:
  // `model` (not owned) must outlive this; `voice` the evidence of all `frames` frames.
  BlockControls(const model::VoxfaceModel& model, const VoiceEvidence& voice, Eigen::Index frames,
                const ControlOptions& options = {});
  // The groups in `parts` of frames [first, first + points.rows()) (points: their rows of
  // runtime::Animation::points). Every field of those groups but `cues`, which stays empty.
  Controls Block(const Eigen::MatrixXd& points, Eigen::Index first, unsigned parts) const;
  // Every frame's voicing, [0, 1].
  const Eigen::VectorXd& voiced() const { return voiced_; }

 private:
  const face::FaceSpace* space_;
  ControlOptions options_;
  FaceMeasurer measurer_;
  Calibration calibration_;
  Eigen::VectorXd voiced_;
};

}  // namespace vox::controls
