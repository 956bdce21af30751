// Progress on stderr as a user sees it (docs/animate.md "Progress"): `voxface animate` of a minute
// of audio to .mp4 under a pseudo-terminal (script(1)) draws a bar for every stage that reaches
// 100 % and shows an ETA on the way; piped, it prints plain lines; with -q, nothing. The tests
// set VOXFACE_PROGRESS_AFTER=0 (and _EVERY=0 for the lines), so what they see depends on the
// work done, not on how fast this machine does it; the 2 s and 10 s themselves are checked on a
// fake clock (progress_display_check.cpp).
#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <sstream>

#include "cli/speech_audio_util.h"
#include "common/shell_util.h"

namespace vox {
namespace {

namespace fs = std::filesystem;

bool HaveScript() { return testutil::Shell("script --version").first == 0; }

// The text's lines, cut at '\r' too (each redraw of a bar is one).
std::vector<std::string> Redraws(const std::string& text) {
  std::vector<std::string> lines;
  std::string line;
  for (const char c : text) {
    if (c == '\r' || c == '\n') {
      if (!line.empty()) lines.push_back(line);
      line.clear();
    } else {
      line += c;
    }
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

TEST(ProgressCli, BarUnderAPseudoTerminal) {
  if (!HaveScript()) GTEST_SKIP() << "script(1) (util-linux) is not installed";
  const fs::path dir = testutil::TestDir();
  const fs::path wav = testutil::WriteWav(dir / "minute.wav", testutil::Buzz(60));
  const fs::path mp4 = dir / "minute.mp4";
  const auto [rc, screen] = testutil::Shell("VOXFACE_PROGRESS_AFTER=0 script -qec \"" + std::string(VOX_CLI_PATH) +
                                            " animate " + wav.string() + " -o " + mp4.string() + "\" /dev/null");
  ASSERT_EQ(rc, 0) << screen;
  ASSERT_TRUE(fs::exists(mp4));
  std::set<std::string> finished;
  bool eta = false;
  const std::regex bar(R"(^(.{18}) +(\d+)% \[[#-]+\] +(\d+)/(\d+) frames  (.*)$)");
  for (std::string line : Redraws(screen)) {
    if (line.size() >= 3 && line.compare(line.size() - 3, 3, "\x1b[K") == 0) line.resize(line.size() - 3);
    std::smatch m;
    if (!std::regex_match(line, m, bar)) continue;
    const std::string stage = std::regex_replace(m[1].str(), std::regex(" +$"), "");
    if (m[2] == "100") {
      EXPECT_EQ(m[3], m[4]) << line;
      EXPECT_TRUE(std::regex_search(m[5].str(), std::regex(R"(^done in \d+:\d\d  )"))) << line;
      finished.insert(stage);
    } else {
      // On the way: the time so far and what remains at the rate so far (once there is a rate).
      EXPECT_TRUE(std::regex_search(m[5].str(), std::regex(R"(^\d+:\d\d ETA (\d+:\d\d|--:--)  (\d|--))"))) << line;
      eta = eta || (stage == "writing minute.mp4" && std::regex_search(m[5].str(), std::regex(R"(ETA \d+:\d\d  \d)")));
    }
  }
  // A minute at the default model's 25 fps is 1500 frames through every stage.
  EXPECT_EQ(finished, (std::set<std::string>{"analysing", "recognising phones", "synthesising", "writing minute.mp4"}))
      << screen.substr(0, 2000);
  EXPECT_NE(screen.find("1500/1500 frames"), std::string::npos);
  EXPECT_TRUE(eta) << "an ETA while the video is written";
}

TEST(ProgressCli, QuietShowsNothing) {
  if (!HaveScript()) GTEST_SKIP() << "script(1) (util-linux) is not installed";
  const fs::path dir = testutil::TestDir();
  const fs::path wav = testutil::WriteWav(dir / "ten.wav", testutil::Buzz(10));
  for (const std::string& command : {"-q animate " + wav.string() + " -o " + (dir / "a.mp4").string(),
                                     "-q lipsync " + wav.string() + " -o " + (dir / "b.tsv").string(),
                                     "lipsync -q " + wav.string() + " -o " + (dir / "c.tsv").string()}) {
    const auto [rc, screen] =
        testutil::Shell("VOXFACE_PROGRESS_AFTER=0 script -qec \"" + std::string(VOX_CLI_PATH) + " " + command + "\" /dev/null");
    EXPECT_EQ(rc, 0) << command << "\n" << screen;
    EXPECT_EQ(screen, "") << command;
  }
}

// `voxface animate INPUT -o OUTPUT` with stderr piped and every progress line the rules allow
// (AFTER=0, EVERY=0): what it printed there, into *text. The call must succeed (a fatal failure
// otherwise: callers wrap it in ASSERT_NO_FATAL_FAILURE).
void PipedProgress(const fs::path& input, const fs::path& output, std::string* text) {
  const fs::path err = output.parent_path() / "stderr.txt";
  ASSERT_EQ(testutil::Shell("(VOXFACE_PROGRESS_AFTER=0 VOXFACE_PROGRESS_EVERY=0 " + std::string(VOX_CLI_PATH) +
                            " animate " + input.string() + " -o " + output.string() + " 2>" + err.string() + ")")
                .first,
            0);
  *text = testutil::ReadFile(err);
}

TEST(ProgressCli, PipedPrintsPlainLines) {
  const fs::path dir = testutil::TestDir();
  const fs::path wav = testutil::WriteWav(dir / "twenty.wav", testutil::Buzz(20));
  const fs::path err = dir / "stderr.txt";
  // Every whole percent (EVERY=0): the most lines the rules allow, all plain.
  std::string text;
  ASSERT_NO_FATAL_FAILURE(PipedProgress(wav, dir / "a.mp4", &text));
  EXPECT_EQ(text.find('\r'), std::string::npos);
  EXPECT_EQ(text.find('\x1b'), std::string::npos);
  const std::regex line(R"(voxface: (analysing|recognising phones|synthesising|writing a\.mp4): (\d+)/500 frames \((\d+)%\)(, \d+:\d\d elapsed, \S+ frames/s, ETA (\d+:\d\d|--:--)| in \d+:\d\d, \S+ frames/s))");
  std::istringstream in(text);
  int count = 0;
  std::string last_writing;
  for (std::string l; std::getline(in, l); ++count) {
    std::smatch m;
    ASSERT_TRUE(std::regex_match(l, m, line)) << l;
    if (m[1] == "writing a.mp4") last_writing = l;
  }
  EXPECT_LE(count, 4 * 102) << "one line a whole percent per stage at most";
  EXPECT_EQ(last_writing.rfind("voxface: writing a.mp4: 500/500 frames (100%) in ", 0), 0u) << text;
  // With the defaults a log stays short: a line every 10 s at most, and each stage's end.
  ASSERT_EQ(testutil::Shell("(" + std::string(VOX_CLI_PATH) + " animate " + wav.string() + " -o " +
                            (dir / "b.mp4").string() + " 2>" + err.string() + ")")
                .first,
            0);
  EXPECT_LE(testutil::CountLines(testutil::ReadFile(err)), 12) << testutil::ReadFile(err);
}

// Audio in a container (decoded by FFmpeg, not libsndfile) has a length too, from the container's
// header: the analysis counts against the whole, so its lines have a total and an ETA (before,
// FFmpeg's sources said "length unknown", and a film's soundtrack showed a bare count).
TEST(ProgressCli, AContainersAudioHasATotalAndAnEta) {
  if (!testutil::HaveFfmpeg()) GTEST_SKIP() << "ffmpeg not installed";
  const fs::path dir = testutil::TestDir();
  const fs::path wav = testutil::WriteWav(dir / "twenty.wav", testutil::Buzz(20));
  const fs::path mka = dir / "twenty.mka";
  ASSERT_EQ(testutil::Shell("ffmpeg -loglevel error -y -i " + wav.string() + " -c:a flac " + mka.string()).first, 0);
  std::string text;
  ASSERT_NO_FATAL_FAILURE(PipedProgress(mka, dir / "a.json", &text));
  std::istringstream in(text);
  int analysing = 0, with_eta = 0;
  for (std::string l; std::getline(in, l);) {
    if (l.rfind("voxface: analysing: ", 0) != 0) continue;
    ++analysing;
    EXPECT_NE(l.find("/500 frames ("), std::string::npos) << l;
    // Digits once the stage has run 0.5 s (kMeasured), dashes before: either says a total is known.
    with_eta += std::regex_search(l, std::regex(R"(, ETA (\d+:\d\d|--:--)$)"));
  }
  EXPECT_GT(analysing, 2) << text;
  EXPECT_GT(with_eta, 0) << text;
}

}  // namespace
}  // namespace vox
