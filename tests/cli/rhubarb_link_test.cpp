// Goldens of the `rhubarb` link: each integration's exact command line, as its source builds it
// (read in the stored public code), run through a link named `rhubarb` to the voxface binary, and
// the output and stderr lines checked the way that integration reads them:
//   Blender, scaredyfish/blender-rhubarb-lipsync op_blender_rhubarb.py: JSON stdout, every
//     stderr line json.loads'ed, "progress" and "failure" read;
//   Blender, Premik/blender_rhubarb_lipsync_ng rhubarb_command.py: the same, its --version read
//     with the regex `version\s+(\d+\.\d+\.\d+)`, a non-zero exit an error;
//   After Effects, rhubarb-lip-sync extras/after-effects "Rhubarb Lip Sync.jsx": --logFile at
//     --logLevel fatal, an empty log meaning success, `\[Fatal\] (.*)` the error;
//   Spine, rhubarb-lip-sync extras/esoteric-software-spine rhubarb-task.kt: stderr parsed as JSON
//     objects with a "type" until "success", the cues read from stdout's file;
//   Godot, AniMesuro/rhubarb-lipsync-tp-integration-godot and a Godot 4 tool: -o FILE.tsv,
//     options after the input, the TSV split on tabs;
//   a Python wrapper (WLED lip-sync): each flag and its value in one argument ("-r pocketSphinx");
//   Moho / OpenToonz (Rhubarb's README): -f dat --datFrameRate 24 --datUsePrestonBlair.
#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/speech_audio_util.h"
#include "common/shell_util.h"

namespace vox {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct LinkRun {
  int rc = 0;
  std::string out, err;
};

// A folder with the link, 2.5 s of speech-like audio and a dialog file.
fs::path LinkDir() {
  const fs::path dir = testutil::TestDir();
  fs::create_symlink(VOX_CLI_PATH, dir / "rhubarb");
  testutil::WriteWav(dir / "speech.wav", testutil::Buzz(2.5));
  std::ofstream(dir / "dialog.txt") << "hello there\n";
  return dir;
}

// `./rhubarb ARGS` (shell words) in `dir`, stdout and stderr kept apart.
LinkRun Rhubarb(const fs::path& dir, const std::string& args) {
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  // In a subshell: Shell() adds its own 2>&1 after the command.
  const int rc = testutil::Shell("(cd '" + dir.string() + "' && ./rhubarb " + args + " >'" + out.string() + "' 2>'" +
                                 err.string() + "')")
                     .first;
  return {rc, testutil::ReadFile(out), testutil::ReadFile(err)};
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// Every stderr line as the plugins read it: one JSON object with a "type" and a "log" whose level
// is one of Rhubarb's (json.loads, klaxon's parse; a line that is not JSON fails the test).
std::vector<json> Events(const std::string& err) {
  std::vector<json> events;
  for (const std::string& line : Lines(err)) {
    const json j = json::parse(line);
    EXPECT_TRUE(j.is_object() && j["type"].is_string()) << line;
    EXPECT_TRUE(std::set<std::string>({"Trace", "Debug", "Info", "Warn", "Error", "Fatal"}).count(j["log"]["level"]))
        << line;
    events.push_back(j);
  }
  return events;
}

// The cues as the JSON plugins read them: contiguous from 0 to the audio's end, each a shape.
void ExpectCues(const json& result, double duration, const std::string& shapes = "ABCDEFGHX") {
  const json& cues = result.at("mouthCues");
  ASSERT_FALSE(cues.empty());
  double at = 0;
  for (const json& c : cues) {
    EXPECT_DOUBLE_EQ(c.at("start").get<double>(), at);
    EXPECT_GT(c.at("end").get<double>(), c.at("start").get<double>());
    EXPECT_NE(shapes.find(c.at("value").get<std::string>()), std::string::npos) << c;
    at = c.at("end").get<double>();
  }
  EXPECT_DOUBLE_EQ(at, duration);
}

// Progress in real steps: from 0 to 1, never back, with stops between.
void ExpectProgressSteps(const std::vector<json>& events) {
  std::vector<double> values;
  for (const json& e : events)
    if (e["type"] == "progress") {
      values.push_back(e["value"]);
      EXPECT_TRUE(std::regex_match(e["log"]["message"].get<std::string>(), std::regex("Progress: \\d+%"))) << e;
    }
  ASSERT_GE(values.size(), 4u);
  EXPECT_EQ(values.front(), 0.0);
  EXPECT_EQ(values.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(values.begin(), values.end()));
  EXPECT_GE(std::count_if(values.begin(), values.end(), [](double v) { return v > 0 && v < 1; }), 2);
}

TEST(RhubarbLink, VersionAsThePluginsReadIt) {
  const fs::path dir = LinkDir();
  const LinkRun r = Rhubarb(dir, "--version");
  EXPECT_EQ(r.rc, 0);
  EXPECT_EQ(r.err, "");
  const std::vector<std::string> lines = Lines(r.out);
  const auto first = std::find_if(lines.begin(), lines.end(), [](const std::string& l) { return !l.empty(); });
  ASSERT_NE(first, lines.end());
  EXPECT_EQ(*first, "Rhubarb Lip Sync version 1.14.0");  // Rhubarb's own line, first
  std::smatch m;  // the Blender NG add-on's parse_version_info
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex(R"(version\s+(\d+\.\d+\.\d+))")));
  EXPECT_EQ(m[1], "1.14.0");
  EXPECT_NE(r.out.find("voxface"), std::string::npos) << "names what answers";
}

