// End-to-end `voxface features`: CSV and JSON output, --rate analysis, --deltas, errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <sndfile.h>

namespace {

namespace fs = std::filesystem;

struct CliTest : ::testing::Test {
  fs::path dir;
  void SetUp() override {
    dir = fs::temp_directory_path() / ("vox_features_cli_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    // 1.0 s of a 150 Hz buzz at 16 kHz.
    SF_INFO info{};
    info.samplerate = 16000;
    info.channels = 1;
    info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
    SNDFILE* f = sf_open((dir / "buzz.wav").c_str(), SFM_WRITE, &info);
    std::vector<float> x(16000);
    for (int i = 0; i < 16000; ++i)
      for (int h = 1; h <= 10; ++h)
        x[i] += static_cast<float>(0.05 * std::sin(2 * std::numbers::pi * 150 * h * i / 16000.0));
    sf_writef_float(f, x.data(), 16000);
    sf_close(f);
  }
  void TearDown() override { fs::remove_all(dir); }

  int Cli(const std::string& args, std::string* stderr_text = nullptr) {
    const std::string err = (dir / "stderr.txt").string();
    const int rc = std::system((std::string(VOX_CLI_PATH) + " features " + args + " 2>" + err).c_str());
    if (stderr_text) {
      std::ifstream in(err);
      *stderr_text = std::string(std::istreambuf_iterator<char>(in), {});
    }
    return rc;
  }
  std::vector<std::string> Lines(const fs::path& p) {
    std::ifstream in(p);
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    return lines;
  }
};

TEST_F(CliTest, CsvHasHeaderAndOneRowPerVideoFrame) {
  const fs::path out = dir / "f.csv";
  ASSERT_EQ(Cli((dir / "buzz.wav").string() + " -o " + out.string()), 0);
  const auto lines = Lines(out);
  ASSERT_EQ(lines.size(), 1u + 25u);
  EXPECT_EQ(lines[0].rfind("frame,time,rasta_plp_0,", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find(",lpcc_12,energy"), std::string::npos) << lines[0];
  EXPECT_EQ(lines[1].rfind("0,0,", 0), 0u);
  EXPECT_EQ(lines[2].rfind("1,0.04,", 0), 0u);
}

TEST_F(CliTest, JsonAnalysisRateWithDeltasAndPitch) {
  const fs::path out = dir / "f.json";
  ASSERT_EQ(Cli((dir / "buzz.wav").string() + " --rate analysis --set pitch,energy --deltas -o " +
                out.string()),
            0);
  std::ifstream in(out);
  const auto j = nlohmann::json::parse(in);
  const std::vector<std::string> columns = {"frame", "time", "f0_hz", "voicing", "energy",
                                            "d_f0_hz", "d_voicing", "d_energy"};
  EXPECT_EQ(j["columns"].get<std::vector<std::string>>(), columns);
  EXPECT_EQ(j["frame_rate"], "analysis");
  ASSERT_EQ(j["rows"].size(), (16000u - 400u) / 160u + 1u);
  EXPECT_NEAR(j["rows"][50][2].get<double>(), 150.0, 3.0);
}

// A sound as steady as the buzz reads as noise to the suppression (its power never falls below
// itself): with --denoise its energy sits at the floor, 0.1 of the noise estimate (ln 10 lower), and the
// pitch group is untouched.
TEST_F(CliTest, DenoiseTakesASteadySoundToTheFloor) {
  auto rows = [&](const std::string& extra) {
    const fs::path out = dir / "d.json";
    EXPECT_EQ(Cli((dir / "buzz.wav").string() + " --rate analysis --set pitch,energy " + extra + " -o " +
                  out.string()),
              0);
    std::ifstream in(out);
    return nlohmann::json::parse(in)["rows"];
  };
  const auto plain = rows(""), denoised = rows("--denoise");
  ASSERT_EQ(plain.size(), denoised.size());
  for (std::size_t k = 10; k < plain.size(); ++k) {
    EXPECT_NEAR(plain[k][4].get<double>() - denoised[k][4].get<double>(), std::log(10.0), 0.01) << k;  // its frames vary by ~0.5 %
    EXPECT_EQ(plain[k][2], denoised[k][2]) << k;
  }
}

TEST_F(CliTest, NtscRateGivesRoundedFrameCount) {
  const fs::path out = dir / "f.csv";
  ASSERT_EQ(Cli((dir / "buzz.wav").string() + " --fps 30000/1001 --normalize -o " + out.string()), 0);
  EXPECT_EQ(Lines(out).size(), 1u + 30u);  // 1 s * 29.97 = 29.97 -> 30
}

TEST_F(CliTest, ErrorsAreOneLineNamingTheFile) {
  std::string err;
  const fs::path out = dir / "f.csv";
  EXPECT_NE(Cli((dir / "missing.wav").string() + " -o " + out.string(), &err), 0);
  EXPECT_NE(err.find("missing.wav"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_NE(Cli((dir / "buzz.wav").string() + " -o " + (dir / "f.txt").string(), &err), 0);
  EXPECT_NE(err.find("f.txt"), std::string::npos) << err;
  EXPECT_NE(Cli((dir / "buzz.wav").string() + " --set mfcc -o " + out.string(), &err), 0);
  EXPECT_NE(err.find("mfcc"), std::string::npos) << err;
}

}  // namespace
