#include "controls/frame_controls.h"

#include <cmath>

#include "controls/arkit.h"
#include "controls/mouth_shapes.h"
#include "controls/visemes.h"
#include "core/error.h"
#include "model/voxface_model.h"

namespace vox::controls {

void FrameControlOptions::Validate() const {
  controls.voicing.Validate();
  if (history_frames < 1 || history_frames > 100'000)
    FailOption("live controls: the voicing history must be 1-100000 frames, got {}", history_frames);
}

FrameControls::FrameControls(const model::VoxfaceModel& model, FrameControlOptions options)
    : options_((options.Validate(), options)),
      measurer_(model.face_space.point_names(), model.face_space.mean_face()),
      calibration_(ModelCalibration(model)),
      undriven_(UndrivenArkit(measurer_)) {}

const FrameControlValues& FrameControls::Next(const Eigen::RowVectorXd& points, const std::vector<double>& energy,
                                              const std::vector<double>& periodicity) {
  if (energy.empty() || periodicity.size() != energy.size())
    Fail("live controls: {} energies and {} periodicities for a frame", energy.size(), periodicity.size());
  const Eigen::MatrixXd measures = measurer_.Compute(points);
  values_.blendshapes = ArkitBlendshapes(measures, calibration_, measurer_).row(0);
  // The voicing over the history, this frame and the look-ahead, read at this frame.
  double voiced = 1.0;
  if (!std::isnan(energy.front())) {
    const auto past = static_cast<Eigen::Index>(energy_.size());
    Eigen::Index ahead = 0;
    while (ahead < static_cast<Eigen::Index>(energy.size()) && !std::isnan(energy[static_cast<std::size_t>(ahead)]))
      ++ahead;
    VoiceEvidence voice;
    voice.energy_db.resize(past + ahead);
    const bool gated = !std::isnan(periodicity.front());
    if (gated) voice.periodicity.resize(past + ahead);
    for (Eigen::Index i = 0; i < past; ++i) {
      voice.energy_db(i) = energy_[static_cast<std::size_t>(i)];
      if (gated) voice.periodicity(i) = periodicity_[static_cast<std::size_t>(i)];
    }
    for (Eigen::Index i = 0; i < ahead; ++i) {
      voice.energy_db(past + i) = energy[static_cast<std::size_t>(i)];
      // Not yet analysed: no voice there (the gate looks for one within its reach).
      const double p = periodicity[static_cast<std::size_t>(i)];
      if (gated) voice.periodicity(past + i) = std::isnan(p) ? 0.0 : p;
    }
    voiced = ComputeVoicing(voice, past + ahead, options_.controls.voicing)(past);
    energy_.push_back(energy.front());
    periodicity_.push_back(gated ? periodicity.front() : 0.0);
    while (static_cast<int>(energy_.size()) >= options_.history_frames) {
      energy_.pop_front();
      periodicity_.pop_front();
    }
  }
  const MouthFeatures mouth = CalibratedMouth(measures, calibration_, Eigen::VectorXd::Constant(1, voiced));
  values_.visemes = Visemes(mouth, options_.controls.visemes).row(0);
  values_.opening = mouth.open(0) * voiced;
  values_.voiced = voiced;
  values_.shape = MouthShapeLetter(ChooseMouthShapes(mouth, options_.controls.shapes).front());
  return values_;
}

}  // namespace vox::controls
