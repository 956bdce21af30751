// Silence that is silent (issue 23 point 2): a steady hiss or hum with no speech in it is
// Rhubarb's X throughout, and the controls' lip opening stays shut, however the level compares
// with the utterance's own range (there is none). Digital silence is LipsyncCli.DigitalSilenceIsX.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/speech_audio_util.h"
#include "common/breath_util.h"
#include "common/shell_util.h"

namespace vox {
namespace {

namespace fs = std::filesystem;

// 2 s at 16 kHz: white noise (a hiss) or a 50 Hz hum, RMS `dbfs` below a full-scale sine's.
std::vector<int16_t> Steady(bool hum, double dbfs) {
  const double rms = 32767.0 / std::sqrt(2.0) * std::pow(10.0, dbfs / 20.0);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, rms);
  std::vector<int16_t> s(32000);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double v = hum ? rms * std::sqrt(2.0) * std::sin(2 * M_PI * 50 * static_cast<double>(i) / 16000) : noise(rng);
    s[i] = static_cast<int16_t>(std::lround(std::clamp(v, -32768.0, 32767.0)));
  }
  return s;
}

TEST(SilenceCli, ASteadyHissOrHumIsXAndShut) {
  const fs::path dir = testutil::TestDir();
  for (const bool hum : {false, true}) {
    const fs::path wav = testutil::WriteWav(dir / (hum ? "hum.wav" : "hiss.wav"), Steady(hum, -60));
    const auto [rc, cues] = testutil::Cli("-q lipsync " + wav.string());
    ASSERT_EQ(rc, 0) << cues;
    EXPECT_EQ(cues, "0.00\tX\n2.00\tX\n") << wav;
    const fs::path json = dir / (hum ? "hum.json" : "hiss.json");
    ASSERT_EQ(testutil::Cli("-q animate " + wav.string() + " -o " + json.string()).first, 0);
    const nlohmann::json j = nlohmann::json::parse(testutil::ReadFile(json));
    ASSERT_EQ(j["frames"].size(), 50u) << wav;
    for (const auto& frame : j["frames"]) {
      const nlohmann::json& c = frame["controls"];
      EXPECT_EQ(c["opening"].get<double>(), 0.0) << wav << " frame " << frame["frame"];
      EXPECT_EQ(c["voiced"].get<double>(), 0.0) << wav << " frame " << frame["frame"];
      EXPECT_EQ(c["mouth_shape"], "X") << wav << " frame " << frame["frame"];
      EXPECT_EQ(c["visemes"][0].get<double>(), 1.0) << "sil";
    }
    EXPECT_EQ(j["mouth_cues"].size(), 1u);
  }
}

// A breath between two phrases, as loud as they are (the energy alone would call it speech):
// X, shut and unvoiced, while the phrases keep their voice.
TEST(SilenceCli, ABreathBetweenPhrasesIsXAndShut) {
  const fs::path dir = testutil::TestDir();
  const std::vector<int16_t> phrase = testutil::Buzz(1.6);  // 0.5 s quiet, 0.6 s buzz, 0.5 s quiet
  std::vector<double> x;
  double buzz_power = 0;
  for (std::size_t i = 8000; i < 17600; ++i) buzz_power += static_cast<double>(phrase[i]) * phrase[i];
  const double buzz_rms = std::sqrt(buzz_power / 9600);
  const std::vector<double> breath = testutil::Aspiration(0.6, buzz_rms);  // 0.6 s
  for (int16_t v : phrase) x.push_back(v);                                  // 0.0-1.6 s
  x.insert(x.end(), breath.begin(), breath.end());                          // 1.6-2.2 s: the breath
  for (int16_t v : phrase) x.push_back(v);                                  // 2.2-3.8 s
  std::mt19937 rng(3);
  std::normal_distribution<double> room(0.0, 20.0);  // -64 dBFS of room noise throughout
  std::vector<int16_t> s(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) s[i] = static_cast<int16_t>(std::lround(std::clamp(x[i] + room(rng), -32768.0, 32767.0)));
  const fs::path wav = testutil::WriteWav(dir / "breath.wav", s);
  const fs::path json = dir / "breath.json";
  ASSERT_EQ(testutil::Cli("-q animate " + wav.string() + " -o " + json.string()).first, 0);
  const nlohmann::json j = nlohmann::json::parse(testutil::ReadFile(json));
  int voiced_in_phrases = 0;
  for (const auto& frame : j["frames"]) {
    const double t = frame["time"].get<double>();
    const nlohmann::json& c = frame["controls"];
    if (t >= 1.6 && t <= 2.2) {
      EXPECT_EQ(c["voiced"].get<double>(), 0.0) << "breath at " << t;
      EXPECT_EQ(c["opening"].get<double>(), 0.0) << "breath at " << t;
      EXPECT_EQ(c["mouth_shape"], "X") << "breath at " << t;
    }
    if ((t > 0.6 && t < 1.0) || (t > 2.8 && t < 3.2)) voiced_in_phrases += c["voiced"].get<double>() > 0.5;
  }
  EXPECT_EQ(voiced_in_phrases, 18) << "the phrases' middles are voiced";
  const auto [rc, cues] = testutil::Cli("-q lipsync " + wav.string());
  ASSERT_EQ(rc, 0) << cues;
  EXPECT_NE(cues.find("X\n"), std::string::npos);
}

// A level well above a quiet room's is not taken for silence: the rule is for steady quiet.
TEST(SilenceCli, ALoudSteadyToneIsNotSilence) {
  const fs::path dir = testutil::TestDir();
  std::vector<int16_t> s(32000);
  for (std::size_t i = 0; i < s.size(); ++i) {
    double v = 0;
    for (int h = 1; h <= 6; ++h) v += 0.25 / h * std::sin(2 * M_PI * 150 * h * static_cast<double>(i) / 16000);
    s[i] = static_cast<int16_t>(std::lround(v * 8000));
  }
  const fs::path wav = testutil::WriteWav(dir / "buzz.wav", s);
  const auto [rc, cues] = testutil::Cli("-q lipsync " + wav.string());
  ASSERT_EQ(rc, 0) << cues;
  EXPECT_NE(cues, "0.00\tX\n2.00\tX\n");
}

}  // namespace
}  // namespace vox
