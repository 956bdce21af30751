// The default model's head for the head stage's tests: models/default.vxf (committed, no
// ../shared needed), its reference size read from the PNG.
#pragma once

#include "head/head_fit.h"
#include "model/voxface_model.h"

namespace vox::head::testing {

const model::VoxfaceModel& DefaultModel();
// FitHead on the default model's reference frame and points (cached).
const Head& DefaultHead();
// The reference points as one frame row [x_0, y_0, ...].
Eigen::RowVectorXd ReferenceFrame(const model::VoxfaceModel& m);
// Index of a named point in the default model.
int PointIndex(const std::string& name);

}  // namespace vox::head::testing
