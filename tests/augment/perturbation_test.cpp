// The training perturbations against known answers: a tone's pitch after speed=F, a tone's level
// through a band or a lower rate, the SNR of the added noise, a room's level and decay, a codec's
// alignment; and the recipe grammar with its errors.
#include "augment/perturbation.h"

#include <cmath>
#include <complex>
#include <vector>

#include <gtest/gtest.h>

#include "augment/fft_ops.h"
#include "core/error.h"

namespace vox::augment {
namespace {

constexpr int kRate = 16000;

std::vector<float> Tone(double hz, double seconds, double amplitude = 0.5) {
  std::vector<float> x(static_cast<std::size_t>(seconds * kRate));
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = static_cast<float>(amplitude * std::sin(2 * M_PI * hz * i / kRate));
  return x;
}

double Power(const std::vector<float>& x, std::size_t from = 0, std::size_t to = 0) {
  if (to == 0) to = x.size();
  double s = 0;
  for (std::size_t i = from; i < to; ++i) s += static_cast<double>(x[i]) * x[i];
  return s / static_cast<double>(to - from);
}

double Db(double ratio) { return 10 * std::log10(ratio); }

// Frequency of the largest DFT bin over [from, to), by a direct scan of candidate frequencies.
double PeakHz(const std::vector<float>& x, std::size_t from, std::size_t to, double lo, double hi) {
  double best = lo, best_mag = -1;
  for (double f = lo; f <= hi; f += 0.5) {
    std::complex<double> s = 0;
    for (std::size_t i = from; i < to; ++i) s += static_cast<double>(x[i]) * std::polar(1.0, -2 * M_PI * f * i / kRate);
    if (std::abs(s) > best_mag) best_mag = std::abs(s), best = f;
  }
  return best;
}

Copy One(const std::string& recipe) {
  const std::vector<Copy> copies = ParseRecipe(recipe);
  EXPECT_EQ(copies.size(), 1u);
  return copies.at(0);
}

TEST(Recipe, ParsesAndPrintsBack) {
  const std::vector<Copy> copies = ParseRecipe(" speed=0.9 , band=300-3400+noise=15,reverb=0.4,mp3=32,opus=16,rate=8000");
  ASSERT_EQ(copies.size(), 6u);
  ASSERT_EQ(copies[1].size(), 2u);
  EXPECT_EQ(copies[1][0].kind, Step::Kind::kBand);
  EXPECT_EQ(copies[1][0].a, 300);
  EXPECT_EQ(copies[1][0].b, 3400);
  EXPECT_EQ(copies[1][1].kind, Step::Kind::kNoise);
  EXPECT_EQ(RecipeText(copies), "speed=0.9,band=300-3400+noise=15,reverb=0.4,mp3=32,opus=16,rate=8000");
  EXPECT_EQ(RecipeText(ParseRecipe(RecipeText(copies))), RecipeText(copies));
  EXPECT_TRUE(ParseRecipe("none").empty());
  EXPECT_TRUE(ParseRecipe("").empty());
  EXPECT_EQ(RecipeText({}), "none");
}

std::string ErrorOf(const std::string& recipe) {
  try {
    ParseRecipe(recipe);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Recipe, NamesWhatIsWrong) {
  EXPECT_NE(ErrorOf("speed=2").find("0.8..1.25"), std::string::npos);
  EXPECT_NE(ErrorOf("pitch=3").find("unknown step 'pitch'"), std::string::npos);
  EXPECT_NE(ErrorOf("noise=ten").find("'ten' is not a number"), std::string::npos);
  EXPECT_NE(ErrorOf("band=3400-300").find("low edge"), std::string::npos);
  EXPECT_NE(ErrorOf("band=300").find("LO-HI"), std::string::npos);
  EXPECT_NE(ErrorOf("speed=0.9,,noise=10").find("empty copy"), std::string::npos);
  EXPECT_NE(ErrorOf("speed=0.9+").find("empty step"), std::string::npos);
  EXPECT_NE(ErrorOf("noise").find("name=value"), std::string::npos);
}

TEST(Perturbation, SpeedMovesThePitchAndKeepsTheTempo) {
  // A 200 Hz tone from 1.0 s to 2.0 s in 3 s of silence: after speed=1.1 it is a 220 Hz tone
  // still from 1.0 s to 2.0 s (the face's frames stay where they were).
  std::vector<float> x(3 * kRate, 0.0f);
  const std::vector<float> tone = Tone(200, 1.0);
  std::copy(tone.begin(), tone.end(), x.begin() + kRate);
  for (double f : {0.9, 1.1}) {
    const std::vector<float> y = ApplyCopy(One(fmt::format("speed={}", f)), x, kRate, 1);
    ASSERT_EQ(y.size(), x.size());
    EXPECT_NEAR(PeakHz(y, kRate + 2000, 2 * kRate - 2000, 150, 260), 200 * f, 1.0) << f;
    // Onset and offset: where the 10 ms energy first and last exceeds half the tone's.
    const double half = 0.5 * Power(tone);
    int first = -1, last = -1;
    for (int w = 0; w + 160 <= static_cast<int>(y.size()); w += 160)
      if (Power(y, w, w + 160) > half) {
        if (first < 0) first = w;
        last = w + 160;
      }
    EXPECT_NEAR(first / double(kRate), 1.0, 0.04) << f;
    EXPECT_NEAR(last / double(kRate), 2.0, 0.04) << f;
  }
}

TEST(Perturbation, BandAndRateRemoveWhatIsOutside) {
  const Copy band = One("band=300-3400"), narrow = One("rate=8000");
  // Steady state (the filters' first 50 ms left out).
  auto level = [](const Copy& c, double hz) {
    const std::vector<float> x = Tone(hz, 0.5);
    return Db(Power(ApplyCopy(c, x, kRate, 1), 800, x.size()) / Power(x, 800, x.size()));
  };
  EXPECT_LT(level(band, 60), -12);      // 2-pole: 12 dB/octave below 300 Hz
  EXPECT_NEAR(level(band, 1000), 0, 1.5);
  EXPECT_LT(level(band, 7000), -8);
  EXPECT_NEAR(level(narrow, 1000), 0, 0.5);
  EXPECT_LT(level(narrow, 6000), -40);  // above the 4 kHz Nyquist of 8 kHz
}

TEST(Perturbation, NoiseIsAtTheAskedSnrAndSeeded) {
  const std::vector<float> x = Tone(440, 2.0, 0.3);
  for (double snr : {20.0, 10.0, 0.0}) {
    const std::vector<float> y = ApplyCopy(One(fmt::format("noise={}", snr)), x, kRate, 7);
    std::vector<float> n(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) n[i] = y[i] - x[i];
    EXPECT_NEAR(Db(Power(x) / Power(n)), snr, 0.05) << snr;
  }
  const Copy c = One("noise=10");
  EXPECT_EQ(ApplyCopy(c, x, kRate, 7), ApplyCopy(c, x, kRate, 7));
  EXPECT_NE(ApplyCopy(c, x, kRate, 7), ApplyCopy(c, x, kRate, 8));
  // Digital silence has no level for an SNR: it stays silent.
  const std::vector<float> silence(kRate, 0.0f);
  EXPECT_EQ(ApplyCopy(c, silence, kRate, 7), silence);
}

TEST(Perturbation, ReverbKeepsTheLevelAndDecaysAtRt60) {
  const std::vector<float> x = Tone(300, 2.0, 0.3);
  const std::vector<float> y = ApplyCopy(One("reverb=0.5"), x, kRate, 3);
  ASSERT_EQ(y.size(), x.size());
  EXPECT_NEAR(Db(Power(y) / Power(x)), 0, 0.01);
  // An impulse shows the room: the tail's energy falls 30 dB in about half of RT60 (Schroeder's
  // backward integral, the T30 measurement).
  std::vector<float> impulse(kRate, 0.0f);
  impulse[0] = 1.0f;
  const std::vector<float> h = ApplyCopy(One("reverb=0.5"), impulse, kRate, 3);
  std::vector<double> edc(h.size() + 1, 0.0);
  for (std::size_t i = h.size(); i-- > 1;) edc[i] = edc[i + 1] + static_cast<double>(h[i]) * h[i];
  std::size_t k5 = 1, k35 = 1;
  while (k5 < h.size() && Db(edc[k5] / edc[1]) > -5) ++k5;
  while (k35 < h.size() && Db(edc[k35] / edc[1]) > -35) ++k35;
  const double rt60 = 2.0 * (k35 - k5) / kRate;
  EXPECT_NEAR(rt60, 0.5, 0.08);
}

TEST(Perturbation, CodecsComeBackAlignedAndClose) {
  // A voiced-speech-like signal: harmonics of 150 Hz under a 4 Hz syllable envelope.
  std::vector<float> x(2 * kRate);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double t = static_cast<double>(i) / kRate;
    double v = 0;
    for (int k = 1; k <= 12; ++k) v += std::sin(2 * M_PI * 150 * k * t) / k;
    x[i] = static_cast<float>(0.2 * v * (0.5 + 0.5 * std::sin(2 * M_PI * 4 * t)));
  }
  // The frame energies (10 ms) the features see: a codec at a low rate changes the waveform's
  // phase (Opus's SILK) but not the envelope, and not where it is in time.
  auto envelope = [](const std::vector<float>& s) {
    std::vector<double> e;
    for (std::size_t w = 0; w + 160 <= s.size(); w += 160) e.push_back(Power(s, w, w + 160));
    return e;
  };
  const std::vector<double> ex = envelope(x);
  for (const char* recipe : {"mp3=32", "opus=16"}) {
    const std::vector<float> y = ApplyCopy(One(recipe), x, kRate, 1);
    ASSERT_EQ(y.size(), x.size()) << recipe;
    const std::vector<double> ey = envelope(y);
    double mx = 0, my = 0;
    for (std::size_t i = 0; i < ex.size(); ++i) mx += ex[i] / ex.size(), my += ey[i] / ey.size();
    double xy = 0, xx = 0, yy = 0;
    for (std::size_t i = 0; i < ex.size(); ++i)
      xy += (ex[i] - mx) * (ey[i] - my), xx += (ex[i] - mx) * (ex[i] - mx), yy += (ey[i] - my) * (ey[i] - my);
    EXPECT_GT(xy / std::sqrt(xx * yy), 0.95) << recipe;
    // Shifted by 20 ms the envelopes agree less: the delay is gone, not just roughly.
    double xs = 0, ys = 0;
    for (std::size_t i = 0; i + 2 < ex.size(); ++i) xs += (ex[i] - mx) * (ey[i + 2] - my), ys += 1;
    EXPECT_GT(xy, xs) << recipe;
  }
}

TEST(FftOps, ConvolveAndLagMatchDirectAnswers) {
  const std::vector<float> x = {1, 2, 3, 4, 5}, h = {1, -1, 0.5f};
  const std::vector<float> y = Convolve(x, h);
  const std::vector<float> want = {1, 1, 1.5f, 2, 2.5f};  // truncated to x's length
  ASSERT_EQ(y.size(), want.size());
  for (std::size_t i = 0; i < y.size(); ++i) EXPECT_NEAR(y[i], want[i], 1e-5) << i;
  std::vector<float> a = Tone(313, 0.2), b(a.size() + 37, 0.0f);
  for (std::size_t i = 0; i < a.size(); ++i) b[i + 37] = a[i];
  for (std::size_t i = 0; i < a.size(); ++i) a[i] *= static_cast<float>(1.0 + 0.5 * std::sin(i * 0.001));
  EXPECT_EQ(BestLag(a, b, 100), 37u);
}

TEST(Perturbation, EveryStepKeepsTheLengthAndRange) {
  const std::vector<float> x = Tone(250, 1.0, 0.99);
  for (const char* recipe : {"speed=0.8", "speed=1.25", "band=20-8000", "rate=2000", "noise=-10", "reverb=3",
                             "mp3=8", "opus=6", "speed=1.1+band=300-3400+noise=5+reverb=0.3+mp3=24"}) {
    const std::vector<float> y = ApplyCopy(One(recipe), x, kRate, 5);
    ASSERT_EQ(y.size(), x.size()) << recipe;
    for (float v : y) ASSERT_TRUE(std::isfinite(v) && v >= -1.0f && v <= 1.0f) << recipe;
  }
  EXPECT_TRUE(ApplyCopy(One("speed=1.1"), {}, kRate, 1).empty());
}

}  // namespace
}  // namespace vox::augment
