// Constrained MLLR (fMLLR; Gales 1998, "Maximum likelihood linear transformations for HMM-based
// speech recognition", §4; Povey & Saon 2006 for the full-covariance statistics) of the vocal
// HMM's acoustic features: x' = A x + b chosen to maximise the likelihood of the input under the
// model, log|A| included, by EM over the states (issue 22 point 3: adaptation to the voice being
// animated, the face side fixed). A feature-space transform is one affine map of the input, so it
// changes nothing about the model's Gaussians or the face.
//
// Structure: one A and b per block of columns (the static features, then their deltas: a
// transform of the statics moves their deltas by the same matrix, but the deltas are normalised
// on their own, so each block gets its own), identity elsewhere; the phonetic stream's columns
// are left alone (a speaker-independent recogniser's posteriors), but their correlation with the
// acoustic ones in each state is used: the target of frame t's acoustics in state s is their
// mean given its phonetic columns. Short inputs get diagonal blocks (FmllrOptions::
// full_from_frames): a scale and shift per column.
//
//   const auto blocks = TransformBlocks(model.feature_columns, acoustic_dims);
//   const FmllrResult r = EstimateFmllr(model.vocal, features, blocks);
//   ApplyTransform(r.transform, &features);  // the acoustic columns, in place
//
// Index conventions (core/glossary.h): features T x D one row per frame; the acoustic columns are
// the first `acoustic_dims`; W_k = [A_k b_k] is D_k x (D_k + 1) for block k.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "hmm/gaussian_hmm.h"
#include "model/feature_transform.h"

namespace vox::runtime {

// The transform and its stored form are the model's (model/feature_transform.h).
using model::ApplyTransform;
using model::FeatureTransform;
using model::ToJson;
using model::TransformFromJson;

struct FmllrOptions {
  // EM passes: state posteriors under the current transform, then the transform that maximises
  // the auxiliary function. Three reach the fixed point within 1e-3 nats a frame on GRID clips.
  int iterations = 3;
  // A Gaussian prior on the transform's entries about the identity, in frames' worth of
  // evidence: the auxiliary function gets -prior/2 ||W - [I 0]||^2. A block of 22 statics has
  // 506 entries; a minute of speech at 25 fps is 1,500 frames: 100 keeps the estimate from
  // chasing the few frames of 10 s while leaving a minute's evidence in charge.
  double prior_frames = 100.0;
  // Fewer frames than this (2 s at 25 fps, a short sentence) hold too few phones to say anything
  // of a voice. Above it the prior keeps a short input's transform near the identity: on the
  // 3 s GRID clips of two unseen talkers (75 frames each, diagonal blocks) it moved the mouth's
  // r 0.630 -> 0.634 with the phonetic stream (s26 0.46 -> 0.47) and 0.588 -> 0.592 without.
  int min_frames = 50;
  // Below this many frames only the diagonal of each A (and b) is estimated: 88 parameters
  // instead of 1,012 for the default model's 22 + 22 columns. A full block needs a few frames
  // per entry (Kaldi's fMLLR is estimated from 10-30 s at 100 frames a second: 1-2 frames a
  // parameter); 1,500 frames (a minute at 25 fps) are 1.5 per entry, what `animate --adapt`
  // listens to.
  int full_from_frames = 1500;
  void Validate() const;  // throws vox::OptionError
};

// The blocks of the model's acoustic columns: statics, then the d_ columns, when both are there
// in that order and of equal number; else one block of them all.
std::vector<std::pair<int, int>> TransformBlocks(const std::vector<std::string>& columns, int acoustic_dims);

struct FmllrResult {
  FeatureTransform transform;
  // Per EM pass: the average log-likelihood of a frame, log|A| included (nats), under the
  // transform the pass started from. Never decreases (EM): a test checks.
  std::vector<double> log_likelihood;
};

// Estimates the transform from `features` (T x D, the model's columns, D = vocal.Dims()), the
// first `acoustic_dims` of them transformed. Throws vox::Error for fewer than min_frames rows.
FmllrResult EstimateFmllr(const hmm::GaussianHmm& vocal, const Eigen::MatrixXd& features,
                          const std::vector<std::pair<int, int>>& blocks, const FmllrOptions& options = {});

}  // namespace vox::runtime
