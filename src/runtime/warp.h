// Vocal-tract-length normalisation by warping the input (issue 22 point 3; HTK's and Kaldi's
// VTLN chooses a warp factor by likelihood, as here). Warp alpha scales every frequency of the
// voice, pitch and formants together: the input is resampled to round(rate / alpha) Hz and read
// as `rate` Hz, which also shortens it by alpha, so the features are taken at fps * alpha and
// frame t still describes the input's time t / fps. A voice with a shorter vocal tract than the
// model's speaker (higher formants) wants alpha < 1.
//
//   WarpedSource warped(*source, Warp::Of(0.88));   // an AudioSource like any other
//   fo.fps = warped.warp().Fps(fo.fps);
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "audio/audio_source.h"
#include "audio/resampler.h"
#include "core/rational.h"

namespace vox::runtime {

// A warp as the rate the input is resampled to, so that the frame rate stays an exact
// rational: alpha = rate / resampled_rate.
struct Warp {
  int rate = 16000;            // the analysis rate
  int resampled_rate = 16000;  // == rate: no warp
  static Warp Of(double alpha, int rate = 16000);
  double alpha() const { return static_cast<double>(rate) / resampled_rate; }
  bool none() const { return rate == resampled_rate; }
  // The frame rate at which the warped (shorter or longer) signal keeps the input's frames.
  Rational Fps(Rational fps) const;
};

// The warp for a voice of median pitch `f0_hz` on a model whose speaker's is `reference_hz`:
// (reference / f0)^(1/3), rounded to 0.04 and kept in 0.84-1.16. Pitch predicts a talker's
// VTLN factor (Faria & Gelbart, "Efficient pitch-based estimation of VTLN warp factors",
// Interspeech 2005); the cube root because formants scale far less than pitch between talkers
// (men to women: f0 x ~1.7, formants x ~1.18, log 1.18 / log 1.7 = 0.31). The range is HTK's and
// Kaldi's for adults (0.80-1.20) less its ends, where the warp moves pitch itself far from the
// training speaker's. Choosing by the vocal HMM's own likelihood instead was tried and dropped:
// on 3 s GRID clips of another talker it picked warps on both sides of 1 for the same voice.
double PitchWarp(double f0_hz, double reference_hz);

// `inner` (not owned) warped by `warp`, read at inner's rate (soxr, streaming).
class WarpedSource : public audio::AudioSource {
 public:
  WarpedSource(audio::AudioSource& inner, Warp warp);
  int sample_rate() const override { return inner_->sample_rate(); }
  int source_rate() const override { return inner_->source_rate(); }
  int source_channels() const override { return inner_->source_channels(); }
  const std::string& name() const override { return inner_->name(); }
  std::size_t Read(float* out, std::size_t max_samples) override;
  const Warp& warp() const { return warp_; }
  // Samples read from the inner source: the input's own length.
  std::int64_t input_samples() const { return consumed_; }

 private:
  audio::AudioSource* inner_;
  Warp warp_;
  audio::Resampler resampler_;
  std::vector<float> in_, ready_;
  std::size_t ready_pos_ = 0;
  std::int64_t consumed_ = 0;
  bool ended_ = false;
};

// `head` (samples already taken from `rest`) and then the rest of `rest`.
class ReplaySource : public audio::AudioSource {
 public:
  ReplaySource(std::vector<float> head, audio::AudioSource& rest) : head_(std::move(head)), rest_(rest) {}
  int sample_rate() const override { return rest_.sample_rate(); }
  int source_rate() const override { return rest_.source_rate(); }
  int source_channels() const override { return rest_.source_channels(); }
  const std::string& name() const override { return rest_.name(); }
  std::size_t Read(float* out, std::size_t max_samples) override;
  std::int64_t length() const override { return rest_.length(); }  // the head came from `rest`

 private:
  std::vector<float> head_;
  std::size_t pos_ = 0;
  audio::AudioSource& rest_;
};

}  // namespace vox::runtime
