// The few calibrated mouth quantities, each in [0, 1], that the discrete controls (visemes,
// Rhubarb mouth shapes) are chosen from, and the voicing that tells speech from silence.
#pragma once

#include <limits>
#include <utility>

#include <Eigen/Core>

#include "controls/calibration.h"

namespace vox::controls {

struct MouthFeatures {
  Eigen::VectorXd open;    // lips apart: 0 closed (5th percentile) .. 1 (99th)
  Eigen::VectorXd round;   // corners drawn in: 0 at the median width .. 1 at the 1st percentile
  Eigen::VectorXd spread;  // corners drawn out: 0 at the median .. 1 at the 99th percentile
  Eigen::VectorXd tuck;    // lower lip rolled in / under the teeth (F, V): 0 median .. 1 (1st)
  Eigen::VectorXd voiced;  // 0 silence .. 1 speech (VoicingOptions)
};

struct VoicingOptions {
  // Speech is where the frame's log energy stands above the utterance's quiet level: the 10th
  // percentile of its frames plus this fraction of the range up to the 90th. GRID's clips have
  // a noisy room: silences at ~22 dB, vowels at ~27 dB; 0.4 puts the line near 24 dB. A model
  // whose front end suppresses noise (features/noise_suppression.h, the default since issue 22)
  // puts the silences up to 10 dB lower and the line with them: its cues matched GRID's
  // silences as often (0.934 vs 0.937 of the time), and more often in 10 dB noise (0.934 vs 0.906).
  double threshold_fraction = 0.4;
  // Width of the soft step around the threshold, dB (a 1-2 dB wobble does not flip the class).
  double soft_db = 2.0;
  // An utterance whose 10th-90th percentile range is below this many dB has no silence worth the
  // name (all speech, or all silence): every frame counts as voiced. GRID's range is 4-8 dB.
  double min_range_db = 3.0;
  // Voicing is averaged over this many frames centred on each (0.2 s at 25 fps, a syllable):
  // a consonant's dip or a breath's bump does not open or close an utterance.
  int smooth_frames = 5;
  // The energy of digital silence in the energy's units (runtime Animation::silence_energy: the
  // feature pipeline's dither floor); -inf when unknown. A frame within `silence_margin` of it is
  // silent whatever the utterance's range: 2.3 (the energy is a natural log of power: 10 dB)
  // takes in near-digital silence (white noise at -75 dBFS reads 1.6 above the floor) and stays
  // far below a quiet room (GRID's silences: 6.5 above it).
  double silence_energy = -std::numeric_limits<double>::infinity();
  double silence_margin = 2.3;
  // An utterance with no range (min_range_db) is speech only if it is louder than a quiet room:
  // more than this far above digital silence. 6.9 is about -53 dBFS (0 dB: a full-scale sine's
  // RMS); measured through the default pipeline, white noise at -79 / -64 / -56 / -44 dBFS reads
  // 1.2 / 4.4 / 6.2 / 9.0 above digital silence (the natural log of power: 2.3 per 10 dB) and the
  // 10th percentile of a GRID clip (its room tone) 8.3. A steady hiss or hum alone has no speech
  // in it, and read as all voiced before. Unknown silence_energy: voiced.
  double steady_margin = 6.9;
  // A breath is sound without a voice (issue 23 point 2): a frame is speech only if some frame
  // within `periodic_reach` of it is a voice: loud enough to be speech and periodic
  // (VoiceEvidence::periodicity at least `periodic_threshold`; a quiet hum is periodic too).
  // 0.6: voiced speech reads 0.7-1 and noise, breaths and fricatives under 0.45 (pitch.h's
  // voicing threshold), with room for a creaky or breathy vowel between.
  // 6 frames (240 ms at 25 fps): a consonant cluster next to its vowel (the /s/ of "set" after a
  // pause, the /ks/ of "six") stays speech, while a breath, 300-800 ms of aspiration in a pause,
  // reads silent except for its last 240 ms before the voice starts. Measured on 40 GRID clips
  // (20 of s1, the 20 of s26 and s31) against their word alignments, 6 frames: 'sil' frames
  // read silent 92 % -> 98 % on the other talkers (words voiced 89.2 -> 88.9 %), 97 -> 99 % on
  // s1 (words 88.5 -> 87.1 %: the /s/ of "set", the /ks/ of "six"); 4 frames lost 2.3 % of s1's
  // word frames. Whispered speech has no periodic frame either: it reads as silence.
  double periodic_threshold = 0.6;
  int periodic_reach = 6;
  void Validate() const;  // throws vox::OptionError
};

// The audio's evidence of speech, per frame.
struct VoiceEvidence {
  Eigen::VectorXd energy_db;    // T log energies in dB (empty: every frame voiced)
  Eigen::VectorXd periodicity;  // T, [0, 1] (features::FramePeriodicity; empty: not gated)
  VoiceEvidence() = default;
  // From the energies alone (any Eigen vector expression), or with the periodicity.
  template <typename Derived>
  VoiceEvidence(const Eigen::MatrixBase<Derived>& energy, Eigen::VectorXd periodic = {})  // NOLINT: implicit
      : energy_db(energy), periodicity(std::move(periodic)) {}
};

// Per frame: T x kMeasureCount measures and the voice's evidence.
MouthFeatures ComputeMouthFeatures(const Eigen::MatrixXd& measures, const VoiceEvidence& voice,
                                   const Calibration& calibration, const VoicingOptions& options = {});
// The two halves of ComputeMouthFeatures: the voicing of `frames` frames from their evidence
// (speech 1 .. silence 0), and the calibrated mouth of each frame with a given voicing.
Eigen::VectorXd ComputeVoicing(const VoiceEvidence& voice, Eigen::Index frames, const VoicingOptions& options = {});
MouthFeatures CalibratedMouth(const Eigen::MatrixXd& measures, const Calibration& calibration, Eigen::VectorXd voiced);

}  // namespace vox::controls
