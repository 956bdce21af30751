// The 15 visemes of OVRLipSync / MPEG-4 (sil, PP, FF, TH, DD, kk, CH, SS, nn, RR, aa, E, ih, oh,
// ou) as weights summing to 1 per frame, from the calibrated mouth (mouth_features.h): `sil`
// takes the silence (1 - voiced), and the voiced share goes to the 14 speech visemes by a
// Gaussian kernel around each one's prototype mouth (opening, rounding, spreading, lower-lip
// tuck). Visemes told apart only by the tongue (DD, kk, nn, TH) have near prototypes and share
// their weight: the points see lips, not tongues.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "controls/mouth_features.h"

namespace vox::controls {

const std::vector<std::string>& VisemeNames();

struct VisemeOptions {
  // Kernel width in the [0, 1] mouth-feature units: 0.15 lets neighbouring prototypes
  // (0.1-0.3 apart) share a frame, so weights glide between visemes as the mouth moves.
  double kernel_width = 0.15;
  void Validate() const;  // throws vox::Error
};

// T x 15 weights, rows summing to 1.
Eigen::MatrixXd Visemes(const MouthFeatures& mouth, const VisemeOptions& options = {});

}  // namespace vox::controls
