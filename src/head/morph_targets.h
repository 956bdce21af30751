// The motion as the head's morph targets (TR-98-20 §2.4's 3D head): the clip's mean head as the
// base, the ARKit blendshapes the controls drive, and the modes of what they leave, with the
// weights that reproduce every frame (docs/head3d.md; export/head_gltf.h writes them as glTF).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "head/head_fit.h"

namespace vox::head {

struct HeadClip {
  double fps = 25;
  const Eigen::MatrixXd* points = nullptr;  // T x 2P: the model's points per frame (not owned)
  Eigen::MatrixXd blendshapes;           // T x B in [0, 1] (may be T x 0)
  std::vector<std::string> blendshape_names;  // B
};

// Targets and weights as the file stores them (also what tests check against Head::Pose).
struct MorphTargets {
  Eigen::MatrixX3d base;                 // V x 3 the clip's mean head, image frame
  std::vector<std::string> names;        // N
  std::vector<Eigen::MatrixX3d> shapes;  // N displacements, V x 3, image frame
  // T x N in [0, 1], row-major: the animation's output as glTF stores it (frame by frame).
  Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> weights;
};
MorphTargets ComputeMorphTargets(const Head& head, const HeadClip& clip);

}  // namespace vox::head
