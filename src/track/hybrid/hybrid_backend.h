// The `hybrid` backend's own options (TrackVideoOptions::Get<HybridOptions>()). It also reads
// the mesh's (MeshOptions::track) and dlib's (DlibOptions) settings: it runs both.
#pragma once

namespace vox::track {

// The paper's spring mesh of SSD trackers (TR-98-20 §2.1) on the 68 landmark points, each node
// also pulled toward its landmark fit (mesh_tracker.h PointPrior): SSD for frame-to-frame
// sub-pixel motion, the landmark fits for no drift and the lip contour.
struct HybridOptions {
  // Pull of a landmark fit, as the s.d. (in inter-ocular distances) of its error: 0.01 IOD
  // (0.6 px on GRID) is about the smoothed fits' error on known motion, so where a patch sees
  // the feature well the SSD term (σ 8 gray levels over a 17x17 patch) dominates.
  double prior_sd_iod = 0.01;
  // Pull toward the smoothed fits (true) or the raw per-frame ones.
  bool smoothed_prior = true;
  void Validate() const;
};

}  // namespace vox::track
