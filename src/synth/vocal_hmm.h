// Remapping the facial HMM to a vocal HMM (TR-98-20 §2.2, Figure 3; algorithms.md §2 step 2):
// keep the facial state machine (initial, transition), align the facial training data to its
// states and fit each state's output Gaussian to the synchronous audio features instead.
//   hard: the facial Viterbi path ("a dynamic programming analysis to find the most probable
//         sequence of hidden states given the training video", TR-98-20 §2.2);
//   soft: the facial state posteriors gamma_t(i) as weights (Voice Puppetry's occupancy remap).
// mu_i^a = sum_t w_ti a_t / sum_t w_ti, K_i^a = sum_t w_ti (a_t - mu_i^a)(a_t - mu_i^a)^T / sum w.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "hmm/gaussian_hmm.h"

namespace vox::synth {

enum class RemapMode { kHard, kSoft };

// "hard" / "soft" (the model file's and the CLI's spelling); throws vox::Error otherwise.
RemapMode ParseRemapMode(const std::string& name);
const char* RemapModeName(RemapMode mode);

struct VocalRemapOptions {
  // Hard by default: TR-98-20 §2.2 estimates the audio outputs from the Viterbi state sequence.
  RemapMode mode = RemapMode::kHard;
  // Each state's audio covariance has every eigenvalue, in units of the global per-feature
  // variances (the data are standardised per column for the fit), at least this. 1e-3 keeps a
  // state seen in a handful of frames, or a feature constant within a state (energy floor in
  // silence), from a near-singular Gaussian whose density would dominate decoding, while staying
  // far below real within-state variances (~1e-1 of the global ones).
  double variance_floor = 1e-3;
  // A state whose total weight (frames on its Viterbi path, or summed posteriors) is below this
  // has no audio evidence; it gets the global audio Gaussian of all training frames, so it stays
  // decodable but is never preferred over a state that has data. One frame: a single frame
  // makes a mean but no covariance worth the name, and the floor handles the rest.
  double min_occupancy = 1.0;
  void Validate() const;
};

struct VocalRemapResult {
  hmm::GaussianHmm vocal;          // facial initial/transition, audio outputs
  Eigen::VectorXd occupancy;       // N: frames (hard) or summed posteriors (soft) per state
  std::vector<int> global_states;  // states that received the global audio Gaussian
  // Declared here and defined in vocal_hmm.cpp, so the one definition of each is libvoxface's,
  // which libvoxface_train calls instead of compiling an inline copy of its own.
  VocalRemapResult();
  VocalRemapResult(const VocalRemapResult&);
  VocalRemapResult(VocalRemapResult&&) noexcept;
  VocalRemapResult& operator=(const VocalRemapResult&);
  VocalRemapResult& operator=(VocalRemapResult&&) noexcept;
  ~VocalRemapResult();
};

// face[c] is clip c's facial observation matrix (T_c x facial.Dims()), audio[c] its audio
// features at the video frame rate (T_c x D_a, same T_c). clip_names name clips in errors
// (empty: "clip <c>"). Throws vox::Error naming the clip on a frame-count or width mismatch,
// an empty clip, or non-finite data. Under MPI every rank calls it with all the clips; the
// states' audio Gaussians are shared among `ranks` (hmm::FitGaussians), the result the same.
VocalRemapResult RemapVocalHmm(const hmm::GaussianHmm& facial,
                               const std::vector<Eigen::MatrixXd>& face,
                               const std::vector<Eigen::MatrixXd>& audio,
                               const VocalRemapOptions& options,
                               const std::vector<std::string>& clip_names = {},
                               const Collective& ranks = SingleProcess());

}  // namespace vox::synth
