#include "controls/mouth_features.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "controls/arkit.h"
#include "core/error.h"

namespace vox::controls {

void VoicingOptions::Validate() const {
  if (!(threshold_fraction > 0 && threshold_fraction < 1)) FailOption("voicing: threshold fraction must be in (0, 1)");
  if (!(soft_db > 0) || !std::isfinite(soft_db)) FailOption("voicing: soft width must be positive");
  if (!(min_range_db >= 0) || !std::isfinite(min_range_db)) FailOption("voicing: minimum range must be >= 0");
  if (smooth_frames < 1 || smooth_frames > 1000) FailOption("voicing: smoothing must be 1-1000 frames");
  if (std::isnan(silence_energy)) FailOption("voicing: the energy of digital silence is NaN");
  if (!(silence_margin >= 0) || !std::isfinite(silence_margin)) FailOption("voicing: the silence margin must be >= 0");
  if (!(steady_margin >= 0) || !std::isfinite(steady_margin)) FailOption("voicing: the steady margin must be >= 0");
  if (!(periodic_threshold >= 0 && periodic_threshold <= 1)) FailOption("voicing: the periodicity threshold must be in [0, 1]");
  if (periodic_reach < 0 || periodic_reach > 1000) FailOption("voicing: the periodicity reach must be 0-1000 frames");
}

namespace {

double Percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const double at = p / 100 * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(at));
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (at - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

// Sound with no voice within o.periodic_reach of it is a breath or noise, not speech; a voice is
// a frame both periodic and loud enough to be speech (a quiet hum is periodic too).
void GateByPeriodicity(const Eigen::VectorXd& periodicity, const VoicingOptions& o, Eigen::VectorXd* voiced) {
  const Eigen::Index frames = voiced->size();
  if (periodicity.size() != frames) Fail("controls: {} periodicity values for {} frames", periodicity.size(), frames);
  // The distance from each frame to the nearest periodic one, in two sweeps.
  const Eigen::Index far = frames + o.periodic_reach + 1;
  std::vector<Eigen::Index> gap(static_cast<std::size_t>(frames), far);
  Eigen::Index last = -far;
  const auto voice = [&](Eigen::Index t) { return periodicity(t) >= o.periodic_threshold && (*voiced)(t) >= 0.5; };
  for (Eigen::Index t = 0; t < frames; ++t) {
    if (voice(t)) last = t;
    gap[static_cast<std::size_t>(t)] = t - last;
  }
  last = 2 * far;
  for (Eigen::Index t = frames - 1; t >= 0; --t) {
    if (voice(t)) last = t;
    gap[static_cast<std::size_t>(t)] = std::min(gap[static_cast<std::size_t>(t)], last - t);
  }
  for (Eigen::Index t = 0; t < frames; ++t)
    if (gap[static_cast<std::size_t>(t)] > o.periodic_reach) (*voiced)(t) = 0.0;
}

Eigen::VectorXd Voicing(const VoiceEvidence& voice, Eigen::Index frames, const VoicingOptions& o) {
  Eigen::VectorXd voiced = Eigen::VectorXd::Ones(frames);
  const Eigen::VectorXd& energy = voice.energy_db;
  if (energy.size() == 0) return voiced;
  if (energy.size() != frames) Fail("controls: {} energies for {} frames", energy.size(), frames);
  const std::vector<double> e(energy.data(), energy.data() + energy.size());
  const double quiet = Percentile(e, 10), loud = Percentile(e, 90);
  if (loud - quiet >= o.min_range_db) {
    const double threshold = quiet + o.threshold_fraction * (loud - quiet);
    for (Eigen::Index t = 0; t < frames; ++t)
      voiced(t) = std::clamp((energy(t) - threshold) / o.soft_db + 0.5, 0.0, 1.0);
  } else if (Percentile(e, 50) < o.silence_energy + o.steady_margin) {
    voiced.setZero();  // steady and quiet: a hiss or hum, no speech
  }
  // Whatever the utterance's range: a frame near the energy of digital silence has no sound to
  // speak with (an utterance of silence alone has no range, and read as all voiced before).
  for (Eigen::Index t = 0; t < frames; ++t)
    if (energy(t) < o.silence_energy + o.silence_margin) voiced(t) = 0.0;
  if (voice.periodicity.size() != 0) GateByPeriodicity(voice.periodicity, o, &voiced);
  // Centred moving average, the window shrunk at the ends.
  Eigen::VectorXd smooth(frames);
  const Eigen::Index half = o.smooth_frames / 2;
  for (Eigen::Index t = 0; t < frames; ++t) {
    const Eigen::Index a = std::max<Eigen::Index>(0, t - half), b = std::min(frames - 1, t + half);
    smooth(t) = voiced.segment(a, b - a + 1).mean();
  }
  return smooth;
}

}  // namespace

Eigen::VectorXd ComputeVoicing(const VoiceEvidence& voice, Eigen::Index frames, const VoicingOptions& options) {
  options.Validate();
  return Voicing(voice, frames, options);
}

MouthFeatures CalibratedMouth(const Eigen::MatrixXd& measures, const Calibration& c, Eigen::VectorXd voiced) {
  const Eigen::Index frames = measures.rows();
  if (voiced.size() != frames) Fail("controls: {} voicing values for {} frames", voiced.size(), frames);
  MouthFeatures f;
  f.open.resize(frames);
  f.round.resize(frames);
  f.spread.resize(frames);
  f.tuck.resize(frames);
  for (Eigen::Index t = 0; t < frames; ++t) {
    auto m = [&](Measure k) { return measures(t, static_cast<int>(k)); };
    f.open(t) = Calibrated(m(Measure::kOpen), c, Measure::kOpen, true, true);
    f.round(t) = Calibrated(m(Measure::kWidth), c, Measure::kWidth, false, false);
    f.spread(t) = Calibrated(m(Measure::kWidth), c, Measure::kWidth, true, false);
    f.tuck(t) = Calibrated(m(Measure::kLowerRoll), c, Measure::kLowerRoll, false, false);
  }
  f.voiced = std::move(voiced);
  return f;
}

MouthFeatures ComputeMouthFeatures(const Eigen::MatrixXd& measures, const VoiceEvidence& voice,
                                   const Calibration& c, const VoicingOptions& options) {
  return CalibratedMouth(measures, c, ComputeVoicing(voice, measures.rows(), options));
}

}  // namespace vox::controls
