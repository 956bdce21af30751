// The bad-input corpus (issue 14 point 3), data-driven from bad_inputs.tsv: each case makes its
// inputs, runs the real CLI, and asserts the exit status, one error line naming the file and
// the problem (a regex), no output file and no temporary left behind, and every input as it was
// (byte for byte, or by size and mtime for a sparse giant: a failed run, one refused for writing
// onto its input included, changes none).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <sstream>

#include "cli/bad_input_util.h"
#include "common/shell_util.h"

namespace vox {
namespace {

namespace fs = std::filesystem;

struct Case {
  std::string name, inputs, args, pattern, output;
  int exit = 1;
};

std::vector<Case> ReadCorpus() {
  std::ifstream in(VOX_SOURCE_DIR "/tests/cli/bad_inputs.tsv");
  std::vector<Case> cases;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    std::stringstream s(line);
    for (std::string part; std::getline(s, part, '\t');) f.push_back(part);
    if (f.size() != 6) throw std::runtime_error("bad_inputs.tsv: 6 columns expected: " + line);
    cases.push_back({f[0], f[1], f[2], f[4], f[5], std::stoi(f[3])});
  }
  return cases;
}

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
  return s;
}

// A file as it was: its size and modification time, and its bytes unless it is one of the
// corpus's sparse giants (a header claiming ten hours is a 1.2 GB file of holes: reading it twice
// took 20 s, 100 s under ASan). A write to it would move its mtime.
struct Seen {
  std::uintmax_t size = 0;
  fs::file_time_type mtime;
  std::optional<std::string> bytes;
  bool operator==(const Seen&) const = default;
};
constexpr std::uintmax_t kMaxSnapshotBytes = 64u << 20;

// Every file under `dir` as it is.
std::map<fs::path, Seen> Snapshot(const fs::path& dir) {
  std::map<fs::path, Seen> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) {
      Seen& f = files[e.path()];
      f.size = e.file_size();
      f.mtime = e.last_write_time();
      if (f.size <= kMaxSnapshotBytes) f.bytes = testutil::ReadFile(e.path());
    }
  return files;
}

class BadInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadInput, FailsCleanlyNamingTheFile) {
  const Case& c = GetParam();
  const fs::path dir = testutil::ScratchDir("voxface_bad_inputs") / c.name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  if (c.inputs != "-") {
    std::stringstream s(c.inputs);
    for (std::string spec; std::getline(s, spec, ',');) testutil::MakeInput(spec, dir);
  }
  const std::map<fs::path, Seen> inputs = Snapshot(dir);
  const std::string args = Replace(c.args, "{d}", dir.string());
  // A hang is a failure too: two minutes is ample for inputs this small.
  const auto [rc, text] = testutil::Shell("timeout 120 " + std::string(VOX_CLI_PATH) + " -q " + args);
  EXPECT_EQ(rc, c.exit) << args << "\n" << text;
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
  EXPECT_TRUE(text.rfind("voxface: error: ", 0) == 0 || text.rfind("voxface: usage error: ", 0) == 0) << text;
  const std::regex pattern(Replace(c.pattern, "{d}", dir.string()), std::regex::icase);
  EXPECT_TRUE(std::regex_search(text, pattern)) << "wanted /" << c.pattern << "/ in: " << text;
  if (c.output != "-") {
    EXPECT_FALSE(fs::exists(dir / c.output)) << c.output;
  }
  for (const auto& e : fs::recursive_directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << "left behind: " << e.path();
  EXPECT_FALSE(fs::exists("/sys/voxface-corpus.json"));
  const std::map<fs::path, Seen> after = Snapshot(dir);
  for (const auto& [path, before] : inputs) {
    const auto now = after.find(path);
    EXPECT_TRUE(now != after.end()) << "input gone: " << path;
    if (now != after.end()) {
      EXPECT_TRUE(now->second == before) << "input changed: " << path << " (" << before.size << " bytes before, "
                                         << now->second.size << " after)";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::ValuesIn(ReadCorpus()),
                         [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });

TEST(BadInputCorpus, HasAtLeastFortyCasesCoveringEverySubcommand) {
  const std::vector<Case> cases = ReadCorpus();
  EXPECT_GE(cases.size(), 40u);
  for (const std::string command : {"animate", "lipsync", "features", "track", "train", "eval", "demo", "options", "version"})
    EXPECT_TRUE(std::any_of(cases.begin(), cases.end(), [&](const Case& c) { return c.args.rfind(command + " ", 0) == 0; }))
        << command;
}

}  // namespace
}  // namespace vox
