#include "controls/block_controls.h"

#include <algorithm>

#include "core/error.h"
#include "face/action_units.h"
#include "model/voxface_model.h"

namespace vox::controls {

BlockControls::BlockControls(const model::VoxfaceModel& model, const VoiceEvidence& voice, Eigen::Index frames,
                             const ControlOptions& options)
    : space_(&model.face_space),
      options_(options),
      measurer_(model.face_space.point_names(), model.face_space.mean_face()),
      calibration_(ModelCalibration(model)),
      voiced_(ComputeVoicing(voice, frames, options.voicing)) {}

Controls BlockControls::Block(const Eigen::MatrixXd& points, Eigen::Index first, unsigned parts) const {
  if (points.cols() != 2 * space_->points())
    Fail("controls: {} point columns for {} points", points.cols(), space_->points());
  if (first < 0 || first + points.rows() > voiced_.size())
    Fail("controls: frames {}-{} of {}", first, first + points.rows(), voiced_.size());
  Controls c;
  if ((parts & (kBlendshapes | kMouth)) != 0) {
    const Eigen::MatrixXd measures = measurer_.Compute(points);
    if ((parts & kBlendshapes) != 0) {
      c.blendshapes = ArkitBlendshapes(measures, calibration_, measurer_);
      c.undriven = UndrivenArkit(measurer_);
    }
    if ((parts & kMouth) != 0) {
      const MouthFeatures mouth = CalibratedMouth(measures, calibration_, voiced_.segment(first, points.rows()));
      c.visemes = Visemes(mouth, options_.visemes);
      // Shut where there is no voice (issue 23: silence is X in the cues and no opening here),
      // as the visemes put their weight on sil and the shapes on X.
      c.opening = mouth.open.cwiseProduct(mouth.voiced);
      c.voiced = mouth.voiced;
      c.shapes = ChooseMouthShapes(mouth, options_.shapes);
    }
  }
  if ((parts & kActionUnits) != 0) {
    // TR-98-20 §2.4: the motion as mixtures of facial action units, the face's rest as neutral.
    // The basis needs the eye corners for its unit; a point set without them gets no action units.
    const face::ActionUnitOptions au;
    const auto& names = space_->point_names();
    if (std::find(names.begin(), names.end(), au.left_eye) != names.end() &&
        std::find(names.begin(), names.end(), au.right_eye) != names.end()) {
      const face::ActionUnitBasis basis = face::ActionUnitBasis::Build(names, space_->mean_face(), au);
      c.action_units = basis.units();
      // In blocks of frames: Fit's displacements are n x 2P, 100 MB for an hour of 68 points.
      c.action_unit_values.resize(points.rows(), static_cast<Eigen::Index>(c.action_units.size()));
      constexpr Eigen::Index kFitBlock = 4096;
      for (Eigen::Index t0 = 0; t0 < points.rows(); t0 += kFitBlock) {
        const Eigen::Index n = std::min(kFitBlock, points.rows() - t0);
        c.action_unit_values.middleRows(t0, n) = basis.Fit(points.middleRows(t0, n));
      }
    } else {
      c.action_unit_values.resize(points.rows(), 0);
    }
  }
  return c;
}

}  // namespace vox::controls
