// Accuracy of predicted facial point trajectories against tracked ground truth: TR-98-20 eq. 4's
// Err (algorithms.md §6) plus the measures peers report (design/peers.md: landmark RMSE in pixels
// and in inter-ocular distances, velocity RMSE, Pearson r of the mouth opening).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace vox::eval {

struct MetricsOptions {
  // The eye outer corners: their mean distance in the ground truth is one IOD, the usual
  // face-size normaliser for landmark errors (design/peers.md).
  std::string left_eye = "eye_l_outer";
  std::string right_eye = "eye_r_outer";
  // Mouth opening = distance between the lip mid-points: the one scalar every lip-sync
  // evaluation can agree on.
  std::string upper_lip = "lip_upper_mid";
  std::string lower_lip = "lip_lower_mid";
  // A mouth opening whose standard deviation is below this many pixels counts as constant, so
  // Pearson r is undefined (reported 0, flagged): trackers are never better than ~1e-3 px, so
  // 1e-9 px is rounding, not motion.
  double constant_opening_px = 1e-9;

  void Validate() const;  // throws vox::Error
};

struct TrajectoryMetrics {
  // TR-98-20 eq. 4, ||x - y||^2 / ||x + y||^2 over mean-removed face vectors flattened over
  // points and frames: 0 perfect, 1 uncorrelated, large for motion in the wrong direction.
  // The denominator is floored at 1e-12 (||x||^2 + ||y||^2), so y = -x gives ~2e12, never Inf.
  double err = 0;
  double err_numerator = 0;    // ||x - y||^2, px^2 (kept so that sequences can be pooled)
  double err_denominator = 0;  // ||x + y||^2, px^2
  double rmse_px = 0;          // RMS over frames and points of the point-to-point distance
  double rmse_iod = 0;         // rmse_px in inter-ocular distances of the ground truth
  double vel_rmse_px = 0;      // the same on frame-to-frame velocities; 0 when no frame pair
  double mouth_r = 0;          // Pearson r of predicted vs true mouth opening
  bool mouth_r_defined = false;  // false when either opening is constant (then mouth_r = 0)
  // S.d. of the predicted mouth opening over the true one's: below 1 the predicted mouth moves
  // less than the real one (the paper's eq. 3 trades amplitude for smoothness); 0 when the true
  // opening is constant.
  double mouth_sd_ratio = 0;
  double iod_px = 0;             // the ground truth's mean inter-ocular distance
  long frames = 0;
};

// Predicted and true trajectories are T x 2P ([x_0, y_0, x_1, ...], pixels) in `point_names`
// order. Err's mean removal (algorithms.md §6: Err is only meaningful on centred data): the same
// face is subtracted from both, so an offset error in the prediction still counts. That face is
// `reference_face` (1 x 2P) when given, normally the training mean face
// (face::FaceSpace::mean_face()), else the ground truth's own mean over the sequence. Throws
// vox::Error on shape mismatch, NaN/Inf, missing named points or a zero IOD.
TrajectoryMetrics EvaluateTrajectory(const Eigen::MatrixXd& predicted, const Eigen::MatrixXd& truth,
                                     const std::vector<std::string>& point_names,
                                     const MetricsOptions& options = {},
                                     const Eigen::RowVectorXd& reference_face = {});

// Pooled over sequences: Err = sum of numerators / sum of denominators; the RMSEs pool squared
// errors over all frames (rmse_iod scales each sequence by its own IOD first, so clips at
// different zooms compare fairly); velocities never span two sequences; mouth_r correlates the
// openings of all frames, each in its own sequence's IODs.
TrajectoryMetrics EvaluatePooled(const std::vector<Eigen::MatrixXd>& predicted,
                                 const std::vector<Eigen::MatrixXd>& truth,
                                 const std::vector<std::string>& point_names,
                                 const MetricsOptions& options = {},
                                 const Eigen::RowVectorXd& reference_face = {});

// Eq. 4 from its parts, numerator ||x - y||^2 and denominator ||x + y||^2, with the floor above
// (their sum is 2 (||x||^2 + ||y||^2), so the floor needs nothing else); 0 when both are 0.
double ErrRatio(double numerator, double denominator);

// Pearson r of two equal-length series; `defined` false (and r = 0) if either has standard
// deviation <= `constant_sd`. Never NaN.
double PearsonR(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double constant_sd,
                bool* defined);

}  // namespace vox::eval