TEST(RhubarbLink, BlenderAddOn) {
  const fs::path dir = LinkDir();
  const LinkRun r = Rhubarb(dir, "-f json --machineReadable --extendedShapes GHX -r pocketSphinx speech.wav "
                                 "--dialogFile dialog.txt");
  ASSERT_EQ(r.rc, 0) << r.err;
  ExpectCues(json::parse(r.out), 2.5);
  const std::vector<json> events = Events(r.err);
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.front()["type"], "start");
  EXPECT_EQ(events.front()["file"], "speech.wav");
  EXPECT_EQ(events.back()["type"], "success");
  ExpectProgressSteps(events);
}

TEST(RhubarbLink, BlenderNgAddOn) {
  const fs::path dir = LinkDir();
  const LinkRun r = Rhubarb(dir, "-f json --machineReadable --extendedShapes GHX -r phonetic --dialogFile dialog.txt "
                                 "speech.wav");
  ASSERT_EQ(r.rc, 0) << r.err;  // a non-zero exit is its RuntimeError
  ExpectCues(json::parse(r.out), 2.5);
  for (const json& e : Events(r.err)) EXPECT_NE(e["type"], "failure") << e;
}

TEST(RhubarbLink, AfterEffectsScript) {
  const fs::path dir = LinkDir();
  std::ofstream(dir / "empty.txt").flush();  // the script writes the dialog field, empty or not
  const std::string args = "--dialogFile empty.txt --recognizer pocketSphinx --extendedShapes GHX --exportFormat json "
                           "--logFile log.txt --logLevel fatal --output out.json ";
  LinkRun r = Rhubarb(dir, args + "speech.wav");
  ASSERT_EQ(r.rc, 0) << r.err;
  ASSERT_TRUE(fs::exists(dir / "log.txt"));
  EXPECT_EQ(testutil::ReadFile(dir / "log.txt"), "") << "an empty log is the script's success";
  ExpectCues(json::parse(testutil::ReadFile(dir / "out.json")), 2.5);
  fs::remove(dir / "out.json");
  r = Rhubarb(dir, args + "missing.wav");
  EXPECT_EQ(r.rc, 1);
  std::smatch m;  // the script's message: what follows [Fatal]
  const std::string log = testutil::ReadFile(dir / "log.txt");
  ASSERT_TRUE(std::regex_search(log, m, std::regex(R"(\[Fatal\] ([\s\S]*))"))) << log;
  EXPECT_NE(m[1].str().find("missing.wav"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(dir / "out.json"));
}

TEST(RhubarbLink, SpineIntegration) {
  const fs::path dir = LinkDir();
  for (const std::string shapes : {"GHX", "'\"\"'"}) {
    const LinkRun r = Rhubarb(dir, "--machineReadable --recognizer pocketSphinx --exportFormat json --extendedShapes " +
                                       shapes + " --dialogFile dialog.txt speech.wav");
    ASSERT_EQ(r.rc, 0) << r.err;
    // It reads events until "success", then the result; a "failure" would be its error.
    const std::vector<json> events = Events(r.err);
    ASSERT_FALSE(events.empty());
    EXPECT_EQ(events.back()["type"], "success");
    for (const json& e : events) EXPECT_NE(e["type"], "failure");
    // No extended shapes: the plugin passes the two characters "" (Windows' empty argument).
    ExpectCues(json::parse(r.out), 2.5, shapes == "GHX" ? "ABCDEFGHX" : "ABCDEF");
  }
}

// The TSV's rows as the Godot importers split them: time TAB shape.
std::vector<std::pair<double, std::string>> TsvRows(const std::string& tsv) {
  std::vector<std::pair<double, std::string>> rows;
  for (const std::string& line : Lines(tsv)) {
    const std::size_t tab = line.find('\t');
    EXPECT_NE(tab, std::string::npos) << line;
    if (tab != std::string::npos) rows.emplace_back(std::stod(line.substr(0, tab)), line.substr(tab + 1));
  }
  return rows;
}

TEST(RhubarbLink, GodotImporters) {
  const fs::path dir = LinkDir();
  LinkRun r = Rhubarb(dir, "-o a.tsv speech.wav -r pocketSphinx -f tsv --extendedShapes GHX");  // AniMesuro's TPI
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.out, "");
  const auto rows = TsvRows(testutil::ReadFile(dir / "a.tsv"));
  ASSERT_GE(rows.size(), 2u);
  for (std::size_t i = 1; i < rows.size(); ++i) EXPECT_GT(rows[i].first, rows[i - 1].first);
  EXPECT_EQ(rows.back(), std::make_pair(2.5, std::string("X")));
  r = Rhubarb(dir, "speech.wav --output b.tsv --recognizer pocketSphinx --extendedShapes GHX --exportFormat tsv");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(testutil::ReadFile(dir / "b.tsv"), testutil::ReadFile(dir / "a.tsv"));
}

