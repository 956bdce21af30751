// One rule for command-line mistakes (issue 23 point 3): every flag of every command, given a
// value it does not take (out of range, not of its type, not one of its choices, or one that
// would change nothing), is exit 2 with one `voxface: usage error:` line naming the flag, before
// any input is read (the inputs named here do not exist: a check left for later would fail on
// them with exit 1 instead). usage_errors.tsv holds the bad values; a flag it does not list
// fails the completeness test, so a new flag cannot arrive without its range being refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "common/shell_util.h"

namespace vox {
namespace {

// A command line that is complete but for the flag under test; its files need not exist.
const std::map<std::string, std::string>& BaseLines() {
  static const std::map<std::string, std::string> lines = {
      {"animate", "animate in.wav -o out.json"},
      {"lipsync", "lipsync in.wav"},
      {"features", "features in.wav -o out.csv"},
      {"track", "track in.mp4 -o out.csv"},
      {"train", "train in.mp4 -o out.vxf"},
      {"eval", "eval --model m.vxf in.mp4"},
      {"adapt", "adapt in.wav -o out.vxf"},
      {"live", "live --input in.wav"},
      {"demo figure8", "demo figure8 --out scratch-figure8"},
      {"options", "options"},
      {"version", "version"},
  };
  return lines;
}

struct Row {
  int line = 0;
  std::string command, args, flag, pattern;
};

std::vector<Row> ReadTable() {
  std::ifstream in(std::string(VOX_SOURCE_DIR) + "/tests/cli/usage_errors.tsv");
  std::vector<Row> rows;
  std::string text;
  for (int n = 1; std::getline(in, text); ++n) {
    if (text.empty() || text[0] == '#') continue;
    std::vector<std::string> cols;
    std::stringstream ss(text);
    for (std::string c; std::getline(ss, c, '\t');) cols.push_back(c);
    EXPECT_EQ(cols.size(), 4u) << "usage_errors.tsv:" << n << ": " << text;
    if (cols.size() != 4) continue;
    rows.push_back({n, cols[0], cols[1], cols[2], cols[3]});
  }
  return rows;
}

// The long flags that take a value, from the command's --help (CLI11: "  -o,--output TEXT ...").
std::set<std::string> ValueFlags(const std::string& command) {
  const auto [rc, help] = testutil::Cli(command + " --help");
  EXPECT_EQ(rc, 0) << command << " --help: " << help;
  std::set<std::string> flags;
  const std::regex option(R"(^\s+(?:-\w,)?(--[A-Za-z][\w-]*)(?:,[^ ]+)*\s+(\S+))");
  std::stringstream ss(help);
  for (std::string line; std::getline(ss, line);) {
    std::smatch m;
    if (!std::regex_search(line, m, option)) continue;
    // "FLOAT=1", "TEXT:{2d,3d}=2d", "FLOAT:FLOAT in [-60 - 60]=0": the type is what comes first.
    const std::string token = m[2];
    const std::string type = token.substr(0, token.find_first_of(":="));
    if (type.empty() || token.back() == ':') continue;  // "DAT: Preston Blair..." is a description
    // A value's type is upper case (INT, FLOAT, TEXT, WxH...) or a set of choices; a flag's
    // description starts with a capital and a lower-case letter.
    const bool caps = std::all_of(type.begin(), type.end(), [](char c) { return std::isupper(c) || c == 'x'; });
    const bool takes_value = type[0] == '{' || (caps && std::isupper(static_cast<unsigned char>(type[0])));
    if (takes_value && m[1] != "--help") flags.insert(m[1]);
  }
  return flags;
}

TEST(UsageErrors, EveryBadValueIsOneUsageLineNamingTheFlag) {
  const std::vector<Row> rows = ReadTable();
  ASSERT_GT(rows.size(), 40u);
  for (const Row& row : rows) {
    if (row.args == "-") continue;  // a flag that takes any text (a path): nothing to refuse
    ASSERT_TRUE(BaseLines().count(row.command)) << "usage_errors.tsv:" << row.line << ": no base line for "
                                                << row.command;
    // "=..." is the whole line (for a flag the base line already gives, such as -o).
    const std::string args =
        "-q " + (row.args[0] == '=' ? row.args.substr(1) : BaseLines().at(row.command) + " " + row.args);
    const auto [rc, out] = testutil::Cli(args);
    SCOPED_TRACE("usage_errors.tsv:" + std::to_string(row.line) + ": voxface " + args + "\n" + out);
    EXPECT_EQ(rc, 2);
    EXPECT_EQ(testutil::CountLines(out), 1);
    EXPECT_EQ(out.rfind("voxface: usage error: ", 0), 0u);
    EXPECT_NE(out.find(row.flag), std::string::npos) << "the line does not name " << row.flag;
    EXPECT_TRUE(std::regex_search(out, std::regex(row.pattern))) << "no match for /" << row.pattern << "/";
    // The subcommand's own help is the place to read on.
    const std::string command = row.command.substr(0, row.command.find(' '));
    EXPECT_NE(out.find("(see voxface " + command), std::string::npos);
  }
  EXPECT_FALSE(std::filesystem::exists("scratch-figure8"));
}

TEST(UsageErrors, EveryFlagThatTakesAValueIsInTheTable) {
  std::map<std::string, std::set<std::string>> listed;
  for (const Row& row : ReadTable()) listed[row.command].insert(row.flag);
  for (const auto& [command, line] : BaseLines()) {
    const std::set<std::string> flags = ValueFlags(command);
    if (command == "animate" || command == "train" || command == "track") {
      EXPECT_GT(flags.size(), 5u) << command;
    }
    for (const std::string& flag : flags)
      EXPECT_TRUE(listed[command].count(flag))
          << command << " " << flag << " takes a value but tests/cli/usage_errors.tsv has no bad value for it "
          << "(or '-' where any text is valid)";
  }
}

// A value of the wrong type is refused for every typed flag, whatever the table says.
TEST(UsageErrors, NumbersThatAreNotNumbersAreUsageErrors) {
  for (const auto& [command, line] : BaseLines()) {
    const auto [rc, help] = testutil::Cli(command + " --help");
    std::stringstream ss(help);
    const std::regex numeric(R"(^\s+(?:-\w,)?(--[A-Za-z][\w-]*)\s+(INT|FLOAT|UINT|NUMBER)\b)");
    for (std::string text; std::getline(ss, text);) {
      std::smatch m;
      if (!std::regex_search(text, m, numeric)) continue;
      const std::string args = "-q " + line + " " + std::string(m[1]) + " abc";
      const auto [code, out] = testutil::Cli(args);
      EXPECT_EQ(code, 2) << args << ": " << out;
      EXPECT_EQ(testutil::CountLines(out), 1) << args << ": " << out;
      EXPECT_NE(out.find(std::string(m[1])), std::string::npos) << args << ": " << out;
    }
  }
}

TEST(UsageErrors, HelpAndUnknownCommandsSayWhatTheyAre) {
  const auto [help_rc, help] = testutil::Cli("help animate");
  EXPECT_EQ(help_rc, 0) << help;
  EXPECT_NE(help.find("--gain"), std::string::npos) << help;
  const auto [top_rc, top] = testutil::Cli("help");
  EXPECT_EQ(top_rc, 0) << top;
  EXPECT_NE(top.find("Subcommands:"), std::string::npos) << top;
  for (const std::string& args : {std::string("frobnicate"), std::string("help frobnicate")}) {
    const auto [rc, out] = testutil::Cli(args);
    EXPECT_EQ(rc, 2) << out;
    EXPECT_EQ(testutil::CountLines(out), 1) << out;
    EXPECT_NE(out.find("unknown command 'frobnicate'"), std::string::npos) << out;
    EXPECT_NE(out.find("animate"), std::string::npos) << out;  // the commands are listed
  }
}

// -q and -v are global: after the subcommand too.
TEST(UsageErrors, GlobalFlagsWorkAnywhereOnTheLine) {
  const auto [rc, out] = testutil::Cli("options -q");
  EXPECT_EQ(rc, 0) << out;
  const auto [rc2, out2] = testutil::Cli("animate in.wav -o out.json -q");
  EXPECT_EQ(rc2, 1) << out2;  // the missing input, not an unexpected -q
  EXPECT_NE(out2.find("in.wav"), std::string::npos) << out2;
}

}  // namespace
}  // namespace vox
