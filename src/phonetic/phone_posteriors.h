// Speaker-independent phonetic evidence for the vocal HMM (issue 22 point 4): per video frame,
// the posterior of each of 15 viseme classes of English phones, from a phone-loop decode by
// Debian's pocketsphinx with its en-us acoustic model (trained on many speakers: the recogniser
// Rhubarb Lip Sync uses). A soft stream, not a phoneme path: TR-98-20 §2.2 argues against
// discretising the voice, so every class keeps its probability, and the vocal HMM's Gaussians
// see log posteriors beside the acoustic features.
//
//   const Eigen::MatrixXd p = phonetic::PhoneClassFeatures(samples, Rational{25, 1}, frames, "a.wav");
//   p(t, c)  // log(P(class c | audio around frame t) + kPosteriorFloor)
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "core/progress.h"
#include "core/rational.h"
#include "phonetic/alignment.h"

namespace vox::phonetic {

// pocketsphinx's en-us model is trained on 16 kHz speech.
inline constexpr int kSampleRate = 16000;
// Added to each posterior before the log: a class the decoder ruled out reads log(0.01) = -4.6,
// not -inf, and one at 1 % cannot stand far from one at 0 % (the lattice's pruning decides those).
inline constexpr double kPosteriorFloor = 0.01;

// The feature columns, "ph_" + the viseme (MPEG-4 / Oculus names, as the controls' visemes):
// ph_sil, ph_PP, ph_FF, ph_TH, ph_DD, ph_kk, ph_CH, ph_SS, ph_nn, ph_RR, ph_aa, ph_E, ph_ih, ph_oh,
// ph_ou.
const std::vector<std::string>& ColumnNames();

// The number of leading columns of a feature table that are not the phonetic stream's (the ph_
// ones, which come last): the ones normalisation scales and fMLLR transforms.
std::size_t AcousticColumns(const std::vector<std::string>& columns);

// The viseme class index of a CMU phone ("AA", "B", ...), or of a filler ("SIL", "<s>",
// "[NOISE]"...: silence); -1 for anything else.
int ClassOf(const std::string& phone);

// pocketsphinx's model folder (holding en-us/en-us, en-us/en-us-phone.lm.bin and
// en-us/cmudict-en-us.dict): $VOXFACE_POCKETSPHINX_MODELDIR when set, else Debian's
// pocketsphinx-en-us folder that pkg-config named at build time.
std::string ModelRoot();

// The 39 CMU phones the decoder tells apart (cmudict's set), in the order of their classes.
const std::vector<std::string>& Phones();

// Per 10 ms frame of `samples` (mono, kSampleRate, in [-1, 1]): class posteriors (rows sum to 1)
// from the lattice's forward-backward: of the phone loop, or of the transcript's alignment when
// one is given. The transcript is a soft constraint: when its alignment finds no path through the
// audio, or the input is longer than kMaxAlignedSeconds, the phone loop is used (and logged).
// `name` names the input in errors. A long input's utterances are decoded on up to `decoders`
// cores at once (0: one per core, at most 8); the posteriors are the same for any number.
// `progress` hears kPhoneStage in 10 ms frames as each utterance is decoded (kAlignStage before,
// 0 and then all frames, when a transcript is aligned).
Eigen::MatrixXd FramePosteriors(const std::vector<float>& samples, const std::string& name,
                                const Transcript& transcript = {}, std::size_t decoders = 0,
                                const ProgressReporter& progress = {});

// The stages FramePosteriors reports.
inline constexpr std::string_view kPhoneStage = "recognising phones", kAlignStage = "aligning the transcript";

// The longest input aligned to a transcript in one piece: the alignment cannot be cut at pauses
// without knowing which words fall on which side.
inline constexpr double kMaxAlignedSeconds = 300.0;

// `frames` rows at `fps` (frame k centred at k / fps s): the 10 ms posteriors inside each frame's
// interval averaged, floored and logged. `progress` hears FramePosteriors' stages in those
// `frames`.
Eigen::MatrixXd PhoneClassFeatures(const std::vector<float>& samples, Rational fps, Eigen::Index frames,
                                   const std::string& name, const Transcript& transcript = {},
                                   const ProgressReporter& progress = {});

}  // namespace vox::phonetic
