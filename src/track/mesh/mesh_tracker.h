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
#include "track/mesh/lip_channel.h"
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
  // The channel the lip points (mouth_*, lip_*) track in, templates included (lip_channel.h):
  // in gray the lips' outer edges nearly vanish and their patches follow the dark line between
  // the lips, reading about a third of a known jaw drop (docs/tracking.md). a* is red and not
  // dark, so the lip band stands out from the skin and from the mouth's dark interior alike;
  // R/G and r keep a dark red interior lip-like and read under 40 %. Every other point, and
  // the frame-0 initialisation, stay on gray; sources without colour (gray memory frames) fall
  // back to gray. kGray turns it off.
  LipChannel lip_channel = LipChannel::kLabA;
  // The lip patches' SSD scales, in the channel's levels (ComputeLipChannel puts GRID's skin at
  // ~100 and lips at ~160). Each was chosen on the lip-parting test, the 100
  // GRID clips' lip-speech correlation and the known-motion error together, one at a time
  // around these values (docs/tracking.md).
  // Residuals beyond ±35, over half a lip-to-skin step, are outliers, as on gray: the teeth and
  // interior showing in a lip patch. 60 lets them in (3 GRID clips' lip opening then anti-
  // correlates with speech); 20 clips the lip edges too (a 6 px jaw drop: worst clip 51 %).
  double lip_residual_clip = 35;
  // σ per pixel. Below the lip patches' actual residual (8-14 levels RMS on GRID, most of it
  // the interior showing as the mouth opens), so the lips win over their rest-shape springs,
  // whose pass-1 stiffness (σ 2 px) holds a jaw drop back: a 6 px drop reads 77 % at σ 8, 88 %
  // at 6. σ 5 reads little more and takes one clip's return error (grid_test.cpp) past 0.1.
  double lip_intensity_sigma = 6;
  // As on gray, (levels/px)². It only scales the reported confidence (and so the springs'
  // statistics); one GRID clip's 17x17 lip templates have 4-19 in a*, 3-11 in gray.
  double lip_texture_half = 4;
  // NCC of no weight / full weight. When the mouth opens, the rows of a lip patch that held lip
  // in its closed-mouth template show the interior, dark and so low in a*: at the right place
  // the NCC falls below 0.3 on a quarter of GRID's lower-lip frames (gray: 5 %), and with gray's
  // 0.3 / 0.8 the springs then hold the lips shut (lip-speech r 0.629 against 0.680). Skin has
  // almost no a* texture, so a patch off the lips correlates near 0: there the weight ends.
  double lip_ncc_zero = 0;
  double lip_ncc_full = 0.6;
  // 13x13 lip patches: a lip is 6-8 px thick on GRID and a smaller patch sees less of the
  // interior; 17x17 reads 71 % of a 2 px drop (13x13: 79 %) and takes one clip's return error
  // past 0.1 too. 11x11 reads as 13x13 does, with more low-confidence frames.
  int lip_patch_radius = 6;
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
