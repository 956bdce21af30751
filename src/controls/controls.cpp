#include "controls/controls.h"

#include <algorithm>

#include "core/error.h"
#include "face/action_units.h"
#include "model/voxface_model.h"

namespace vox::controls {

namespace {

// TR-98-20 §2.4: the motion as mixtures of facial action units, the face's rest as neutral.
// The basis needs the eye corners for its unit; a point set without them gets no action units.
void ComputeActionUnits(const face::FaceSpace& space, const Eigen::MatrixXd& points, Controls* c) {
  const face::ActionUnitOptions au;
  const auto& names = space.point_names();
  if (std::find(names.begin(), names.end(), au.left_eye) != names.end() &&
      std::find(names.begin(), names.end(), au.right_eye) != names.end()) {
    const face::ActionUnitBasis basis = face::ActionUnitBasis::Build(names, space.mean_face(), au);
    c->action_units = basis.units();
    // In blocks of frames: Fit's displacements are T x 2P, 100 MB for an hour of 68 points.
    c->action_unit_values.resize(points.rows(), static_cast<Eigen::Index>(c->action_units.size()));
    constexpr Eigen::Index kBlock = 4096;
    for (Eigen::Index t0 = 0; t0 < points.rows(); t0 += kBlock) {
      const Eigen::Index n = std::min(kBlock, points.rows() - t0);
      c->action_unit_values.middleRows(t0, n) = basis.Fit(points.middleRows(t0, n));
    }
  } else {
    c->action_unit_values.resize(points.rows(), 0);
  }
}

}  // namespace

std::vector<MouthCue> TimedCues(const std::vector<MouthShape>& shapes, double fps, const MouthCueOptions& options,
                                double duration) {
  if (shapes.empty()) return {};
  std::vector<MouthCue> cues = MakeMouthCues(shapes, fps, options);
  return duration > 0 ? ClipCues(std::move(cues), duration) : cues;
}

Controls ComputeControls(const model::VoxfaceModel& model, const Eigen::MatrixXd& points,
                         const VoiceEvidence& voice, double fps, const ControlOptions& options,
                         double duration, unsigned parts) {
  const face::FaceSpace& space = model.face_space;
  if (points.cols() != 2 * space.points()) Fail("controls: {} point columns for {} points", points.cols(), space.points());
  Controls c;
  if ((parts & (kBlendshapes | kMouth)) != 0) {
    const FaceMeasurer measurer(space.point_names(), space.mean_face());
    const Calibration calibration = ModelCalibration(model);
    const Eigen::MatrixXd measures = measurer.Compute(points);
    if ((parts & kBlendshapes) != 0) {
      c.blendshapes = ArkitBlendshapes(measures, calibration, measurer);
      c.undriven = UndrivenArkit(measurer);
    }
    if ((parts & kMouth) != 0) {
      const MouthFeatures mouth = ComputeMouthFeatures(measures, voice, calibration, options.voicing);
      c.visemes = Visemes(mouth, options.visemes);
      // Shut where there is no voice (issue 23: silence is X in the cues and no opening here),
      // as the visemes put their weight on sil and the shapes on X.
      c.opening = mouth.open.cwiseProduct(mouth.voiced);
      c.voiced = mouth.voiced;
      c.shapes = ChooseMouthShapes(mouth, options.shapes);
      c.cues = TimedCues(c.shapes, fps, options.cues, duration);
    }
  }
  if ((parts & kActionUnits) != 0) ComputeActionUnits(space, points, &c);
  return c;
}

}  // namespace vox::controls
