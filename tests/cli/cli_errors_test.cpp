// The CLI's own failures (issue 14, point 5): a command-line mistake is one line and exit 2;
// an output path that cannot be written, or that is the input, fails before any work, naming
// the path, and leaves nothing behind (the input intact).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>

#include "common/shell_util.h"

namespace vox {
namespace {

namespace fs = std::filesystem;

// A small 16-bit WAV of a vowel-like buzz.
fs::path Wav(const std::string& name) {
  const fs::path path = testutil::ScratchDir("voxface_cli_errors") / name;
  const int rate = 16000, n = rate;
  std::ofstream f(path, std::ios::binary);
  auto u32 = [&](uint32_t v) { f.write(reinterpret_cast<const char*>(&v), 4); };
  auto u16 = [&](uint16_t v) { f.write(reinterpret_cast<const char*>(&v), 2); };
  f.write("RIFF", 4), u32(36 + 2 * n), f.write("WAVEfmt ", 8), u32(16), u16(1), u16(1), u32(rate), u32(2 * rate);
  u16(2), u16(16), f.write("data", 4), u32(2 * n);
  for (int i = 0; i < n; ++i) u16(static_cast<uint16_t>(static_cast<int16_t>(3000 * std::sin(i * 0.06))));
  return path;
}

TEST(CliErrors, UsageMistakesAreOneLineAndExitTwo) {
  const fs::path wav = Wav("usage.wav");
  for (const std::string& args : {std::string("animate ") + wav.string(),                  // missing -o
                                  std::string("animate --no-such-flag ") + wav.string() + " -o x.json",
                                  std::string("animate ") + wav.string() + " -o x.json --gain abc",
                                  std::string("train a.mpg -o m.vxf --states many"),
                                  std::string("frobnicate")}) {
    const auto [rc, out] = testutil::Cli(args);
    EXPECT_EQ(rc, 2) << args << ": " << out;
    EXPECT_EQ(testutil::CountLines(out), 1) << args << ": " << out;
    EXPECT_EQ(out.rfind("voxface: usage error: ", 0), 0u) << out;
  }
  EXPECT_EQ(testutil::Cli("--help").first, 0);
  EXPECT_EQ(testutil::Cli("--version").first, 0);
}

TEST(CliErrors, OutputIntoAMissingFolderFailsFirst) {
  const fs::path wav = Wav("folder.wav");
  const fs::path out = wav.parent_path() / "no-such-dir" / "m.json";
  const auto [rc, text] = testutil::Cli("-q animate " + wav.string() + " -o " + out.string());
  EXPECT_EQ(rc, 1);
  EXPECT_NE(text.find(out.string() + ": cannot write here"), std::string::npos) << text;
  EXPECT_EQ(testutil::CountLines(text), 1) << text;
  EXPECT_FALSE(fs::exists(out.parent_path()));
}

TEST(CliErrors, OutputOntoTheInputIsRefusedAndTheInputKept) {
  const fs::path wav = Wav("onto.wav");
  const auto size = fs::file_size(wav);
  // The same file under another name (a .json the exporter accepts, linked to the WAV).
  const fs::path alias = wav.parent_path() / "onto.json";
  fs::remove(alias);
  fs::create_hard_link(wav, alias);
  const auto [rc, text] = testutil::Cli("-q animate " + wav.string() + " -o " + alias.string());
  EXPECT_EQ(rc, 1);
  EXPECT_NE(text.find("would overwrite the input"), std::string::npos) << text;
  EXPECT_EQ(fs::file_size(wav), size);
  const auto [rc2, text2] = testutil::Cli("-q lipsync " + wav.string() + " -o " + wav.string());
  EXPECT_EQ(rc2, 1);
  EXPECT_EQ(fs::file_size(wav), size);
}

TEST(CliErrors, TrackChecksTheOverlayBeforeWritingTheTracks) {
  const fs::path dir = testutil::ScratchDir("voxface_cli_errors");
  const fs::path tracks = dir / "t.csv";
  fs::remove(tracks);
  for (const std::string& overlay : {(dir / "nodir" / "o.mp4").string(), (dir / "o.avi").string()}) {
    const auto [rc, text] =
        testutil::Cli("-q track /no/video/needed.mpg -o " + tracks.string() + " --overlay " + overlay);
    // A missing folder is the work's failure (1); a format no writer has, a usage error (2).
    EXPECT_EQ(rc, overlay.ends_with(".avi") ? 2 : 1) << text;
    EXPECT_NE(text.find(overlay), std::string::npos) << text;
    EXPECT_FALSE(fs::exists(tracks));
  }
}

}  // namespace
}  // namespace vox
