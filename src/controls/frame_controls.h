// The controls of one frame at a time, for a live stream (issue 24 point 3): ARKit blendshapes,
// visemes, the calibrated opening, voicing and the Rhubarb mouth shape of each frame as it
// leaves, the same per-frame rules as ComputeControls (controls.h). Only voicing looks beyond the
// frame: its utterance statistics (the 10th and 90th energy percentiles) come from the frames of
// the last `history_frames` instead, and its smoothing and breath gate (VoicingOptions) reach
// only as far ahead as the stream has analysed. Rhubarb's timed cues need the whole utterance
// and are not produced here.
//
//   controls::FrameControls c(model, {});
//   const FrameControlValues& v = c.Next(points_row, energies, periodicities);
#pragma once

#include <deque>
#include <vector>

#include <Eigen/Core>

#include "controls/calibration.h"
#include "controls/controls.h"
#include "controls/face_measures.h"

namespace vox::controls {

struct FrameControlOptions {
  ControlOptions controls;  // voicing.silence_energy: the animator's Animation::silence_energy
  // 250 frames, 10 s at 25 fps: a few sentences with their pauses, so the energy percentiles
  // see both speech and silence, while a new room or level is taken in within 10 s.
  int history_frames = 250;
  void Validate() const;  // throws vox::OptionError
};

struct FrameControlValues {
  Eigen::RowVectorXd blendshapes;  // 52, ArkitNames() order, [0, 1]
  Eigen::RowVectorXd visemes;      // 15, VisemeNames() order, summing to 1
  double opening = 0;              // calibrated opening x voicing, [0, 1]
  double voiced = 0;               // [0, 1]
  char shape = 'X';                // Rhubarb's letter, A-H or X
};

class FrameControls {
 public:
  FrameControls(const model::VoxfaceModel& model, FrameControlOptions options);
  // The next frame: its points (2P) and the audio's evidence at it and at the frames after it
  // already analysed (runtime::StreamFrame::energy / periodicity: NaN energies are none, every
  // frame voiced; NaN periodicities not yet known).
  const FrameControlValues& Next(const Eigen::RowVectorXd& points, const std::vector<double>& energy,
                                 const std::vector<double>& periodicity);
  const std::vector<std::string>& undriven() const { return undriven_; }

 private:
  FrameControlOptions options_;
  FaceMeasurer measurer_;
  Calibration calibration_;
  std::vector<std::string> undriven_;
  std::deque<double> energy_, periodicity_;  // the frames before this one
  FrameControlValues values_;
};

}  // namespace vox::controls
