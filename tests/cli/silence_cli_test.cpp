// Silence that is silent (issue 23 point 2): a steady hiss or hum with no speech in it is
// Rhubarb's X throughout, and the controls' lip opening stays shut, however the level compares
// with the utterance's own range (there is none). Digital silence is LipsyncCli.DigitalSilenceIsX.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/speech_audio_util.h"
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
