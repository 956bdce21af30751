#include "synth/vocal_hmm.h"

#include <gtest/gtest.h>

#include <random>

#include "core/error.h"
#include "hmm/forward_backward.h"
#include "hmm/viterbi.h"

namespace vox::synth {
namespace {

// Three sticky facial states over [position, velocity] in one PCA dimension, plus a fourth state
// nothing ever enters (initial 0, no transitions into it).
hmm::GaussianHmm FacialHmm() {
  hmm::GaussianHmm m;
  m.initial = Eigen::Vector4d(0.5, 0.25, 0.25, 0.0);
  m.transition.resize(4, 4);
  m.transition << 0.90, 0.05, 0.05, 0.0,
                  0.05, 0.90, 0.05, 0.0,
                  0.05, 0.05, 0.90, 0.0,
                  0.30, 0.30, 0.30, 0.1;
  const double pos[4] = {0.0, 3.0, -3.0, 20.0};
  for (double p : pos)
    m.outputs.push_back({Eigen::Vector2d(p, 0.0), Eigen::Vector2d(0.2, 0.3).asDiagonal()});
  return m;
}

// Audio features a known function of the true state: a state-specific 3-vector plus noise, and a
// fourth column that is constant (a feature that never varies must not break the fit).
Eigen::MatrixXd AudioFor(const std::vector<int>& states, std::mt19937_64& rng) {
  const double means[4][3] = {{0, 0, 0}, {2, -1, 1}, {-2, 1, 2}, {9, 9, 9}};
  std::normal_distribution<double> noise(0, 0.4);
  Eigen::MatrixXd a(static_cast<Eigen::Index>(states.size()), 4);
  for (std::size_t t = 0; t < states.size(); ++t) {
    for (int d = 0; d < 3; ++d) a(static_cast<Eigen::Index>(t), d) = means[states[t]][d] + noise(rng);
    a(static_cast<Eigen::Index>(t), 3) = 7.5;
  }
  return a;
}

struct Data {
  std::vector<Eigen::MatrixXd> face, audio;
  std::vector<std::vector<int>> facial_paths;
};

Data MakeData(const hmm::GaussianHmm& facial, int clips, int frames, unsigned long long seed) {
  Data d;
  std::mt19937_64 rng(seed);
  for (int c = 0; c < clips; ++c) {
    const hmm::HmmSample s = hmm::SampleHmm(facial, frames, seed + 100 + static_cast<unsigned>(c));
    d.face.push_back(s.observations);
    d.audio.push_back(AudioFor(s.states, rng));
    d.facial_paths.push_back(
        hmm::Viterbi(facial.initial, facial.transition,
                     hmm::EmissionLogLikelihoods(facial, {s.observations})[0]).states);
  }
  return d;
}

double Agreement(const std::vector<int>& a, const std::vector<int>& b) {
  int same = 0;
  for (std::size_t t = 0; t < a.size(); ++t) same += a[t] == b[t];
  return static_cast<double>(same) / static_cast<double>(a.size());
}

void ExpectRecoversFacialPaths(RemapMode mode) {
  const hmm::GaussianHmm facial = FacialHmm();
  const Data train = MakeData(facial, 3, 300, 5);
  VocalRemapOptions options;
  options.mode = mode;
  const VocalRemapResult r = RemapVocalHmm(facial, train.face, train.audio, options);
  EXPECT_EQ(r.vocal.initial, facial.initial);
  EXPECT_EQ(r.vocal.transition, facial.transition);
  ASSERT_EQ(r.vocal.Dims(), 4);
  // State 1's audio mean is its generating mean.
  EXPECT_NEAR(r.vocal.outputs[1].mean(0), 2.0, 0.1);
  EXPECT_NEAR(r.vocal.outputs[1].mean(1), -1.0, 0.1);
  EXPECT_NEAR(r.vocal.outputs[1].covariance(0, 0), 0.16, 0.05);
  // The never-visited state gets the global audio Gaussian.
  EXPECT_EQ(r.global_states, std::vector<int>{3});
  EXPECT_LT(r.occupancy(3), 1e-6);
  // Decoding new audio with the vocal HMM recovers the facial Viterbi path.
  const Data test = MakeData(facial, 2, 400, 77);
  for (std::size_t c = 0; c < test.audio.size(); ++c) {
    const std::vector<int> audio_path =
        hmm::Viterbi(r.vocal.initial, r.vocal.transition,
                     hmm::EmissionLogLikelihoods(r.vocal, {test.audio[c]})[0]).states;
    EXPECT_GT(Agreement(audio_path, test.facial_paths[c]), 0.97) << "clip " << c;
  }
}

TEST(VocalHmm, HardRemapRecoversTheFacialPathFromAudio) { ExpectRecoversFacialPaths(RemapMode::kHard); }

TEST(VocalHmm, SoftRemapRecoversTheFacialPathFromAudio) { ExpectRecoversFacialPaths(RemapMode::kSoft); }

TEST(VocalHmm, ConstantFeatureIsFlooredRelativeToItsScale) {
  const hmm::GaussianHmm facial = FacialHmm();
  const Data train = MakeData(facial, 1, 300, 9);
  // A constant column keeps scale 1 (its standard deviation is 0), so its variance in every
  // state is exactly the floor, and it is uncorrelated with the other features.
  VocalRemapOptions options;
  options.variance_floor = 2e-3;
  const VocalRemapResult r = RemapVocalHmm(facial, train.face, train.audio, options);
  for (const hmm::Gaussian& g : r.vocal.outputs) {
    EXPECT_DOUBLE_EQ(g.mean(3), 7.5);
    EXPECT_NEAR(g.covariance(3, 3), 2e-3, 1e-12);
    for (Eigen::Index k = 0; k < g.covariance.rows(); ++k)
      if (k != 3) {
        EXPECT_NEAR(g.covariance(3, k), 0.0, 1e-12) << k;
      }
  }
}

TEST(VocalHmm, MismatchedClipsAreNamed) {
  const hmm::GaussianHmm facial = FacialHmm();
  Data d = MakeData(facial, 2, 50, 3);
  d.audio[1].conservativeResize(49, Eigen::NoChange);
  try {
    RemapVocalHmm(facial, d.face, d.audio, {}, {"take1", "take2"});
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "take2: 50 video frames but 49 audio feature frames");
  }
  d = MakeData(facial, 2, 50, 3);
  d.audio.pop_back();
  EXPECT_THROW(RemapVocalHmm(facial, d.face, d.audio, {}), Error);
  d = MakeData(facial, 1, 50, 3);
  d.audio[0](4, 1) = std::nan("");
  try {
    RemapVocalHmm(facial, d.face, d.audio, {});
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "clip 0: audio features hold NaN or Inf");
  }
  EXPECT_EQ(ParseRemapMode("soft"), RemapMode::kSoft);
  EXPECT_THROW(ParseRemapMode("medium"), Error);
}

}  // namespace
}  // namespace vox::synth
