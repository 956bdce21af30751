// The speaking head as a glTF 2.0 file (TR-98-20 §2.4's 3D head, for engines and Blender): the
// fitted mesh (head_fit.h) with normals and the reference frame embedded as its texture, a mouth
// cavity, and morph targets whose weights, animated at the model's frame rate, reproduce the
// motion (the head itself and its morph targets: head/). Layout (docs/head3d.md):
//   node "voxface_head" -> mesh "voxface_head": primitive 0 the textured face, primitive 1 the
//   mouth's inside (one shared vertex set: POSITION, NORMAL, TEXCOORD_0, COLOR_0); unlit
//   materials, since the photo already carries its lighting.
//   Base shape: the clip's mean face, so a weightless mesh is the speaker at rest.
//   Targets, in order (mesh.extras.targetNames):
//     1. the ARKit blendshapes the controls drive (controls/arkit.h), each weighted by its
//        control, with the displacement that best explains the motion by them (least squares
//        over the clip's frames, slightly ridged so symmetric pairs share evenly);
//     2. what they leave, as modes of the rest (its SVD over the frames), each split into a "+"
//        and a "-" target so every weight is in [0, 1] (Blender clamps negative shape keys).
//   One animation "speech": LINEAR weights at each frame's time t / fps.
// Every frame's weights times the targets give the frame's head (head::Head::Pose) to float precision.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "export/format.h"
#include "head/head_fit.h"
#include "head/morph_targets.h"

namespace vox::exporting {

struct GltfOptions {
  bool binary = true;                       // .glb, else .gltf with the buffer inline
  std::array<double, 3> interior{0.25, 0.12, 0.15};  // the mouth's inside, sRGB 0-1
  std::string generator = "voxface";
  std::string copyright;                    // the texture's and mesh's credit (asset.copyright)
};

// `png`: the reference frame's PNG bytes (the texture); `morph` from head::ComputeMorphTargets (which
// throws vox::Error on a clip without frames or with non-finite values), at `fps`.
void WriteHeadGltf(const head::Head& head, const std::vector<std::uint8_t>& png, const head::MorphTargets& morph, double fps,
                   const GltfOptions& options, std::ostream& out);
// head::ComputeMorphTargets(head, clip), then the above.
void WriteHeadGltf(const head::Head& head, const std::vector<std::uint8_t>& png, const head::HeadClip& clip,
                   const GltfOptions& options, std::ostream& out);

// The head as the registry's formats "glb" (binary) and "gltf" (JSON, buffer inline): the
// model's reference face fitted as the head, the ARKit blendshapes the controls drive as targets.
std::shared_ptr<const Format> MakeGltfFormat(bool binary);

}  // namespace vox::exporting