TEST(RhubarbLink, FlagAndValueInOneArgument) {
  const fs::path dir = LinkDir();
  const LinkRun r = Rhubarb(dir, "speech.wav --machineReadable '-r pocketSphinx' '-f json' '-d dialog.txt' "
                                 "'--consoleLevel Info' '-o out.json'");
  ASSERT_EQ(r.rc, 0) << r.err;
  ExpectCues(json::parse(testutil::ReadFile(dir / "out.json")), 2.5);
  bool info = false;  // --consoleLevel Info lets the Info entries through as "log" events
  for (const json& e : Events(r.err)) info = info || (e["type"] == "log" && e["log"]["message"] == "Starting animation.");
  EXPECT_TRUE(info) << r.err;
}

TEST(RhubarbLink, MohoDat) {
  const fs::path dir = LinkDir();
  const LinkRun r = Rhubarb(dir, "-f dat --datFrameRate 24 --datUsePrestonBlair -o lip.dat speech.wav");
  ASSERT_EQ(r.rc, 0) << r.err;
  const std::vector<std::string> lines = Lines(testutil::ReadFile(dir / "lip.dat"));
  ASSERT_GE(lines.size(), 3u);
  EXPECT_EQ(lines[0], "MohoSwitch1");
  const std::set<std::string> names{"MBP", "etc", "E", "AI", "O", "U", "FV", "L", "rest"};
  int previous = 0;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    int frame = 0;
    char name[16] = {};
    ASSERT_EQ(std::sscanf(lines[i].c_str(), "%d %15s", &frame, name), 2) << lines[i];
    EXPECT_GT(frame, previous);
    EXPECT_TRUE(names.count(name)) << lines[i];
    previous = frame;
  }
}

TEST(RhubarbLink, UsageErrorsAreOneLineOrOneJsonEvent) {
  const fs::path dir = LinkDir();
  const std::vector<std::pair<std::string, std::string>> cases{
      {"--extendedShapes Q speech.wav", "Q is not a valid Shape value."},
      {"-f dat --datFrameRate 10 speech.wav", "Frame rate must be between 24 and 100 fps."},
      {"--frob speech.wav", "--frob is not a Rhubarb Lip Sync option"},
      {"-f yaml speech.wav", "yaml is not a valid ExportFormat value"},
      {"--consoleLevel Loud speech.wav", "Loud is not a valid Level value"},
      {"--threads 0 speech.wav", "Thread count must be 1 or higher."},
      {"--threads x speech.wav", "--threads: 'x' is not a number"},
      {"speech.wav --output", "--output needs a value"},
      {"speech.wav other.wav", "one input file only"},
      {"-q -q speech.wav", "--quiet is given more than once"},
      {"", "the input file is missing"},
  };
  for (const auto& [args, problem] : cases) {
    LinkRun r = Rhubarb(dir, "--machineReadable " + args);
    EXPECT_EQ(r.rc, 1) << args;  // Rhubarb's status for every failure
    EXPECT_EQ(r.out, "") << args;
    const std::vector<json> events = Events(r.err);
    ASSERT_FALSE(events.empty()) << args;
    EXPECT_EQ(events.back()["type"], "failure") << args;
    EXPECT_NE(events.back()["reason"].get<std::string>().find(problem), std::string::npos) << r.err;
    r = Rhubarb(dir, args);
    EXPECT_EQ(r.rc, 1) << args;
    EXPECT_EQ(Lines(r.err).size(), 1u) << r.err;
    EXPECT_NE(r.err.find(problem), std::string::npos) << r.err;
  }
}

