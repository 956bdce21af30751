// Offline smoothing of landmark tracks that keeps the lips' speed: a constant-velocity Kalman
// filter and Rauch-Tung-Striebel smoother per coordinate (state [position, velocity], white
// acceleration noise), with the two noise levels chosen per group of points by maximum
// likelihood over the clip, and outlying fits down-weighted (Huber) and re-smoothed.
//
// Why ML noise levels rather than fixed ones: the right amount of smoothing differs by part of
// the face (the eye corners move only with the head; the inner lips accelerate by pixels per
// frame in speech) and by video (face size, noise). The filter's innovation likelihood prefers
// the acceleration level the motion really has, so fast lips keep their speed while still
// points are smoothed hard. Frames are 0-based (glossary.h); positions in pixels.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace vox::track {

// The noise levels are searched on the grid below by coordinate ascent of the likelihood (a line
// search over one level with the other fixed, alternating until neither moves), from the
// grid's middle: the likelihood is unimodal in practice, and this costs ~1/3 of the full grid.
struct SmootherOptions {
  // Candidate measurement noise s.d., in inter-ocular distances (outer eye corners): 0.001-0.03
  // (0.06-2 px for GRID's 65 px IOD) spans dlib's sub-pixel error (~0.17 px on known shifts) up
  // to a poor contour fit.
  std::vector<double> measurement_sd_iod = {0.001, 0.0015, 0.002, 0.003, 0.005,
                                            0.007, 0.01,   0.015, 0.02,  0.03};
  // Candidate acceleration noise s.d. per frame², in IODs: from a point fixed to the skull, seen
  // in the head's frame (0.01 px) to lips opening at speech rate (8 px/frame² at 25 fps).
  std::vector<double> accel_sd_iod = {0.00015, 0.0003, 0.0006, 0.00125, 0.0025, 0.005,
                                      0.01,    0.02,   0.04,   0.08,    0.16};
  // Acceleration noise of a point fixed to the skull, seen in the head's frame (the registration
  // points): fixed rather than learnt. Their head-fixed positions cannot move by definition, yet
  // dlib's errors drift with the face's appearance and the likelihood reads that drift as
  // acceleration (0.08 px/frame² on GRID, making the registered eye corners wander 0.06
  // px/frame). 0.00015 IOD (0.01 px/frame²) is the grid's floor: a slow drift only.
  double rigid_accel_sd_iod = 0.00015;
  // Huber re-weighting: fits further than huber_k measurement s.d. from the smoothed track get
  // weight (huber_k sd / residual)², and the track is smoothed again, this many times.
  int robust_iterations = 2;
  double huber_k = 3;
  // Confidence = exp(-½ (d / (confidence_k sd))²), d the 2-D distance between a fit and the
  // smoothed track: ~0.9 for ordinary noise, ~0.1 for a fit 6 s.d. off.
  double confidence_k = 3;
  void Validate() const;  // throws vox::Error
};

// One run of consecutive frames of one coordinate: z (T), weights w (> 0; 1 = a full fit, less
// for a down-weighted one). r = measurement variance, q = acceleration variance (per frame²,
// continuous white-noise model, so Q = q [[1/3, 1/2], [1/2, 1]] per frame step).
struct SeriesModel {
  double r = 1, q = 1;
};
// Smoothed positions into `out` (T); returns the filter's innovation log-likelihood (nats).
// `scratch` is reused between calls, so smoothing a video allocates once.
double SmoothSeries(const double* z, const double* w, int frames, const SeriesModel& model, double* out,
                    std::vector<double>* scratch);

// Smooths T x K point tracks (x, y) in place. `groups` gives each point's group id (0..G-1):
// one ML noise model per group; groups listed in `rigid` (ids) keep rigid_accel_sd_iod and learn
// only their measurement noise. `found` marks frames with measurements, `segment_start` frames
// the motion restarts at; each run of found frames is smoothed on its own and frames without a
// fit hold the nearest smoothed position (extrapolating a velocity through a gap would drift). `iod` scales
// the candidate noise levels. `confidence` receives T x K agreement confidences (0 on frames without a fit).
// Returns each group's chosen model.
std::vector<SeriesModel> SmoothTracks(const std::vector<int>& groups, const std::vector<int>& rigid,
                                      const std::vector<uint8_t>& found,
                                      const std::vector<uint8_t>& segment_start, double iod,
                                      const SmootherOptions& options, Eigen::MatrixXd* x, Eigen::MatrixXd* y,
                                      Eigen::MatrixXd* confidence);

}  // namespace vox::track
