#include "cli/speech_audio_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace vox::testutil {

std::filesystem::path TestDir() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "no_test";
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "voxface_cli" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::vector<int16_t> Buzz(double seconds, int rate) {
  const auto n = static_cast<std::size_t>(std::lround(seconds * rate));
  std::vector<int16_t> s(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / rate;
    double v = 0;
    for (int h = 1; h <= 6; ++h) v += 0.25 / h * std::sin(2 * M_PI * 150 * h * t) * (1 + 0.5 * std::sin(2 * M_PI * 4 * t));
    if (t < 0.5 || t > seconds - 0.5 || std::fmod(t, 3.0) > 2.7) v *= 0.01;
    s[i] = static_cast<int16_t>(std::lround(v * 12000));
  }
  return s;
}

}  // namespace vox::testutil
