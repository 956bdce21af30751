// Known answers for formants (synthetic vowels of known F1-F3 through a resonator cascade) and
// pitch (harmonic signals at 100, 150 and 220 Hz), plus silence and noise behaviour.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "features/feature_test_util.h"
#include "features/formants.h"
#include "features/frame_analysis.h"
#include "features/lpc.h"
#include "features/pitch.h"

namespace vox::features {
namespace {

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Vowel {
  const char* name;
  double f1, f2, f3;
};

class FormantVowels : public ::testing::TestWithParam<Vowel> {};

TEST_P(FormantVowels, WithinFivePercent) {
  const Vowel v = GetParam();
  const int rate = 16000;
  const auto x = testing::SynthVowel(110.0, {v.f1, v.f2, v.f3}, {60.0, 90.0, 120.0}, rate, 0.5);
  const FormantComputer formants(FormantOptions{}, rate);
  LpcOptions lpc_options;
  lpc_options.order = formants.lpc_order();
  const FrameLayout layout = FrameLayout::Make(FrameOptions{}, rate);
  const LpcComputer lpc(lpc_options, layout.window);
  auto lpc_scratch = lpc.MakeScratch();
  auto scratch = formants.MakeScratch();
  std::vector<double> a(lpc.order() + 1), out(6), f1, f2, f3;
  for (std::int64_t k = 5; k < layout.NumFrames(static_cast<std::int64_t>(x.size())); ++k) {
    lpc.Compute(&x[k * layout.hop], a.data(), &lpc_scratch);
    formants.Compute(a.data(), out.data(), &scratch);
    f1.push_back(out[0]);
    f2.push_back(out[2]);
    f3.push_back(out[4]);
  }
  EXPECT_NEAR(Median(f1), v.f1, 0.05 * v.f1) << v.name;
  EXPECT_NEAR(Median(f2), v.f2, 0.05 * v.f2) << v.name;
  EXPECT_NEAR(Median(f3), v.f3, 0.05 * v.f3) << v.name;
}

// Peterson & Barney (1952) male averages.
INSTANTIATE_TEST_SUITE_P(PetersonBarney, FormantVowels,
                         ::testing::Values(Vowel{"a", 730, 1090, 2440}, Vowel{"i", 270, 2290, 3010},
                                           Vowel{"u", 300, 870, 2240}, Vowel{"ae", 660, 1720, 2410}));

TEST(FormantComputer, SilenceGivesNeutralTube) {
  const FormantComputer formants(FormantOptions{}, 16000);
  auto scratch = formants.MakeScratch();
  std::vector<double> a(formants.lpc_order() + 1, 0.0), out(6);
  a[0] = 1.0;
  formants.Compute(a.data(), out.data(), &scratch);
  EXPECT_EQ(out[0], 500.0);
  EXPECT_EQ(out[2], 1500.0);
  EXPECT_EQ(out[4], 2500.0);
  EXPECT_EQ(out[1], 400.0);
}

class PitchTones : public ::testing::TestWithParam<double> {};

TEST_P(PitchTones, WithinTwoPercent) {
  const double f0 = GetParam();
  const int rate = 16000;
  const auto x = testing::HarmonicSignal(f0, rate, 0.5, 0.5);
  const PitchComputer pitch(PitchOptions{}, rate);
  auto scratch = pitch.MakeScratch();
  std::vector<double> estimates;
  for (int start = 0; start + pitch.window() <= static_cast<int>(x.size()); start += 160) {
    double hz = 0.0, voicing = 0.0;
    pitch.Compute(&x[start], &hz, &voicing, &scratch);
    EXPECT_GT(voicing, 0.9);
    estimates.push_back(hz);
  }
  for (double hz : estimates) EXPECT_NEAR(hz, f0, 0.02 * f0);
}

INSTANTIATE_TEST_SUITE_P(Harmonic, PitchTones, ::testing::Values(100.0, 150.0, 220.0));

TEST(PitchComputer, VowelPitchFollowsImpulseTrain) {
  const auto x = testing::SynthVowel(125.0, {730, 1090, 2440}, {60, 90, 120}, 16000, 0.3);
  const PitchComputer pitch(PitchOptions{}, 16000);
  auto scratch = pitch.MakeScratch();
  double hz = 0.0, voicing = 0.0;
  pitch.Compute(&x[1600], &hz, &voicing, &scratch);
  EXPECT_NEAR(hz, 125.0, 2.5);  // 16000/128 = 125 exactly
}

TEST(PitchComputer, SilenceAndNoiseAreUnvoiced) {
  const PitchComputer pitch(PitchOptions{}, 16000);
  auto scratch = pitch.MakeScratch();
  std::vector<float> x(pitch.window(), 0.0f);
  double hz = 1.0, voicing = 1.0;
  pitch.Compute(x.data(), &hz, &voicing, &scratch);
  EXPECT_EQ(hz, 0.0);
  EXPECT_EQ(voicing, 0.0);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 0.1);
  int voiced = 0;
  double mean_voicing = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    for (float& v : x) v = static_cast<float>(noise(rng));
    pitch.Compute(x.data(), &hz, &voicing, &scratch);
    voiced += hz > 0.0;
    mean_voicing += voicing / 50;
  }
  EXPECT_LE(voiced, 2);
  EXPECT_LT(mean_voicing, 0.3);
}

}  // namespace
}  // namespace vox::features
