// Draws the figure-eight experiment like TR-98-20 Figure 4: the data with each model's state
// means (x), covariance ellipses and allowed transitions, then the three syntheses.
#pragma once

#include <filesystem>

#include "eval/figure8_experiment.h"

namespace vox::preview {

// Writes a PNG of six panels: entropic HMM on the data, conventional HMM on the data, and the
// pos_vel (eq. 3), pos_only and pos_smooth trajectories over the noiseless test curve, plus the
// conventional model's eq. 3 trajectory for comparison. Atomic write.
void DrawFigure8(const eval::Figure8Result& result, const std::filesystem::path& png);

}  // namespace vox::preview
