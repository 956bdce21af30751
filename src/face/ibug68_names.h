// The names of the iBUG 300-W 68 points, in iBUG order: here, below every stage that needs them
// (the tracker's table, track/ibug68.h, and the 3D head's correspondence, head/landmark_vertices.h,
// which must not depend on the tracker). Index conventions: track/ibug68.h. Names never change:
// models store them.
#pragma once

#include <string>
#include <vector>

namespace vox::face {

const std::vector<std::string>& Ibug68Names();

}  // namespace vox::face