TEST(RhubarbLink, LogFileAtItsLevel) {
  const fs::path dir = LinkDir();
  const std::regex entry(R"(\[\d{4}-\d\d-\d\d \d\d:\d\d:\d\d\] 1 \[(Trace|Debug|Info|Warn|Error|Fatal)\] .+)");
  ASSERT_EQ(Rhubarb(dir, "--logFile log.txt --logLevel info -q speech.wav").rc, 0);
  std::string log = testutil::ReadFile(dir / "log.txt");
  for (const std::string& line : Lines(log)) EXPECT_TRUE(std::regex_match(line, entry)) << line;
  EXPECT_NE(log.find("[Info] Application startup. Input file: speech.wav."), std::string::npos) << log;
  EXPECT_NE(log.find("[Info] Application terminating normally."), std::string::npos) << log;
  EXPECT_EQ(log.find("[Debug]"), std::string::npos) << log;
  ASSERT_EQ(Rhubarb(dir, "--logFile log.txt -q speech.wav").rc, 0);  // Debug by default
  log = testutil::ReadFile(dir / "log.txt");
  EXPECT_NE(log.find("[Debug] Command line: \"./rhubarb\" \"--logFile\" \"log.txt\""), std::string::npos) << log;
  EXPECT_EQ(log.find("[Trace]"), std::string::npos) << log;
  ASSERT_EQ(Rhubarb(dir, "--logFile log.txt --logLevel TRACE -q speech.wav").rc, 0);
  log = testutil::ReadFile(dir / "log.txt");
  EXPECT_NE(log.find("[Trace] Progress: 100%"), std::string::npos) << log;
  EXPECT_EQ(Rhubarb(dir, "--logFile speech.wav -q speech.wav").rc, 1) << "the log never overwrites the input";
  EXPECT_EQ(testutil::ReadFile(dir / "speech.wav").substr(0, 4), "RIFF");
}

TEST(RhubarbLink, ConsoleLevelFiltersStderr) {
  const fs::path dir = LinkDir();
  LinkRun r = Rhubarb(dir, "-q speech.wav");
  EXPECT_EQ(r.rc, 0);
  EXPECT_EQ(r.err, "") << "errors only, by default";
  r = Rhubarb(dir, "-q --consoleLevel info speech.wav");
  EXPECT_NE(r.err.find("[Info] Starting animation.\n"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("[Debug]"), std::string::npos) << r.err;
  r = Rhubarb(dir, "speech.wav");  // not quiet: Rhubarb's first and last lines around the progress
  const std::vector<std::string> lines = Lines(r.err);
  ASSERT_GE(lines.size(), 2u) << r.err;
  EXPECT_EQ(lines.front(), "Generating lip sync data for speech.wav.");
  EXPECT_EQ(lines.back(), "Done.");
}

TEST(RhubarbLink, HelpNamesEveryOption) {
  const fs::path dir = LinkDir();
  const LinkRun r = Rhubarb(dir, "--help");
  EXPECT_EQ(r.rc, 0);
  for (const char* option : {"--output", "--logLevel", "--logFile", "--consoleLevel", "--machineReadable", "--quiet",
                             "--threads", "--extendedShapes", "--dialogFile", "--datUsePrestonBlair", "--datFrameRate",
                             "--exportFormat", "--recognizer", "--version", "--help", "-o,", "-q,", "-d,", "-f,",
                             "-r,", "-h,"})
    EXPECT_NE(r.out.find(option), std::string::npos) << option;
}

}  // namespace
}  // namespace vox
