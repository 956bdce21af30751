// `voxface lipsync` as Rhubarb's callers use it: each -f format's layout, -o atomically or
// stdout, --extendedShapes, --machineReadable's JSON lines (success and failure), and a link to
// voxface named `rhubarb` taking Rhubarb's own arguments.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>
#include <sstream>
#include <tuple>

#include <nlohmann/json.hpp>

#include "cli/speech_audio_util.h"
#include "common/shell_util.h"

namespace vox {
namespace {

namespace fs = std::filesystem;

// 2.5 s of speech-like audio in the test's own folder (the folders differ under ctest -j).
fs::path SpeechWav() { return testutil::WriteWav(testutil::TestDir() / "speech.wav", testutil::Buzz(2.5)); }

std::pair<int, std::string> Lipsync(const std::string& args) {
  return testutil::Shell(std::string(VOX_CLI_PATH) + " lipsync " + args);
}

// The same, stderr alone (in a subshell: Shell() adds its own 2>&1 after the command).
std::pair<int, std::string> LipsyncStderr(const std::string& args) {
  return testutil::Shell(std::string("(") + VOX_CLI_PATH + " lipsync " + args + " >/dev/null)");
}

// Digital silence, and a hiss one LSB deep, are Rhubarb's X throughout (issue 23: they read as
// A and B once, an utterance with no loud part counting as all speech).
TEST(LipsyncCli, DigitalSilenceIsX) {
  std::vector<int16_t> zeros(32000, 0), lsb(32000);
  for (std::size_t i = 0; i < lsb.size(); ++i) lsb[i] = static_cast<int16_t>((i * 7919) % 3) - 1;
  const fs::path dir = testutil::TestDir();
  for (const fs::path& wav : {testutil::WriteWav(dir / "zeros.wav", zeros), testutil::WriteWav(dir / "lsb.wav", lsb)}) {
    // The cues alone: stdout (stderr has Rhubarb's "Generating lip sync data" lines).
    const auto [rc, out] = testutil::Shell(std::string("(") + VOX_CLI_PATH + " lipsync " + wav.string() + " 2>/dev/null)");
    ASSERT_EQ(rc, 0) << out;
    EXPECT_EQ(out, "0.00\tX\n2.00\tX\n") << wav;
  }
}

TEST(LipsyncCli, EveryFormatHasRhubarbsLayout) {
  const fs::path wav = SpeechWav();
  const fs::path dir = wav.parent_path();
  auto [rc, tsv] = testutil::Shell(std::string(VOX_CLI_PATH) + " lipsync -q " + wav.string() + " 2>/dev/null");
  ASSERT_EQ(rc, 0) << tsv;
  std::istringstream lines(tsv);
  std::string line, last;
  double previous = -1;
  while (std::getline(lines, line)) {
    double t;
    char shape;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf\t%c", &t, &shape), 2) << line;
    EXPECT_GT(t, previous);
    EXPECT_NE(std::string("ABCDEFGHX").find(shape), std::string::npos);
    previous = t;
    last = line;
  }
  EXPECT_EQ(last, "2.50\tX");
  // The other formats carry the TSV's cues: (start, end, shape) read back from each file.
  std::vector<std::tuple<std::string, std::string, std::string>> cues;
  {
    std::istringstream again(tsv);
    std::string start, shape, next_start, next_shape;
    again >> start >> shape;
    while (again >> next_start >> next_shape) {
      cues.emplace_back(start, next_start, shape);
      std::tie(start, shape) = std::pair(next_start, next_shape);
    }
  }
  ASSERT_GE(cues.size(), 3u) << tsv;
  ASSERT_EQ(Lipsync("-q -f json -o " + (dir / "o.json").string() + " " + wav.string()).first, 0);
  const nlohmann::json j = nlohmann::json::parse(testutil::ReadFile(dir / "o.json"));
  EXPECT_EQ(j["metadata"]["soundFile"], fs::absolute(wav).string());
  EXPECT_EQ(j["metadata"]["duration"], 2.5);
  ASSERT_EQ(j["mouthCues"].size(), cues.size());
  for (std::size_t i = 0; i < cues.size(); ++i) {
    const auto& [start, end, shape] = cues[i];
    EXPECT_EQ(j["mouthCues"][i]["start"], std::stod(start)) << i;
    EXPECT_EQ(j["mouthCues"][i]["end"], std::stod(end)) << i;
    EXPECT_EQ(j["mouthCues"][i]["value"], shape) << i;
  }
  // XML with the basic six shapes only: every cue's shape among A-F, the cues contiguous from 0
  // to the end, in Rhubarb's element layout.
  ASSERT_EQ(Lipsync("-q -f xml --extendedShapes '' -o " + (dir / "o.xml").string() + " " + wav.string()).first, 0);
  const std::string xml = testutil::ReadFile(dir / "o.xml");
  EXPECT_EQ(xml.rfind("<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<rhubarbResult>\n  <metadata>\n    <soundFile>" +
                      fs::absolute(wav).string() + "</soundFile>\n    <duration>2.50</duration>\n  </metadata>\n",
                      0),
            0u)
      << xml;
  const std::regex element("<mouthCue start=\"([0-9.]+)\" end=\"([0-9.]+)\">([A-Z])</mouthCue>");
  std::string expected_start = "0.00";
  int elements = 0;
  for (auto m = std::sregex_iterator(xml.begin(), xml.end(), element); m != std::sregex_iterator(); ++m, ++elements) {
    EXPECT_EQ((*m)[1], expected_start);
    EXPECT_NE(std::string("ABCDEF").find((*m)[3].str()), std::string::npos) << (*m)[0] << ": not among the basic six";
    expected_start = (*m)[2];
  }
  EXPECT_GE(elements, 2);
  EXPECT_EQ(expected_start, "2.50");
  // DAT at 30 fps with Preston Blair's names: a line per cue at frame 1 + int(30 * start) (a cue on
  // a frame already written left out), then the closing rest.
  ASSERT_EQ(Lipsync("-q -f dat --datFrameRate 30 --datUsePrestonBlair -o " + (dir / "o.dat").string() + " " +
                    wav.string()).first, 0);
  const std::map<std::string, std::string> blair = {{"A", "MBP"}, {"B", "etc"}, {"C", "E"}, {"D", "AI"}, {"E", "O"},
                                                    {"F", "U"},   {"G", "FV"},  {"H", "L"}, {"X", "rest"}};
  std::string dat = "MohoSwitch1\n";
  int written = 0;
  for (const auto& [start, end, shape] : cues) {
    const int frame = 1 + static_cast<int>(30 * std::stod(start));
    if (frame == written) continue;
    dat += std::to_string(frame) + " " + blair.at(shape) + "\n";
    written = frame;
  }
  const int end_frame = 1 + static_cast<int>(30 * 2.5);
  dat += std::to_string(end_frame == written ? end_frame + 1 : end_frame) + " rest\n";
  EXPECT_EQ(testutil::ReadFile(dir / "o.dat"), dat);
}

TEST(LipsyncCli, BadInputFailsInOneLineAndWritesNothing) {
  const fs::path wav = SpeechWav();
  const fs::path out = wav.parent_path() / "never.tsv";
  // A wrong option value is a command-line mistake: exit 2, as every voxface usage error.
  auto [rc, text] = Lipsync("-q --extendedShapes Q -o " + out.string() + " " + wav.string());
  EXPECT_EQ(rc, 2);
  EXPECT_NE(text.find("usage error: --extendedShapes: Q is not a valid Shape value."), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(out));
  std::tie(rc, text) = Lipsync("-q -o " + out.string() + " /no/such.wav");
  EXPECT_EQ(rc, 1);
  EXPECT_NE(text.find("/no/such.wav: no such file"), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(out));
}

TEST(LipsyncCli, MachineReadableLinesAreAllJson) {
  const fs::path wav = SpeechWav();
  for (const std::string& input : {wav.string(), std::string("/no/such.wav")}) {
    const fs::path err = wav.parent_path() / "events.txt";
    // In a subshell: Shell() adds its own 2>&1 after the command.
    const int rc = testutil::Shell(std::string("(") + VOX_CLI_PATH + " lipsync --machineReadable " + input +
                                   " >/dev/null 2>" + err.string() + ")").first;
    const std::string text = testutil::ReadFile(err);
    std::istringstream lines(text);
    std::string line;
    std::vector<std::string> types;
    while (std::getline(lines, line)) {
      const nlohmann::json j = nlohmann::json::parse(line);  // throws (and fails) on a non-JSON line
      types.push_back(j["type"]);
    }
    ASSERT_FALSE(types.empty());
    EXPECT_EQ(types.front(), "start");
    EXPECT_EQ(types.back(), input == wav.string() ? "success" : "failure");
    EXPECT_EQ(rc, input == wav.string() ? 0 : 1);
  }
}

// Every command-line mistake is one JSON failure event under --machineReadable (Rhubarb's
// status 1), and voxface's usage error naming the flag (status 2) without it.
TEST(LipsyncCli, UsageErrorsNameTheFlagOrAreJson) {
  const fs::path wav = SpeechWav();
  // The flags, voxface's usage error, and the JSON event's reason: the parser's mistakes are an
  // "Invalid command line", the values Rhubarb checks once its sinks are up are in its own words.
  const std::vector<std::array<std::string, 3>> cases{
      {"--extendedShapes Q", "--extendedShapes: Q is not a valid Shape value.", "Q is not a valid Shape value."},
      {"-f dat --datFrameRate 10", "--datFrameRate: Frame rate must be between 24 and 100 fps.",
       "Frame rate must be between 24 and 100 fps."},
      {"--threads 0", "--threads: Thread count must be 1 or higher.", "Thread count must be 1 or higher."},
      {"--datFrameRate fast", "--datFrameRate: 'fast' is not a number",
       "Invalid command line: --datFrameRate: 'fast' is not a number."},
      {"--frob", "The following argument was not expected: --frob",
       "Invalid command line: The following argument was not expected: --frob."},
      {"-f yaml", "--exportFormat: yaml is not a valid ExportFormat value",
       "Invalid command line: --exportFormat: yaml is not a valid ExportFormat value"},
      {"--logLevel Loud", "--logLevel: Loud is not a valid Level value",
       "Invalid command line: --logLevel: Loud is not a valid Level value"},
      {"-r sphinx", "--recognizer: sphinx is not a valid RecognizerType value",
       "Invalid command line: --recognizer: sphinx is not a valid RecognizerType value"},
      // voxface's own flags, checked by the parser itself (main's parse-error handler).
      {"--warp 2", "--warp: animate: warp 2 is outside [0.8, 1.25]",
       "Invalid command line: --warp: animate: warp 2 is outside [0.8, 1.25]"},
      {"--phonetic-weight 0.5 --no-phonetic", "--no-phonetic excludes --phonetic-weight",
       "Invalid command line: --no-phonetic excludes --phonetic-weight"},
  };
  for (const auto& [args, usage, reason] : cases) {
    auto [rc, text] = LipsyncStderr(args + " " + wav.string());
    EXPECT_EQ(rc, 2) << args;
    EXPECT_EQ(testutil::CountLines(text), 1) << text;
    EXPECT_NE(text.find("voxface: usage error: " + usage), std::string::npos) << text;
    std::tie(rc, text) = LipsyncStderr("--machineReadable " + args + " " + wav.string());
    EXPECT_EQ(rc, 1) << args;
    ASSERT_EQ(testutil::CountLines(text), 1) << text;
    const nlohmann::json event = nlohmann::json::parse(text);
    EXPECT_EQ(event["type"], "failure");
    EXPECT_EQ(event["reason"].get<std::string>().rfind(reason, 0), 0u) << text;
  }
}

// Rhubarb's progress events come as the work goes, not only at 0 and 1; --logFile keeps the
// same entries as the link's (rhubarb_link_test.cpp); --version answers as Rhubarb's.
TEST(LipsyncCli, ProgressEventsLogFileAndVersion) {
  const fs::path dir = testutil::TestDir();
  const fs::path wav = testutil::WriteWav(dir / "long.wav", testutil::Buzz(8));
  const fs::path events = dir / "events.txt", log = dir / "log.txt";
  ASSERT_EQ(testutil::Shell(std::string("(") + VOX_CLI_PATH + " lipsync --machineReadable --logFile " + log.string() +
                            " --logLevel Info " + wav.string() + " >/dev/null 2>" + events.string() + ")")
                .first,
            0);
  std::istringstream lines(testutil::ReadFile(events));
  std::vector<double> progress;
  for (std::string line; std::getline(lines, line);) {
    const nlohmann::json j = nlohmann::json::parse(line);
    if (j["type"] == "progress") progress.push_back(j["value"]);
  }
  ASSERT_GE(progress.size(), 5u);
  EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end()));
  EXPECT_EQ(progress.back(), 1.0);
  EXPECT_GE(std::count_if(progress.begin(), progress.end(), [](double v) { return v > 0 && v < 1; }), 3);
  const std::string text = testutil::ReadFile(log);
  EXPECT_NE(text.find("] 1 [Info] Application startup. Input file: " + wav.string() + "."), std::string::npos) << text;
  EXPECT_NE(text.find("] 1 [Info] Application terminating normally.\n"), std::string::npos) << text;
  const auto [rc, version] = Lipsync("--version");
  EXPECT_EQ(rc, 0);
  EXPECT_EQ(version.rfind("\nRhubarb Lip Sync version 1.14.0\nvoxface ", 0), 0u) << version;
}

TEST(LipsyncCli, ALinkNamedRhubarbTakesRhubarbsArguments) {
  const fs::path wav = SpeechWav();
  const fs::path link = wav.parent_path() / "rhubarb";
  fs::remove(link);
  fs::create_symlink(VOX_CLI_PATH, link);
  auto [rc, text] = testutil::Shell(link.string() + " -f tsv -q " + wav.string() + " 2>/dev/null");
  EXPECT_EQ(rc, 0);
  auto [rc2, direct] = testutil::Shell(std::string(VOX_CLI_PATH) + " lipsync -q " + wav.string() + " 2>/dev/null");
  EXPECT_EQ(rc2, 0);
  EXPECT_EQ(text, direct);
}

}  // namespace
}  // namespace vox
