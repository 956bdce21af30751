// Per-model calibration of the face measures (face_measures.h): percentiles of each measure over
// the model's training frames, so a control reads 0 at the speaker's rest and 1 at the training
// data's 99th (or 1st) percentile, whatever the face's proportions. `voxface train` computes it
// from the training clips' registered points and stores it in the model's provenance
// ("controls_calibration"); a model trained before has none, and its calibration is estimated
// from the facial HMM (each state's mean face, weighted by its training occupancy).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "controls/face_measures.h"

namespace vox::model {
struct VoxfaceModel;
}

namespace vox::controls {

// The percentiles kept: enough for rest (5th, 50th) and range (1st, 99th) with a few between.
const std::vector<double>& CalibrationPercentiles();

struct Calibration {
  // kMeasureCount x CalibrationPercentiles().size(), IOD units; row m ascending.
  Eigen::MatrixXd percentiles;
  // "training_frames" (from the clips) or "hmm_states" (estimated for an older model).
  std::string source;

  // The measure's value at percentile p (one of CalibrationPercentiles()).
  double At(Measure m, double p) const;
  nlohmann::json ToJson() const;
  // Throws vox::Error on a malformed entry (wrong measures, sizes, non-finite or unsorted values).
  static Calibration FromJson(const nlohmann::json& j);
};

// Percentiles of `measures` (rows = frames; `weights` per row, empty = all 1), linear
// interpolation between order statistics. Throws vox::Error with no frames.
Calibration Calibrate(const Eigen::MatrixXd& measures, const Eigen::VectorXd& weights = {});

// The model's stored calibration, or the HMM estimate when it has none.
Calibration ModelCalibration(const model::VoxfaceModel& model);

}  // namespace vox::controls
