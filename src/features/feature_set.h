// The per-analysis-frame feature vector: which groups, their options, their column names, and
// one const computer that fills a row from one frame of samples (SPTK/Kaldi pattern:
// immutable object + caller-owned Scratch and per-utterance State; no allocation per frame).
//
// Groups and columns (in the order the groups are listed):
//   rasta-plp  rasta_plp_0..rasta_plp_P   RASTA-PLP cepstra c0..cP (rastamat, algorithms.md §5.1)
//   plp        plp_0..plp_P               PLP cepstra, same chain without RASTA
//   lpc        lpc_1..lpc_p               a_1..a_p of A(z) = 1 + sum a_i z^-i (algorithms.md §5.3)
//   lpcc       lpcc_1..lpcc_p             cepstrum of 1/A(z) (lpc2cep recursion)
//   formants   f1_hz f1_bw f2_hz f2_bw f3_hz f3_bw   from the LPC roots
//   energy     energy                     rastamat log energy (natural log, 16-bit units)
//   bands      energy_80_1000 energy_1000_3000 energy_3000_8000   log band energies
//   pitch      f0_hz voicing              MPM/NSDF pitch, f0_hz = 0 when unvoiced
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "features/band_energy.h"
#include "features/formants.h"
#include "features/frame_analysis.h"
#include "features/lpc.h"
#include "features/noise_suppression.h"
#include "features/pitch.h"
#include "features/plp.h"
#include "features/power_spectrum.h"

namespace vox::features {

enum class FeatureGroup { kRastaPlp, kPlp, kLpc, kLpcc, kFormants, kEnergy, kBands, kPitch };

// "rasta-plp,lpcc,energy" -> groups; throws vox::Error naming an unknown group.
std::vector<FeatureGroup> ParseFeatureGroups(const std::string& list);
std::string FeatureGroupName(FeatureGroup group);

struct FeatureSetOptions {
  // RASTA-PLP + LPC cepstra + log energy: TR-98-20 §2.1 drives the vocal HMM with "a mix of LPC
  // and RASTA-PLP features"; the LPC enters as cepstra, whose near-diagonal covariance suits
  // the HMM's Gaussians better than raw a_i, and energy carries the loudness the face follows.
  std::vector<FeatureGroup> groups = {FeatureGroup::kRastaPlp, FeatureGroup::kLpcc,
                                      FeatureGroup::kEnergy};
  FrameOptions frame;               // 25 ms / 10 ms (rastamat)
  PowerSpectrumOptions spectrum;    // rastamat powspec
  PlpOptions plp;                   // order 8, lifter 0.6; `rasta` is set per group
  LpcOptions lpc;                   // order 12, pre-emphasis 0.97
  FormantOptions formants;          // order 2 + fs/1000
  BandEnergyOptions bands;          // 80-1000-3000-8000 Hz
  PitchOptions pitch;               // 60-500 Hz, 40 ms
  // Off: TR-98-20's features. On: the PLP bands and the energy column are noise-suppressed
  // (noise_suppression.h); the LPC cepstra, formants, bands and pitch are not.
  NoiseSuppressionOptions noise;
  void Validate() const;
  // Declared here and defined in feature_set.cpp, so the one definition of each is libvoxface's,
  // which libvoxface_train calls instead of compiling an inline copy of its own.
  FeatureSetOptions();
  FeatureSetOptions(const FeatureSetOptions&);
  FeatureSetOptions(FeatureSetOptions&&) noexcept;
  FeatureSetOptions& operator=(const FeatureSetOptions&);
  FeatureSetOptions& operator=(FeatureSetOptions&&) noexcept;
  ~FeatureSetOptions();
};

class FeatureSet {
 public:
  // Caller-owned buffers for every group's computer, sized once.
  struct Scratch {
    PowerSpectrumComputer::Scratch spectrum;
    PlpComputer::Scratch rasta_plp, plp;
    LpcComputer::Scratch lpc, formant_lpc;
    FormantComputer::Scratch formants;
    PitchComputer::Scratch pitch;
    std::vector<double> power, a, formant_a, cepstrum;
  };
  // Per utterance: the RASTA filter memory and the noise estimates.
  struct State {
    RastaFilter::State rasta;
    NoiseSuppressor::State rasta_plp_noise, plp_noise, energy_noise;
  };

  FeatureSet(const FeatureSetOptions& options, int sample_rate);
  ~FeatureSet();

  const FrameLayout& layout() const { return layout_; }
  int dim() const { return static_cast<int>(columns_.size()); }
  const std::vector<std::string>& column_names() const { return columns_; }
  // Length of the pitch window (0 without the pitch group); it is centred on the frame centre.
  int pitch_window() const;
  // Column of f0_hz, or -1: video-rate averaging treats it specially (unvoiced frames are 0).
  int f0_column() const { return f0_column_; }

  std::unique_ptr<Scratch> MakeScratch() const;
  std::unique_ptr<State> MakeState() const;
  // frame: layout().window samples from the frame start; pitch_frame: pitch_window() samples
  // centred on the frame centre (may be null without pitch). row: dim() values, all finite.
  void Compute(const float* frame, const float* pitch_frame, State* state, double* row,
               Scratch* scratch) const;

 private:
  FeatureSetOptions options_;
  FrameLayout layout_;
  std::vector<std::string> columns_;
  int f0_column_ = -1;
  PowerSpectrumComputer spectrum_;
  std::unique_ptr<PlpComputer> rasta_plp_, plp_;
  std::unique_ptr<LpcComputer> lpc_, formant_lpc_;
  std::unique_ptr<FormantComputer> formants_;
  std::unique_ptr<BandEnergyComputer> bands_;
  std::unique_ptr<PitchComputer> pitch_;
  // Null unless options.noise.enabled: for the PLP groups' Bark bands (each group its own
  // State), and for the energy.
  std::unique_ptr<NoiseSuppressor> band_noise_, energy_noise_;
};

}  // namespace vox::features
