// The mesh of SSD trackers joined by springs (TR-98-20 §2.1; algorithms.md §7.2). Each frame
// the whole mesh relaxes by solving, per Gauss-Newton iteration and pyramid level, the coupled
// system  (blkdiag(w_k H_k) + Σ_e κ_e L_e) Δ = Σ w_k b_k − Σ_e κ_e ∂‖p_k − p_l − S d_e‖²/2,
// where d_e is edge e's rest offset in the head-fixed frame and S the current head similarity.
// Spring rest offsets and stiffnesses are re-estimated from each edge's mean and variance over
// a pass, and the video is run again ("a few repetitions sufficed", §2.1).
#pragma once

#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "track/face_template.h"
#include "track/frame_source.h"
#include "track/tracks.h"

namespace vox::track {

struct TrackOptions {
  // 17x17 patches: big enough to hold an eye corner or lip edge, small enough to move rigidly
  // with it (the issue asks 15-21 px; XVision's demos use 16-24).
  int patch_radius = 8;
  // Three levels (1, 1/2, 1/4) handle the 4-8 px/frame motions of a talking head at 360x288.
  int pyramid_levels = 3;
  // Gauss-Newton iterations per level; algorithms.md §7.2 suggests 3-10.
  int iterations = 8;
  // Stop a level once no point moves more than this (pixels of that level).
  double step_tolerance = 0.01;
  // Residuals beyond ±35 gray levels are clipped, as XVision's check_outliers does.
  double residual_clip = 35;
  // One standard deviation of the per-pixel intensity residual (gray levels): converts a patch's
  // SSD into a log-likelihood comparable with the spring energies.
  double intensity_sigma = 8;
  // Global spring strength κ multiplying each edge's 1/variance (algorithms.md §7.2: it trades
  // drift resistance against expression freedom).
  double spring_weight = 0.25;
  // Spread assumed for every edge before any statistics exist (first pass), in pixels.
  double initial_spring_sd = 2;
  // Floor on an edge's measured spread: stops a rigid edge from becoming infinitely stiff as
  // the passes feed on their own output.
  double min_spring_sd = 0.75;
  // Passes over the video with spring re-estimation; the default, "a few" in §2.1.
  int passes = 3;
  // Sample every template through the head's current rotation and scale (off: translation
  // only, as plain XVision SSD). Known motion with ±5° and ±6 % head motion: see tracking.md.
  bool warp_templates = true;
  // Springs on; off gives independent trackers (for comparisons).
  bool use_springs = true;
  // NCC at which a tracker's data term has no weight / full weight: below 0.3 the patch is not
  // the template (occluded, off the face); above 0.8 it is, allowing for expression change.
  double ncc_zero = 0.3;
  double ncc_full = 0.8;
  // Texture (smallest eigenvalue of H per pixel, (gray/px)²) at which confidence halves: a
  // patch with gradients under 2 gray levels/px cannot be located reliably.
  double texture_half = 4;
  void Validate() const;
};

// A data term from outside the mesh (the hybrid backend's landmark fits): each frame's energy
// gains Σ_k λ_tk ‖p_k − m_tk‖² / 2, pulling point k toward m_tk = (x(t, k), y(t, k)) with
// information λ_tk = weight(t, k) in 1/px² (0: no pull). All three are T x K.
struct PointPrior {
  Eigen::MatrixXd x, y, weight;
};

class MeshTracker {
 public:
  MeshTracker(FaceTemplate face, TrackOptions options);
  // Tracks every frame of `source`; `initial` holds the points (template order) on frame
  // `start`, where the templates are taken. Frames before `start` (a damaged or blank opening)
  // keep the start positions with confidence 0. Throws vox::Error when there is no frame `start`.
  // `prior` (optional) adds its data term on every tracked frame; it must cover every frame.
  Tracks Track(FrameSource& source, const std::vector<cv::Point2d>& initial, int start = 0,
               const PointPrior* prior = nullptr) const;
  const TrackOptions& options() const { return options_; }
  const FaceTemplate& face() const { return face_; }

 private:
  FaceTemplate face_;
  TrackOptions options_;
};

}  // namespace vox::track
